// Smart smoothing and condition-number descent of hex meshes (see optimise.h).
#include "mesher/core/optimise.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace plaster {

namespace {
// The 12 edges of a VTK hexahedron.
constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                  {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// For a hex node L, the 4 corners whose Jacobian moves with it: L's own corner (column −1,
// every column changes) and the 3 corners that have L as edge neighbour nb[column].
struct MovingCorner {
  int corner, column;
};
const std::array<std::array<MovingCorner, 4>, 8> kMovingCorners = [] {
  std::array<std::array<MovingCorner, 4>, 8> t{};
  for (int l = 0; l < 8; ++l) {
    int n = 0;
    t[l][n++] = {l, -1};
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 3; ++j)
        if (kHexCornerNeighbours[k][j] == l) t[l][n++] = {k, j};
  }
  return t;
}();
}  // namespace

NodeQuality node_quality(const HexMesh& mesh, const std::vector<int>& hexes, int v, Vec3* gradient,
                         double reject_below, double untangled_volume) {
  NodeQuality q;
  const auto rejected = [&q] {
    q.kappa = q.kappa2 = q.max_kappa = std::numeric_limits<double>::infinity();
    return q;
  };
  if (gradient) gradient->setZero();
  for (int c : hexes) {
    const Hex& h = mesh.hexes[c];
    const int local = static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin());
    for (const MovingCorner& m : kMovingCorners[local]) {
      const auto& nb = kHexCornerNeighbours[m.corner];
      const Vec3& o = mesh.points[h[m.corner]];
      const Vec3 a = mesh.points[h[nb[0]]] - o, b = mesh.points[h[nb[1]]] - o, d = mesh.points[h[nb[2]]] - o;
      const Vec3 bd = b.cross(d), da = d.cross(a), ab = a.cross(b);  // rows of adj A
      const double det = a.dot(bd);
      if (untangled_volume > 0 && det < untangled_volume)
        q.shortfall += (untangled_volume - det) * (untangled_volume - det);
      const double la = a.squaredNorm(), lb = b.squaredNorm(), ld = d.squaredNorm();
      const double lengths = std::sqrt(la * lb * ld);
      const double sj = lengths > 0 ? std::clamp(det / lengths, -1.0, 1.0) : 0.0;
      q.min_sj = std::min(q.min_sj, sj);
      if (sj < reject_below) return rejected();
      if (!(det > 0)) {  // inverted: no finite κ, but the scan goes on for the true minimum (untangling)
        q.kappa = q.kappa2 = q.max_kappa = std::numeric_limits<double>::infinity();
        continue;
      }
      const double a2 = la + lb + ld, i2 = (bd.squaredNorm() + da.squaredNorm() + ab.squaredNorm()) / (det * det);
      const double kappa = std::sqrt(a2 * i2);
      q.kappa += kappa;
      q.kappa2 += a2 * i2;
      q.max_kappa = std::max(q.max_kappa, kappa);
      if (!gradient) continue;
      // Only one column of ∂κ²/∂A is needed (the own corner: minus their sum), so A⁻ᵀA⁻¹A⁻ᵀ is
      // applied to a vector: A⁻¹ has rows bd, da, ab over det, A⁻ᵀ those as columns.
      const Vec3 row = m.column == 0 ? bd : m.column == 1 ? da : m.column == 2 ? ab : Vec3(bd + da + ab);
      const Vec3 column = m.column == 0 ? a : m.column == 1 ? b : m.column == 2 ? d : Vec3(a + b + d);
      const Vec3 y(bd.dot(row), da.dot(row), ab.dot(row));
      const Vec3 z = (y(0) * bd + y(1) * da + y(2) * ab) / (det * det * det);
      const Vec3 dA = 2.0 * i2 * column - 2.0 * a2 * z;
      if (m.column >= 0) *gradient += dA;
      else *gradient -= dA;
    }
  }
  return q;
}

