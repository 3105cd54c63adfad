// mesh_bench: plaster mesh and gmsh's all-hex path (reparametrised STL, tets subdivided into hexes,
// Mesh.SubdivisionAlgorithm = 2) on each model at the same size, in one run; both rated by
// `plaster quality`. Prints a Markdown table and writes JSON.
#include "tests/support/run_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

using namespace plaster;
namespace fs = std::filesystem;

namespace {
struct Case {
  std::string model;
  double size;
};

struct Run {
  bool ok = false;
  double seconds = 0;
  nlohmann::json quality;
  std::string error;
};

Run timed(const std::string& command, const fs::path& mesh) {
  Run r;
  fs::remove(mesh);
  const auto start = std::chrono::steady_clock::now();
  const auto result = test::run_command(command);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.exit_code != 0 || !fs::exists(mesh)) {
    r.error = result.err.substr(0, 300);
    return r;
  }
  const auto q = test::run_command(test::bin("plaster") + " quality --json " + mesh.string());
  if (q.exit_code != 0) {
    r.error = q.err.substr(0, 300);
    return r;
  }
  r.quality = nlohmann::json::parse(q.out);
  r.ok = true;
  return r;
}

nlohmann::json row(const Run& r) {
  if (!r.ok) return {{"valid", false}, {"seconds", r.seconds}, {"error", r.error}};
  const std::size_t hexes = r.quality["hexes"];
  const std::size_t inverted = r.quality["inverted"];
  return {{"hexes", hexes},
          {"seconds", r.seconds},
          {"hex_per_second", hexes / r.seconds},
          {"inverted", inverted},
          {"min_scaled_jacobian", r.quality["min_scaled_jacobian"]},
          {"mean_scaled_jacobian", r.quality["mean_scaled_jacobian"]},
          {"mean_corner_condition", r.quality["mean_corner_condition"]},
          {"valid", inverted == 0 && r.quality["other_cell_count"].get<std::size_t>() == 0}};
}

std::string cell(const nlohmann::json& j) {
  if (!j["valid"].get<bool>() && !j.contains("hexes")) return "failed | | | | | | ";
  return fmt::format("{} | {:.2f} | {:.0f} | {} | {:.3f} | {:.3f} | {:.3f}", j["hexes"].get<std::size_t>(),
                     j["seconds"].get<double>(), j["hex_per_second"].get<double>(), j["inverted"].get<std::size_t>(),
                     j["min_scaled_jacobian"].get<double>(), j["mean_scaled_jacobian"].get<double>(),
                     j["mean_corner_condition"].get<double>());
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"plaster mesh next to gmsh's all-hex subdivision, same models and sizes"};
  std::string json_path = "mesh_bench.json";
  app.add_option("--json", json_path, "where to write the JSON results");
  CLI11_PARSE(app, argc, argv);

  const std::vector<Case> cases = {{"sphere.stl", 1.2},   {"torus.stl", 1.0},  {"cube.stl", 1.5},
                                   {"lbracket.stl", 1.5}, {"plate.stl", 1.0},  {"cad_cylinder.stl", 1.5},
                                   {"bracket_cad.stl", 2.0}, {"wedge.stl", 1.0}, {"cone.stl", 0.4},
                                   {"flange.stl", 0.75}, {"dumbbell.stl", 1.5}};
  const fs::path dir = fs::temp_directory_path() / fmt::format("plaster-mesh-bench-{}", getpid());
  fs::create_directories(dir);
  nlohmann::json results = nlohmann::json::array();
  fmt::print("| model | h | mesher | hexes | seconds | hex/s | inverted | min SJ | mean SJ | mean κ | valid |\n");
  fmt::print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Case& c : cases) {
    const std::string model = test::source("models/" + c.model);
    const fs::path ours = dir / "plaster.vtu";
    const Run p = timed(fmt::format("{} mesh {} -o {} --size {} -q", test::bin("plaster"), model, ours.string(), c.size), ours);
    const fs::path geo = dir / "gmsh.geo", theirs = dir / "gmsh.vtk";
    std::ofstream(geo) << fmt::format(
        "Merge \"{}\";\nClassifySurfaces{{40 * Pi / 180, 1, 1, Pi}};\nCreateGeometry;\n"
        "Surface Loop(1) = Surface{{:}};\nVolume(1) = {{1}};\nPhysical Volume(1) = {{1}};\n"
        "Mesh.MeshSizeMin = {};\nMesh.MeshSizeMax = {};\nMesh.SubdivisionAlgorithm = 2;\n",
        model, c.size, c.size);
    const Run g = timed(fmt::format("gmsh -3 {} -format vtk -o {} -v 1", geo.string(), theirs.string()), theirs);
    const nlohmann::json pr = row(p), gr = row(g);
    fmt::print("| {} | {} | plaster | {} | {} |\n", c.model, c.size, cell(pr), pr["valid"].get<bool>() ? "yes" : "no");
    fmt::print("| {} | {} | gmsh | {} | {} |\n", c.model, c.size, cell(gr), gr["valid"].get<bool>() ? "yes" : "no");
    results.push_back({{"model", c.model}, {"size", c.size}, {"plaster", pr}, {"gmsh", gr}});
  }
  std::ofstream(json_path) << results.dump(2) << "\n";
  fs::remove_all(dir);
  return 0;
}
