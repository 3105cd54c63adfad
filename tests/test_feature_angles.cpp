// Sharpest feature edges and corners: a 15° wedge has both at 15° where they are, a notch's
// concave edge and corner count for nothing, a box allows everything.
#include "front/feature_angles.h"

#include "front/feature_curves.h"
#include "front/prepare_surface.h"
#include "tests/support/cad_exports.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace plaster;

namespace {
front::SharpestFeatures sharpest_of(const SurfaceMesh& surface) {
  return front::sharpest_features(surface, front::sharp_edges(surface, 40));
}
}  // namespace

TEST(FeatureAngles, AWedgeIsAsSharpAsItsEdgeAndItsCapsCorner) {
  // The section of models/wedge.stl: its corner at the origin is atan(5.36 / 20) = 15.0°.
  const double tip = std::atan2(5.36, 20.0) * 180 / M_PI;
  const auto s = sharpest_of(test::extruded_polygon({{0, 0}, {20, 0}, {20, 5.36}}, 10));
  EXPECT_NEAR(s.edge.degrees, tip, 1e-9);
  EXPECT_NEAR(s.edge.at.x(), 0, 1e-12);  // on the edge through the origin, at its middle
  EXPECT_NEAR(s.edge.at.y(), 0, 1e-12);
  EXPECT_NEAR(s.edge.at.z(), 5, 1e-12);
  EXPECT_NEAR(s.corner.degrees, tip, 1e-9);
  EXPECT_TRUE(s.corner.at.head<2>().isZero(1e-12));  // a cap's corner at the origin
  EXPECT_NEAR(front::scaled_jacobian_ceiling(s), std::sin(tip * M_PI / 180), 1e-12);
}

TEST(FeatureAngles, ConcaveEdgesAndCornersAllowAnyQuality) {
  // A square with a 15° V-notch cut into its top: the notch's bottom edge is concave (345°
  // inside the part, its faces' normals 165° apart) and so is the caps' corner there; the
  // sharpest convex ones are the square's 90°.
  const double half = 3 * std::tan(7.5 * M_PI / 180);
  const auto s = sharpest_of(
      test::extruded_polygon({{-5, -5}, {5, -5}, {5, 5}, {half, 5}, {0, 2}, {-half, 5}, {-5, 5}}, 4));
  EXPECT_NEAR(s.edge.degrees, 90, 1e-9);
  EXPECT_NEAR(s.corner.degrees, 90, 1e-9);
  EXPECT_EQ(front::scaled_jacobian_ceiling(s), 1.0);
}

TEST(FeatureAngles, ARemeshedWedgeKeepsItsAngles) {
  // After remeshing to h (the surface plaster meshes) the wedge's feature curves are still
  // straight, so the angles are the same: the fans around a corner add up to its angle.
  front::SurfaceOptions options;
  options.size = 1;
  const front::PreparedSurface p =
      front::prepare_surface(test::extruded_polygon({{0, 0}, {20, 0}, {20, 5.36}}, 10), options, "wedge");
  const auto s = front::sharpest_features(p.mesh, p.feature_edge);
  const double tip = std::atan2(5.36, 20.0) * 180 / M_PI;
  EXPECT_NEAR(s.edge.degrees, tip, 1e-6);
  EXPECT_NEAR(s.corner.degrees, tip, 1e-6);
  const auto box = front::prepare_surface(test::faceted_box(4, 3, 2), options, "box");
  EXPECT_EQ(front::scaled_jacobian_ceiling(front::sharpest_features(box.mesh, box.feature_edge)), 1.0);
}
