// Void fill: the split of a regular tet; which tets lie flat on a boundary front and are left
// out of the split; split hexes that surface nodes inverted or flattened; TetGen's point limit.
#include "mesher/void_fill.h"

#include "front/layers.h"
#include "front/prepare_surface.h"
#include "io/surface_io.h"
#include "mesher/core/error.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"
#include "mesher/mesh_pipeline.h"
#include "mesher/self_check.h"
#include "tests/support/cad_exports.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <regex>

using namespace plaster;

namespace {
// A 2×2×2 box whose top is folded along the diagonal v–a, raised by `rise` (v = 0, b = 1, a = 2,
// c = 3 on top; 4–7 below them), in 6 tets: the tet spanned by the two top triangles, then the
// box under the other diagonal b–c in 5. The front is the tets' boundary.
struct RidgedBox {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  front::Front front;
};

RidgedBox ridged_box(double rise, bool ridge_is_feature) {
  RidgedBox r;
  r.points = {{0, 0, rise}, {2, 0, 0}, {2, 2, rise}, {0, 2, 0}, {0, 0, -2}, {2, 0, -2}, {2, 2, -2}, {0, 2, -2}};
  r.tets = {{0, 2, 1, 3}, {0, 1, 3, 4}, {2, 1, 3, 6}, {5, 1, 4, 6}, {7, 3, 4, 6}, {1, 3, 4, 6}};
  std::map<std::array<int, 3>, int> uses;
  for (const auto& t : r.tets)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> f = {t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  for (const auto& [f, n] : uses) {
    if (n != 1) continue;
    r.front.corners.push_back(f);
    // The ridge is the edge 0–2 of the two top triangles {0,1,2} and {0,2,3}.
    const bool top = f == std::array<int, 3>{0, 1, 2} || f == std::array<int, 3>{0, 2, 3};
    r.front.feature.push_back({0, 0, 0});
    if (top && ridge_is_feature)
      for (int k = 0; k < 3; ++k)
        if (std::min(f[k], f[(k + 1) % 3]) == 0 && std::max(f[k], f[(k + 1) % 3]) == 2) r.front.feature.back()[k] = 1;
  }
  return r;
}
}  // namespace

TEST(VoidFill, TheTetUnderANearlyFlatRidgeLiesFlatOnTheFront) {
  // rise 0.05: the top triangles bend by 4°, the tet between them has a 176° dihedral at v–a.
  const RidgedBox box = ridged_box(0.05, false);
  ASSERT_EQ(box.front.corners.size(), 12u);  // a closed box: 2 triangles per side
  const std::vector<char> flat = mesher::tets_flat_on_front(box.tets, box.points, box.front);
  EXPECT_EQ(flat, (std::vector<char>{1, 0, 0, 0, 0, 0}));
}

TEST(VoidFill, ARidgeThatIsAFeatureOrBentFarIsKept) {
  const RidgedBox feature = ridged_box(0.05, true);
  EXPECT_EQ(mesher::tets_flat_on_front(feature.tets, feature.points, feature.front), std::vector<char>(6, 0));
  // rise 0.5: the top triangles bend by 39°, a 141° dihedral, below kFlatDihedral.
  const RidgedBox bent = ridged_box(0.5, false);
  EXPECT_EQ(mesher::tets_flat_on_front(bent.tets, bent.points, bent.front), std::vector<char>(6, 0));
}

TEST(VoidFill, TetsFlatToRoundingBetweenPartsInContactAreAnErrorSayingWhere) {
  // tests/data/touching_parts_front.off, exact: where two of the chair's parts touch, TetGen fills
  // a gap a few ulps thick with tets whose vertices are all on the surface's plane z = 51.343.
  // Their split hexes are flat and stay so; without this error the self-check refused the
  // mesh for a flat corner (scaled Jacobian 2e-15), naming neither the cause nor a remedy.
  front::PreparedSurface surface;  // 17 digits: the doubles as they were
  surface.mesh = io::read_surface(test::source("tests/data/touching_parts_front.off"));
  surface.feature_edge = front::sharp_edges(surface.mesh, 40);
  HexMesh mesh;
  const front::Front f = front::make_front(surface, mesh.points);
  try {
    mesher::fill_void(mesh, f, "chair");
    FAIL() << "no error";
  } catch (const MeshingFailure& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("chair: the core has a tetrahedron flat to rounding at "
                                                        "\\([0-9.]+, [0-9.]+, 51\\.34\\)")))
        << e.what();
  }
}

