// Knupp corner metrics: analytic values and agreement with VTK's vtkMeshQuality (Verdict).
#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"
#include "tests/support/random_hex.h"
#include "tests/support/vtk_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace plaster;

namespace {
HexPoints box(double a, double b, double c) {
  HexPoints x;
  for (int i = 0; i < 8; ++i)
    x.col(i) = Vec3(a * (kHexNodeLocal[i].x() + 1) / 2, b * (kHexNodeLocal[i].y() + 1) / 2,
                    c * (kHexNodeLocal[i].z() + 1) / 2);
  return x;
}
}  // namespace

TEST(Quality, UnitCubeIsPerfectAtEveryCorner) {
  const HexPoints x = box(1, 1, 1);
  for (int c = 0; c < 8; ++c) {
    const Mat3 a = corner_jacobian(x, c);
    EXPECT_NEAR(a.determinant(), 1.0, 1e-15);
    EXPECT_NEAR(corner_scaled_jacobian(a), 1.0, 1e-15);
    EXPECT_NEAR(corner_condition_number(a), 3.0, 1e-14);
  }
  EXPECT_NEAR(hex_scaled_jacobian(x), 1.0, 1e-15);
  EXPECT_NEAR(hex_condition(x), 1.0, 1e-15);
}

TEST(Quality, ScaledBoxHasHandComputedCondition) {
  // A = diag(a, b, c): |A|_F = sqrt(a²+b²+c²), |A⁻¹|_F = sqrt(1/a²+1/b²+1/c²); SJ stays 1.
  const double a = 1, b = 2, c = 4;
  const HexPoints x = box(a, b, c);
  const double expected = std::sqrt(a * a + b * b + c * c) *
                          std::sqrt(1 / (a * a) + 1 / (b * b) + 1 / (c * c));  // = sqrt(21 · 21/16)
  EXPECT_NEAR(expected, 21.0 / 4.0, 1e-14);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(corner_condition_number(corner_jacobian(x, k)), expected, 1e-13);
    EXPECT_NEAR(corner_scaled_jacobian(corner_jacobian(x, k)), 1.0, 1e-15);
  }
}

TEST(Quality, ShearedCubeHasHandComputedCornerValues) {
  // Shear x += s·z of the unit cube. At corner 0, A = [e1, e2, (s,0,1)]:
  // det = 1, |A|_F² = 3 + s², A⁻¹ = [[1,0,−s],[0,1,0],[0,0,1]] so |A⁻¹|_F² = 3 + s²,
  // κ = 3 + s²; SJ = 1/sqrt(1 + s²).
  const double s = 0.5;
  HexPoints x = box(1, 1, 1);
  for (int i = 4; i < 8; ++i) x(0, i) += s;
  const Mat3 a = corner_jacobian(x, 0);
  EXPECT_NEAR(corner_condition_number(a), 3 + s * s, 1e-14);
  EXPECT_NEAR(corner_scaled_jacobian(a), 1 / std::sqrt(1 + s * s), 1e-15);
  EXPECT_NEAR(hex_scaled_jacobian(x), 1 / std::sqrt(1 + s * s), 1e-15);
  EXPECT_NEAR(hex_condition(x), (3 + s * s) / 3, 1e-14);
}

TEST(Quality, InvertedHexIsDetected) {
  HexPoints x = box(1, 1, 1);
  x.col(6) = Vec3(0.2, 0.2, 0.2);  // node 6 pushed through the opposite corner's octant
  EXPECT_TRUE(hex_is_inverted(x));
  EXPECT_LT(hex_scaled_jacobian(x), 0);
  EXPECT_TRUE(std::isinf(hex_condition(x)));
  HexPoints mirrored = box(1, 1, 1);
  for (int i = 0; i < 8; ++i) mirrored(0, i) = -mirrored(0, i);  // left-handed: all corners negative
  EXPECT_NEAR(hex_scaled_jacobian(mirrored), -1.0, 1e-15);
  EXPECT_FALSE(hex_is_inverted(box(1, 1, 1)));
}

TEST(Quality, AgreesWithVtkMeshQualityOnRandomValidHexes) {
  std::mt19937 rng(4);
  for (int t = 0; t < 2000; ++t) {
    const HexPoints x = test::random_valid_hex(rng, 0.2);
    EXPECT_NEAR(hex_scaled_jacobian(x), test::vtk_hex_scaled_jacobian(x), 1e-9) << "hex " << t;
    const double vtk_condition = test::vtk_hex_condition(x);
    EXPECT_NEAR(hex_condition(x), vtk_condition, 1e-9 * vtk_condition) << "hex " << t;
  }
}

TEST(Quality, ConditionNumberMatchesSingularValueFormula) {
  // κ = |A|_F |A⁻¹|_F = sqrt(Σσ²) sqrt(Σ1/σ²), computed here from an SVD instead of an adjugate.
  std::mt19937 rng(5);
  for (int t = 0; t < 200; ++t) {
    const HexPoints x = test::random_valid_hex(rng, 0.25);
    for (int c = 0; c < 8; ++c) {
      const Mat3 a = corner_jacobian(x, c);
      const Vec3 s = Eigen::JacobiSVD<Mat3>(a).singularValues();
      const double expected = s.norm() * s.cwiseInverse().norm();
      EXPECT_NEAR(corner_condition_number(a), expected, 1e-9 * expected);
    }
  }
}

TEST(Quality, SummaryOfGridCountsAndHistograms) {
  HexMesh m = test::grid_mesh(3, 2, 2);
  QualitySummary s = summarize_quality(m);
  EXPECT_EQ(s.hexes, 12u);
  EXPECT_EQ(s.nodes, 36u);
  EXPECT_EQ(s.inverted, 0u);
  EXPECT_DOUBLE_EQ(s.min_scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(s.mean_corner_condition, 3.0);
  EXPECT_NEAR(s.volume, 12.0, 1e-12);
  std::size_t total = 0;
  for (auto c : s.scaled_jacobian_histogram.counts) total += c;
  EXPECT_EQ(total, 12u);
  EXPECT_EQ(s.scaled_jacobian_histogram.counts.back(), 12u);  // SJ = 1 lands in the closed last bin
  total = 0;
  for (auto c : s.corner_condition_histogram.counts) total += c;
  EXPECT_EQ(total, 96u);

  // Invert one hex by swapping its top and bottom faces.
  std::swap_ranges(m.hexes[5].begin(), m.hexes[5].begin() + 4, m.hexes[5].begin() + 4);
  s = summarize_quality(m);
  EXPECT_EQ(s.inverted, 1u);
  EXPECT_EQ(s.inverted_corners, 8u);
  EXPECT_DOUBLE_EQ(s.min_scaled_jacobian, -1.0);
  EXPECT_DOUBLE_EQ(s.mean_corner_condition, 3.0);  // over the 88 valid corners
  EXPECT_NEAR(s.mean_scaled_jacobian, 10.0 / 12.0, 1e-15);
  EXPECT_EQ(s.worst_hex, 5u);  // and where it is: the mean of its 8 nodes
  Vec3 centre = Vec3::Zero();
  for (int v : m.hexes[5]) centre += m.points[v] / 8.0;
  EXPECT_LT((s.worst_hex_centre - centre).norm(), 1e-12);
}

TEST(Quality, EmptyMeshGivesZeros) {
  const QualitySummary s = summarize_quality(HexMesh{});
  EXPECT_EQ(s.hexes, 0u);
  EXPECT_EQ(s.inverted, 0u);
}
