// Quality summaries as JSON and text (see report.h).
#include "io/report.h"

#include "mesher/core/point_text.h"

#include <fmt/format.h>

#include <cmath>

namespace plaster::io {

namespace {
nlohmann::json histogram_json(const Histogram& h) {
  nlohmann::json edges = nlohmann::json::array();
  for (double e : h.edges) edges.push_back(std::isinf(e) ? nlohmann::json("inf") : nlohmann::json(e));
  return {{"edges", edges}, {"counts", h.counts}};
}
}  // namespace

nlohmann::json quality_json(const QualitySummary& s) {
  return {
      {"hexes", s.hexes},
      {"nodes", s.nodes},
      {"inverted", s.inverted},
      {"inverted_corners", s.inverted_corners},
      {"min_scaled_jacobian", s.min_scaled_jacobian},
      {"mean_scaled_jacobian", s.mean_scaled_jacobian},
      {"worst_hex", s.hexes == 0 ? nlohmann::json(nullptr)
                                 : nlohmann::json{{"id", s.worst_hex},
                                                  {"centre", {s.worst_hex_centre.x(), s.worst_hex_centre.y(),
                                                              s.worst_hex_centre.z()}}}},
      {"p01_scaled_jacobian", s.p01_scaled_jacobian},
      {"p05_scaled_jacobian", s.p05_scaled_jacobian},
      {"p25_scaled_jacobian", s.p25_scaled_jacobian},
      {"median_scaled_jacobian", s.median_scaled_jacobian},
      {"mean_corner_condition", s.mean_corner_condition},
      {"max_corner_condition", s.max_corner_condition},
      {"volume", s.volume},
      {"histogram",
       {{"scaled_jacobian", histogram_json(s.scaled_jacobian_histogram)},
        {"corner_condition", histogram_json(s.corner_condition_histogram)}}},
  };
}

std::string quality_text(const QualitySummary& s) {
  std::string t;
  t += fmt::format("hexes                    {}\n", s.hexes);
  t += fmt::format("nodes                    {}\n", s.nodes);
  t += fmt::format("inverted hexes           {} ({} corners)\n", s.inverted, s.inverted_corners);
  t += fmt::format("scaled Jacobian          min {:.4f}  p1 {:.4f}  p5 {:.4f}  median {:.4f}  mean {:.4f}\n",
                   s.min_scaled_jacobian, s.p01_scaled_jacobian, s.p05_scaled_jacobian,
                   s.median_scaled_jacobian, s.mean_scaled_jacobian);
  if (s.hexes > 0)
    t += fmt::format("worst hex                {} at {}\n", s.worst_hex, point_text(s.worst_hex_centre));
  t += fmt::format("corner condition (3=best) mean {:.4f}  max {:.4f}  (non-inverted corners)\n",
                   s.mean_corner_condition, s.max_corner_condition);
  t += fmt::format("volume                   {:.6g}\n", s.volume);
  return t;
}

std::string quality_comparison_text(const std::string& name_a, const QualitySummary& a,
                                    const std::string& name_b, const QualitySummary& b) {
  std::string t = fmt::format("{:<28} {:>16} {:>16}\n", "", name_a.substr(name_a.find_last_of('/') + 1),
                              name_b.substr(name_b.find_last_of('/') + 1));
  const auto row = [&](const char* label, double x, double y, const char* format) {
    t += fmt::format("{:<28} {:>16} {:>16}\n", label, fmt::format(fmt::runtime(format), x), fmt::format(fmt::runtime(format), y));
  };
  row("hexes", a.hexes, b.hexes, "{:.0f}");
  row("nodes", a.nodes, b.nodes, "{:.0f}");
  row("inverted hexes", a.inverted, b.inverted, "{:.0f}");
  row("min scaled Jacobian", a.min_scaled_jacobian, b.min_scaled_jacobian, "{:.4f}");
  row("p1 scaled Jacobian", a.p01_scaled_jacobian, b.p01_scaled_jacobian, "{:.4f}");
  row("median scaled Jacobian", a.median_scaled_jacobian, b.median_scaled_jacobian, "{:.4f}");
  row("mean scaled Jacobian", a.mean_scaled_jacobian, b.mean_scaled_jacobian, "{:.4f}");
  row("mean corner condition", a.mean_corner_condition, b.mean_corner_condition, "{:.4f}");
  row("max corner condition", a.max_corner_condition, b.max_corner_condition, "{:.4g}");
  row("volume", a.volume, b.volume, "{:.6g}");
  return t;
}

}  // namespace plaster::io
