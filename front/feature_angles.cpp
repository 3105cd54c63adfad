// Sharpest feature edges and corners of a surface (see feature_angles.h).
#include "front/feature_angles.h"

#include <algorithm>
#include <cmath>

namespace plaster::front {

namespace {
double degrees(double radians) { return radians * 180.0 / M_PI; }
}  // namespace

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
  for (auto v : triangles.vertices()) {
    SurfaceMesh::HalfedgeHandle start;
    int features = 0;
    for (auto h : triangles.voh_range(v))
      if (is_feature(h) && !triangles.is_boundary(h)) start = h, ++features;
    if (features < 2) continue;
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
  return angle >= 90 ? 1.0 : std::sin(angle * M_PI / 180.0);
}

}  // namespace plaster::front
