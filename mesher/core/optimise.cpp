// Smart smoothing and condition-number descent of hex meshes (see optimise.h).
#include "mesher/core/optimise.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#ifdef __AVX__
#include <immintrin.h>
#endif

namespace plaster {

namespace {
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

// A list of ids per node (its hexes, its edge neighbours) in one array: node v's are
// items[offset[v], offset[v + 1]) — no allocation per node (a vector per node took 0.17 s of
// the optimiser's set-up on a 142k-node mesh, called twice by the pipeline).
struct NodeLists {
  std::vector<int> offset, items;
  std::span<const int> operator[](std::size_t v) const {
    return {items.data() + offset[v], items.data() + offset[v + 1]};
  }
};

// The hexes holding each node, in hex order.
NodeLists hexes_of_nodes(const HexMesh& mesh) {
  NodeLists l;
  l.offset.assign(mesh.points.size() + 1, 0);
  for (const Hex& h : mesh.hexes)
    for (int v : h) ++l.offset[v + 1];
  std::partial_sum(l.offset.begin(), l.offset.end(), l.offset.begin());
  l.items.resize(l.offset.back());
  std::vector<int> fill(l.offset.begin(), l.offset.end() - 1);
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c)
    for (int v : mesh.hexes[c]) l.items[fill[v]++] = static_cast<int>(c);
  return l;
}

// The nodes joined to each node by a hex edge, in increasing order, from the hexes of each node.
NodeLists edge_neighbours(const HexMesh& mesh, const NodeLists& hexes_of) {
  NodeLists l;
  l.offset.reserve(mesh.points.size() + 1);
  l.offset.push_back(0);
  std::vector<int> around;
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    around.clear();
    for (int c : hexes_of[v]) {
      const Hex& h = mesh.hexes[c];
      const auto local = std::find(h.begin(), h.end(), static_cast<int>(v)) - h.begin();
      for (int n : kHexCornerNeighbours[local]) around.push_back(h[n]);
    }
    std::sort(around.begin(), around.end());
    l.items.insert(l.items.end(), around.begin(), std::unique(around.begin(), around.end()));
    l.offset.push_back(static_cast<int>(l.items.size()));
  }
  return l;
}

// Four corners side by side, one per SIMD lane (a GCC/Clang vector, as in merge/lanes.h), so that
// the corners moving with a node are scored four at a time: slot 0 is the corner, slots 1–3 its
// edge neighbours (kHexCornerNeighbours order), and the node sits in slot column + 1 of each lane.
using Lanes = double __attribute__((vector_size(32)));
using LaneMask = std::int64_t __attribute__((vector_size(32)));  // a comparison's lanes: −1 true, 0 false
using Lanes3 = std::array<Lanes, 3>;
struct FourCorners {
  std::array<Lanes3, 4> points;  // [slot][coordinate]
  LaneMask column;  // −1: the node is the corner; j: it is edge neighbour j; −2: an unused lane
  LaneMask used;    // true for a corner, false for an unused lane (a unit cube corner)
};
// The corners whose Jacobian moves with a node, copied out of the mesh once per node: its trial
// positions are then scored without reading the mesh's hexes and points again.
using NodeStar = std::vector<FourCorners>;

Lanes broadcast(double v) { return Lanes{} + v; }
Lanes select(LaneMask m, Lanes yes, Lanes no) { return m ? yes : no; }
Lanes lane_sqrt(Lanes v) {
#ifdef __AVX__
  return _mm256_sqrt_pd(v);
#else
  for (int k = 0; k < 4; ++k) v[k] = std::sqrt(v[k]);
  return v;
#endif
}
bool any(LaneMask m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
Lanes3 cross(const Lanes3& u, const Lanes3& w) {
  return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}
Lanes dot(const Lanes3& u, const Lanes3& w) { return u[0] * w[0] + u[1] * w[1] + u[2] * w[2]; }

// Four unused lanes: unit cube corners, which score as perfect and are masked out of the sums.
// Copied in whole where a star needs another FourCorners: value-initialising one (a `rep stos`
// of its 448 bytes, 14% of the gather's samples on the flange) and then filling it cost more.
const FourCorners kUnusedLanes = [] {
  FourCorners f;
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 3; ++k) f.points[s][k] = broadcast(s == k + 1 ? 1.0 : 0.0);
  f.column = LaneMask{} - 2;
  f.used = LaneMask{};
  return f;
}();

