// CAD-style faceted solids (see cad_exports.h).
#include "tests/support/cad_exports.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace plaster::test {

SurfaceMesh extruded_polygon(const std::vector<Eigen::Vector2d>& section, double length) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::VertexHandle> bottom, top;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : section) {
    bottom.push_back(m.add_vertex({p.x(), p.y(), 0}));
    top.push_back(m.add_vertex({p.x(), p.y(), length}));
    centre += p / static_cast<double>(section.size());
  }
  const auto bottom_centre = m.add_vertex({centre.x(), centre.y(), 0});
  const auto top_centre = m.add_vertex({centre.x(), centre.y(), length});
  for (std::size_t k = 0; k < section.size(); ++k) {
    const std::size_t j = (k + 1) % section.size();
    m.add_face(bottom[k], bottom[j], top[j]);
    m.add_face(bottom[k], top[j], top[k]);
    m.add_face(bottom_centre, bottom[j], bottom[k]);
    m.add_face(top_centre, top[k], top[j]);
  }
  return m;
}

SurfaceMesh faceted_cylinder(double radius, double length, int sides) {
  std::vector<Eigen::Vector2d> section;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides;
    section.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return extruded_polygon(section, length);
}

SurfaceMesh faceted_box(double x, double y, double z) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::VertexHandle> v;
  for (int k = 0; k < 8; ++k) v.push_back(m.add_vertex({k & 1 ? x : 0, k & 2 ? y : 0, k & 4 ? z : 0}));
  // Each face's corners counter-clockwise seen from outside (bit 0 = x, 1 = y, 2 = z).
  for (const auto& [a, b, c, d] : std::vector<std::array<int, 4>>{
           {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
    m.add_face(v[a], v[b], v[c]);
    m.add_face(v[a], v[c], v[d]);
  }
  return m;
}

SurfaceMesh cube_with_boss(double side, double width, double height) {
  const double lo = (side - width) / 2, hi = (side + width) / 2, top = side + height;
  SurfaceMesh m;
  std::vector<SurfaceMesh::VertexHandle> v;
  for (int k = 0; k < 8; ++k) v.push_back(m.add_vertex({k & 1 ? side : 0, k & 2 ? side : 0, k & 4 ? side : 0}));
  // The boss's foot (8–11) and top (12–15), counter-clockwise seen from above.
  for (double z : {side, top})
    for (const auto& [x, y] : std::vector<std::array<double, 2>>{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}})
      v.push_back(m.add_vertex({x, y, z}));
  std::vector<std::array<int, 3>> faces{{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}, {1, 3, 7}, {1, 7, 5},
                                        {3, 2, 6}, {3, 6, 7}, {2, 0, 4}, {2, 4, 6}, {12, 13, 14}, {12, 14, 15}};
  const std::array<int, 4> outer{4, 5, 7, 6};  // the top face's corners, counter-clockwise from above
  for (int k = 0; k < 4; ++k) {
    const int o = outer[k], o_next = outer[(k + 1) % 4], foot = 8 + k, foot_next = 8 + (k + 1) % 4;
    faces.push_back({o, o_next, foot_next});                 // the top face's annulus
    faces.push_back({o, foot_next, foot});
    faces.push_back({foot, foot_next, foot_next + 4});       // the boss's wall
    faces.push_back({foot, foot_next + 4, foot + 4});
  }
  for (const auto& [a, b, c] : faces) m.add_face(v[a], v[b], v[c]);
  return m;
}

SurfaceMesh chamfered_box(double x, double y, double z, double c) {
  const Eigen::Vector3d size(x, y, z);
  // At each box corner (bit k of `corner` set: the far end along axis k), the vertex on the face
  // normal to axis k: c in from the corner along the other two axes.
  SurfaceMesh m;
  std::array<std::array<SurfaceMesh::VertexHandle, 3>, 8> vertex;
  const auto far = [](int corner, int axis) { return (corner >> axis & 1) != 0; };
  for (int corner = 0; corner < 8; ++corner)
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a) {
        const double inset = a == k ? 0 : c;
        p(a) = far(corner, a) ? size(a) - inset : inset;
      }
      vertex[corner][k] = m.add_vertex({p.x(), p.y(), p.z()});
    }
  // Each facet's vertices in order around its centre, counter-clockwise seen from outside (the
  // box is convex: outside is away from its centre).
  const Eigen::Vector3d middle = size / 2;
  const auto at = [&](SurfaceMesh::VertexHandle v) { return Eigen::Vector3d(m.point(v).data()); };
  const auto add_facet = [&](std::vector<SurfaceMesh::VertexHandle> face) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (auto v : face) centre += at(v) / static_cast<double>(face.size());
    const Eigen::Vector3d out = (centre - middle).normalized();
    const Eigen::Vector3d u = (at(face[0]) - centre).normalized(), w = out.cross(u);
    const auto angle = [&](SurfaceMesh::VertexHandle v) {
      const Eigen::Vector3d d = at(v) - centre;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(face.begin(), face.end(), [&](auto a, auto b) { return angle(a) < angle(b); });
    m.add_face(face);
  };
  for (int k = 0; k < 3; ++k)
    for (int side = 0; side < 2; ++side) {  // the face normal to axis k
      std::vector<SurfaceMesh::VertexHandle> face;
      for (int corner = 0; corner < 8; ++corner)
        if (far(corner, k) == (side == 1)) face.push_back(vertex[corner][k]);
      add_facet(face);
    }
  for (int j = 0; j < 3; ++j)  // the chamfers along axis j: between the faces normal to k and l
    for (int sides = 0; sides < 4; ++sides) {
      const int k = (j + 1) % 3, l = (j + 2) % 3;
      std::vector<SurfaceMesh::VertexHandle> face;
      for (int corner = 0; corner < 8; ++corner)
        if (far(corner, k) == ((sides & 1) != 0) && far(corner, l) == ((sides & 2) != 0))
          face.insert(face.end(), {vertex[corner][k], vertex[corner][l]});
      add_facet(face);
    }
  for (int corner = 0; corner < 8; ++corner) add_facet({vertex[corner].begin(), vertex[corner].end()});
  return m;
}

SurfaceMesh regular_tetrahedron() {
  return triangle_surface({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                          {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
}

SurfaceMesh turned_inside_out(const SurfaceMesh& surface) {
  SurfaceMesh m;
  for (auto v : surface.vertices()) m.add_vertex(surface.point(v));
  std::vector<SurfaceMesh::VertexHandle> face;
  for (auto f : surface.faces()) {
    face.assign(surface.fv_range(f).begin(), surface.fv_range(f).end());
    std::reverse(face.begin(), face.end());
    m.add_face(face);
  }
  return m;
}

}  // namespace plaster::test
