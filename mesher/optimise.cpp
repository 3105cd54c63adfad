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

namespace {
// For node v: Σ κ² over the corners of its hexes whose Jacobian involves v, and its gradient.
// With A = [x_j − x_i, x_k − x_i, x_l − x_i]: ∂κ²/∂A = 2A|A⁻¹|² − 2|A|² A⁻ᵀA⁻¹A⁻ᵀ.
double condition_objective(const HexMesh& mesh, const std::vector<int>& hexes, int v, Vec3* gradient) {
  double f = 0;
  if (gradient) gradient->setZero();
  for (int c : hexes) {
    const Hex& h = mesh.hexes[c];
    const int local = static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin());
    for (int k = 0; k < 8; ++k) {
      const auto& nb = kHexCornerNeighbours[k];
      const int column = k == local ? -1 : nb[0] == local ? 0 : nb[1] == local ? 1 : nb[2] == local ? 2 : -2;
      if (column == -2) continue;  // this corner does not move with v
      Mat3 A;
      for (int j = 0; j < 3; ++j) A.col(j) = mesh.points[h[nb[j]]] - mesh.points[h[k]];
      const double det = A.determinant();
      if (!(det > 0)) return std::numeric_limits<double>::infinity();
      const Mat3 inv = A.inverse();
      const double a2 = A.squaredNorm(), i2 = inv.squaredNorm();
      f += a2 * i2;
      if (!gradient) continue;
      const Mat3 dA = 2.0 * i2 * A - 2.0 * a2 * inv.transpose() * inv * inv.transpose();
      if (column >= 0) *gradient += dA.col(column);
      else *gradient -= dA.rowwise().sum();
    }
  }
  return f;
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
  for (int sweep = 0; sweep < options.smoothing_sweeps; ++sweep) {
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
  for (int sweep = 0; sweep < options.condition_sweeps; ++sweep) {
    std::size_t moved = 0;
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      if (fixed[v] || hexes_of[v].empty()) continue;
      const int node = static_cast<int>(v);
      Vec3 g;
      const double f0 = condition_objective(mesh, hexes_of[v], node, &g);
      if (!std::isfinite(f0) || g.squaredNorm() == 0) continue;
      const double min_sj = local_quality(mesh, hexes_of[v]).min_sj;
      double edge = 0;
      for (int n : neighbours[v]) edge += (mesh.points[n] - mesh.points[v]).norm();
      edge /= static_cast<double>(neighbours[v].size());
      const Vec3 start = mesh.points[v];
      const Vec3 direction = -g.normalized();
      bool accepted = false;
      for (double step = 0.1 * edge; step > 1e-4 * edge; step *= 0.5) {
        mesh.points[v] = start + step * direction;
        const double f = condition_objective(mesh, hexes_of[v], node, nullptr);
        if (f < f0 && local_quality(mesh, hexes_of[v]).min_sj >= min_sj) {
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
