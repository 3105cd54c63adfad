// TetGen void fill and conformal tet → 4 hex split (see void_fill.h).
#include "mesher/void_fill.h"

#include "mesher/core/error.h"
#include "mesher/core/point_text.h"
#include "mesher/core/quality.h"
#include "mesher/self_check.h"
#include "mesher/tetgen_process.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace plaster::mesher {

namespace {
using Key2 = std::array<int, 2>;
using Key3 = std::array<int, 3>;
Key2 key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }
Key3 key(int a, int b, int c) {
  Key3 k = {a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Interior dihedral angle (degrees) of the tet at its edge (v, a), whose other vertices are b, c.
double dihedral_at_edge(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = (a - v).normalized();
  const Vec3 pb = (b - v) - (b - v).dot(u) * u, pc = (c - v) - (c - v).dot(u) * u;
  return std::atan2(pb.cross(pc).norm(), pb.dot(pc)) * 180.0 / M_PI;
}

}  // namespace

// TetGen cannot remove these tets (all four vertices are on the fixed front), and their split
// hexes get a corner at the shared edge's mid node whose three edges all run along the front:
// its scaled Jacobian is about the sine of the dihedral, and no sliding of front nodes raises it.
std::vector<char> tets_flat_on_front(const std::vector<std::array<int, 4>>& tets, const std::vector<Vec3>& points,
                                     const front::Front& front) {
  std::vector<char> removed(tets.size(), 0);
  std::set<Key3> faces;
  std::map<Key2, int> edges;  // front edge → number of front triangles using it (2), or −1 on a feature
  for (std::size_t t = 0; t < front.corners.size(); ++t) {
    const auto& c = front.corners[t];
    faces.insert(key(c[0], c[1], c[2]));
    for (int k = 0; k < 3; ++k) {
      int& uses = edges[key(c[k], c[(k + 1) % 3])];
      uses = front.feature[t][k] || uses < 0 ? -1 : uses + 1;
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t t = 0; t < tets.size(); ++t) {
      if (removed[t]) continue;
      const auto& q = tets[t];
      // Face k of the tet leaves out vertex k.
      std::array<bool, 4> on_front;
      int n = 0;
      for (int k = 0; k < 4; ++k)
        n += on_front[k] = faces.count(key(q[(k + 1) % 4], q[(k + 2) % 4], q[(k + 3) % 4])) > 0;
      if (n != 2) continue;
      // The front faces leave out b and c; the edge they share is (v, a).
      std::array<int, 2> far{}, shared{};
      for (int k = 0, f = 0, e = 0; k < 4; ++k) (on_front[k] ? far[f++] : shared[e++]) = q[k];
      const int v = shared[0], a = shared[1], b = far[0], c = far[1];
      if (edges[key(v, a)] < 0 || edges.count(key(b, c))) continue;
      if (dihedral_at_edge(points[v], points[a], points[b], points[c]) <= kFlatDihedral) continue;
      removed[t] = 1;
      changed = true;
      faces.erase(key(v, a, b)), faces.erase(key(v, a, c));
      faces.insert(key(v, b, c)), faces.insert(key(a, b, c));
      edges.erase(key(v, a));
      edges[key(b, c)] = 2;
    }
  }
  return removed;
}

VoidFill fill_void(HexMesh& mesh, const front::Front& inner, const std::string& name, const TetQuality& quality) {
  VoidFill out;
  const bool front_is_boundary = mesh.hexes.empty();  // no layers: the front is the surface
  // Front corner nodes → TetGen point indices.
  std::vector<int> corner_nodes;
  std::map<int, int> local;
  for (const auto& t : inner.corners)
    for (int v : t)
      if (local.try_emplace(v, static_cast<int>(corner_nodes.size())).second) corner_nodes.push_back(v);

  // Components of the front, and which are cavities (negative enclosed volume).
  std::vector<std::size_t> parent(corner_nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : inner.corners)
    for (int k = 1; k < 3; ++k) parent[root(parent, local[t[k]])] = root(parent, local[t[0]]);
  // Each component's signed volume from tets with their apex at a front node, not the origin,
  // whose terms for a part far from it cancel to noise (see front::enclosed_volume).
  const Vec3 apex = corner_nodes.empty() ? Vec3::Zero() : mesh.points[corner_nodes[0]];
  std::map<std::size_t, double> volume;
  std::map<std::size_t, std::size_t> largest;  // component → patch of largest area
  std::map<std::size_t, double> largest_area;
  double edge_sum = 0;
  for (std::size_t t = 0; t < inner.corners.size(); ++t) {
    const auto& c = inner.corners[t];
    const Vec3 &a = mesh.points[c[0]], &b = mesh.points[c[1]], &d = mesh.points[c[2]];
    const std::size_t comp = root(parent, local[c[0]]);
    volume[comp] += (a - apex).dot((b - apex).cross(d - apex)) / 6.0;
    const double area = 0.5 * (b - a).cross(d - a).norm();
    if (area > largest_area[comp]) largest_area[comp] = area, largest[comp] = t;
    edge_sum += (b - a).norm() + (d - b).norm() + (a - d).norm();
  }
  const double mean_edge = edge_sum / (3.0 * inner.corners.size());
  std::vector<Vec3> holes;
  for (const auto& [comp, v] : volume) {
    if (v > 0) {
      ++out.voids;
      continue;
    }
    // A cavity shell points into the cavity: step off its largest triangle along its normal.
    const auto& c = inner.corners[largest[comp]];
    const Vec3 &a = mesh.points[c[0]], &b = mesh.points[c[1]], &d = mesh.points[c[2]];
    const Vec3 n = (b - a).cross(d - a).normalized();
    holes.push_back((a + b + d) / 3.0 + 1e-3 * mean_edge * n);
  }

  TetGenInput in;
  for (int v : corner_nodes) in.points.push_back(mesh.points[v]);
  for (const auto& c : inner.corners) in.triangles.push_back({local[c[0]], local[c[1]], local[c[2]]});
  in.holes = std::move(holes);
  // Volume bound: a regular tet of twice the front's edge length, l³/(6√2) with l = 2 ē (tets
  // at the front stay front-sized; the interior coarsens, which raises the share of good layer
  // hexes). Quality: radius-edge 1.3 and dihedral ≥ 15°, then TetGen's optimisation (O7/7):
  // slivers make the worst split hexes; q1.3/15 lifted the minimum scaled Jacobian of a
  // bracket's core from 0.15 to 0.24. (q1.1/20 did not terminate on it.) The optimisation works
  // on tets with a dihedral angle above 130° (o/130; TetGen's default, 165°, leaves nearly flat
  // tets whose two front faces meet at a flat front edge, and the split hex there a corner with
  // all three edges on the front): minimum scaled Jacobian 0.11 → 0.26 on a CAD part, mean
  // +0.01–0.02 on every model in models/.
  const double max_volume = std::pow(2.0 * mean_edge, 3) / (6.0 * std::sqrt(2.0));
  double enclosed = 0;  // bodies less cavities
  for (const auto& [comp, v] : volume) enclosed += v;
  const double bound_tets = std::max(enclosed, 0.0) / max_volume;
  out.steiner_limit = static_cast<std::size_t>(std::ceil(kSteinerPerTet * (bound_tets + corner_nodes.size())));
  out.switches = fmt::format("pYQq{:g}/{:g}O7/7o/130a{:.6g}S{}", quality.radius_edge, quality.min_dihedral, max_volume,
                             out.steiner_limit);
  const TetGenOutput result = run_tetgen(
      in, out.switches, kTetGenSeconds + kTetGenSecondsPerPoint * (in.points.size() + out.steiner_limit), name);
  if (result.tets.empty()) throw MeshingFailure(fmt::format("{}: TetGen produced no tetrahedra", name));
  out.tetrahedra = result.tets.size();
  out.steiner_points = result.points.size() - in.points.size();

  // TetGen keeps the input points first (-Y adds none on the boundary); new ones are interior.
  std::vector<int> node(result.points.size());
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    if (i < in.points.size()) {
      node[i] = corner_nodes[i];
    } else {
      node[i] = static_cast<int>(mesh.points.size());
      mesh.points.push_back(result.points[i]);
    }
  }
  std::vector<std::array<int, 4>> tets(result.tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) tets[t][k] = node[result.tets[t][k]];
  std::vector<char> removed(tets.size(), 0);
  if (front_is_boundary) removed = tets_flat_on_front(tets, mesh.points, inner);
  out.peeled = static_cast<std::size_t>(std::count(removed.begin(), removed.end(), 1));
  // A tet flat to rounding (6 × volume at most 1e-9 of its longest edge cubed) with all four
  // vertices on the boundary front splits into flat hexes that no move of its nodes can mend
  // (they slide on the surface's plane there). TetGen, exact, makes them where front faces lie on
  // one plane but for the last bits of their coordinates: two components of the part in contact
  // face to face (a chair's stacked parts, at some sizes) leave a gap or an overlap a few ulps
  // thick. Said here, not as the self-check's flat corner.
  for (std::size_t t = 0; t < tets.size() && front_is_boundary; ++t) {
    const auto& q = tets[t];
    if (removed[t]) continue;
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) longest = std::max(longest, (mesh.points[q[i]] - mesh.points[q[j]]).norm());
    const Vec3 &p0 = mesh.points[q[0]], &p1 = mesh.points[q[1]], &p2 = mesh.points[q[2]], &p3 = mesh.points[q[3]];
    if (std::abs((p1 - p0).dot((p2 - p0).cross(p3 - p0))) > 1e-9 * longest * longest * longest ||
        !std::all_of(q.begin(), q.end(), [&](int v) { return local.count(v) > 0; }))
      continue;
    throw MeshingFailure(fmt::format(
        "{}: the core has a tetrahedron flat to rounding at {}, between faces of the surface that lie on one "
        "plane but for the last bits of their coordinates (parts in contact face to face?); another --size may "
        "avoid it", name, point_text((p0 + p1 + p2 + p3) / 4.0, 4)));
  }

  // Mid and centre nodes: the front's on its edges and triangles, new ones inside.
  std::map<Key2, int> mid;
  std::map<Key3, int> face_centre;
  for (std::size_t t = 0; t < inner.corners.size(); ++t) {
    const auto& c = inner.corners[t];
    for (int k = 0; k < 3; ++k) mid[key(c[k], c[(k + 1) % 3])] = inner.mids[t][k];
    face_centre[key(c[0], c[1], c[2])] = inner.centres[t];
  }
  const auto mid_of = [&](int a, int b) {
    const auto [it, inserted] = mid.try_emplace(key(a, b), static_cast<int>(mesh.points.size()));
    if (inserted) mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
    return it->second;
  };
  const auto centre_of = [&](int a, int b, int c) {
    const auto [it, inserted] = face_centre.try_emplace(key(a, b, c), static_cast<int>(mesh.points.size()));
    if (inserted) mesh.points.push_back((mesh.points[a] + mesh.points[b] + mesh.points[c]) / 3.0);
    return it->second;
  };
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (removed[t]) continue;
    std::array<int, 4> v = tets[t];
    const Vec3 &p0 = mesh.points[v[0]], &p1 = mesh.points[v[1]], &p2 = mesh.points[v[2]], &p3 = mesh.points[v[3]];
    if ((p1 - p0).dot((p2 - p0).cross(p3 - p0)) < 0) std::swap(v[2], v[3]);
    const int centre = static_cast<int>(mesh.points.size());
    mesh.points.push_back(0.25 * (mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]] + mesh.points[v[3]]));
    // Corner a of the positively oriented (a,b,c,d): bottom face a, m_ab, f_abc, m_ac in face
    // abc (normal towards d), top face above it towards d. Even permutations keep orientation.
    static constexpr int kCorners[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
    for (const auto& p : kCorners) {
      const int a = v[p[0]], b = v[p[1]], c = v[p[2]], d = v[p[3]];
      mesh.hexes.push_back({a, mid_of(a, b), centre_of(a, b, c), mid_of(a, c), mid_of(a, d),
                            centre_of(a, b, d), centre, centre_of(a, c, d)});
      ++out.hexes;
    }
  }
  return out;
}

