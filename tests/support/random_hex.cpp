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
