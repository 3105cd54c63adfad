// Hex layers advanced inward from the quad front (see layers.h).
#include "front/layers.h"

#include "front/collisions.h"
#include "front/feature_curves.h"
#include "front/quad_front.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/optimise.h"
#include "mesher/core/point_text.h"
#include "mesher/core/quality.h"

#include <fmt/format.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace plaster::front {

Front make_front(const PreparedSurface& surface, std::vector<Vec3>& points, const SurfaceProjector* input) {
  const QuadFront q = split_into_quads(surface.mesh);
  points = q.points;
  if (input)
    for (std::size_t i = surface.mesh.n_vertices(); i < points.size(); ++i) points[i] = input->closest_point(points[i]);
  Front f;
  f.corners = q.patch_corners;
  f.mids = q.patch_mids;
  f.centres = q.patch_centres;
  const SurfaceMesh& m = surface.mesh;
  for (auto face : m.faces()) {
    std::array<char, 3> flags{};
    int k = 0;
    for (auto h : m.fh_range(face)) flags[k++] = surface.feature_edge[m.edge_handle(h).idx()];
    f.feature.push_back(flags);
  }
  return f;
}

SurfaceMesh front_surface(const Front& front, const std::vector<Vec3>& points) {
  return triangle_surface(points, front.corners);
}

SurfaceMesh front_quad_surface(const Front& front, const std::vector<Vec3>& points) {
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(6 * front.corners.size());
  for (std::size_t t = 0; t < front.corners.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int corner = front.corners[t][k], mid = front.mids[t][k], centre = front.centres[t],
                previous_mid = front.mids[t][(k + 2) % 3];
      triangles.push_back({corner, mid, centre});
      triangles.push_back({corner, centre, previous_mid});
    }
  return triangle_surface(points, triangles);
}