namespace {
double min_scaled_jacobian(const HexMesh& mesh, const std::vector<int>& hexes) {
  double sj = 1;
  for (int c : hexes) sj = std::min(sj, hex_scaled_jacobian(hex_points(mesh, c)));
  return sj;
}
std::vector<int> all_hexes(const HexMesh& mesh) {
  std::vector<int> hexes(mesh.hexes.size());
  std::iota(hexes.begin(), hexes.end(), 0);
  return hexes;
}
}  // namespace

TEST(VoidFill, SplitHexesThatSurfaceNodesFlattenGetThemBackOnTheirTriangles) {
  // The core of a cube (no layers); one front centre node is then moved off its face, by a
  // bisected distance, until the split hexes around it are flat (positive, scaled Jacobian below
  // the self-check's 0.01) or merely poor (0.05): only the first are repaired.
  front::SurfaceOptions o;
  o.remesh = false;
  const front::PreparedSurface surface =
      front::prepare_surface(io::read_surface(test::source("models/cube.stl")), o, "cube");
  HexMesh core;
  const front::Front f = front::make_front(surface, core.points);
  mesher::fill_void(core, f, "cube");
  const int t = 0, node = f.centres[t];
  const Vec3 &a = core.points[f.corners[t][0]], &b = core.points[f.corners[t][1]], &c = core.points[f.corners[t][2]];
  const Vec3 centroid = (a + b + c) / 3.0, normal = (b - a).cross(c - a).normalized();
  std::vector<int> around;
  for (std::size_t h = 0; h < core.hexes.size(); ++h)
    if (std::find(core.hexes[h].begin(), core.hexes[h].end(), node) != core.hexes[h].end())
      around.push_back(static_cast<int>(h));
  ASSERT_FALSE(around.empty());
  ASSERT_GT(min_scaled_jacobian(core, around), 0.05);
  // The offset along ±normal at which the hexes around the node have scaled Jacobian `target`.
  const auto moved_to = [&](double target) {
    HexMesh m = core;
    const double edge = (b - a).norm();
    for (double side : {-1.0, 1.0}) {
      double lo = 0, hi = edge;
      const auto sj_at = [&](double d) {
        m.points[node] = centroid + side * d * normal;
        return min_scaled_jacobian(m, around);
      };
      while (sj_at(hi) > 0 && hi < 100 * edge) hi *= 2;
      if (sj_at(hi) > 0) continue;
      // Bisection; m is left at the last midpoint tried.
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi), sj = sj_at(mid);
        if (std::abs(sj - target) <= 0.2 * target) break;
        (sj > target ? lo : hi) = mid;
      }
      return m;
    }
    ADD_FAILURE() << "moving the centre never inverted a hex";
    return m;
  };
  HexMesh flat = moved_to(0.5 * kMinCornerScaledJacobian);
  const double flat_sj = min_scaled_jacobian(flat, around);
  ASSERT_GT(flat_sj, 0.0);
  ASSERT_LT(flat_sj, kMinCornerScaledJacobian);
  EXPECT_GE(mesher::flatten_front_nodes_of_poor_hexes(flat, f, 0), 1u);
  EXPECT_LT((flat.points[node] - centroid).norm(), 1e-12);
  EXPECT_GE(min_scaled_jacobian(flat, around), 0.05);

  HexMesh poor = moved_to(0.05);
  const Vec3 kept = poor.points[node];
  EXPECT_EQ(mesher::flatten_front_nodes_of_poor_hexes(poor, f, 0), 0u);
  EXPECT_EQ(poor.points[node], kept);
}

