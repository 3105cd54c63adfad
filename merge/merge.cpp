// Energy-based merge of hexahedra (see merge.h).
#include "merge/merge.h"

#include "mesher/core/hex_element.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <memory_resource>

namespace plaster::merge {

const char* to_string(FaceChoice c) {
  switch (c) {
    case FaceChoice::signal: return "signal";
    case FaceChoice::closest_centres: return "closest_centres";
    case FaceChoice::all_face_pairs: return "all_face_pairs";
  }
  return "unknown";
}

const char* to_string(MergeStatus s) {
  switch (s) {
    case MergeStatus::merged: return "merged";
    case MergeStatus::invalid_input: return "invalid_input";
    case MergeStatus::no_valid_pairing: return "no_valid_pairing";
  }
  return "unknown";
}

namespace {
double cell_size(const HexPoints& x) {
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

Vec3 face_centre(const HexPoints& x, int face) {
  Vec3 c = Vec3::Zero();
  for (int i : kHexFaces[face]) c += x.col(i);
  return c / 4;
}

// The face of x that the direction from its centre towards `target` leaves through: the paper's
// B = O + εA, with ε chosen so that B lies 5% of the cell's size from O whatever |A| is.
std::optional<int> signal_face(const HexPoints& x, const Vec3& target) {
  const Vec3 o = hex_centre(x);
  const Vec3 towards = (target - o).normalized();
  const auto b = map_to_local(x, o + 0.05 * cell_size(x) * towards, 1e-10);
  if (!b) return std::nullopt;
  Eigen::Index axis;
  b->cwiseAbs().maxCoeff(&axis);
  return static_cast<int>(2 * axis + ((*b)(axis) > 0 ? 1 : 0));
}
}  // namespace

FacePair choose_faces(const HexPoints& a, const HexPoints& b) {
  // B = O + εA maps to b = (0,0,0) + ε a in local coordinates (paper §3); the largest |b_i| names
  // the face the centre line crosses.
  FacePair p;
  const Vec3 oa = hex_centre(a), ob = hex_centre(b);
  if ((ob - oa).norm() >= 1e-3 * std::max(cell_size(a), cell_size(b))) {
    const auto fa = signal_face(a, ob), fb = signal_face(b, oa);
    if (fa && fb) {
      p.face_a = *fa, p.face_b = *fb;
      return p;
    }
  }
  p.choice = FaceChoice::closest_centres;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double d = (face_centre(a, i) - face_centre(b, j)).squaredNorm();
      if (d < best) best = d, p.face_a = i, p.face_b = j;
    }
  return p;
}

const std::array<std::array<int, 4>, 24>& face_pairings() {
  static const std::array<std::array<int, 4>, 24> pairings = [] {
    std::array<std::array<int, 4>, 24> all;
    std::array<int, 4> p = {0, 1, 2, 3};
    for (auto& q : all) {
      q = p;
      std::next_permutation(p.begin(), p.end());
    }
    return all;
  }();
  return pairings;
}

namespace {
// Lane k of chunk c stands for pairing 8c + k. For each face slot s of cell a, the slot of cell b
// its node is merged with (q[s]); for each slot s of cell b, the slot of cell a merged with it.
struct PairingLanes {
  std::array<std::array<LaneIndices, 4>, 3> of_a, of_b;  // [chunk][slot]
};

const PairingLanes& pairing_lanes() {
  static const PairingLanes lanes = [] {
    PairingLanes l;
    for (int p = 0; p < 24; ++p)
      for (int s = 0; s < 4; ++s) {
        const auto& q = face_pairings()[p];
        l.of_a[p / 8][s][p % 8] = q[s];
        l.of_b[p / 8][s][p % 8] = std::find(q.begin(), q.end(), s) - q.begin();
      }
    return l;
  }();
  return lanes;
}

// Bit p set when x's corners stay positive once its face nodes face[s] move to candidates[s][t]
// with t = index[p / 8][s][p % 8]. Each non-face corner has one face neighbour, so its Jacobian
// is linear in that neighbour's position: 4 dot products per slot, permuted into the lanes. The
// 4 face corners are triple products over the lanes.
std::uint32_t positive_corners_per_pairing(const HexPoints& x, const std::array<int, 4>& face,
                                           const std::array<std::array<Vec3, 4>, 4>& candidates,
                                           const std::array<std::array<LaneIndices, 4>, 3>& index) {
  std::array<int, 8> slot;
  slot.fill(-1);
  for (int s = 0; s < 4; ++s) slot[face[s]] = s;
  std::array<GaussLanes, 4> non_face{};  // [slot] lane t: the non-face neighbour's Jacobian
  std::array<std::array<GaussLanes, 3>, 4> at{};  // [slot][axis] lane t: candidate position
  for (int s = 0; s < 4; ++s)
    for (int t = 0; t < 4; ++t)
      for (int a = 0; a < 3; ++a) at[s][a][t] = candidates[s][t](a);
  for (int c = 0; c < 8; ++c) {
    if (slot[c] >= 0) continue;
    const auto& n = kHexCornerNeighbours[c];
    const int k = slot[n[0]] >= 0 ? 0 : slot[n[1]] >= 0 ? 1 : 2;  // the face neighbour
    // det[e0 e1 e2] = e_k · (e_{k+1} × e_{k+2}), cyclic.
    const Vec3 w = (x.col(n[(k + 1) % 3]) - x.col(c)).cross(x.col(n[(k + 2) % 3]) - x.col(c));
    for (int t = 0; t < 4; ++t) non_face[slot[n[k]]][t] = (candidates[slot[n[k]]][t] - x.col(c)).dot(w);
  }
  std::uint32_t valid = 0;
  for (int chunk = 0; chunk < 3; ++chunk) {
    std::array<std::array<GaussLanes, 3>, 4> p;  // [slot][axis]: positions in this chunk's pairings
    unsigned mask = 0xFF;
    for (int s = 0; s < 4; ++s) {
      for (int a = 0; a < 3; ++a) p[s][a] = permute(at[s][a], index[chunk][s]);
      mask &= positive_lanes(permute(non_face[s], index[chunk][s]));
    }
    for (int s = 0; s < 4; ++s) {
      const auto& n = kHexCornerNeighbours[face[s]];
      GaussLanes e[3][3];  // [neighbour][axis]
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a)
          e[k][a] = (slot[n[k]] >= 0 ? p[slot[n[k]]][a] : broadcast(x(a, n[k]))) - p[s][a];
      const GaussLanes det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) +
                             e[0][1] * (e[1][2] * e[2][0] - e[1][0] * e[2][2]) +
                             e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      mask &= positive_lanes(det);
    }
    valid |= mask << (8 * chunk);
  }
  return valid;
}
}  // namespace