// Fills `star` (reusing its storage) with the moving corners of v in each of `hexes`.
void gather_node_star(const HexMesh& mesh, std::span<const int> hexes, int v, NodeStar& star) {
  star.clear();
  int lane = 4;
  for (int c : hexes) {
    const Hex& h = mesh.hexes[c];
    const int local = static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin());
    for (const MovingCorner& m : kMovingCorners[local]) {
      if (lane == 4) {
        star.push_back(kUnusedLanes);
        lane = 0;
      }
      FourCorners& f = star.back();
      const auto& nb = kHexCornerNeighbours[m.corner];
      const std::array<int, 4> slots = {h[m.corner], h[nb[0]], h[nb[1]], h[nb[2]]};
      for (int s = 0; s < 4; ++s)
        for (int k = 0; k < 3; ++k) f.points[s][k][lane] = mesh.points[slots[s]][k];
      f.column[lane] = m.column;
      f.used[lane] = -1;
      ++lane;
    }
  }
}

// Asks the caches for the rows of `hexes`, or for the points those rows name.
void prefetch_hexes(const HexMesh& mesh, std::span<const int> hexes) {
  for (int c : hexes) __builtin_prefetch(&mesh.hexes[c]);
}
void prefetch_points(const HexMesh& mesh, std::span<const int> hexes) {
  for (int c : hexes)
    for (int w : mesh.hexes[c]) __builtin_prefetch(&mesh.points[w]);
}

// node_quality of the star's node at position p (see optimise.h).
NodeQuality star_quality(const NodeStar& star, const Vec3& p, Vec3* gradient = nullptr,
                         double reject_below = -std::numeric_limits<double>::infinity(),
                         double untangled_volume = 0) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const Lanes zero{}, infinity = broadcast(kInfinity);
  Lanes min_sj = infinity, kappa{}, kappa2{}, max_kappa{}, shortfall{};
  Lanes3 g{};
  LaneMask inverted{};
  const Lanes3 at = {broadcast(p[0]), broadcast(p[1]), broadcast(p[2])};
  for (const FourCorners& f : star) {
    std::array<Lanes3, 4> x;  // the node's slot holds p
    for (int s = 0; s < 4; ++s)
      for (int k = 0; k < 3; ++k) x[s][k] = select(f.column == s - 1, at[k], f.points[s][k]);
    Lanes3 a, b, d;
    for (int k = 0; k < 3; ++k) {
      a[k] = x[1][k] - x[0][k];
      b[k] = x[2][k] - x[0][k];
      d[k] = x[3][k] - x[0][k];
    }
    const Lanes3 bd = cross(b, d), da = cross(d, a), ab = cross(a, b);  // rows of adj A
    const Lanes det = dot(a, bd);
    if (untangled_volume > 0) {
      const Lanes short_by = untangled_volume - det;
      shortfall += select(f.used & (short_by > 0), short_by * short_by, zero);
    }
    const Lanes la = dot(a, a), lb = dot(b, b), ld = dot(d, d);
    const Lanes lengths = lane_sqrt(la * lb * ld);
    Lanes sj = select(lengths > 0, det / lengths, zero);
    sj = select(sj < -1, broadcast(-1), select(sj > 1, broadcast(1), sj));
    sj = select(f.used, sj, infinity);
    min_sj = select(sj < min_sj, sj, min_sj);
    if (any(min_sj < reject_below)) {
      double lowest = kInfinity;
      for (int k = 0; k < 4; ++k) lowest = std::min(lowest, min_sj[k]);
      return {lowest, kInfinity, kInfinity, kInfinity, 0};
    }
    // Inverted: no finite κ, but the scan goes on for the true minimum (untangling).
    const LaneMask valid = f.used & (det > 0);
    inverted |= f.used & ~valid;
    const Lanes a2 = la + lb + ld, i2 = (dot(bd, bd) + dot(da, da) + dot(ab, ab)) / (det * det);
    const Lanes k2 = select(valid, a2 * i2, zero), k = lane_sqrt(k2);
    kappa += k;
    kappa2 += k2;
    max_kappa = select(k > max_kappa, k, max_kappa);
    if (!gradient) continue;
    // Only one column of ∂κ²/∂A is needed (the own corner: minus their sum), so A⁻ᵀA⁻¹A⁻ᵀ is
    // applied to a vector: A⁻¹ has rows bd, da, ab over det, A⁻ᵀ those as columns.
    const LaneMask own = f.column == -1, in0 = (f.column == 0) | own, in1 = (f.column == 1) | own,
                   in2 = (f.column == 2) | own;
    Lanes3 row, edge;
    for (int c = 0; c < 3; ++c) {
      row[c] = select(in0, bd[c], zero) + select(in1, da[c], zero) + select(in2, ab[c], zero);
      edge[c] = select(in0, a[c], zero) + select(in1, b[c], zero) + select(in2, d[c], zero);
    }
    const Lanes y0 = dot(bd, row), y1 = dot(da, row), y2 = dot(ab, row), det3 = det * det * det;
    for (int c = 0; c < 3; ++c) {
      const Lanes z = (y0 * bd[c] + y1 * da[c] + y2 * ab[c]) / det3;
      const Lanes dA = 2.0 * i2 * edge[c] - 2.0 * a2 * z;
      g[c] += select(valid, select(own, -dA, dA), zero);
    }
  }
  NodeQuality q;
  q.min_sj = std::min({min_sj[0], min_sj[1], min_sj[2], min_sj[3]});
  q.shortfall = shortfall[0] + shortfall[1] + shortfall[2] + shortfall[3];
  if (any(inverted)) {
    q.kappa = q.kappa2 = q.max_kappa = kInfinity;
  } else {
    q.kappa = kappa[0] + kappa[1] + kappa[2] + kappa[3];
    q.kappa2 = kappa2[0] + kappa2[1] + kappa2[2] + kappa2[3];
    q.max_kappa = std::max({max_kappa[0], max_kappa[1], max_kappa[2], max_kappa[3]});
  }
  if (gradient)
    for (int c = 0; c < 3; ++c) (*gradient)[c] = g[c][0] + g[c][1] + g[c][2] + g[c][3];
  return q;
}
}  // namespace

