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
