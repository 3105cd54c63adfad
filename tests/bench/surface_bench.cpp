// surface_bench: times surface preparation (self-intersection check, orientation, sharp edges,
// isotropic remeshing) on a ~100k-triangle input, next to gmsh remeshing the same STL; prints JSON.
#include "front/prepare_surface.h"
#include "io/surface_io.h"
#include "tests/support/run_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

using namespace plaster;

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times surface preparation of a ~100k-triangle surface against gmsh"};
  std::string model = test::source("models/bracket_cad.stl");
  int triangles = 100000;
  double size = 0;
  app.add_option("--model", model, "closed surface to densify and then remesh");
  app.add_option("--triangles", triangles, "size of the densified input");
  app.add_option("--size", size,
                 "time the model as it is (not densified), remeshed to this size: e.g. a CAD export's "
                 "long, thin triangles");
  CLI11_PARSE(app, argc, argv);

  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("plaster-surface-bench-{}", getpid());
  fs::create_directories(dir);
  // Input: the model as it is with --size; else remeshed (untimed) to about `triangles`
  // triangles, area-equivalent size, and timed at 1.5 × that edge length (a typical coarsening).
  const SurfaceMesh model_mesh = io::read_surface(model);
  SurfaceMesh input = model_mesh;
  if (!(size > 0)) {
    double area = 0;
    for (auto f : model_mesh.faces()) {  // fan-triangulated polygon area
      std::vector<OpenMesh::Vec3d> p;
      for (auto v : model_mesh.fv_range(f)) p.push_back(model_mesh.point(v));
      for (std::size_t k = 1; k + 1 < p.size(); ++k) area += 0.5 * OpenMesh::cross(p[k] - p[0], p[k + 1] - p[0]).norm();
    }
    front::SurfaceOptions dense;
    dense.size = std::sqrt(area / (triangles * std::sqrt(3.0) / 4));
    input = front::prepare_surface(model_mesh, dense, model).mesh;
    size = 1.5 * dense.size;
  }
  const fs::path input_path = dir / "input.stl";
  io::write_surface(input_path, input);

  // plaster: read + prepare.
  front::SurfaceOptions o;
  o.size = size;
  auto start = std::chrono::steady_clock::now();
  const SurfaceMesh read = io::read_surface(input_path);
  const double read_seconds = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const front::PreparedSurface prepared = front::prepare_surface(read, o, "bench");
  const double prepare_seconds = seconds_since(start);

  // gmsh: classify the STL at the same feature angle, rebuild a geometry, remesh to the same size.
  const fs::path geo = dir / "remesh.geo";
  std::ofstream(geo) << fmt::format(
      "Merge \"{}\";\nClassifySurfaces{{40 * Pi / 180, 1, 1, Pi}};\nCreateGeometry;\n"
      "Mesh.MeshSizeMin = {};\nMesh.MeshSizeMax = {};\n",
      input_path.string(), o.size, o.size);
  start = std::chrono::steady_clock::now();
  const auto gmsh = test::run_command(fmt::format("gmsh -2 {} -o {} -v 1", geo.string(), (dir / "gmsh.stl").string()));
  const double gmsh_seconds = seconds_since(start);
  std::size_t gmsh_triangles = 0;
  if (gmsh.exit_code == 0) {
    try {
      gmsh_triangles = io::read_surface(dir / "gmsh.stl").n_faces();
    } catch (const std::exception&) {
    }
  }
  const nlohmann::json out = {
      {"model", model},
      {"input_triangles", read.n_faces()},
      {"size", o.size},
      {"plaster", {{"read_seconds", read_seconds}, {"prepare_seconds", prepare_seconds},
                   {"output_triangles", prepared.mesh.n_faces()}}},
      {"gmsh", {{"seconds", gmsh_seconds}, {"exit_code", gmsh.exit_code},
                {"output_triangles", gmsh_triangles}}},
  };
  fmt::print("{}\n", out.dump(2));
  fs::remove_all(dir);
  return 0;
}
