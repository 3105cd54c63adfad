// The optimiser: never lowers the minimum scaled Jacobian, improves a jittered grid, keeps fixed
// nodes, keeps sliding nodes on their surface or curve, and gives the same mesh on any number of
// threads.
#include "mesher/core/optimise.h"
#include "mesher/core/quality.h"
#include "tests/support/random_hex.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

using namespace plaster;

namespace {
// A 6×6×6 grid of unit hexes, every node but those on the box's boundary moved by up to ±0.3.
HexMesh jittered_grid() {
  HexMesh m = test::grid_mesh(6, 6, 6);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (Vec3& p : m.points)
    if ((p.array() > 0).all() && (p.array() < 6).all()) p += Vec3(jitter(rng), jitter(rng), jitter(rng));
  return m;
}

// kFixed on the box's boundary, kSlides on its bottom face z = 0 (when `slide_bottom`), else kFree.
std::vector<char> box_mobility(const HexMesh& m, bool slide_bottom) {
  std::vector<char> mobility(m.points.size(), kFree);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Vec3& p = m.points[v];
    if ((p.array() <= 0).any() || (p.array() >= 6).any()) mobility[v] = kFixed;
    if (slide_bottom && p.z() == 0 && (p.head<2>().array() > 0).all() && (p.head<2>().array() < 6).all())
      mobility[v] = kSlides;
  }
  return mobility;
}
}  // namespace

TEST(Optimise, ImprovesAJitteredGridWithoutLoweringItsMinimum) {
  HexMesh m = jittered_grid();
  const HexMesh before = m;
  const QualitySummary q0 = summarize_quality(m);
  const OptimiseResult r = optimise(m, box_mobility(m, false));
  const QualitySummary q1 = summarize_quality(m);
  EXPECT_EQ(q1.inverted, 0u);
  EXPECT_GE(q1.min_scaled_jacobian, q0.min_scaled_jacobian);
  EXPECT_GT(q1.mean_scaled_jacobian, q0.mean_scaled_jacobian + 0.02);
  EXPECT_LT(q1.mean_corner_condition, q0.mean_corner_condition);
  EXPECT_NEAR(r.min_scaled_jacobian_after, q1.min_scaled_jacobian, 1e-12);
  EXPECT_GT(r.moves, 100u);
  const std::vector<char> mobility = box_mobility(before, false);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (mobility[v] == kFixed) {
      EXPECT_EQ(m.points[v], before.points[v]) << v;
    }
}

TEST(Optimise, SlidingNodesStayOnTheirSurface) {
  HexMesh m = jittered_grid();
  // Tilt the bottom face's interior nodes off their grid positions within the plane z = 0.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const std::vector<char> mobility = box_mobility(m, true);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (mobility[v] == kSlides) m.points[v] += Vec3(jitter(rng), jitter(rng), 0);
  const HexMesh before = m;
  optimise(m, mobility, {}, [](int, const Vec3& p) { return Vec3(p.x(), p.y(), 0.0); });
  std::size_t slid = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (mobility[v] != kSlides) continue;
    EXPECT_EQ(m.points[v].z(), 0.0) << v;
    slid += (m.points[v] - before.points[v]).norm() > 1e-3;
  }
  EXPECT_GT(slid, 5u);
  EXPECT_GE(summarize_quality(m).min_scaled_jacobian, summarize_quality(before).min_scaled_jacobian);
}

TEST(Optimise, NodesOnACurveSlideAlongIt) {
  // The bottom face's interior nodes slide in z = 0; the nodes inside its edge y = z = 0 slide
  // along that line (a feature curve), moved off their grid positions along it.
  HexMesh m = jittered_grid();
  std::vector<char> mobility = box_mobility(m, true);
  std::vector<char> on_edge(m.points.size(), 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Vec3& p = m.points[v];
    if (p.y() == 0 && p.z() == 0 && p.x() > 0 && p.x() < 6) {
      on_edge[v] = 1;
      mobility[v] = kSlides;
      m.points[v].x() += jitter(rng);
    }
  }
  const HexMesh before = m;
  optimise(m, mobility, {}, [&](int v, const Vec3& p) {
    return on_edge[v] ? Vec3(p.x(), 0.0, 0.0) : Vec3(p.x(), p.y(), 0.0);
  });
  std::size_t slid = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (!on_edge[v]) continue;
    EXPECT_EQ(m.points[v].y(), 0.0) << v;
    EXPECT_EQ(m.points[v].z(), 0.0) << v;
    slid += std::abs(m.points[v].x() - before.points[v].x()) > 1e-3;
  }
  EXPECT_GE(slid, 3u);  // of the 5
  EXPECT_GE(summarize_quality(m).min_scaled_jacobian, summarize_quality(before).min_scaled_jacobian);
}

TEST(Optimise, SameResultOnOneOrTwoThreads) {
  // Bigger than the optimiser's serial threshold per colour, so the parallel path runs.
  HexMesh a = test::grid_mesh(24, 24, 24);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (Vec3& p : a.points)
    if ((p.array() > 0).all() && (p.array() < 24).all()) p += Vec3(jitter(rng), jitter(rng), jitter(rng));
  HexMesh b = a;
  std::vector<char> mobility(a.points.size(), kFree);
  for (std::size_t v = 0; v < a.points.size(); ++v)
    if ((a.points[v].array() <= 0).any() || (a.points[v].array() >= 24).any()) mobility[v] = kFixed;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  optimise(a, mobility);
  omp_set_num_threads(2);
  optimise(b, mobility);
  omp_set_num_threads(threads);
  EXPECT_EQ(a.points, b.points);
}
