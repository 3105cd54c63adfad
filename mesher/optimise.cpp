// Smart smoothing of hex meshes (see optimise.h).
#include "mesher/optimise.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plaster::mesher {

namespace {
// The 12 edges of a VTK hexahedron.
constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                  {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

struct Local {
  double min_sj, mean_kappa;
};

// Quality of the hexes around a node: min scaled Jacobian and mean corner κ (+∞ if inverted).
Local local_quality(const HexMesh& mesh, const std::vector<int>& hexes) {
  Local q{std::numeric_limits<double>::infinity(), 0};
  for (int c : hexes) {
    const HexPoints x = hex_points(mesh, c);
    for (int k = 0; k < 8; ++k) {
      const Mat3 a = corner_jacobian(x, k);
      q.min_sj = std::min(q.min_sj, corner_scaled_jacobian(a));
      q.mean_kappa += corner_condition_number(a);
    }
  }
  q.mean_kappa /= 8.0 * hexes.size();
  return q;
}
}  // namespace

OptimiseResult optimise(HexMesh& mesh, const std::vector<char>& fixed, const OptimiseOptions& options) {
  OptimiseResult r;
  const QualitySummary before = summarize_quality(mesh);
  r.min_scaled_jacobian_before = before.min_scaled_jacobian;
  r.mean_condition_before = before.mean_corner_condition;

  std::vector<std::vector<int>> hexes_of(mesh.points.size()), neighbours(mesh.points.size());
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    for (int v : mesh.hexes[c]) hexes_of[v].push_back(static_cast<int>(c));
    for (const auto& e : kHexEdges) {
      const int a = mesh.hexes[c][e[0]], b = mesh.hexes[c][e[1]];
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
  }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    std::size_t moved = 0;
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      if (fixed[v] || hexes_of[v].empty()) continue;
      const Local old = local_quality(mesh, hexes_of[v]);
      Vec3 centroid = Vec3::Zero();
      for (int n : neighbours[v]) centroid += mesh.points[n];
      centroid /= static_cast<double>(neighbours[v].size());
      const Vec3 start = mesh.points[v];
      bool accepted = false;
      for (double step : {1.0, 0.5, 0.25}) {
        mesh.points[v] = start + step * (centroid - start);
        const Local q = local_quality(mesh, hexes_of[v]);
        if (q.min_sj >= old.min_sj && q.mean_kappa < old.mean_kappa) {
          accepted = true;
          break;
        }
      }
      if (accepted) {
        ++moved;
      } else {
        mesh.points[v] = start;
      }
    }
    r.moves += moved;
    if (moved == 0) break;
  }
  const QualitySummary after = summarize_quality(mesh);
  r.min_scaled_jacobian_after = after.min_scaled_jacobian;
  r.mean_condition_after = after.mean_corner_condition;
  return r;
}

}  // namespace plaster::mesher
