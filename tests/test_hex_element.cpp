// Hex element maths: shape functions, derivatives, Gauss volume, inverse map.
#include "mesher/core/hex_element.h"
#include "tests/support/random_hex.h"

#include <gtest/gtest.h>

#include <random>

using namespace plaster;

TEST(HexElement, ShapeFunctionsAreKroneckerAtNodesAndSumToOne) {
  for (int i = 0; i < 8; ++i) {
    const auto n = shape_functions(kHexNodeLocal[i]);
    for (int j = 0; j < 8; ++j) EXPECT_DOUBLE_EQ(n(j), i == j ? 1.0 : 0.0);
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 100; ++t) {
    const Vec3 xi(u(rng), u(rng), u(rng));
    EXPECT_NEAR(shape_functions(xi).sum(), 1.0, 1e-14);
    EXPECT_NEAR(shape_derivatives(xi).colwise().sum().norm(), 0.0, 1e-14);
  }
}

TEST(HexElement, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 1e-6;
  for (int t = 0; t < 50; ++t) {
    const Vec3 xi(u(rng), u(rng), u(rng));
    const auto d = shape_derivatives(xi);
    for (int a = 0; a < 3; ++a) {
      const Vec3 e = h * Vec3::Unit(a);
      const Eigen::Matrix<double, 8, 1> fd = (shape_functions(xi + e) - shape_functions(xi - e)) / (2 * h);
      EXPECT_LT((fd - d.col(a)).norm(), 1e-9);
    }
  }
}

TEST(HexElement, JacobianOfAffineHexIsTheAffineMap) {
  Mat3 A;
  A << 2, 0.3, 0, 0.1, 1.5, 0.2, 0, 0.4, 3;
  const Vec3 b(1, -2, 0.5);
  HexPoints x;
  for (int i = 0; i < 8; ++i) x.col(i) = A * kHexNodeLocal[i] + b;
  EXPECT_LT((jacobian(x, Vec3(0.3, -0.7, 0.1)) - A).norm(), 1e-14);
  EXPECT_NEAR(hex_volume(x), 8 * A.determinant(), 1e-12);
  EXPECT_LT((hex_centre(x) - b).norm(), 1e-14);
  EXPECT_LT((corner_jacobian(x, 0) - 2 * A).norm(), 1e-14);
}

TEST(HexElement, GaussVolumeOfTrilinearHexMatchesTetDecomposition) {
  // A trilinear hex with planar faces: a frustum-like block; the 2×2×2 rule is exact for det J.
  HexPoints x;
  for (int i = 0; i < 8; ++i) {
    const Vec3& s = kHexNodeLocal[i];
    const double scale = s.z() > 0 ? 0.5 : 1.0;  // top face half the size of the bottom
    x.col(i) = Vec3(scale * s.x(), scale * s.y(), s.z());
  }
  // Frustum of a square pyramid: h/3 (A1 + A2 + sqrt(A1 A2)) with A1 = 4, A2 = 1, h = 2.
  EXPECT_NEAR(hex_volume(x), 2.0 / 3.0 * (4 + 1 + 2), 1e-12);
}

TEST(HexElement, InverseMapRoundTripsOnRandomDistortedHexes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 500; ++t) {
    const HexPoints x = test::random_valid_hex(rng, 0.15);
    const Vec3 xi(u(rng), u(rng), u(rng));
    const auto back = map_to_local(x, map_to_global(x, xi));
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - xi).norm(), 1e-9);
  }
}

TEST(HexElement, InverseMapOfPointOutsideGivesLocalCoordinateBeyondOne) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x.col(i) = kHexNodeLocal[i];
  const auto xi = map_to_local(x, Vec3(3, 0, 0));
  ASSERT_TRUE(xi.has_value());
  EXPECT_NEAR(xi->x(), 3.0, 1e-12);
}

TEST(HexElement, InverseMapRefusesCollapsedHex) {
  HexPoints x = HexPoints::Zero();  // every node at the origin
  EXPECT_FALSE(map_to_local(x, Vec3(0.1, 0, 0)).has_value());
}

TEST(HexElement, FacesPointOutward) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x.col(i) = kHexNodeLocal[i];
  for (int f = 0; f < 6; ++f) {
    const auto& q = kHexFaces[f];
    const Vec3 n = (x.col(q[1]) - x.col(q[0])).cross(x.col(q[2]) - x.col(q[0]));
    const Vec3 centre = (x.col(q[0]) + x.col(q[1]) + x.col(q[2]) + x.col(q[3])) / 4;
    EXPECT_GT(n.dot(centre), 0) << "face " << f;
    EXPECT_DOUBLE_EQ(centre(f / 2), f % 2 ? 1.0 : -1.0) << "face " << f;
  }
}
