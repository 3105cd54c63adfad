// `plaster quality MESH [--json]`: Knupp node-Jacobian quality of an existing hex mesh.
#include "io/hex_mesh_io.h"
#include "io/html_report.h"
#include "io/report.h"
#include "mesher/cli/commands.h"
#include "mesher/core/quality.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

namespace plaster::cli {

Action add_quality_command(CLI::App& app) {
  struct Options {
    std::string mesh;
    std::string output;
    std::string compare;
    std::string html;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "quality",
      "Report the quality of a hex mesh (.vtu or legacy .vtk): scaled Jacobian per hex (min over "
      "its 8 corners, 1 = ideal) and Knupp's corner condition number (3 = perfect corner).");
  sub->add_option("MESH", o->mesh, "hex mesh file (.vtu, .vtk)")->required();
  sub->add_flag("--json", o->json, "print one JSON object instead of a table");
  sub->add_option("--html", o->html, "also write a self-contained HTML report (histograms, worst hexes)")
      ->check(writable_file());
  sub->add_option("--compare", o->compare,
                  "a second hex mesh to rate next to the first (e.g. another mesher's on the same model)");
  sub->add_option("-o,--output", o->output,
                  "also write the hexes (.vtu/.vtk) with cell arrays scaled_jacobian and condition")
      ->check(writable_file());
  return [o] {
    const io::HexMeshFile file = io::read_hex_mesh(o->mesh);
    const QualitySummary summary = summarize_quality(file.mesh);
    const HexQualityArrays q =
        o->html.empty() && o->output.empty() ? HexQualityArrays{} : hex_quality_arrays(file.mesh);
    if (!o->html.empty()) io::write_html_report(o->html, o->mesh, file.mesh, summary, q, 20);
    if (!o->output.empty()) {
      io::write_hex_mesh(o->output, file.mesh,
                         {{"scaled_jacobian", q.scaled_jacobian}, {"condition", q.condition}});
    }
    std::size_t other = 0;
    for (const auto& [type, count] : file.other_cells) {
      other += count;
      fmt::print(stderr, "plaster: warning: {}: {} {} cells are not hexahedra and were not rated\n",
                 o->mesh, count, type);
    }
    if (!o->compare.empty()) {
      const QualitySummary other = summarize_quality(io::read_hex_mesh(o->compare).mesh);
      if (o->json) {
        fmt::print("{}\n", nlohmann::json{{o->mesh, io::quality_json(summary)}, {o->compare, io::quality_json(other)}}.dump(2));
      } else {
        fmt::print("{}", io::quality_comparison_text(o->mesh, summary, o->compare, other));
      }
      return 0;
    }
    if (o->json) {
      nlohmann::json j = io::quality_json(summary);
      j["file"] = o->mesh;
      j["other_cells"] = file.other_cells;
      j["other_cell_count"] = other;
      fmt::print("{}\n", j.dump(2));
    } else {
      fmt::print("{}\n{}", o->mesh, io::quality_text(summary));
    }
    return 0;
  };
}

}  // namespace plaster::cli
