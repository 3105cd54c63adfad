// The optimiser: never lowers the minimum scaled Jacobian, improves a jittered grid, keeps fixed
// nodes, keeps sliding nodes on their surface or curve, and gives the same mesh on any number of
// threads.
#include "mesher/core/hex_element.h"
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

// Σκ² and the minimum scaled Jacobian over all 8 corners of `hexes`, from quality.h's per-corner
// metrics: a reference independent of node_quality's adjugate formulas.
std::pair<double, double> corner_sums(const HexMesh& m, const std::vector<int>& hexes) {
  double kappa2 = 0, min_sj = 1;
  for (int c : hexes)
    for (int k = 0; k < 8; ++k) {
      const Mat3 a = corner_jacobian(hex_points(m, c), k);
      kappa2 += std::pow(corner_condition_number(a), 2);
      min_sj = std::min(min_sj, corner_scaled_jacobian(a));
    }
  return {kappa2, min_sj};
}
}  // namespace

TEST(Optimise, NodeQualityGradientMatchesFiniteDifferences) {
  // Corners that do not move with v are constant, so the derivative of Σκ² over all corners of
  // v's hexes is node_quality's gradient; its sums differ from the reference by a constant.
  HexMesh m = jittered_grid();
  std::vector<std::vector<int>> hexes_of(m.points.size());
  for (std::size_t c = 0; c < m.hexes.size(); ++c)
    for (int v : m.hexes[c]) hexes_of[v].push_back(static_cast<int>(c));
  int checked = 0;
  for (int v = 0; v < static_cast<int>(m.points.size()); v += 5) {
    if (hexes_of[v].size() != 8) continue;  // interior nodes: 4 moving corners in each of 8 hexes
    Vec3 g;
    const NodeQuality q = node_quality(m, hexes_of[v], v, &g);
    const auto [kappa2, min_sj] = corner_sums(m, hexes_of[v]);
    if (!std::isfinite(kappa2)) continue;  // an inverted corner (the jitter is large)
    EXPECT_GE(q.min_sj, min_sj - 1e-12);  // over a subset of the corners: never lower
    Vec3 fd;
    const Vec3 start = m.points[v];
    for (int a = 0; a < 3; ++a) {
      const double step = 1e-6;
      m.points[v] = start + step * Vec3::Unit(a);
      const double up = corner_sums(m, hexes_of[v]).first, up_local = node_quality(m, hexes_of[v], v).kappa2;
      m.points[v] = start - step * Vec3::Unit(a);
      const double down = corner_sums(m, hexes_of[v]).first, down_local = node_quality(m, hexes_of[v], v).kappa2;
      m.points[v] = start;
      fd(a) = (up - down) / (2 * step);
      EXPECT_NEAR(up_local - down_local, up - down, 1e-6 * std::abs(kappa2)) << v;
    }
    EXPECT_LT((g - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << v << ": " << g.transpose() << " vs " << fd.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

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

TEST(Optimise, UntanglesNodesPushedThroughTheirNeighbours) {
  // Every fifth interior node of a grid pushed 1.1–1.4 edges along an axis, past its neighbour:
  // the hexes around it invert, some corners to scaled Jacobian −1. Raising the local minimum
  // alone (the optimiser before its untangling phase) left 5 of the 96 inverted, min −0.76.
  HexMesh m = test::grid_mesh(6, 6, 6);
  const std::vector<char> mobility = box_mobility(m, false);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> length(1.1, 1.4);
  std::uniform_int_distribution<int> axis(0, 2);
  for (std::size_t v = 0; v < m.points.size(); v += 5) {
    const Vec3 p = m.points[v];
    if (!((p.array() > 0).all() && (p.array() < 6).all())) continue;
    m.points[v] += length(rng) * (axis(rng) == 0 ? Vec3(1, 0, 0) : axis(rng) == 1 ? Vec3(0, -1, 0) : Vec3(0, 0, 1));
  }
  const QualitySummary q0 = summarize_quality(m);
  ASSERT_GT(q0.inverted, 20u);
  optimise(m, mobility);
  const QualitySummary q1 = summarize_quality(m);
  EXPECT_EQ(q1.inverted, 0u) << "of " << q0.inverted << ", min " << q1.min_scaled_jacobian;
  EXPECT_GT(q1.min_scaled_jacobian, 0.3);
}

TEST(Optimise, RaisingTheWorstCornersMakesNoConditionNumberAboveItsBound) {
  // Raising the worst corners alone, to a target most hexes miss, on a jittered grid squashed to
  // a tenth of its height (hexes as flat as those next to details below h): without a bound it
  // lifts the minimum but makes corners of far higher κ (a scaled Jacobian sees angles, not
  // lengths); bounded by the worst κ of the start, it still lifts the minimum and makes none.
  HexMesh start = test::grid_mesh(6, 6, 6);
  const std::vector<char> mobility = box_mobility(start, false);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (Vec3& p : start.points) {
    if ((p.array() > 0).all() && (p.array() < 6).all()) p += Vec3(jitter(rng), jitter(rng), jitter(rng));
    p.z() *= 0.1;
  }
  const QualitySummary q0 = summarize_quality(start);
  ASSERT_EQ(q0.inverted, 0u);
  OptimiseOptions raise;
  raise.untangle_sweeps = raise.smoothing_sweeps = raise.condition_sweeps = 0;
  raise.worst_sweeps = 16;
  raise.worst_target = 0.9;
  HexMesh unbounded = start, bounded = start;
  optimise(unbounded, mobility, raise);
  OptimiseOptions bound = raise;
  // 87: quality.h's corner κ, not node_quality's (over non-inverted corners: raising never inverts)
  bound.worst_max_kappa = q0.max_corner_condition;
  optimise(bounded, mobility, bound);
  const QualitySummary qu = summarize_quality(unbounded), qb = summarize_quality(bounded);
  EXPECT_GT(qu.min_scaled_jacobian, q0.min_scaled_jacobian + 0.05);  // 0.031 → 0.141
  EXPECT_GT(qu.max_corner_condition, 1.5 * bound.worst_max_kappa);   // 155
  EXPECT_GT(qb.min_scaled_jacobian, q0.min_scaled_jacobian + 0.05)
      << q0.min_scaled_jacobian << " → " << qb.min_scaled_jacobian;
  EXPECT_LE(qb.max_corner_condition, bound.worst_max_kappa * (1 + 1e-12));
}

TEST(Optimise, TheDescentTradesGoodCornersForAllTheRest) {
  // Σκ² descent alone, once keeping every node's local minimum scaled Jacobian (floor above 1)
  // and once letting free nodes lower theirs down to the default floor: the second goes further
  // and still never lowers the mesh's minimum.
  const HexMesh start = jittered_grid();
  const std::vector<char> mobility = box_mobility(start, false);
  OptimiseOptions descent;
  descent.untangle_sweeps = descent.smoothing_sweeps = descent.worst_sweeps = 0;
  HexMesh strict = start, traded = start;
  OptimiseOptions keep_minima = descent;
  keep_minima.descent_floor = 2;
  optimise(strict, mobility, keep_minima);
  optimise(traded, mobility, descent);
  const QualitySummary q0 = summarize_quality(start), qs = summarize_quality(strict), qt = summarize_quality(traded);
  EXPECT_LT(qs.mean_corner_condition, q0.mean_corner_condition);
  EXPECT_LT(qt.mean_corner_condition, qs.mean_corner_condition - 0.003)  // 3.025 → 3.018
      << q0.mean_corner_condition << " → " << qs.mean_corner_condition << " / " << qt.mean_corner_condition;
  EXPECT_GE(qs.min_scaled_jacobian, q0.min_scaled_jacobian);
  EXPECT_GE(qt.min_scaled_jacobian, q0.min_scaled_jacobian);
  EXPECT_LE(qt.inverted, q0.inverted);  // an inverted hex's nodes have no finite Σκ² to descend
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