namespace {
// The 16 pair means of two faces' nodes (paper eq. 20), indexed from each cell's side:
// of_a[i][j] = of_b[j][i] merges node kHexFaces[face_a][i] of a with kHexFaces[face_b][j] of b.
struct PairMeans {
  std::array<std::array<Vec3, 4>, 4> of_a, of_b;
};

PairMeans pair_means(const HexPoints& a, const HexPoints& b, const FacePair& faces) {
  const auto& fa = kHexFaces[faces.face_a];
  const auto& fb = kHexFaces[faces.face_b];
  PairMeans m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m.of_a[i][j] = m.of_b[j][i] = 0.5 * (a.col(fa[i]) + b.col(fb[j]));
  return m;
}

std::uint32_t positive_corner_mask(const HexPoints& a, const HexPoints& b, const FacePair& faces,
                                   const PairMeans& means) {
  const PairingLanes& lanes = pairing_lanes();
  return positive_corners_per_pairing(a, kHexFaces[faces.face_a], means.of_a, lanes.of_a) &
         positive_corners_per_pairing(b, kHexFaces[faces.face_b], means.of_b, lanes.of_b);
}
}  // namespace

std::uint32_t pairings_with_positive_corners(const HexPoints& a, const HexPoints& b, const FacePair& faces) {
  return positive_corner_mask(a, b, faces, pair_means(a, b, faces));
}

