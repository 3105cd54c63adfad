// Trilinear hexahedron maths (see hex_element.h).
#include "mesher/core/hex_element.h"


#include <cmath>

namespace plaster {

const std::array<Vec3, 8> kHexNodeLocal = {
    Vec3(-1, -1, -1), Vec3(1, -1, -1), Vec3(1, 1, -1), Vec3(-1, 1, -1),
    Vec3(-1, -1, 1),  Vec3(1, -1, 1),  Vec3(1, 1, 1),  Vec3(-1, 1, 1)};

const std::array<std::array<int, 3>, 8> kHexCornerNeighbours = {{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

const std::array<std::array<int, 4>, 6> kHexFaces = {{
    {0, 4, 7, 3},   // ξ = −1
    {1, 2, 6, 5},   // ξ = +1
    {0, 1, 5, 4},   // η = −1
    {2, 3, 7, 6},   // η = +1
    {0, 3, 2, 1},   // ζ = −1
    {4, 5, 6, 7}}}; // ζ = +1

Eigen::Matrix<double, 8, 1> shape_functions(const Vec3& xi) {
  Eigen::Matrix<double, 8, 1> n;
  for (int i = 0; i < 8; ++i) {
    const Vec3& s = kHexNodeLocal[i];
    n(i) = 0.125 * (1 + s.x() * xi.x()) * (1 + s.y() * xi.y()) * (1 + s.z() * xi.z());
  }
  return n;
}

Eigen::Matrix<double, 8, 3> shape_derivatives(const Vec3& xi) {
  Eigen::Matrix<double, 8, 3> d;
  for (int i = 0; i < 8; ++i) {
    const Vec3& s = kHexNodeLocal[i];
    const double a = 1 + s.x() * xi.x(), b = 1 + s.y() * xi.y(), c = 1 + s.z() * xi.z();
    d(i, 0) = 0.125 * s.x() * b * c;
    d(i, 1) = 0.125 * s.y() * a * c;
    d(i, 2) = 0.125 * s.z() * a * b;
  }
  return d;
}

const std::array<Vec3, 8>& gauss_points() {
  static const std::array<Vec3, 8> points = [] {
    std::array<Vec3, 8> p;
    const double g = 1.0 / std::sqrt(3.0);
    for (int i = 0; i < 8; ++i) p[i] = g * kHexNodeLocal[i];
    return p;
  }();
  return points;
}

Vec3 map_to_global(const HexPoints& x, const Vec3& xi) { return x * shape_functions(xi); }

Mat3 jacobian(const HexPoints& x, const Vec3& xi) { return x * shape_derivatives(xi); }

std::optional<Vec3> map_to_local(const HexPoints& x, const Vec3& X, double tol,
                                 int max_iterations) {
  // x(ξ) as a polynomial, x = c0 + c1 ξ + c2 η + c3 ζ + c4 ξη + c5 ηζ + c6 ζξ + c7 ξηζ with
  // c_k = ⅛ Σ_i m_k(node i) x_i, so that a Newton step costs a few dozen flops instead of the
  // shape-function sums (the merge's face choice maps two points per merge).
  Eigen::Matrix<double, 3, 8> c = Eigen::Matrix<double, 3, 8>::Zero();
  for (int i = 0; i < 8; ++i) {
    const Vec3& s = kHexNodeLocal[i];
    const double m[8] = {1, s.x(), s.y(), s.z(), s.x() * s.y(), s.y() * s.z(), s.z() * s.x(),
                         s.x() * s.y() * s.z()};
    for (int k = 0; k < 8; ++k) c.col(k) += 0.125 * m[k] * x.col(i);
  }
  Vec3 xi = Vec3::Zero();
  // Scale-free singularity test: compare det J with the cube of the element's size.
  const double size = (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
  const double tiny = 1e-14 * size * size * size;
  for (int it = 0; it < max_iterations; ++it) {
    const double u = xi.x(), v = xi.y(), w = xi.z();
    Mat3 J;
    J.col(0) = c.col(1) + v * c.col(4) + w * c.col(6) + v * w * c.col(7);
    J.col(1) = c.col(2) + u * c.col(4) + w * c.col(5) + u * w * c.col(7);
    J.col(2) = c.col(3) + v * c.col(5) + u * c.col(6) + u * v * c.col(7);
    const Vec3 at = c.col(0) + u * c.col(1) + v * c.col(2) + w * c.col(3) + u * v * c.col(4) +
                    v * w * c.col(5) + w * u * c.col(6) + u * v * w * c.col(7);
    const double det = J.determinant();
    if (!(std::abs(det) > tiny)) return std::nullopt;
    const Vec3 delta = J.inverse() * (X - at);
    xi += delta;
    if (!xi.allFinite()) return std::nullopt;
    if (delta.norm() < tol) return xi;
  }
  return std::nullopt;
}

Mat3 corner_jacobian(const HexPoints& x, int corner) {
  const auto& n = kHexCornerNeighbours[corner];
  Mat3 a;
  for (int k = 0; k < 3; ++k) a.col(k) = x.col(n[k]) - x.col(corner);
  return a;
}

Vec3 hex_centre(const HexPoints& x) { return x.rowwise().mean(); }

double hex_volume(const HexPoints& x) {
  double v = 0;
  for (const Vec3& g : gauss_points()) v += jacobian(x, g).determinant();
  return v;
}

}  // namespace plaster
