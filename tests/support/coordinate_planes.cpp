// A point is near a triangle in the plane x_k = c when |x_k − c| ≤ tolerance and its projection
// on the plane lies in the triangle, widened by the tolerance (brute force: tests only).
#include "tests/support/coordinate_planes.h"

#include <array>
#include <cmath>

namespace plaster::test {

OnCoordinatePlanes on_coordinate_planes(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& points,
                                        double tolerance) {
  struct PlanarTriangle {
    int axis;
    std::array<Eigen::Vector2d, 3> corners;  // in the other two coordinates
    double value;
  };
  std::vector<PlanarTriangle> planar;
  for (auto f : surface.faces()) {
    std::array<Eigen::Vector3d, 3> t;
    int n = 0;
    for (auto v : surface.fv_range(f))
      if (n < 3) t[n++] = Eigen::Vector3d(surface.point(v)[0], surface.point(v)[1], surface.point(v)[2]);
    for (int k = 0; k < 3 && n == 3; ++k)
      if (t[0][k] == t[1][k] && t[1][k] == t[2][k]) {
        PlanarTriangle p{k, {}, t[0][k]};
        for (int i = 0; i < 3; ++i) p.corners[i] = {t[i][(k + 1) % 3], t[i][(k + 2) % 3]};
        planar.push_back(p);
      }
  }
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  OnCoordinatePlanes out;
  for (const Eigen::Vector3d& p : points)
    for (const PlanarTriangle& t : planar) {
      if (std::abs(p[t.axis] - t.value) > tolerance) continue;
      const Eigen::Vector2d q(p[(t.axis + 1) % 3], p[(t.axis + 2) % 3]);
      const double area = cross(t.corners[1] - t.corners[0], t.corners[2] - t.corners[0]);
      if (area == 0) continue;
      bool inside = true;  // on the inner side of each edge, or within the tolerance of it
      for (int i = 0; i < 3 && inside; ++i) {
        const Eigen::Vector2d& a = t.corners[i];
        const Eigen::Vector2d& b = t.corners[(i + 1) % 3];
        inside = cross(b - a, q - a) * (area > 0 ? 1 : -1) >= -tolerance * (b - a).norm();
      }
      if (!inside) continue;
      ++out.near;
      out.off += p[t.axis] != t.value;
      break;
    }
  return out;
}

}  // namespace plaster::test