NodeQuality node_quality(const HexMesh& mesh, std::span<const int> hexes, int v, Vec3* gradient,
                         double reject_below, double untangled_volume) {
  NodeStar star;
  gather_node_star(mesh, hexes, v, star);
  return star_quality(star, mesh.points[v], gradient, reject_below, untangled_volume);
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
  r.min_scaled_jacobian_before = min_scaled_jacobian(mesh);
  const bool tangled = r.min_scaled_jacobian_before <= 0;  // some corner with det A ≤ 0

  const NodeLists hexes_of = hexes_of_nodes(mesh), neighbours = edge_neighbours(mesh, hexes_of);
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
  const int total_sweeps = std::max(1, (tangled ? options.untangle_sweeps : 0) + options.smoothing_sweeps +
                                             options.condition_sweeps + options.worst_sweeps);
  int sweeps_done = 0;
  const auto run_sweeps = [&](int sweeps, double active_below, const auto& try_move) {
    // A phase turned off costs nothing (the pipeline's two calls each turn off one or two; the
    // scan for nodes to visit took 11–16 ms of each on the flange).
    if (sweeps <= 0) return;
    std::vector<char> active = initial_active(active_below);
    const int end = sweeps_done + sweeps;
    for (int sweep = 0; sweep < sweeps; ++sweep, ++sweeps_done) {
      if (progress) progress(static_cast<double>(sweeps_done) / total_sweeps);
      std::vector<char> next(mesh.points.size(), 0), moved_now(mesh.points.size(), 0);
      std::size_t moved = 0;
      for (const std::vector<int>& nodes : by_colour) {
        const auto count = static_cast<std::ptrdiff_t>(nodes.size());
#pragma omp parallel reduction(+ : moved) if (count >= 1024)
        {
          NodeStar star;  // one per thread, its storage reused from node to node
#pragma omp for schedule(dynamic, 256)
          for (std::ptrdiff_t i = 0; i < count; ++i) {
            const int v = nodes[i];
            if (!active[v]) continue;
            // The next nodes' hexes and points are fetched while this one is tried: a colour's
            // nodes are spread over the whole mesh, so the gather's reads are rarely in cache
            // (3-5% of the optimiser's time on the flange's benchmark).
            if (i + 2 < count) prefetch_hexes(mesh, hexes_of[nodes[i + 2]]);
            if (i + 1 < count) prefetch_points(mesh, hexes_of[nodes[i + 1]]);
            gather_node_star(mesh, hexes_of[v], v, star);  // only v moves while it is tried
            if (try_move(v, star)) moved_now[v] = 1, ++moved;
          }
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
  if (tangled) {
    const double mesh_min = r.min_scaled_jacobian_before;
    run_sweeps(options.untangle_sweeps, std::numeric_limits<double>::min(), [&](int v, const NodeStar& star) {
      const double edge = mean_edge(v), h = 1e-4 * edge, volume = 0.1 * edge * edge * edge;
      const auto quality = [&] {
        return star_quality(star, mesh.points[v], nullptr, -std::numeric_limits<double>::infinity(), volume);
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
  run_sweeps(options.smoothing_sweeps, 0.7, [&](int v, const NodeStar& star) {
    const NodeQuality old = star_quality(star, mesh.points[v]);
    Vec3 centroid = Vec3::Zero();
    for (int n : neighbours[v]) centroid += mesh.points[n];
    centroid /= static_cast<double>(neighbours[v].size());
    const Vec3 start = mesh.points[v];
    for (double step : {1.0, 0.5, 0.25}) {
      place(v, start + step * (centroid - start));
      const NodeQuality q = star_quality(star, mesh.points[v], nullptr, old.min_sj);
      if (q.min_sj >= old.min_sj && q.kappa < old.kappa) return true;
    }
    mesh.points[v] = start;
    return false;
  });
  // Phase 2: raise the worst corners. Around the nodes of hexes below worst_target, step along the
  // central-difference gradient of the local minimum scaled Jacobian (the worst corner's, where
  // one corner is the minimum); a step is kept only if that minimum rises and no corner gets a
  // condition number above worst_max_kappa (or the node's worst before the step).
  run_sweeps(options.worst_sweeps, options.worst_target, [&](int v, const NodeStar& star) {
    const NodeQuality old = star_quality(star, mesh.points[v]);
    if (!(old.min_sj < options.worst_target)) return false;
    const double edge = mean_edge(v), h = 1e-4 * edge;
    const Vec3 start = mesh.points[v];
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      place(v, start + h * Vec3::Unit(a));
      const double up = star_quality(star, mesh.points[v]).min_sj;
      place(v, start - h * Vec3::Unit(a));
      const double down = star_quality(star, mesh.points[v]).min_sj;
      mesh.points[v] = start;
      g(a) = (up - down) / (2 * h);
    }
    if (!(g.squaredNorm() > 0)) return false;
    const Vec3 direction = g.normalized();
    double step = 0.05 * edge;
    for (int k = 0; k < 5; ++k, step *= 0.5) {
      place(v, start + step * direction);
      const NodeQuality q = star_quality(star, mesh.points[v], nullptr, old.min_sj);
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
  const double mesh_min = options.condition_sweeps > 0 ? min_scaled_jacobian(mesh) : 0.0;
  const double descent_floor = std::max(mesh_min, options.descent_floor);
  run_sweeps(options.condition_sweeps, 0.7, [&](int v, const NodeStar& star) {
    Vec3 g;
    const NodeQuality old = star_quality(star, mesh.points[v], &g);
    if (!std::isfinite(old.kappa2) || g.squaredNorm() == 0) return false;
    const double floor = mobility[v] == kSlides ? old.min_sj : std::min(old.min_sj, descent_floor);
    const Vec3 start = mesh.points[v];
    const Vec3 direction = -g.normalized();
    double step = 0.1 * mean_edge(v);
    for (int k = 0; k < 5; ++k, step *= 0.5) {
      place(v, start + step * direction);
      const NodeQuality q = star_quality(star, mesh.points[v], nullptr, floor);
      if (q.kappa2 < old.kappa2 && q.min_sj >= floor) return true;
    }
    mesh.points[v] = start;
    return false;
  });
  r.min_scaled_jacobian_after = min_scaled_jacobian(mesh);
  return r;
}

}  // namespace plaster