OptimiseResult optimise(HexMesh& mesh, const std::vector<char>& mobility, const OptimiseOptions& options,
                        const std::function<Vec3(int node, const Vec3& p)>& project,
                        const std::function<void(double)>& progress) {
  const auto fixed = [&](std::size_t v) { return mobility[v] == kFixed; };
  // A trial position of node v: on the surface for sliding nodes.
  const auto place = [&](int v, const Vec3& p) {
    mesh.points[v] = mobility[v] == kSlides && project ? project(v, p) : p;
  };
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
  const auto initial_active = [&](double below) {
    std::vector<char> active(mesh.points.size(), 0);
    for (std::size_t c = 0; c < mesh.hexes.size(); ++c)
      if (hex_scaled_jacobian(hex_points(mesh, c)) < below)
        for (int v : mesh.hexes[c]) active[v] = !fixed(v);
    return active;
  };
  // Nodes coloured so that no two of one colour share a hex: a node's move reads only the nodes of
  // its hexes, so the nodes of one colour move independently — in parallel, and with a result
  // that does not depend on the number of threads (greedy colouring, in node order). Colours of
  // few nodes run serially: there a parallel region costs more than it saves, and a lot more when
  // other processes share the cores (spinning OpenMP threads).
  std::vector<std::vector<int>> by_colour;
  {
    std::vector<int> colour(mesh.points.size(), -1);
    std::vector<int> seen_by;  // colour → last node that saw it among its hex neighbours
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      if (fixed(v) || hexes_of[v].empty()) continue;
      for (int c : hexes_of[v])
        for (int w : mesh.hexes[c])
          if (colour[w] >= 0) seen_by[colour[w]] = static_cast<int>(v);
      int k = 0;
      while (k < static_cast<int>(seen_by.size()) && seen_by[k] == static_cast<int>(v)) ++k;
      if (k == static_cast<int>(seen_by.size())) {
        seen_by.push_back(-1);
        by_colour.emplace_back();
      }
      colour[v] = k;
      by_colour[k].push_back(static_cast<int>(v));
    }
  }
  const int total_sweeps = std::max(1, (before.inverted > 0 ? options.untangle_sweeps : 0) + options.smoothing_sweeps +
                                             options.condition_sweeps + options.worst_sweeps);
  int sweeps_done = 0;
  const auto run_sweeps = [&](int sweeps, double active_below, const auto& try_move) {
    std::vector<char> active = initial_active(active_below);
    const int end = sweeps_done + sweeps;
    for (int sweep = 0; sweep < sweeps; ++sweep, ++sweeps_done) {
      if (progress) progress(static_cast<double>(sweeps_done) / total_sweeps);
      std::vector<char> next(mesh.points.size(), 0), moved_now(mesh.points.size(), 0);
      std::size_t moved = 0;
      for (const std::vector<int>& nodes : by_colour) {
        const auto count = static_cast<std::ptrdiff_t>(nodes.size());
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : moved) if (count >= 1024)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
          const int v = nodes[i];
          if (active[v] && try_move(v)) moved_now[v] = 1, ++moved;
        }
      }
      for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        if (!moved_now[v]) continue;
        next[v] = 1;
        for (int n : neighbours[v]) next[n] = !fixed(n);
      }
      r.moves += moved;
      if (moved == 0) break;
      active = std::move(next);
    }
    sweeps_done = end;  // a phase that converged early counts as done
  };

  const auto mean_edge = [&](int v) {
    double edge = 0;
    for (int n : neighbours[v]) edge += (mesh.points[n] - mesh.points[v]).norm();
    return edge / static_cast<double>(neighbours[v].size());
  };
  // Phase 0, only for a tangled mesh: at the nodes of inverted corners, descent of their
  // shortfall from a tenth of the cubed local edge length (central-difference gradient; first
  // step half that edge, halved 6 times). A sum, unlike the minimum phase 2 raises, moves on
  // where one corner is held by another node; the mesh's minimum still never drops.
  if (before.inverted > 0) {
    const double mesh_min = before.min_scaled_jacobian;
    run_sweeps(options.untangle_sweeps, std::numeric_limits<double>::min(), [&](int v) {
      const double edge = mean_edge(v), h = 1e-4 * edge, volume = 0.1 * edge * edge * edge;
      const auto quality = [&] {
        return node_quality(mesh, hexes_of[v], v, nullptr, -std::numeric_limits<double>::infinity(), volume);
      };
      const NodeQuality old = quality();
      if (old.min_sj > 0) return false;
      const Vec3 start = mesh.points[v];
      Vec3 g;
      for (int a = 0; a < 3; ++a) {
        place(v, start + h * Vec3::Unit(a));
        const double up = quality().shortfall;
        place(v, start - h * Vec3::Unit(a));
        g(a) = (up - quality().shortfall) / (2 * h);
      }
      mesh.points[v] = start;
      if (!(g.squaredNorm() > 0)) return false;
      const Vec3 direction = -g.normalized();
      double step = 0.5 * edge;
      for (int k = 0; k < 7; ++k, step *= 0.5) {
        place(v, start + step * direction);
        if (const NodeQuality q = quality(); q.shortfall < old.shortfall && q.min_sj >= mesh_min) return true;
      }
      mesh.points[v] = start;
      return false;
    });
  }
  // Phase 1: smart Laplacian smoothing towards the hex-edge neighbours' centroid.
  run_sweeps(options.smoothing_sweeps, 0.7, [&](int v) {
    const NodeQuality old = node_quality(mesh, hexes_of[v], v);
    Vec3 centroid = Vec3::Zero();
    for (int n : neighbours[v]) centroid += mesh.points[n];
    centroid /= static_cast<double>(neighbours[v].size());
    const Vec3 start = mesh.points[v];
    for (double step : {1.0, 0.5, 0.25}) {
      place(v, start + step * (centroid - start));
      const NodeQuality q = node_quality(mesh, hexes_of[v], v, nullptr, old.min_sj);
      if (q.min_sj >= old.min_sj && q.kappa < old.kappa) return true;
    }
    mesh.points[v] = start;
    return false;
  });
  // Phase 2: raise the worst corners. Around the nodes of hexes below worst_target, step along the
  // central-difference gradient of the local minimum scaled Jacobian (the worst corner's, where
  // one corner is the minimum); a step is kept only if that minimum rises and no corner gets a
  // condition number above worst_max_kappa (or the node's worst before the step).
  run_sweeps(options.worst_sweeps, options.worst_target, [&](int v) {
    const NodeQuality old = node_quality(mesh, hexes_of[v], v);
    if (!(old.min_sj < options.worst_target)) return false;
    const double edge = mean_edge(v), h = 1e-4 * edge;
    const Vec3 start = mesh.points[v];
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      place(v, start + h * Vec3::Unit(a));
      const double up = node_quality(mesh, hexes_of[v], v).min_sj;
      place(v, start - h * Vec3::Unit(a));
      const double down = node_quality(mesh, hexes_of[v], v).min_sj;
      mesh.points[v] = start;
      g(a) = (up - down) / (2 * h);
    }
    if (!(g.squaredNorm() > 0)) return false;
    const Vec3 direction = g.normalized();
    double step = 0.05 * edge;
    for (int k = 0; k < 5; ++k, step *= 0.5) {
      place(v, start + step * direction);
      const NodeQuality q = node_quality(mesh, hexes_of[v], v, nullptr, old.min_sj);
      if (q.min_sj > old.min_sj + 1e-9 && q.max_kappa <= std::max(old.max_kappa, options.worst_max_kappa)) return true;
    }
    mesh.points[v] = start;
    return false;
  });

  // Phase 3: descent of Σκ² at each node; first step 10% of the local edge length, halved 4
  // times. Most descent steps lower some corner a little while they improve the rest: at a free
  // node the local minimum may drop, but not below descent_floor nor the mesh's minimum now, so
  // phase 2's minimum stands. (With every local minimum kept, 98% of the descents that failed on
  // the flange failed for that, at every step length.) Sliding nodes keep their local minimum:
  // freed too, they drifted on a cone's Ø0.6 tip at h 0.4 and left its rim 0.52% of the
  // diagonal from the mesh, over the 0.5% goal (0.47% kept).
  double mesh_min = std::numeric_limits<double>::infinity();
  if (options.condition_sweeps > 0)
    for (std::size_t c = 0; c < mesh.hexes.size(); ++c)
      mesh_min = std::min(mesh_min, hex_scaled_jacobian(hex_points(mesh, c)));
  const double descent_floor = std::max(mesh_min, options.descent_floor);
  run_sweeps(options.condition_sweeps, 0.7, [&](int v) {
    Vec3 g;
    const NodeQuality old = node_quality(mesh, hexes_of[v], v, &g);
    if (!std::isfinite(old.kappa2) || g.squaredNorm() == 0) return false;
    const double floor = mobility[v] == kSlides ? old.min_sj : std::min(old.min_sj, descent_floor);
    const Vec3 start = mesh.points[v];
    const Vec3 direction = -g.normalized();
    double step = 0.1 * mean_edge(v);
    for (int k = 0; k < 5; ++k, step *= 0.5) {
      place(v, start + step * direction);
      const NodeQuality q = node_quality(mesh, hexes_of[v], v, nullptr, floor);
      if (q.kappa2 < old.kappa2 && q.min_sj >= floor) return true;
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