namespace {
// Around each corner node: its patches, and which sector (maximal fan between feature edges)
// each belongs to.
struct CornerFans {
  std::vector<int> nodes;                                   // distinct corner node ids
  std::vector<int> index;                                   // node id → position in `nodes`, or −1
  std::vector<std::vector<std::pair<int, int>>> incidences; // per node: (patch, local corner)
  std::vector<std::vector<int>> sector;                     // per node, per incidence: sector id
  std::vector<int> sectors;                                 // per node: number of sectors
  std::vector<std::vector<int>> neighbours;                 // per node: adjacent corner nodes
  std::vector<std::vector<int>> feature_neighbours;         // per node: adjacent along features
};

std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

CornerFans corner_fans(const Front& f) {
  CornerFans c;
  int last = -1;
  for (const auto& corners : f.corners) last = std::max({last, corners[0], corners[1], corners[2]});
  c.index.assign(static_cast<std::size_t>(last) + 1, -1);
  for (std::size_t t = 0; t < f.corners.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = f.corners[t][k];
      if (c.index[v] < 0) {
        c.index[v] = static_cast<int>(c.nodes.size());
        c.nodes.push_back(v);
        c.incidences.emplace_back();
        c.neighbours.emplace_back();
        c.feature_neighbours.emplace_back();
      }
      const int i = c.index[v];
      c.incidences[i].emplace_back(static_cast<int>(t), k);
      for (int e : {k, (k + 2) % 3}) {  // the patch's two edges at this corner
        const int j = f.corners[t][e == k ? (k + 1) % 3 : (k + 2) % 3];
        for (auto* list : {&c.neighbours[i], f.feature[t][e] ? &c.feature_neighbours[i] : nullptr})
          if (list && std::find(list->begin(), list->end(), j) == list->end()) list->push_back(j);
      }
    }
  c.sector.resize(c.nodes.size());
  c.sectors.resize(c.nodes.size());
  std::vector<std::pair<int, std::size_t>> edge_ends;  // (other end of a non-feature edge, incidence)
  std::vector<std::size_t> parent;
  std::vector<int> id;
  for (std::size_t i = 0; i < c.nodes.size(); ++i) {
    const auto& inc = c.incidences[i];
    // Two patches at this node are in one sector when they share a non-feature edge at it.
    edge_ends.clear();
    for (std::size_t j = 0; j < inc.size(); ++j) {
      const auto [t, k] = inc[j];
      if (!f.feature[t][k]) edge_ends.emplace_back(f.corners[t][(k + 1) % 3], j);
      if (!f.feature[t][(k + 2) % 3]) edge_ends.emplace_back(f.corners[t][(k + 2) % 3], j);
    }
    std::sort(edge_ends.begin(), edge_ends.end());
    parent.resize(inc.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t e = 1; e < edge_ends.size(); ++e)
      if (edge_ends[e].first == edge_ends[e - 1].first)
        parent[root(parent, edge_ends[e].second)] = root(parent, edge_ends[e - 1].second);
    // Sectors numbered in the order of their first incidence.
    id.assign(inc.size(), -1);
    int sectors = 0;
    for (std::size_t j = 0; j < inc.size(); ++j) {
      int& sector = id[root(parent, j)];
      if (sector < 0) sector = sectors++;
      c.sector[i].push_back(sector);
    }
    c.sectors[i] = sectors;
  }
  return c;
}

// Outward offset direction d with n_s·d = 1 for every sector normal n_s (least squares), and the
// unit average normal; falls back to the average normal where the sectors are nearly parallel.
std::pair<Vec3, Vec3> offset_direction(const std::vector<Vec3>& sector_normals, const Vec3& average) {
  const Vec3 n = average.normalized();
  if (sector_normals.size() < 2) return {n, n};
  Mat3 A = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  for (const Vec3& s : sector_normals) {
    A += s * s.transpose();
    b += s;
  }
  // With two sectors A has rank 2: regularise along the feature direction so d stays in their span.
  A += 1e-9 * Mat3::Identity();
  const Vec3 d = A.ldlt().solve(b);
  if (!d.allFinite() || d.norm() > 3.0 || d.dot(n) <= 0.3) return {n, n};
  return {d, n};
}

// Spreads the tangential shift that sharp features force on their offset nodes over the faces
// next to them, so a face shrinks (or, at a concave edge, grows) as a whole instead of crushing
// the rows next to the edge. The displacements δ_i = moved_i − old_i get a tangential part that
// makes them discrete-harmonic: Σ_j (δ_j − δ_i) has no component along node i's free directions,
// plus a weak spring (ε) to the plain offset so that a surface without features (nothing
// forces a shift) stays put. First the nodes inside feature curves, along the curve over their
// feature neighbours (curve ends fixed); then the nodes off features, in their tangent plane
// over all neighbours (curves fixed). On a cube face this is the uniform shrinking of the face;
// the few Jacobi sweeps it replaces left the first row at half its width after 3 layers.
void relax_tangentially(const CornerFans& fans, const std::vector<Vec3>& points, const std::vector<Vec3>& normal,
                        std::vector<Vec3>& moved) {
  const std::size_t n = fans.nodes.size();
  // One solve: free nodes with their free directions (1 or 2 unit vectors) and neighbour lists.
  const auto solve = [&](const std::vector<std::vector<Vec3>>& basis,
                         const std::vector<std::vector<int>> CornerFans::*neighbours) {
    constexpr double kSpring = 0.01;
    std::vector<int> first(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) first[i + 1] = first[i] + static_cast<int>(basis[i].size());
    if (first[n] == 0) return;
    std::vector<Vec3> c(n);  // displacements so far
    for (std::size_t i = 0; i < n; ++i) c[i] = moved[i] - points[fans.nodes[i]];
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(first[n]);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& around = (fans.*neighbours)[i];
      for (std::size_t a = 0; a < basis[i].size(); ++a) {
        const int row = first[i] + static_cast<int>(a);
        entries.emplace_back(row, row, static_cast<double>(around.size()) + kSpring);
        for (int v : around) {
          const auto j = static_cast<std::size_t>(fans.index[v]);
          rhs[row] += basis[i][a].dot(c[j] - c[i]);
          for (std::size_t b = 0; b < basis[j].size(); ++b)
            entries.emplace_back(row, first[j] + static_cast<int>(b), -basis[i][a].dot(basis[j][b]));
        }
      }
    }
    Eigen::SparseMatrix<double> m(first[n], first[n]);
    m.setFromTriplets(entries.begin(), entries.end());
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg(m);
    cg.setTolerance(1e-8);
    const Eigen::VectorXd y = cg.solve(rhs);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t a = 0; a < basis[i].size(); ++a) moved[i] += y[first[i] + static_cast<int>(a)] * basis[i][a];
  };
  std::vector<std::vector<Vec3>> along_curve(n), in_plane(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (fans.sectors[i] == 1) {
      const Vec3 u = normal[i].unitOrthogonal();
      in_plane[i] = {u, normal[i].cross(u)};
    } else if (fans.sectors[i] == 2 && fans.feature_neighbours[i].size() == 2) {
      const Vec3& a = points[fans.feature_neighbours[i][0]];
      const Vec3& b = points[fans.feature_neighbours[i][1]];
      along_curve[i] = {(b - a).normalized()};
    }
  }
  solve(along_curve, &CornerFans::feature_neighbours);
  solve(in_plane, &CornerFans::neighbours);
}
}  // namespace

