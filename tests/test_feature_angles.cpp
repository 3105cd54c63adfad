// Sharpest feature edges and corners: a 15° wedge has both at 15° where they are, a notch's
// concave edge and corner count for nothing, a box allows everything; a corner's cone allows what
// three unit vectors in it span at most (a regular tetrahedron's 1/√2, a pyramid's tip).
#include "front/feature_angles.h"

#include "front/feature_curves.h"
#include "front/prepare_surface.h"
#include "tests/support/cad_exports.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace plaster;

namespace {
front::SharpestFeatures sharpest_of(const SurfaceMesh& surface) {
  return front::sharpest_features(surface, front::sharp_edges(surface, 40));
}

// A pyramid over a regular n-gon, its tip (vertex 0) at the origin and its side edges at `half_angle`
// degrees from the axis (the tip's rays, returned in `rays`), closed by a fan from the base's centre.
SurfaceMesh pyramid(int n, double half_angle, std::vector<Vec3>* rays = nullptr) {
  const double a = half_angle * M_PI / 180;
  std::vector<Vec3> points{Vec3::Zero(), Vec3(0, 0, -std::cos(a))};
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    points.emplace_back(std::sin(a) * std::cos(t), std::sin(a) * std::sin(t), -std::cos(a));
    if (rays) rays->push_back(points.back());
    const int b = 2 + i, c = 2 + (i + 1) % n;
    triangles.push_back({0, b, c});  // outward: the tip points up, the base down
    triangles.push_back({1, c, b});
  }
  return triangle_surface(points, triangles);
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

TEST(FeatureAngles, ARegularTetrahedronsCornerAllowsOneOverRootTwo) {
  // Three unit edges at 60° to each other span det = √(1 − 3 cos²60° + 2 cos³60°) = 1/√2, below
  // sin 60° (its faces' corners) and sin 70.5° (its edges): what splitting it into 4 hexes gives
  // (VoidFill.ARegularTetrahedronSplitsIntoHexesOfScaledJacobianOneOverRootTwo).
  const SurfaceMesh tet = test::regular_tetrahedron();
  ASSERT_GT(front::enclosed_volume(tet), 0);
  for (auto v : tet.vertices()) EXPECT_NEAR(front::corner_cone_ceiling(tet, v), 1 / std::sqrt(2.0), 1e-12);
  const auto s = sharpest_of(tet);
  EXPECT_NEAR(s.corner.degrees, 60, 1e-9);
  EXPECT_NEAR(s.cone.scaled_jacobian, 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(front::scaled_jacobian_ceiling(s), 1 / std::sqrt(2.0), 1e-12);
}

TEST(FeatureAngles, APyramidsTipAllowsTheMostThreeUnitVectorsInItsConeSpan) {
  // A 12-sided pyramid's tip: every fourth edge is on the circle of the 20° cone, and three unit
  // vectors 120° apart on it span (3√3 / 2) sin²20° cos 20°, the most any three in that cone can
  // (the polygon's cone lies inside the circle's).
  const SurfaceMesh twelve = pyramid(12, 20);
  ASSERT_GT(front::enclosed_volume(twelve), 0);
  const double on_circle = 1.5 * std::sqrt(3.0) * std::pow(std::sin(20 * M_PI / 180), 2) * std::cos(20 * M_PI / 180);
  EXPECT_NEAR(front::corner_cone_ceiling(twelve, twelve.vertex_handle(0)), on_circle, 1e-9);
  // A 4-sided one's best triple of edges spans 0.324, but the vectors that span the most are not
  // all on edges: no triple of 300000 unit vectors on its faces' arcs spans more than the
  // ceiling, the best of them spans more than those edges, and the ceiling is within 0.002 of it.
  std::vector<Vec3> rays;
  const SurfaceMesh four = pyramid(4, 25, &rays);
  const double ceiling = front::corner_cone_ceiling(four, four.vertex_handle(0));
  const double best_edges = std::abs(rays[0].dot(rays[1].cross(rays[2])));
  std::mt19937 random(1);
  std::uniform_real_distribution<double> t(0, 1);
  std::uniform_int_distribution<int> face(0, 3);
  double sampled = 0;
  for (int k = 0; k < 300000; ++k) {
    std::array<Vec3, 3> u;
    for (Vec3& x : u) {
      const int i = face(random);
      const double w = t(random);
      x = ((1 - w) * rays[i] + w * rays[(i + 1) % 4]).normalized();
    }
    sampled = std::max(sampled, std::abs(u[0].dot(u[1].cross(u[2]))));
  }
  EXPECT_LE(sampled, ceiling + 1e-12);
  EXPECT_GT(sampled, best_edges + 0.01);
  EXPECT_LT(ceiling, sampled + 2e-3);
  // Its side edges are sharp (90° between the normals of neighbouring faces), so the tip is
  // where its feature curves meet, and it is the narrowest corner.
  const auto s = sharpest_of(four);
  EXPECT_NEAR(s.cone.scaled_jacobian, ceiling, 1e-12);
  EXPECT_TRUE(s.cone.at.isZero(1e-12));
}

TEST(FeatureAngles, BoxCornersFlatAndConcaveVerticesAllowAnyQuality) {
  // A box's corner spans 1 with its edges; a vertex inside a face has a half-space, one on an edge
  // a 90° wedge (there the ascent creeps towards 1, the best frames not being unique, and stops
  // within 1e-5 of it); a notch's bottom corner is concave (its cone holds more than a
  // half-space's worth).
  const SurfaceMesh box = test::faceted_box(4, 3, 2);
  for (auto v : box.vertices()) EXPECT_NEAR(front::corner_cone_ceiling(box, v), 1.0, 1e-12);
  front::SurfaceOptions options;
  options.size = 0.5;
  const front::PreparedSurface remeshed = front::prepare_surface(box, options, "box");
  for (auto v : remeshed.mesh.vertices()) EXPECT_NEAR(front::corner_cone_ceiling(remeshed.mesh, v), 1.0, 1e-5);
  const double half = 3 * std::tan(7.5 * M_PI / 180);
  const SurfaceMesh notch =
      test::extruded_polygon({{-5, -5}, {5, -5}, {5, 5}, {half, 5}, {0, 2}, {-half, 5}, {-5, 5}}, 4);
  int bottoms = 0;
  for (auto v : notch.vertices()) {
    if (std::abs(notch.point(v)[0]) > 1e-12 || std::abs(notch.point(v)[1] - 2) > 1e-12) continue;
    EXPECT_EQ(front::corner_cone_ceiling(notch, v), 1.0);
    ++bottoms;
  }
  EXPECT_EQ(bottoms, 2);
  EXPECT_EQ(sharpest_of(notch).cone.scaled_jacobian, 1.0);
}
