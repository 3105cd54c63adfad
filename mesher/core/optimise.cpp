// Smart smoothing and condition-number descent of hex meshes (see optimise.h).
#include "mesher/core/optimise.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plaster {

namespace {
// The 12 edges of a VTK hexahedron.
constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                  {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// Quality of the corners that move with node v (v is the corner or one of its 3 edge
// neighbours, in every hex around v): their minimum scaled Jacobian, Σκ and Σκ², and with
// `gradient` ∂Σκ²/∂x_v, from ∂κ²/∂A = 2A|A⁻¹|² − 2|A|² A⁻ᵀA⁻¹A⁻ᵀ for A = [x_j−x_i, x_k−x_i, x_l−x_i].
// An inverted corner gives infinite sums.
struct Local {
  double min_sj = std::numeric_limits<double>::infinity();
  double kappa = 0, kappa2 = 0;
};

Local local_quality(const HexMesh& mesh, const std::vector<int>& hexes, int v, Vec3* gradient = nullptr) {
  Local q;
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
      q.min_sj = std::min(q.min_sj, corner_scaled_jacobian(A));
      if (!(A.determinant() > 0)) {
        q.kappa = q.kappa2 = std::numeric_limits<double>::infinity();
        return q;
      }
      const Mat3 inv = A.inverse();
      const double a2 = A.squaredNorm(), i2 = inv.squaredNorm();
      q.kappa += std::sqrt(a2 * i2);
      q.kappa2 += a2 * i2;
      if (!gradient) continue;
      const Mat3 dA = 2.0 * i2 * A - 2.0 * a2 * inv.transpose() * inv * inv.transpose();
      if (column >= 0) *gradient += dA.col(column);
      else *gradient -= dA.rowwise().sum();
    }
  }
  return q;
}
}  // namespace

OptimiseResult optimise(HexMesh& mesh, const std::vector<char>& fixed, const OptimiseOptions& options,
                        const std::function<void(double)>& progress) {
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
  // Only nodes of hexes worth improving are visited at first (good layer hexes have SJ ≈ 0.8);
  // a node that moves re-activates its neighbours, one that cannot move rests.
  const auto initial_active = [&] {
    std::vector<char> active(mesh.points.size(), 0);
    for (std::size_t c = 0; c < mesh.hexes.size(); ++c)
      if (hex_scaled_jacobian(hex_points(mesh, c)) < 0.7)
        for (int v : mesh.hexes[c]) active[v] = !fixed[v];
    return active;
  };
  const int total_sweeps = std::max(1, options.smoothing_sweeps + options.condition_sweeps);
  int sweeps_done = 0;
  const auto run_sweeps = [&](int sweeps, const auto& try_move) {
    std::vector<char> active = initial_active();
    const int end = sweeps_done + sweeps;
    for (int sweep = 0; sweep < sweeps; ++sweep, ++sweeps_done) {
      if (progress) progress(static_cast<double>(sweeps_done) / total_sweeps);
      std::vector<char> next(mesh.points.size(), 0);
      std::size_t moved = 0;
      for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        if (!active[v] || hexes_of[v].empty() || !try_move(static_cast<int>(v))) continue;
        ++moved;
        next[v] = 1;
        for (int n : neighbours[v]) next[n] = !fixed[n];
      }
      r.moves += moved;
      if (moved == 0) break;
      active = std::move(next);
    }
    sweeps_done = end;  // a phase that converged early counts as done
  };

  // Phase 1: smart Laplacian smoothing towards the hex-edge neighbours' centroid.
  run_sweeps(options.smoothing_sweeps, [&](int v) {
    const Local old = local_quality(mesh, hexes_of[v], v);
    Vec3 centroid = Vec3::Zero();
    for (int n : neighbours[v]) centroid += mesh.points[n];
    centroid /= static_cast<double>(neighbours[v].size());
    const Vec3 start = mesh.points[v];
    for (double step : {1.0, 0.5, 0.25}) {
      mesh.points[v] = start + step * (centroid - start);
      const Local q = local_quality(mesh, hexes_of[v], v);
      if (q.min_sj >= old.min_sj && q.kappa < old.kappa) return true;
    }
    mesh.points[v] = start;
    return false;
  });
  // Phase 2: descent of Σκ² at each node; first step 10% of the local edge length, halved 4 times.
  run_sweeps(options.condition_sweeps, [&](int v) {
    Vec3 g;
    const Local old = local_quality(mesh, hexes_of[v], v, &g);
    if (!std::isfinite(old.kappa2) || g.squaredNorm() == 0) return false;
    double edge = 0;
    for (int n : neighbours[v]) edge += (mesh.points[n] - mesh.points[v]).norm();
    edge /= static_cast<double>(neighbours[v].size());
    const Vec3 start = mesh.points[v];
    const Vec3 direction = -g.normalized();
    double step = 0.1 * edge;
    for (int k = 0; k < 5; ++k, step *= 0.5) {
      mesh.points[v] = start + step * direction;
      const Local q = local_quality(mesh, hexes_of[v], v);
      if (q.kappa2 < old.kappa2 && q.min_sj >= old.min_sj) return true;
    }
    mesh.points[v] = start;
    return false;
  });

  const QualitySummary after = summarize_quality(mesh);
  r.min_scaled_jacobian_after = after.min_scaled_jacobian;
  r.mean_condition_after = after.mean_corner_condition;
  return r;
}

}  // namespace plaster
