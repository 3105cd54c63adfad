// Test helpers: random distorted hexahedra and grids (see random_hex.h).
#include "tests/support/random_hex.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"

#include <Eigen/Geometry>

namespace plaster::test {

HexPoints random_distorted_hex(std::mt19937& rng, double jitter) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  HexPoints x;
  for (int i = 0; i < 8; ++i)
    x.col(i) = 0.5 * kHexNodeLocal[i] + jitter * Vec3(u(rng), u(rng), u(rng));
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  const double scale = std::exp(2.0 * u(rng));
  const Vec3 shift = 10.0 * Vec3(u(rng), u(rng), u(rng));
  for (int i = 0; i < 8; ++i) x.col(i) = scale * (q * x.col(i)) + shift;
  return x;
}

HexPoints random_valid_hex(std::mt19937& rng, double jitter) {
  for (;;) {
    const HexPoints x = random_distorted_hex(rng, jitter);
    if (!hex_is_inverted(x)) return x;
  }
}

std::pair<HexPoints, HexPoints> random_hex_pair(std::mt19937& rng, Placement placement) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const auto rotation = [&] {
    return Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  };
  const auto jittered_cube = [&] {
    HexPoints x;
    for (int i = 0; i < 8; ++i) x.col(i) = 0.5 * kHexNodeLocal[i] + 0.1 * Vec3(u(rng), u(rng), u(rng));
    return x;
  };
  const double lo[] = {1.1, 0.95, 0.5}, hi[] = {1.5, 1.05, 0.9};
  const int k = static_cast<int>(placement);
  for (;;) {
    HexPoints a = jittered_cube(), b = jittered_cube();
    const Mat3 rb = rotation();
    const double sb = 0.8 + 0.45 * unit(rng);
    const Vec3 direction = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 centre_b = (lo[k] + (hi[k] - lo[k]) * unit(rng)) * direction;
    const Mat3 r = rotation();
    const double s = std::exp(2.0 * u(rng));
    const Vec3 t = 10.0 * Vec3(u(rng), u(rng), u(rng));
    for (int i = 0; i < 8; ++i) {
      b.col(i) = sb * (rb * b.col(i)) + centre_b;
      a.col(i) = s * (r * a.col(i)) + t;
      b.col(i) = s * (r * b.col(i)) + t;
    }
    if (!hex_is_inverted(a) && !hex_is_inverted(b)) return {a, b};
  }
}

HexMesh grid_mesh(int nx, int ny, int nz) {
  HexMesh m;
  const auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.points.emplace_back(i, j, k);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  return m;
}

}  // namespace plaster::test
