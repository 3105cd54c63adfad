// Self-contained HTML quality report (see html_report.h).
#include "io/html_report.h"

#include "io/atomic_file.h"
#include "mesher/core/error.h"
#include "mesher/core/hex_element.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace plaster::io {

namespace {
std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// A bar chart of a histogram as inline SVG; bar labels are the bins' lower edges.
std::string histogram_svg(const Histogram& h, const std::string& caption) {
  const int width = 640, height = 240, left = 50, bottom = 40, top = 20;
  const std::size_t peak = std::max<std::size_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  const double bar = double(width - left - 10) / h.counts.size();
  std::string s = fmt::format("<figure><svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' "
                              "font-family='sans-serif' font-size='10'>\n", width, height);
  s += fmt::format("<text x='{}' y='12'>max count {}</text>\n", left, peak);
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    const double bh = double(h.counts[i]) / peak * (height - bottom - top);
    const double x = left + i * bar;
    s += fmt::format("<rect x='{:.1f}' y='{:.1f}' width='{:.1f}' height='{:.1f}' fill='steelblue'><title>{}</title></rect>\n",
                     x, height - bottom - bh, bar - 1, bh, h.counts[i]);
    s += fmt::format("<text x='{:.1f}' y='{}' text-anchor='end' transform='rotate(-60 {:.1f} {})'>{:.3g}</text>\n",
                     x + bar / 2, height - bottom + 12, x + bar / 2, height - bottom + 12, h.edges[i]);
  }
  s += fmt::format("</svg><figcaption>{}</figcaption></figure>\n", escape(caption));
  return s;
}
}  // namespace

void write_html_report(const std::string& path, const std::string& title, const HexMesh& mesh,
                       const QualitySummary& q, const HexQualityArrays& arrays, std::size_t worst,
                       const std::vector<std::pair<std::string, double>>& seconds,
                       const std::vector<std::string>& warnings, const std::vector<HtmlTable>& tables) {
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" + escape(title) +
                  "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
                  "td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}</style></head><body>\n";
  h += "<h1>" + escape(title) + "</h1>\n<h2>Summary</h2>\n<table>\n";
  const auto row = [&](const std::string& k, const std::string& v) { h += "<tr><th>" + k + "</th><td>" + v + "</td></tr>\n"; };
  row("hexes", std::to_string(q.hexes));
  row("nodes", std::to_string(q.nodes));
  row("inverted hexes", std::to_string(q.inverted));
  row("min scaled Jacobian", fmt::format("{:.4f}", q.min_scaled_jacobian));
  row("p1 / p5 / median scaled Jacobian",
      fmt::format("{:.4f} / {:.4f} / {:.4f}", q.p01_scaled_jacobian, q.p05_scaled_jacobian, q.median_scaled_jacobian));
  row("mean scaled Jacobian", fmt::format("{:.4f}", q.mean_scaled_jacobian));
  row("mean / max corner condition (3 = perfect)", fmt::format("{:.4f} / {:.4g}", q.mean_corner_condition, q.max_corner_condition));
  row("volume", fmt::format("{:.6g}", q.volume));
  h += "</table>\n";
  if (!warnings.empty()) {
    h += "<h2>Warnings</h2>\n<ul>\n";
    for (const std::string& w : warnings) h += "<li>" + escape(w) + "</li>\n";
    h += "</ul>\n";
  }
  h += "<h2>Histograms</h2>\n";
  h += histogram_svg(q.scaled_jacobian_histogram, "per-hex scaled Jacobian (min over its corners; 1 = ideal)");
  h += histogram_svg(q.corner_condition_histogram, "corner condition number κ (3 = perfect corner)");

  std::vector<std::size_t> order(arrays.scaled_jacobian.size());
  std::iota(order.begin(), order.end(), 0);
  const std::size_t n = std::min(worst, order.size());
  std::partial_sort(order.begin(), order.begin() + n, order.end(),
                    [&](std::size_t a, std::size_t b) { return arrays.scaled_jacobian[a] < arrays.scaled_jacobian[b]; });
  h += fmt::format("<h2>The {} worst hexes</h2>\n<table><tr><th>hex id</th><th>scaled Jacobian</th>"
                   "<th>condition (max κ/3)</th><th>centroid x</th><th>y</th><th>z</th></tr>\n", n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c = order[k];
    const Vec3 centre = hex_centre(hex_points(mesh, c));
    h += fmt::format("<tr><td>{}</td><td>{:.4f}</td><td>{:.4g}</td><td>{:.6g}</td><td>{:.6g}</td><td>{:.6g}</td></tr>\n",
                     c, arrays.scaled_jacobian[c], arrays.condition[c], centre.x(), centre.y(), centre.z());
  }
  h += "</table>\n";
  if (!seconds.empty()) {
    h += "<h2>Seconds per stage</h2>\n<table>\n";
    for (const auto& [stage, s] : seconds) row(escape(stage), fmt::format("{:.3f}", s));
    h += "</table>\n";
  }
  for (const HtmlTable& t : tables) {
    h += "<h2>" + escape(t.heading) + "</h2>\n<table><tr>";
    for (const std::string& c : t.columns) h += "<th>" + escape(c) + "</th>";
    h += "</tr>\n";
    for (const auto& cells : t.rows) {
      h += "<tr>";
      for (const std::string& c : cells) h += "<td>" + escape(c) + "</td>";
      h += "</tr>\n";
    }
    h += "</table>\n";
  }
  h += "</body></html>\n";
  write_stream_atomically(path, [&](std::ostream& out) { out << h; });
}

}  // namespace plaster::io
