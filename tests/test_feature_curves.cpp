// Feature curves: a box's 12 edges end at its corners, a faceted cylinder's rims are closed loops,
// and closest points stay on the curve asked for.
#include "front/feature_curves.h"

#include "tests/support/cad_exports.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace plaster;

TEST(FeatureCurves, ABoxHasTwelveEdgesEndingAtItsCorners) {
  const front::FeatureCurves curves(test::faceted_box(4, 3, 2), 40);
  EXPECT_EQ(curves.curves(), 12u);
  // On the edge y = z = 0 (x from 0 to 4), off it by 0.01: that edge, and points on its line.
  const int c = curves.curve_at({1.5, 0.01, 0}, 0.05);
  ASSERT_GE(c, 0);
  EXPECT_EQ(curves.curve_at({2.5, 0, -0.01}, 0.05), c);
  EXPECT_TRUE(curves.closest_point(c, {2.7, 0.3, -0.2}).isApprox(Vec3(2.7, 0, 0), 1e-12));
  // Past the edge's end its closest point is the corner.
  EXPECT_TRUE(curves.closest_point(c, {5, 0.1, 0.1}).isApprox(Vec3(4, 0, 0), 1e-12));
  // Nearer the edge z = 0, x = 4 than this one: still on this one.
  EXPECT_TRUE(curves.closest_point(c, {3.99, 0.5, 0}).isApprox(Vec3(3.99, 0, 0), 1e-12));
  // At a corner, mid-face, or farther than the tolerance: no curve (a corner stays put).
  EXPECT_EQ(curves.curve_at({4, 0, 0}, 0.05), -1);
  EXPECT_EQ(curves.curve_at({3.98, 0, 0}, 0.05), -1);
  EXPECT_EQ(curves.curve_at({2, 1.5, 0}, 0.05), -1);
  EXPECT_EQ(curves.curve_at({2, 0.1, 0}, 0.05), -1);
}

TEST(FeatureCurves, ACylindersRimsAreClosedLoops) {
  // 48 facets: the rims turn 7.5° at each vertex, the side edges between facets bend 7.5° (smooth).
  const double radius = 5, length = 12;
  const front::FeatureCurves curves(test::faceted_cylinder(radius, length, 48), 40);
  EXPECT_EQ(curves.curves(), 2u);
  const int bottom = curves.curve_at({radius, 0, 0}, 0.05), top = curves.curve_at({radius, 0, length}, 0.05);
  ASSERT_GE(bottom, 0);
  ASSERT_GE(top, 0);
  EXPECT_NE(bottom, top);
  // A loop has no ends: every rim vertex is on the curve, and points slide round it.
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * M_PI * k / 48;
    EXPECT_EQ(curves.curve_at({radius * std::cos(a), radius * std::sin(a), 0}, 0.05), bottom) << k;
  }
  const Vec3 q = curves.closest_point(bottom, {0, 7, 0.5});
  EXPECT_NEAR(q.z(), 0, 1e-12);
  EXPECT_NEAR(std::atan2(q.y(), q.x()), M_PI / 2, 1e-12);  // a vertex of the rim lies at 90°
  EXPECT_NEAR(q.norm(), radius, 1e-12);
}