TEST(VoidFill, ARegularTetrahedronSplitsIntoHexesOfScaledJacobianOneOverRootTwo) {
  // The front of one regular tetrahedron, its mid and centre nodes at the edge midpoints and
  // centroids: TetGen keeps the tet as it is (it meets every bound) and splits it into 4 equal
  // hexes. Each has its worst corner at the tet's vertex, three edges at 60° to one another:
  // scaled Jacobian √(1 − 3 cos² 60° + 2 cos³ 60°) = 1/√2, and κ there √(3 · 4.5) (the Gram
  // matrix of unit edges at 60° has eigenvalues 2, ½, ½). Their mean corner κ, 3.547 (computed
  // with numpy's inverse), is what a core of regular tets would average; TetGen's are less regular.
  front::SurfaceOptions o;
  o.remesh = false;
  HexMesh mesh;
  const front::Front f = front::make_front(front::prepare_surface(test::regular_tetrahedron(), o, "tet"), mesh.points);
  const mesher::VoidFill fill = mesher::fill_void(mesh, f, "tet");
  ASSERT_EQ(fill.tetrahedra, 1u) << fill.switches;
  EXPECT_EQ(fill.steiner_points, 0u);
  ASSERT_EQ(mesh.hexes.size(), 4u);
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const HexPoints x = hex_points(mesh, c);
    EXPECT_NEAR(hex_scaled_jacobian(x), 1 / std::sqrt(2.0), 1e-12) << "hex " << c;
    double lowest_kappa = 1e300, highest_kappa = 0;
    for (int k = 0; k < 8; ++k) {
      const double kappa = corner_condition_number(corner_jacobian(x, k));
      lowest_kappa = std::min(lowest_kappa, kappa), highest_kappa = std::max(highest_kappa, kappa);
    }
    EXPECT_NEAR(highest_kappa, std::sqrt(13.5), 1e-9) << "hex " << c;
    EXPECT_GT(lowest_kappa, 3.4);
  }
  const QualitySummary q = summarize_quality(mesh);
  EXPECT_NEAR(q.mean_scaled_jacobian, 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.mean_corner_condition, 3.547, 1e-3);
}

TEST(VoidFill, TetGensRefinementStopsAtItsLimitOfAddedPoints) {
  // Bounds tighter than TetGen's refinement can reach with the front kept whole: at q1.1/20 it
  // added points without end on the L-bracket. The -S limit stops it there, and the split of
  // what it made is still a valid core. At the default bounds it ends far below the limit.
  front::SurfaceOptions o;
  o.size = 1.5;
  const front::PreparedSurface surface =
      front::prepare_surface(io::read_surface(test::source("models/lbracket.stl")), o, "lbracket");
  HexMesh tight_core, core;
  const front::Front tight_front = front::make_front(surface, tight_core.points);
  const front::Front f = front::make_front(surface, core.points);
  const mesher::VoidFill tight = mesher::fill_void(tight_core, tight_front, "lbracket", {1.1, 20});
  EXPECT_EQ(tight.steiner_points, tight.steiner_limit);
  EXPECT_NE(tight.switches.find("q1.1/20"), std::string::npos) << tight.switches;
  EXPECT_EQ(tight_core.hexes.size(), 4 * tight.tetrahedra);
  EXPECT_GT(min_scaled_jacobian(tight_core, all_hexes(tight_core)), 0);
  const mesher::VoidFill normal = mesher::fill_void(core, f, "lbracket");
  EXPECT_LT(normal.steiner_points, normal.steiner_limit / 5) << normal.switches;
  EXPECT_EQ(normal.steiner_limit, tight.steiner_limit);  // the same front
  EXPECT_GT(min_scaled_jacobian(core, all_hexes(core)), 0);
}

TEST(VoidFill, AMeshWhoseCoreStoppedAtTheLimitSaysSo) {
  mesher::MeshOptions options;
  options.surface.size = 1.5;
  options.core = {1.1, 20};
  options.layers.max_layers = 0;  // the core's front is the surface, where those bounds are out of reach
  const mesher::MeshResult r =
      mesher::mesh_surface(io::read_surface(test::source("models/lbracket.stl")), options, "lbracket");
  EXPECT_TRUE(r.check.ok);
  EXPECT_EQ(r.core.steiner_points, r.core.steiner_limit) << r.core.switches;
  ASSERT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("lbracket: TetGen stopped refining the core at its limit of ") == 0;
  })) << testing::PrintToString(r.warnings);
}
