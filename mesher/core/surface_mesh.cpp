// Surface meshes built from id triangles over a point array (see surface_mesh.h).
#include "mesher/core/surface_mesh.h"

#include <unordered_map>

namespace plaster {

SurfaceMesh triangle_surface(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles) {
  SurfaceMesh m;
  std::unordered_map<int, SurfaceMesh::VertexHandle> handle;
  const auto vertex = [&](int v) {
    auto [it, inserted] = handle.try_emplace(v);
    if (inserted) it->second = m.add_vertex({points[v].x(), points[v].y(), points[v].z()});
    return it->second;
  };
  for (const auto& t : triangles) {
    const auto a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    m.add_face(a, b, c);
  }
  return m;
}

}  // namespace plaster