std::size_t flatten_front_nodes_of_poor_hexes(HexMesh& mesh, const front::Front& front, std::size_t first) {
  std::map<int, std::vector<int>> flat_of;  // front mid or centre node → the corners it is the mean of
  for (std::size_t t = 0; t < front.corners.size(); ++t) {
    const auto& k = front.corners[t];
    for (int e = 0; e < 3; ++e) flat_of[front.mids[t][e]] = {k[e], k[(e + 1) % 3]};
    flat_of[front.centres[t]] = {k[0], k[1], k[2]};
  }
  // A mid node is in the splits of two tets: putting it back can invert the other tet's hex
  // when that one keeps a projected centre, so repeat until none is left (each pass moves
  // nodes for good; with all of them back every split hex is positive).
  std::set<int> moved;
  for (std::size_t before = 1; moved.size() != before;) {
    before = moved.size();
    for (std::size_t c = first; c < mesh.hexes.size(); ++c) {
      if (!(hex_scaled_jacobian(hex_points(mesh, c)) < kMinCornerScaledJacobian)) continue;
      for (int v : mesh.hexes[c]) {
        const auto it = flat_of.find(v);
        if (it == flat_of.end() || !moved.insert(v).second) continue;
        Vec3 mean = Vec3::Zero();
        for (int corner : it->second) mean += mesh.points[corner];
        mesh.points[v] = mean / static_cast<double>(it->second.size());
      }
    }
  }
  return moved.size();
}

}  // namespace plaster::mesher
