// Sharpest feature edges and corners of a surface (see feature_angles.h).
#include "front/feature_angles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace plaster::front {

namespace {
double degrees(double radians) { return radians * 180.0 / M_PI; }

// One of a vertex's triangles as seen from the vertex: the unit vectors along its two edges there,
// in the triangle's (counter-clockwise, outward) order, and its outward normal.
struct ConeFace {
  Vec3 a, c, normal;
};

// The most w·u of a unit vector u in the convex cone bounded by `faces`, and that u: w's own
// direction where it is in the cone (behind every face), else the best point of a face's arc on
// the unit sphere, as a linear function on the sphere has no other local maximum.
std::pair<double, Vec3> furthest_along(const Vec3& w, const std::vector<ConeFace>& faces) {
  if (w.norm() > 0 && std::all_of(faces.begin(), faces.end(), [&](const ConeFace& f) { return f.normal.dot(w) <= 0; }))
    return {w.norm(), w.normalized()};
  std::pair<double, Vec3> best{-std::numeric_limits<double>::infinity(), Vec3::Zero()};
  for (const ConeFace& f : faces) {
    // The arc cos θ a + sin θ b, θ in [0, span], b ⟂ a towards c; along it w·u = A cos θ + B sin θ,
    // the most of which is at θ = atan2(B, A) when that is on the arc, else at an end.
    const Vec3 towards = f.c - f.a.dot(f.c) * f.a;
    if (!(towards.norm() > 0)) continue;
    const Vec3 b = towards.normalized();
    const double span = std::atan2(towards.norm(), f.a.dot(f.c)), A = w.dot(f.a), B = w.dot(b);
    const double peak = std::atan2(B, A);
    for (double theta : {0.0, span, std::clamp(peak, 0.0, span)}) {
      const Vec3 u = std::cos(theta) * f.a + std::sin(theta) * b;
      if (w.dot(u) > best.first) best = {w.dot(u), u};
    }
  }
  return best;
}
}  // namespace

double corner_cone_ceiling(const SurfaceMesh& triangles, SurfaceMesh::VertexHandle v) {
  const Vec3 p = to_vec3(triangles.point(v));
  const auto direction = [&](SurfaceMesh::VertexHandle w) { return (to_vec3(triangles.point(w)) - p).normalized(); };
  std::vector<ConeFace> faces;
  for (auto h : triangles.voh_range(v)) {
    if (triangles.is_boundary(h)) return 1;
    ConeFace f{direction(triangles.to_vertex_handle(h)),
               direction(triangles.to_vertex_handle(triangles.next_halfedge_handle(h))), Vec3::Zero()};
    f.normal = f.a.cross(f.c);
    faces.push_back(f);
  }
  if (faces.size() < 3) return 1;
  for (const ConeFace& f : faces)
    for (const ConeFace& g : faces)
      if (f.normal.dot(g.a) > 1e-9 * f.normal.norm()) return 1;  // not convex: a hex corner may span more
  // The best triple of v's edges, then block ascent (each update can only raise |det|).
  std::array<Vec3, 3> u;
  double best = -1;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = i + 1; j < faces.size(); ++j)
      for (std::size_t k = j + 1; k < faces.size(); ++k)
        if (const double d = std::abs(faces[i].a.dot(faces[j].a.cross(faces[k].a))); d > best) {
          best = d;
          u = {faces[i].a, faces[j].a, faces[k].a};
        }
  for (int sweep = 0; sweep < 100; ++sweep) {
    const double before = best;
    for (int i = 0; i < 3; ++i) {
      const Vec3 w = u[(i + 1) % 3].cross(u[(i + 2) % 3]);
      const auto plus = furthest_along(w, faces), minus = furthest_along(-w, faces);
      const auto& better = plus.first >= minus.first ? plus : minus;
      if (better.first > best) best = better.first, u[i] = better.second;
    }
    if (best - before <= 1e-12) break;
  }
  return std::min(best, 1.0);
}