namespace {
// The merge as a small mesh: the cells that touch a free point, each with its current corner
// positions and the (corner, free index) of its moving corners. Evaluates Σ U and its gradient
// restricted to the free points without gathering or allocating: set() writes the free points
// straight into the cells that hold them. Its arrays come from `arena`, which a pair merge keeps
// on the stack (heap blocks of a cell's 2.3 kB made malloc consolidate its free lists every merge).
struct NodeSystem {
  struct ActiveCell {
    // Built in place: a copied temporary cost a 2 kB memmove and a 1.3 kB memset per cell.
    ActiveCell(const ReferenceCell& reference, const HexPoints& corners_x,
               const std::array<std::array<int, 2>, 8>& moving_slots, const int* corners, int n,
               double c1)
        : energy(reference, corners_x, corners, n, c1), x(corners_x), moving(moving_slots), n_moving(n) {}
    CellEnergy energy;
    HexPoints x;
    std::array<std::array<int, 2>, 8> moving;  // (corner, index in free_nodes)
    int n_moving;
    GaussState state;  // of the latest gradient evaluation, for curvature()
  };
  std::pmr::vector<ActiveCell> active;

  NodeSystem(std::span<const Vec3> points, std::span<const Hex> cells,
             std::span<const ReferenceCell> references, std::span<const int> free_nodes, double c1,
             std::pmr::memory_resource* arena)
      : active(arena) {
    std::pmr::vector<int> slot(points.size(), -1, arena);  // point → index in free_nodes, or −1
    active.reserve(cells.size());
    for (std::size_t i = 0; i < free_nodes.size(); ++i) slot[free_nodes[i]] = static_cast<int>(i);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      std::array<std::array<int, 2>, 8> moving;
      int corners[8], n = 0;
      HexPoints x;
      for (int i = 0; i < 8; ++i) {
        x.col(i) = points[cells[k][i]];
        if (const int s = slot[cells[k][i]]; s >= 0) moving[n] = {i, s}, corners[n++] = i;
      }
      if (n > 0) active.emplace_back(references[k], x, moving, corners, n, c1);
    }
  }

  template <class Vector>
  void set(const Vector& v) {
    for (ActiveCell& c : active)
      for (int m = 0; m < c.n_moving; ++m) c.x.col(c.moving[m][0]) = v.template segment<3>(3 * c.moving[m][1]);
  }
  double energy() const {
    double total = 0;
    for (const ActiveCell& c : active) {
      const double u = c.energy.energy(c.x);
      if (u == kMaxEnergy) return kMaxEnergy;
      total += u;
    }
    return total;
  }
  template <class Vector>
  double energy_and_gradient(Vector& grad) {
    grad.setZero();
    double total = 0;
    HexPoints g;
    for (ActiveCell& c : active) {
      const double u = c.energy.energy_and_gradient(c.x, g, &c.state);
      if (u == kMaxEnergy) return kMaxEnergy;
      total += u;
      for (int m = 0; m < c.n_moving; ++m)  // eq. 41: a node's gradient sums over its cells
        grad.template segment<3>(3 * c.moving[m][1]) += g.col(c.moving[m][0]);
    }
    return total;
  }
  // dᵀ∇²U d at the point of the latest energy_and_gradient: the cells' curvatures summed.
  template <class Vector>
  double curvature(const Vector& d) const {
    double total = 0;
    HexPoints v;
    for (const ActiveCell& c : active) {
      for (int m = 0; m < c.n_moving; ++m) v.col(c.moving[m][0]) = d.template segment<3>(3 * c.moving[m][1]);
      total += c.energy.curvature(c.state, v);
    }
    return total;
  }
  // Second central difference of energy() along d, displacing the nodes by h.
  template <class Vector>
  double fd_curvature(Vector v, const Vector& d, double h) {
    const double t = h / d.norm();
    set(v);
    const double e = energy();
    set(Vector(v + t * d));
    const double up = energy();
    set(Vector(v - t * d));
    const double down = energy();
    set(v);
    if (e == kMaxEnergy || up == kMaxEnergy || down == kMaxEnergy) return 0.0;
    return (up - 2 * e + down) / (t * t);
  }
  // Central differences of energy(), for the benchmark's comparison and the tests.
  template <class Vector>
  double energy_and_fd_gradient(Vector v, Vector& grad, double h) {
    set(v);
    const double e = energy();
    if (e == kMaxEnergy) return e;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double c0 = v(i);
      v(i) = c0 + h;
      set(v);
      const double up = energy();
      v(i) = c0 - h;
      set(v);
      const double down = energy();
      v(i) = c0;
      grad(i) = (up == kMaxEnergy || down == kMaxEnergy) ? 0.0 : (up - down) / (2 * h);
    }
    set(v);
    return e;
  }
};

