// Hex layers: the first k of a front's layers are the layers of a front stopped after k; how
// sharply the front's faces meet at a node.
#include "front/layers.h"

#include "front/prepare_surface.h"
#include "io/surface_io.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

using namespace plaster;

namespace {
void expect_same_fronts(const front::Front& a, const front::Front& b) {
  EXPECT_EQ(a.corners, b.corners);
  EXPECT_EQ(a.mids, b.mids);
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_EQ(a.feature, b.feature);
}
}  // namespace

TEST(Layers, TheFirstKLayersAreTheLayersOfAFrontStoppedAfterK) {
  front::SurfaceOptions s;
  s.size = 2;
  const front::PreparedSurface surface =
      front::prepare_surface(io::read_surface(test::source("models/cube.stl")), s, "cube");
  front::LayerOptions three, two;
  three.max_layers = 3;
  two.max_layers = 2;
  std::vector<Vec3> points;
  const front::Front outer = front::make_front(surface, points);
  const front::Layers all = front::plaster_layers(surface, outer, points, three);
  const front::Layers stopped = front::plaster_layers(surface, outer, points, two);
  ASSERT_EQ(all.hexes_per_layer.size(), 3u);
  ASSERT_EQ(all.fronts.size(), 4u);  // the surface's front and one per layer

  const front::Layers first = front::first_layers(all, 2);
  EXPECT_EQ(first.hexes_per_layer, stopped.hexes_per_layer);
  EXPECT_EQ(first.hex_layer, stopped.hex_layer);
  EXPECT_EQ(first.mesh.hexes, stopped.mesh.hexes);
  ASSERT_EQ(first.mesh.points.size(), stopped.mesh.points.size());  // no node of layer 3 left
  for (std::size_t v = 0; v < first.mesh.points.size(); ++v)
    EXPECT_EQ(first.mesh.points[v], stopped.mesh.points[v]) << "node " << v;  // layer 3 moved no older node
  ASSERT_EQ(first.fronts.size(), stopped.fronts.size());
  for (std::size_t k = 0; k < first.fronts.size(); ++k) expect_same_fronts(first.fronts[k], stopped.fronts[k]);
  EXPECT_EQ(first.surface_nodes, stopped.surface_nodes);
  EXPECT_NE(first.stop_reason.find("kept 2 of the 3 layers"), std::string::npos) << first.stop_reason;

  // No layers: the surface's front over the surface nodes alone.
  const front::Layers none = front::first_layers(all, 0);
  EXPECT_TRUE(none.mesh.hexes.empty());
  EXPECT_EQ(none.mesh.points.size(), all.surface_nodes);
  ASSERT_EQ(none.fronts.size(), 1u);
  expect_same_fronts(none.fronts[0], all.fronts[0]);
}

TEST(Layers, SharpestFaceAngleIsTheEdgeAngleAtANode) {
  // The wedge's long edge has a 15° dihedral angle (models/src/wedge.geo); at a node inside it
  // the sharpest pair of faces meets at 15°, inside its rectangular side faces at 180°, and on
  // an edge between two side faces at 90° (the prism's end faces are normal to its sides).
  front::SurfaceOptions s;
  s.size = 1;
  const front::PreparedSurface surface =
      front::prepare_surface(io::read_surface(test::source("models/wedge.stl")), s, "wedge");
  std::vector<Vec3> points;
  const front::Front f = front::make_front(surface, points);
  const auto nearest_corner = [&](const Vec3& p) {
    int best = f.corners[0][0];
    for (const auto& k : f.corners)
      for (int v : k)
        if ((points[v] - p).norm() < (points[best] - p).norm()) best = v;
    return best;
  };
  EXPECT_NEAR(front::sharpest_face_angle(f, points, nearest_corner({0, 0, 5})), 15.0, 0.5);
  EXPECT_NEAR(front::sharpest_face_angle(f, points, nearest_corner({10, 0, 5})), 180.0, 1e-6);
  EXPECT_NEAR(front::sharpest_face_angle(f, points, nearest_corner({20, 2.68, 0})), 90.0, 0.5);
}
