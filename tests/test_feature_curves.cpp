// Feature curves: a box's 12 edges end at its corners, a finely faceted cylinder's rims are closed
// loops and a coarse one's end at every vertex, and closest points stay on the curve asked for;
// closest points on the input found from a hint are the ones found without.
#include "front/feature_curves.h"
#include "front/prepare_surface.h"

#include "tests/support/cad_exports.h"
#include "tests/support/coordinate_planes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

TEST(FeatureCurves, AFineRimIsAClosedLoopACoarseOneEndsAtEveryVertex) {
  const double radius = 5, length = 12;
  // 120 facets: the rims turn 3° at each vertex (the side edges between facets bend 3°: smooth).
  const front::FeatureCurves fine(test::faceted_cylinder(radius, length, 120), 40);
  EXPECT_EQ(fine.curves(), 2u);
  const int bottom = fine.curve_at({radius, 0, 0}, 0.05), top = fine.curve_at({radius, 0, length}, 0.05);
  ASSERT_GE(bottom, 0);
  ASSERT_GE(top, 0);
  EXPECT_NE(bottom, top);
  // A loop has no ends: every rim vertex is on the curve, and points slide round it.
  for (int k = 0; k < 120; ++k) {
    const double a = 2 * M_PI * k / 120;
    EXPECT_EQ(fine.curve_at({radius * std::cos(a), radius * std::sin(a), 0}, 0.05), bottom) << k;
  }
  const Vec3 q = fine.closest_point(bottom, {0, 7, 0.5});
  EXPECT_NEAR(q.z(), 0, 1e-12);
  EXPECT_NEAR(std::atan2(q.y(), q.x()), M_PI / 2, 1e-12);  // a vertex of the rim lies at 90°
  EXPECT_NEAR(q.norm(), radius, 1e-12);

  // 48 facets turn 7.5° a vertex: each rim segment is a curve of its own, ending at the vertices,
  // so a node cannot slide past one (it would cut the input's corner there).
  const front::FeatureCurves coarse(test::faceted_cylinder(radius, length, 48), 40);
  EXPECT_EQ(coarse.curves(), 96u);
  const Vec3 a(radius, 0, 0), b(radius * std::cos(M_PI / 24), radius * std::sin(M_PI / 24), 0);
  const int segment = coarse.curve_at(0.5 * (a + b), 0.05);
  ASSERT_GE(segment, 0);
  EXPECT_EQ(coarse.curve_at(a, 0.05), -1);
  EXPECT_TRUE(coarse.closest_point(segment, a + (a - b)).isApprox(a, 1e-12));
}

TEST(SurfaceProjector, KeptFacesGiveTheSameClosestPointAsTheTree) {
  // A point's kept faces answer only where no other face can be closer: along a walk of small
  // steps (the optimiser's case, answered by them), across jumps, outside, inside and past the
  // caps, the closest point is the one found without them.
  const double radius = 5, length = 12;
  const front::SurfaceProjector input(test::faceted_cylinder(radius, length, 60));
  front::SurfaceNeighbourhood near;
  int answered_by_kept = 0;  // the kept ball's centre moves only when the tree answers
  for (int k = 0; k < 400; ++k) {
    const Vec3 centre = near.centre;
    const double t = 0.01 * k + (k % 50 == 49 ? 2.0 : 0.0);
    const Vec3 p(6 * std::cos(t), 6 * std::sin(t) - 0.5, 0.03 * k - 0.5);
    const Vec3 plain = input.closest_point(p), kept = input.closest_point(p, near, 0.5);
    EXPECT_NEAR((kept - p).norm(), (plain - p).norm(), 1e-12) << "query " << k;
    EXPECT_LT((kept - plain).norm(), 1e-9) << "query " << k;
    EXPECT_GT(near.count, 0) << "query " << k;
    answered_by_kept += k > 0 && near.centre == centre;
  }
  EXPECT_GT(answered_by_kept, 300);
}

TEST(SurfaceProjector, APointProjectedOntoAFaceInACoordinatePlaneHasItsCoordinate) {
  // A computed projection onto the face y = 7.3 gives 7.3 or the doubles beside it; the face's
  // own coordinate is the exact projection's, which keeps a part's flat faces flat to the bit.
  const SurfaceMesh box = test::faceted_box(10, 7.3, 3.1);
  const front::SurfaceProjector input(box);
  front::SurfaceNeighbourhood near;
  std::vector<Vec3> plain, kept;
  for (int k = 0; k < 600; ++k) {
    const double t = 0.013 * k;
    // Walks just outside and inside each of the six faces, small steps (the kept faces answer).
    const int face = k / 100;
    const double off = (k % 2 ? 0.05 : -0.05) * (face % 2 ? 1 : -1);
    Vec3 p(1 + 8 * std::fmod(t, 1.0), 0.7 + 5.9 * std::fmod(1.7 * t, 1.0), 0.3 + 2.5 * std::fmod(2.3 * t, 1.0));
    const int axis = face / 2;
    p[axis] = (face % 2 ? Vec3(10, 7.3, 3.1)[axis] : 0.0) + off;
    plain.push_back(input.closest_point(p));
    kept.push_back(input.closest_point(p, near, 0.5));
  }
  for (const auto& points : {plain, kept}) {
    const test::OnCoordinatePlanes on = test::on_coordinate_planes(box, points, 1e-9);
    EXPECT_EQ(on.near, points.size());
    EXPECT_EQ(on.off, 0u);
  }
}

TEST(SurfaceProjector, TheThicknessThroughAPointIsTheWallsAlongTheNearestFacesNormal) {
  const front::SurfaceProjector box(test::faceted_box(10, 7.3, 3.1));
  EXPECT_NEAR(box.thickness_through(Vec3(4, 3, 0.4)), 3.1, 1e-12);   // nearest face z = 0
  EXPECT_NEAR(box.thickness_through(Vec3(4, 6.9, 1.5)), 7.3, 1e-12);  // nearest face y = 7.3
  EXPECT_NEAR(box.thickness_through(Vec3(9.5, 3, 1.5)), 10, 1e-12);   // nearest face x = 10
  EXPECT_EQ(box.thickness_through(Vec3(4, 3, 3.1)), std::numeric_limits<double>::infinity());   // on it
  EXPECT_EQ(box.thickness_through(Vec3(4, 3, -0.5)), std::numeric_limits<double>::infinity());  // outside
  EXPECT_EQ(box.thickness_through(Vec3(14, 3, 1.5)), std::numeric_limits<double>::infinity());
}

TEST(SurfaceProjector, WhereTooManyFacesAreNearNoneAreKept) {
  // 4000 facets round a cylinder of radius 5 are 0.008 wide: more than kCapacity meet the ball
  // reaching 0.5 beyond the answer (or 0.125), so the tree answers every query.
  const front::SurfaceProjector input(test::faceted_cylinder(5, 12, 4000));
  front::SurfaceNeighbourhood near;
  for (int k = 0; k < 20; ++k) {
    const Vec3 p(6 * std::cos(0.001 * k), 6 * std::sin(0.001 * k), 6);
    EXPECT_LT((input.closest_point(p, near, 0.5) - input.closest_point(p)).norm(), 1e-9) << "query " << k;
    EXPECT_TRUE(near.crowded);
    EXPECT_LT(near.radius, 0);
  }
}
