// Triangle → 3 quads split of the front (see quad_front.h).
#include "front/quad_front.h"

#include <stdexcept>

namespace plaster::front {

QuadFront split_into_quads(const SurfaceMesh& m) {
  QuadFront q;
  for (auto v : m.vertices()) q.points.push_back(to_vec3(m.point(v)));
  const int first_mid = static_cast<int>(q.points.size());
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    const auto& a = m.point(m.from_vertex_handle(h));
    const auto& b = m.point(m.to_vertex_handle(h));
    const auto mid = 0.5 * (a + b);
    q.points.emplace_back(mid[0], mid[1], mid[2]);
  }
  for (auto f : m.faces()) {
    if (m.valence(f) != 3) throw std::invalid_argument("split_into_quads: face is not a triangle");
    std::array<int, 3> corners, mids;
    int k = 0;
    for (auto h : m.fh_range(f)) {  // h runs from corner k to corner k+1
      corners[k] = m.from_vertex_handle(h).idx();
      mids[k] = first_mid + m.edge_handle(h).idx();
      ++k;
    }
    const int centre = static_cast<int>(q.points.size());
    q.points.push_back((q.points[corners[0]] + q.points[corners[1]] + q.points[corners[2]]) / 3.0);
    for (k = 0; k < 3; ++k) q.quads.push_back({corners[k], mids[k], centre, mids[(k + 2) % 3]});
    q.patch_corners.push_back(corners);
    q.patch_mids.push_back(mids);
    q.patch_centres.push_back(centre);
  }
  return q;
}

SurfaceMesh quad_surface(const QuadFront& front) {
  SurfaceMesh m;
  for (const Vec3& p : front.points) m.add_vertex({p.x(), p.y(), p.z()});
  for (const auto& quad : front.quads)
    m.add_face({SurfaceMesh::VertexHandle(quad[0]), SurfaceMesh::VertexHandle(quad[1]),
                SurfaceMesh::VertexHandle(quad[2]), SurfaceMesh::VertexHandle(quad[3])});
  return m;
}

}  // namespace plaster::front
