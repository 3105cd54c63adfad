// `plaster mesh IN -o OUT.vtu`: the main job — closed surface to checked all-hex mesh.
#include "io/atomic_file.h"
#include "io/file_names.h"
#include "io/hex_mesh_io.h"
#include "io/html_report.h"
#include "io/report.h"
#include "io/surface_io.h"
#include "mesher/cli/commands.h"
#include "mesher/core/error.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/point_text.h"
#include "mesher/core/quality.h"
#include "mesher/mesh_pipeline.h"
#include "mesher/tetgen_process.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace plaster::cli {

namespace {
// Per node, the worst scaled Jacobian of the corners at it (for finding bad spots in ParaView).
std::vector<double> worst_corner_per_node(const HexMesh& mesh) {
  std::vector<double> worst(mesh.points.size(), 1.0);
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const HexPoints x = hex_points(mesh, c);
    for (int k = 0; k < 8; ++k)
      worst[mesh.hexes[c][k]] = std::min(worst[mesh.hexes[c][k]], corner_scaled_jacobian(corner_jacobian(x, k)));
  }
  return worst;
}

nlohmann::json report_json(const std::string& input, const std::string& output,
                           const mesher::MeshResult& r, const QualitySummary& q, double total_seconds) {
  nlohmann::json seconds = nlohmann::json::object();
  for (const auto& s : r.seconds) seconds[s.stage] = s.seconds;
  seconds["total"] = total_seconds;
  std::size_t layer_hexes = 0;
  for (auto n : r.hexes_per_layer) layer_hexes += n;
  nlohmann::json j = io::quality_json(q);
  j["input"] = input;
  j["output"] = output;
  j["size"] = r.size;
  // The sharpest feature edge and corner, the narrowest corner cone (null where there is none)
  // and the minimum scaled Jacobian they allow: how far this mesh's minimum is from what the
  // part's shape permits.
  const auto feature_angle = [](const front::FeatureAngle& a) {
    return a.degrees < 360 ? nlohmann::json{{"degrees", a.degrees}, {"at", {a.at.x(), a.at.y(), a.at.z()}}}
                           : nlohmann::json(nullptr);
  };
  j["surface"] = {{"triangles", r.surface_triangles},
                  {"feature_edges", r.surface_features},
                  {"sharpest_feature_edge", feature_angle(r.sharpest.edge)},
                  {"sharpest_feature_corner", feature_angle(r.sharpest.corner)},
                  {"narrowest_corner_cone",
                   r.sharpest.cone.scaled_jacobian < 1
                       ? nlohmann::json{{"scaled_jacobian_ceiling", r.sharpest.cone.scaled_jacobian},
                                        {"at", {r.sharpest.cone.at.x(), r.sharpest.cone.at.y(), r.sharpest.cone.at.z()}}}
                       : nlohmann::json(nullptr)},
                  {"scaled_jacobian_ceiling", front::scaled_jacobian_ceiling(r.sharpest)}};
  j["front"] = {{"layers", r.hexes_per_layer.size()},
                {"hexes_per_layer", r.hexes_per_layer},
                {"stop_reason", r.layer_stop_reason},
                {"collisions", r.layer_collisions}};
  if (!r.layer_trials.empty()) {
    nlohmann::json trials = nlohmann::json::array();
    for (const auto& [layers, min_sj] : r.layer_trials) trials.push_back({{"layers", layers}, {"min_scaled_jacobian", min_sj}});
    j["front"]["layer_trials"] = trials;
  }
  // The remedies and sizes tried (null for a minimum where it made no mesh).
  const auto trials = [](const std::vector<mesher::MeshResult::Trial>& tried) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& t : tried) {
      nlohmann::json one{{"size", t.size},
                         {"min_scaled_jacobian", std::isnan(t.min_scaled_jacobian) ? nlohmann::json(nullptr)
                                                                                    : nlohmann::json(t.min_scaled_jacobian)},
                         {"seconds", t.seconds},
                         {"outcome", t.outcome},
                         {"kept", t.kept}};
      if (!t.remedy.empty()) one["remedy"] = t.remedy;
      list.push_back(one);
    }
    return list;
  };
  if (!r.remedy_trials.empty()) j["remedy_trials"] = trials(r.remedy_trials);
  if (!r.size_trials.empty()) j["size_trials"] = trials(r.size_trials);
  j["regions"] = {{"layers", layer_hexes}, {"core", r.core.hexes}};
  j["core"] = {{"tetrahedra", r.core.tetrahedra}, {"tetgen_switches", r.core.switches},
               {"peeled_tetrahedra", r.core.peeled}, {"steiner_points", r.core.steiner_points},
               {"steiner_limit", r.core.steiner_limit}};
  j["optimisation"] = {{"moves", r.optimisation.moves},
                       {"min_scaled_jacobian_before", r.optimisation.min_scaled_jacobian_before},
                       {"mean_corner_condition_before", r.condition_before_optimising}};
  j["check"] = {{"ok", r.check.ok},
                {"interior_faces", r.check.interior_faces},
                {"boundary_faces", r.check.boundary.size()},
                {"boundary_distance", r.boundary_distance},
                {"boundary_distance_over_diagonal", r.boundary_distance / r.bounding_diagonal},
                {"volume_error", mesher::volume_error(r)}};
  j["seconds"] = seconds;
  j["hexes_per_second"] = total_seconds > 0 ? q.hexes / total_seconds : 0.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  j["peak_memory_mb"] = usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
  j["warnings"] = r.warnings;
  return j;
}
}  // namespace