Front advance_layer(const Front& front, std::vector<Vec3>& points, std::vector<Hex>& hexes,
                    const LayerOptions& options) {
  const CornerFans fans = corner_fans(front);
  const std::size_t n = fans.nodes.size();
  // Patch normals (area-weighted) and corner angles, from the current positions.
  std::vector<Vec3> direction(n), normal(n);
  std::vector<double> length(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Vec3> sector_normals(fans.sectors[i], Vec3::Zero());
    Vec3 average = Vec3::Zero();
    for (std::size_t j = 0; j < fans.incidences[i].size(); ++j) {
      const auto [t, k] = fans.incidences[i][j];
      const Vec3& p = points[front.corners[t][k]];
      const Vec3 a = points[front.corners[t][(k + 1) % 3]] - p, b = points[front.corners[t][(k + 2) % 3]] - p;
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      const Vec3 face_normal = a.cross(b).normalized();
      sector_normals[fans.sector[i][j]] += angle * face_normal;
      average += angle * face_normal;
    }
    for (Vec3& s : sector_normals) s.normalize();
    std::tie(direction[i], normal[i]) = offset_direction(sector_normals, average);
    for (int j : fans.neighbours[i]) length[i] += (points[j] - points[fans.nodes[i]]).norm();
    length[i] /= fans.neighbours[i].size();
  }
  // Thickness from the local edge length, smoothed once over the neighbours.
  std::vector<double> thickness(n);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int j : fans.neighbours[i]) s += length[fans.index[j]];
    thickness[i] = options.thickness_ratio * 0.5 * (length[i] + s / fans.neighbours[i].size());
  }
  std::vector<Vec3> moved(n);
  for (std::size_t i = 0; i < n; ++i) moved[i] = points[fans.nodes[i]] - thickness[i] * direction[i];
  relax_tangentially(fans, points, normal, moved);

  Front inner = front;
  std::vector<int> new_id(points.size(), -1);  // old front node → its offset node
  for (std::size_t i = 0; i < n; ++i) {
    new_id[fans.nodes[i]] = static_cast<int>(points.size());
    points.push_back(moved[i]);
  }
  const auto moved_corner = [&](int v) { return moved[fans.index[v]]; };
  for (std::size_t t = 0; t < front.corners.size(); ++t) {
    const auto& c = front.corners[t];
    for (int k = 0; k < 3; ++k) {
      inner.corners[t][k] = new_id[c[k]];
      int& mid = new_id[front.mids[t][k]];
      if (mid < 0) {
        mid = static_cast<int>(points.size());
        points.push_back(0.5 * (moved_corner(c[k]) + moved_corner(c[(k + 1) % 3])));
      }
      inner.mids[t][k] = mid;
    }
    inner.centres[t] = static_cast<int>(points.size());
    new_id[front.centres[t]] = inner.centres[t];
    points.push_back((moved_corner(c[0]) + moved_corner(c[1]) + moved_corner(c[2])) / 3.0);
    // One hex per quad; the quad's outward normal points away from the new layer, so its
    // reversed order is the VTK bottom face and the offset quad the top.
    for (int k = 0; k < 3; ++k) {
      const std::array<int, 4> q = {c[k], front.mids[t][k], front.centres[t], front.mids[t][(k + 2) % 3]};
      hexes.push_back({q[0], q[3], q[2], q[1], new_id[q[0]], new_id[q[3]], new_id[q[2]], new_id[q[1]]});
    }
  }
  return inner;
}

double sharpest_face_angle(const Front& front, const std::vector<Vec3>& points, int node) {
  std::vector<Vec3> normals;
  for (const auto& k : front.corners)
    if (std::find(k.begin(), k.end(), node) != k.end())
      normals.push_back((points[k[1]] - points[k[0]]).cross(points[k[2]] - points[k[0]]).normalized());
  double least_cosine = 1;
  for (std::size_t i = 0; i < normals.size(); ++i)
    for (std::size_t j = i + 1; j < normals.size(); ++j) least_cosine = std::min(least_cosine, normals[i].dot(normals[j]));
  return 180.0 - std::acos(std::clamp(least_cosine, -1.0, 1.0)) * 180.0 / M_PI;
}

