// optimise_bench: times the optimiser alone on a real mesh whose interior nodes were jittered
// (seeded, so every run and every binary optimises the same input); prints JSON.
#include "io/hex_mesh_io.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/hex_faces.h"
#include "mesher/core/optimise.h"
#include "mesher/core/quality.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <random>

using namespace plaster;

int main(int argc, char** argv) {
  CLI::App app{"Times the optimiser on a hex mesh with jittered interior nodes"};
  std::string mesh_path, json_path;
  double jitter = 0.15;
  int repeats = 5;
  OptimiseOptions options;
  app.add_option("mesh", mesh_path, "hex mesh (.vtu or .vtk), e.g. one `plaster mesh` wrote")->required();
  app.add_option("--jitter", jitter, "interior nodes moved by up to this share of their shortest hex edge");
  app.add_option("--repeats", repeats, "optimiser runs on fresh copies of the input (the fastest is reported)")
      ->check(CLI::PositiveNumber);
  app.add_option("--descent-sweeps", options.condition_sweeps, "passes of the Σκ² descent (the optimiser's default otherwise)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--json", json_path, "also write the result here");
  CLI11_PARSE(app, argc, argv);

  const HexMesh mesh = io::read_hex_mesh(mesh_path).mesh;
  // Boundary nodes stay where they are (the pipeline slides them on the input; no input here).
  std::vector<char> mobility(mesh.points.size(), kFree);
  for (const FaceUse& f : boundary_faces(mesh))
    for (int v : f.oriented) mobility[v] = kFixed;
  std::vector<double> shortest(mesh.points.size(), std::numeric_limits<double>::infinity());
  for (const Hex& h : mesh.hexes)
    for (int k = 0; k < 8; ++k)
      for (int n : kHexCornerNeighbours[k]) {
        const double edge = (mesh.points[h[k]] - mesh.points[h[n]]).norm();
        shortest[h[k]] = std::min(shortest[h[k]], edge);
      }
  HexMesh input = mesh;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (std::size_t v = 0; v < input.points.size(); ++v)
    if (mobility[v] == kFree) input.points[v] += jitter * shortest[v] * Vec3(unit(rng), unit(rng), unit(rng));
  const QualitySummary before = summarize_quality(input);

  std::vector<double> seconds;
  OptimiseResult result;
  HexMesh m;
  for (int r = 0; r < repeats; ++r) {
    m = input;
    const auto start = std::chrono::steady_clock::now();
    result = optimise(m, mobility, options);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const QualitySummary after = summarize_quality(m);
  const nlohmann::json out = {{"mesh", mesh_path},
                              {"hexes", mesh.hexes.size()},
                              {"nodes", mesh.points.size()},
                              {"jitter", jitter},
                              {"descent_sweeps", options.condition_sweeps},
                              {"inverted_before", before.inverted},
                              {"min_scaled_jacobian_before", before.min_scaled_jacobian},
                              {"min_scaled_jacobian_after", result.min_scaled_jacobian_after},
                              {"mean_corner_condition_before", before.mean_corner_condition},
                              {"mean_corner_condition_after", after.mean_corner_condition},
                              {"moves", result.moves},
                              {"seconds_fastest", seconds.front()},
                              {"seconds_median", seconds[seconds.size() / 2]},
                              {"moves_per_second", result.moves / seconds.front()}};
  std::cout << out.dump(1) << '\n';
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(1) << '\n';
}