Action add_mesh_command(CLI::App& app) {
  struct Options {
    std::string input, output, report;
    mesher::MeshOptions mesh;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "mesh",
      "Mesh a closed surface (STL, OFF, OBJ, PLY) into a conforming all-hex mesh: the surface is "
      "checked, oriented and remeshed to size h (quads are triangulated), hex layers are plastered "
      "inward, the remaining void is filled with TetGen tetrahedra split into 4 hexes each, the "
      "mesh is smoothed and self-checked, and only a mesh that passes is written.");
  sub->add_option("IN", o->input, "closed surface")->required();
  sub->add_option("-o,--output", o->output,
                  "hex mesh: .vtu .vtk (with quality arrays), .exo (Exodus II), .msh (Gmsh 4.1), .inp (Abaqus C3D8)")
      ->required()
      ->check(writable_file());
  add_surface_options(*sub, o->mesh.surface);
  sub->add_option("--layers", o->mesh.layers.max_layers,
                  "number of hex layers (default: automatic, until the fronts would collide, a layer "
                  "would be poor, or no room is left for the core; one or two fewer where the core "
                  "left between close fronts is poor)")
      ->check(CLI::Range(0, 100));
  sub->add_flag("--shell-only", o->mesh.shell_only, "write only the layers (no core)");
  sub->add_option("--max-hexes", o->mesh.max_hexes,
                  "refuse inputs whose mesh would exceed this many hexes (default 20000000)")
      ->check(positive_number());
  sub->add_option("--report", o->report,
                  "write a report: JSON (quality, regions, seconds per stage), or with .html a "
                  "self-contained page with histograms, the 20 worst hexes and seconds per stage")
      ->check(writable_file());
  sub->add_flag("-q,--quiet", o->quiet, "no progress or summary on stderr");
  return [o] {
    mesher::start_tetgen_process();  // while this process is small (see its header)
    const auto start = std::chrono::steady_clock::now();
    const bool show = !o->quiet && isatty(fileno(stderr));
    const auto progress = [&](const std::string& stage, double fraction) {
      if (show)
        fmt::print(stderr, "\rplaster: {:<10} {:3.0f}% {:7.1f} s", stage, 100 * fraction,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    };
    io::check_hex_mesh_extension(o->output);
    io::SurfaceReadReport read;
    const SurfaceMesh input = io::read_surface(o->input, &read);
    const mesher::MeshResult r = mesher::mesh_surface(input, o->mesh, o->input, progress);
    const QualitySummary q = summarize_quality(r.mesh);
    const HexQualityArrays arrays = hex_quality_arrays(r.mesh);
    std::vector<double> region(r.region.begin(), r.region.end());
    io::write_hex_mesh(o->output, r.mesh,
                       {{"scaled_jacobian", arrays.scaled_jacobian}, {"condition", arrays.condition}, {"region", region}},
                       {{"worst_corner_scaled_jacobian", worst_corner_per_node(r.mesh)}});
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o->report.empty() && io::lower_extension(o->report) == ".html") {
      std::vector<std::pair<std::string, double>> seconds;
      for (const auto& s : r.seconds) seconds.emplace_back(s.stage, s.seconds);
      seconds.emplace_back("total", total);
      // The remedies and sizes tried, as the JSON report's remedy_trials and size_trials.
      std::vector<io::HtmlTable> tables;
      const auto trials = [&tables](const std::string& heading, const std::vector<mesher::MeshResult::Trial>& tried,
                                    bool remedies) {
        if (tried.empty()) return;
        io::HtmlTable t{heading, {"size", "min scaled Jacobian", "seconds", "kept", "outcome"}, {}};
        if (remedies) t.columns.insert(t.columns.begin(), "remedy");
        for (const auto& x : tried) {
          t.rows.push_back({fmt::format("{:.4g}", x.size),
                            std::isnan(x.min_scaled_jacobian) ? "no mesh" : fmt::format("{:.4f}", x.min_scaled_jacobian),
                            fmt::format("{:.2f}", x.seconds), x.kept ? "yes" : "no", x.outcome});
          if (remedies) t.rows.back().insert(t.rows.back().begin(), x.remedy);
        }
        tables.push_back(std::move(t));
      };
      trials("Remedies tried", r.remedy_trials, true);
      trials("Sizes tried", r.size_trials, false);
      io::write_html_report(o->report, o->input + " → " + o->output, r.mesh, q, arrays, 20, seconds, r.warnings,
                            tables);
    } else if (!o->report.empty()) {
      const nlohmann::json j = report_json(o->input, o->output, r, q, total);
      io::write_stream_atomically(o->report, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
    }
    if (!o->quiet) {
      if (show) fmt::print(stderr, "\r");
      for (const auto& w : read.warnings) fmt::print(stderr, "plaster: warning: {}\n", w);
      for (const auto& w : r.warnings) fmt::print(stderr, "plaster: warning: {}\n", w);
      fmt::print(stderr,
                 "{}: {} hexes ({} layers, {} core), min SJ {:.3f} (hex {} near {}), mean SJ {:.3f}, mean corner κ "
                 "{:.3f}, {:.2f} s\n",
                 o->output, q.hexes, r.hexes_per_layer.size(), r.core.hexes, q.min_scaled_jacobian, q.worst_hex,
                 point_text(q.worst_hex_centre, 4), q.mean_scaled_jacobian, q.mean_corner_condition, total);
    }
    return 0;
  };
}

}  // namespace plaster::cli