// The CG over the free nodes' coordinates, held in a Vector (fixed-size for a pair merge).
template <class Vector>
CgResult minimise_energy(NodeSystem& system, std::span<Vec3> points, std::span<const int> free_nodes,
                         double size, const MergeOptions& options) {
  const double fd_step = 1e-6 * size;
  // With finite differences, every derivative the CG uses is a difference: the gradient and the
  // curvature along d at the latest point (kept for that), with 100× the step for the second one.
  Vector latest;
  const auto objective = [&](const Vector& v, Vector& grad) {
    if (options.finite_difference_gradient) {
      latest = v;
      return system.energy_and_fd_gradient(v, grad, fd_step);
    }
    system.set(v);
    return system.energy_and_gradient(grad);
  };
  const auto curvature = [&](const Vector& d) {
    if (options.finite_difference_gradient) return system.fd_curvature(latest, d, 100 * fd_step);
    return system.curvature(d);
  };
  CgOptions cg = options.cg;
  cg.initial_step *= 0.01 * size;  // first trial moves the nodes by ~1% of the cell size
  Vector v(3 * free_nodes.size());
  for (std::size_t i = 0; i < free_nodes.size(); ++i) v.template segment<3>(3 * i) = points[free_nodes[i]];
  CgResult result = minimise_fletcher_reeves(objective, v, cg, curvature);
  // The last accepted (feasible) point.
  for (std::size_t i = 0; i < free_nodes.size(); ++i) points[free_nodes[i]] = v.template segment<3>(3 * i);
  return result;
}
}  // namespace

CgResult optimise_nodes(std::span<Vec3> points, std::span<const Hex> cells,
                        std::span<const ReferenceCell> references, std::span<const int> free_nodes,
                        const MergeOptions& options) {
  // Room for a pair merge's two cells and its point slots; larger systems spill to the heap.
  alignas(64) std::array<std::byte, 3 * sizeof(NodeSystem::ActiveCell)> buffer;
  std::pmr::monotonic_buffer_resource arena(buffer.data(), buffer.size());
  NodeSystem system(points, cells, references, free_nodes, options.c1, &arena);
  double size = 0;
  for (const ReferenceCell& r : references) size = std::max(size, cell_size(r.X));
  if (free_nodes.size() == 4)  // a pair merge's face
    return minimise_energy<Eigen::Matrix<double, 12, 1>>(system, points, free_nodes, size, options);
  return minimise_energy<Eigen::VectorXd>(system, points, free_nodes, size, options);
}