SharpestFeatures sharpest_features(const SurfaceMesh& triangles, const std::vector<char>& feature_edge) {
  SharpestFeatures s;
  const auto is_feature = [&](SurfaceMesh::HalfedgeHandle h) { return feature_edge[triangles.edge_handle(h).idx()] != 0; };
  for (auto e : triangles.edges()) {
    if (!feature_edge[e.idx()] || triangles.is_boundary(e)) continue;
    // OpenMesh's dihedral angle is the angle between the face normals, positive at a convex edge.
    const double dihedral = triangles.calc_dihedral_angle(e);
    if (!(dihedral > 0)) continue;
    if (const double angle = 180.0 - degrees(dihedral); angle < s.edge.degrees)
      s.edge = {angle, to_vec3(0.5 * (triangles.point(triangles.to_vertex_handle(triangles.halfedge_handle(e, 0))) +
                                     triangles.point(triangles.from_vertex_handle(triangles.halfedge_handle(e, 0)))))};
  }
  std::vector<Vec3> along;  // the feature edges' directions from the vertex, reused
  for (auto v : triangles.vertices()) {
    SurfaceMesh::HalfedgeHandle start;
    along.clear();
    for (auto h : triangles.voh_range(v))
      if (is_feature(h) && !triangles.is_boundary(h)) {
        start = h;
        along.push_back(to_vec3(triangles.point(triangles.to_vertex_handle(h)) - triangles.point(v)).normalized());
      }
    if (along.empty()) continue;
    // Where curves end, meet or turn by more than 5° (as FeatureCurves ends them), a node stays.
    if (along.size() != 2 || along[0].dot(along[1]) > -std::cos(5 * M_PI / 180))
      if (const double ceiling = corner_cone_ceiling(triangles, v); ceiling < s.cone.scaled_jacobian)
        s.cone = {ceiling, to_vec3(triangles.point(v))};
    if (along.size() < 2) continue;
    // Round v from a feature edge, face by face (the face of outgoing h, then the one across its
    // other edge at v), summing the angles at v until the next feature edge.
    double sector = 0;
    SurfaceMesh::HalfedgeHandle h = start;
    do {
      if (triangles.is_boundary(h)) break;  // an open surface has no closed round
      const auto in = triangles.prev_halfedge_handle(h);  // ends at v, in the same face
      sector += degrees(triangles.calc_sector_angle(in));
      h = triangles.opposite_halfedge_handle(in);
      if (is_feature(h)) {
        if (sector < s.corner.degrees) s.corner = {sector, to_vec3(triangles.point(v))};
        sector = 0;
      }
    } while (h != start);
  }
  return s;
}

SharpestFeatures sharpest_followed_features(const PreparedSurface& surface, const FeatureCurves& curves,
                                            const std::vector<Vec3>& smoothed_near) {
  const SurfaceMesh& m = surface.mesh;
  const double near = 0.5 * surface.size;
  std::vector<char> along = surface.feature_edge;
  for (auto e : m.edges()) {
    if (!along[e.idx()]) continue;
    const auto h = m.halfedge_handle(e, 0);
    const Vec3 mid = to_vec3(0.5 * (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h))));
    along[e.idx()] = curves.curve_at(mid, kOnCurve * surface.size) >= 0 &&
                     std::none_of(smoothed_near.begin(), smoothed_near.end(),
                                  [&](const Vec3& p) { return (p - mid).squaredNorm() <= near * near; });
  }
  return sharpest_features(m, along);
}

double scaled_jacobian_ceiling(const SharpestFeatures& sharpest) {
  const double angle = std::min(sharpest.edge.degrees, sharpest.corner.degrees);
  return std::min(angle >= 90 ? 1.0 : std::sin(angle * M_PI / 180.0), sharpest.cone.scaled_jacobian);
}

}  // namespace plaster::front
