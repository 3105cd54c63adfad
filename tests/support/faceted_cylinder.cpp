// A CAD-style faceted cylinder (see faceted_cylinder.h).
#include "tests/support/faceted_cylinder.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace plaster::test {

SurfaceMesh faceted_cylinder(double radius, double length, int sides) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::VertexHandle> bottom, top;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides;
    bottom.push_back(m.add_vertex({radius * std::cos(a), radius * std::sin(a), 0}));
    top.push_back(m.add_vertex({radius * std::cos(a), radius * std::sin(a), length}));
  }
  const auto bottom_centre = m.add_vertex({0, 0, 0}), top_centre = m.add_vertex({0, 0, length});
  for (int k = 0; k < sides; ++k) {
    const int j = (k + 1) % sides;
    m.add_face(bottom[k], bottom[j], top[j]);
    m.add_face(bottom[k], top[j], top[k]);
    m.add_face(bottom_centre, bottom[j], bottom[k]);
    m.add_face(top_centre, top[k], top[j]);
  }
  return m;
}

}  // namespace plaster::test