namespace {
// U of both cells for each of the 24 pairings of the given faces, merged nodes at the pair means
// (paper eq. 20), kMaxEnergy where a cell is invalid; returns the least-energy pairing or −1.
// The corners of all 24 are checked first, 8 at a time, so only the pairings that keep both
// cells' corners positive (3.5 of 24 in merge_bench) have their energies computed.
int pairing_energies(const ReferenceCell& a, const ReferenceCell& b, const FacePair& faces,
                     double c1, std::array<double, 24>& energies) {
  const auto& fa = kHexFaces[faces.face_a];
  const auto& fb = kHexFaces[faces.face_b];
  const CellEnergy energy_a(a, a.X, fa.data(), 4, c1);  // only the face nodes move
  const CellEnergy energy_b(b, b.X, fb.data(), 4, c1);
  const PairMeans means = pair_means(a.X, b.X, faces);
  const std::uint32_t valid = positive_corner_mask(a.X, b.X, faces, means);
  int best = -1;
  HexPoints xa = a.X, xb = b.X;  // every pairing overwrites all 4 face nodes of both
  for (int p = 0; p < 24; ++p) {
    energies[p] = kMaxEnergy;
    if (!(valid >> p & 1)) continue;
    const auto& q = face_pairings()[p];
    for (int i = 0; i < 4; ++i) xa.col(fa[i]) = xb.col(fb[q[i]]) = means.of_a[i][q[i]];
    const double ua = energy_a.energy_with_positive_corners(xa);
    const double ub = energy_b.energy_with_positive_corners(xb);
    if (ua == kMaxEnergy || ub == kMaxEnergy) continue;
    energies[p] = ua + ub;
    if (best < 0 || energies[p] < energies[best]) best = p;
  }
  return best;
}
}  // namespace

PairMerge merge_hex_pair(const HexPoints& a, const HexPoints& b, const MergeOptions& options) {
  PairMerge m;
  m.merged_a = a, m.merged_b = b;
  auto ref_a = make_reference_cell(a), ref_b = make_reference_cell(b);
  if (!ref_a || !ref_b) return m;
  // On the stack, like the rest of a pair merge's scratch: heap blocks of this size (a
  // ReferenceCell is 1.7 kB) made malloc consolidate its free lists on every merge.
  const std::array<ReferenceCell, 2> references = {*ref_a, *ref_b};
  const ReferenceCell &reference_a = references[0], &reference_b = references[1];

  // Step 1: faces. Step 2: the least-energy pairing (see pairing_energies).
  m.faces = choose_faces(a, b);
  m.pairing = pairing_energies(reference_a, reference_b, m.faces, options.c1, m.pairing_energies);
  if (m.pairing < 0) {
    std::array<double, 24> energies;
    double best = kMaxEnergy;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const FacePair faces{i, j, FaceChoice::all_face_pairs};
        const int p = pairing_energies(reference_a, reference_b, faces, options.c1, energies);
        if (p >= 0 && energies[p] < best)
          best = energies[p], m.faces = faces, m.pairing = p, m.pairing_energies = energies;
      }
  }
  if (m.pairing < 0) {
    m.status = MergeStatus::no_valid_pairing;
    return m;
  }
  const auto& fa = kHexFaces[m.faces.face_a];
  const auto& fb = kHexFaces[m.faces.face_b];

  // Step 3: CG on the 4 merged nodes. Points 0–7 are cell a; cell b's other 4 nodes follow.
  const auto& q = face_pairings()[m.pairing];
  std::array<Vec3, 12> points;
  for (int i = 0; i < 8; ++i) points[i] = a.col(i);
  Hex cell_b{};
  std::array<bool, 8> b_merged{};
  for (int i = 0; i < 4; ++i) {
    cell_b[fb[q[i]]] = fa[i];
    b_merged[fb[q[i]]] = true;
    points[fa[i]] = 0.5 * (a.col(fa[i]) + b.col(fb[q[i]]));
  }
  int next = 8;
  for (int i = 0; i < 8; ++i)
    if (!b_merged[i]) points[next] = b.col(i), cell_b[i] = next++;
  const std::array<Hex, 2> cells = {Hex{0, 1, 2, 3, 4, 5, 6, 7}, cell_b};
  m.cg = optimise_nodes(points, cells, references, fa, options);

  for (int i = 0; i < 8; ++i) {
    m.merged_a.col(i) = points[i];
    m.merged_b.col(i) = points[cell_b[i]];
  }
  for (int i = 0; i < 4; ++i) m.merged_nodes[i] = points[fa[i]];
  m.status = MergeStatus::merged;
  return m;
}

}  // namespace plaster::merge