Layers plaster_layers(const PreparedSurface& surface, Front outer, std::vector<Vec3> points, const LayerOptions& options,
                      const SurfaceProjector* input, const FeatureCurves* curves) {
  Layers out;
  out.mesh.points = std::move(points);
  out.fronts.push_back(std::move(outer));
  out.surface_nodes = out.mesh.points.size();
  out.on_feature.assign(out.surface_nodes, 0);
  {
    const Front& outer = out.fronts[0];
    for (std::size_t t = 0; t < outer.corners.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (outer.feature[t][k])
          for (int v : {outer.corners[t][k], outer.corners[t][(k + 1) % 3], outer.mids[t][k]}) out.on_feature[v] = 1;
  }
  const bool automatic = options.max_layers < 0;
  const int limit = automatic ? options.automatic_limit : options.max_layers;

  // A layer candidate: the mesh with the layer added, its inner front, and what is wrong with it.
  struct Candidate {
    HexMesh mesh;  ///< everything so far plus the layer
    Front front;
    std::string problem;         ///< why the layer is not acceptable, or empty
    std::size_t collisions = 0;  ///< its hexes overlapping others they share no node with
    std::optional<Vec3> meets_near;  ///< where it crosses a front or overlaps a hex (the problem's place)
  };
  // The BVH of the layers so far: each candidate is added as a batch (a refused one is the last).
  CollisionTrees trees;
  const auto build_layer = [&](const HexMesh& before, const Front& from, double min_scaled_jacobian,
                               double min_mean_scaled_jacobian) {
    Candidate c{before, {}, {}, 0, {}};
    // The layer on its own (all points, its hexes): its new nodes are in no other hex, so
    // smoothing and judging it need not look at the older layers.
    HexMesh layer{std::move(c.mesh.points), {}};
    std::vector<Vec3>& points = layer.points;
    c.front = advance_layer(from, points, layer.hexes, options);
    // Smooth the new nodes against the fixed older ones before judging the layer: next to a
    // sharp edge the offset of a thin boundary quad is a tall, slanted hex (scaled Jacobian
    // ~0.07 on a CAD bracket) that moving its top nodes repairs (to ~0.2) — one bad spot would
    // otherwise refuse the whole layer. Under the first layer the surface nodes slide as the final
    // optimiser will let them: fixed, a CAD fillet's first layer kept a corner at 0.008.
    if (options.smooth_layers) {
      std::vector<char> mobility(points.size(), kFixed);
      std::fill(mobility.begin() + static_cast<std::ptrdiff_t>(before.points.size()), mobility.end(), kFree);
      std::function<Vec3(int, const Vec3&)> project;
      if (before.hexes.empty() && input && curves)
        project = slide_on_input(points, out.on_feature, *input, *curves, surface.size, mobility);
      // Every local minimum is kept here (descent_floor 1): the layer is judged by its scaled
      // Jacobian, and with the final optimiser's trade of good corners for κ the flange's first
      // layer kept a hex at 0.0087 in a build without -march=native and was refused (0 layers,
      // min 0.049, boundary 0.62% of the diagonal off; kept: 2 layers, min 0.300), while the
      // fronts stopped a layer sooner on most models (a sphere 12 → 9).
      OptimiseOptions smoothing;
      smoothing.descent_floor = 1;
      optimise(layer, mobility, smoothing, project);
      // The new mids and centres stay where the smoothing put them, off the corners' edges and
      // triangles: the void fill's split hexes only need them as nodes (the optimiser moves them
      // on). Put back on the edge midpoints and centroids, they cost layers their quality: 51
      // unseen parts gained 0.007 of mean scaled Jacobian on average (median 0.0015; up to 0.085
      // where a first layer that the put-back inverted was kept), models 0.005.
    }
    const QualitySummary q = summarize_quality(layer);
    // Where the layer's worst hex is, for a user looking for the detail that stopped it, and how
    // sharply the front's faces meet at its front corner (node 0): faces nearly back to back, at a
    // sharp edge or looking to both sides of a plane, leave no offset that keeps them all positive.
    const auto worst_at = [&layer, &from, &q] {
      std::string where = "near " + point_text(q.worst_hex_centre, 4);
      if (const double angle = sharpest_face_angle(from, layer.points, layer.hexes[q.worst_hex][0]); angle < 30)
        where += fmt::format(", where two of the front's faces meet at {:.0f}° (nearly back to back: no inward "
                             "offset keeps both)", angle);
      return where;
    };
    if (q.inverted)
      c.problem = fmt::format("{} hexes of the layer would be inverted, the worst {}", q.inverted, worst_at());
    else if (q.min_scaled_jacobian < min_scaled_jacobian)
      c.problem = fmt::format("a hex of the layer would have scaled Jacobian {:.3g}, below {:g}, {}",
                              q.min_scaled_jacobian, min_scaled_jacobian, worst_at());
    else if (automatic && q.mean_scaled_jacobian < min_mean_scaled_jacobian)
      c.problem = fmt::format("the layer's mean scaled Jacobian would be {:.3f}, below {}: no better than "
                              "the hexes it would replace", q.mean_scaled_jacobian, min_mean_scaled_jacobian);
    c.mesh.points = std::move(layer.points);
    c.mesh.hexes.insert(c.mesh.hexes.end(), layer.hexes.begin(), layer.hexes.end());
    const SurfaceMesh inner = front_surface(c.front, c.mesh.points), outer = front_surface(from, c.mesh.points);
    const SelfIntersections crossing = c.problem.empty() ? self_intersections(inner) : SelfIntersections{};
    if (crossing.pairs > 0) {
      c.problem = fmt::format("the fronts would collide (the new front self-intersects: {} pairs of faces, the "
                              "first near {})", crossing.pairs, point_text(crossing.first_near, 4));
      c.meets_near = crossing.first_near;
    } else if (c.problem.empty() && surfaces_intersect(inner, outer)) {
      c.problem = "the new front would cross the previous one";
    }
    // Element level: new hexes overlapping hexes they share no node with (another part of the
    // front, an older layer), from the BVH; the checks above see only the fronts' faces. Counted
    // for every candidate, so the report says how many pairs collided where the front stopped.
    const std::vector<HexCollision> overlaps = trees.add_batch(c.mesh);
    c.collisions = overlaps.size();
    if (c.problem.empty() && !overlaps.empty()) {
      const Vec3 at = hex_centre(hex_points(c.mesh, overlaps[0].a));
      c.problem = fmt::format("{} pairs of hexes would overlap (first near {})", overlaps.size(), point_text(at, 4));
      c.meets_near = at;
    }
    return c;
  };

  std::string reason = limit > 0 ? "layer limit reached" : "no layers requested";
  for (int layer = 1; layer <= limit; ++layer) {
    Candidate next = layer == 1 ? build_layer(out.mesh, out.fronts.back(), options.first_min_scaled_jacobian,
                                              options.first_min_mean_scaled_jacobian)
                                : build_layer(out.mesh, out.fronts.back(), options.min_scaled_jacobian,
                                              options.min_mean_scaled_jacobian);
    if (!next.problem.empty()) {
      reason = next.problem;
      out.collisions = next.collisions;
      out.fronts_meet_near = next.meets_near;
      break;
    }
    out.hexes_per_layer.push_back(next.mesh.hexes.size() - out.mesh.hexes.size());
    out.hex_layer.resize(next.mesh.hexes.size(), layer);
    out.mesh = std::move(next.mesh);
    out.fronts.push_back(std::move(next.front));
  }
  out.stop_reason = reason;
  return out;
}

Layers first_layers(const Layers& layers, std::size_t k) {
  Layers out = layers;
  out.fronts.resize(k + 1);
  out.hexes_per_layer.resize(k);
  std::size_t hexes = 0;
  for (std::size_t n : out.hexes_per_layer) hexes += n;
  out.mesh.hexes.resize(hexes);
  out.hex_layer.resize(hexes);
  // Layer k's nodes are the newest points, and its front holds all of them.
  int last = static_cast<int>(layers.surface_nodes) - 1;
  const Front& inner = out.fronts.back();
  for (std::size_t t = 0; t < inner.corners.size(); ++t)
    for (int v : {inner.corners[t][0], inner.corners[t][1], inner.corners[t][2], inner.mids[t][0], inner.mids[t][1],
                  inner.mids[t][2], inner.centres[t]})
      last = std::max(last, v);
  out.mesh.points.resize(static_cast<std::size_t>(last) + 1);
  if (k < layers.hexes_per_layer.size())
    out.stop_reason = fmt::format("kept {} of the {} layers (layer {}: {})", k, layers.hexes_per_layer.size(),
                                  layers.hexes_per_layer.size() + 1, layers.stop_reason);
  return out;
}

}  // namespace plaster::front
