// Energy merge: analytic gradient, invariances, the paper's three situations, pairing choice,
// CG monotonicity, and the many-cell optimiser.
#include "merge/merge.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"
#include "tests/support/random_hex.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

using namespace plaster;
using namespace plaster::merge;

namespace {
HexPoints unit_cube(const Vec3& centre = Vec3::Zero(), const Mat3& rotation = Mat3::Identity()) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x.col(i) = rotation * (0.5 * kHexNodeLocal[i]) + centre;
  return x;
}

Mat3 rotation(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Central differences of strain_energy with respect to every coordinate of x.
HexPoints fd_gradient(const ReferenceCell& ref, HexPoints x, double h) {
  HexPoints g;
  for (int i = 0; i < 8; ++i)
    for (int a = 0; a < 3; ++a) {
      const double c = x(a, i);
      x(a, i) = c + h;
      const double up = strain_energy(ref, x);
      x(a, i) = c - h;
      const double down = strain_energy(ref, x);
      x(a, i) = c;
      g(a, i) = (up - down) / (2 * h);
    }
  return g;
}

bool gauss_points_positive(const HexPoints& x) {
  for (const Vec3& g : gauss_points())
    if (!(jacobian(x, g).determinant() > 0)) return false;
  return true;
}

// The number of node positions the two merged cells have in common.
int shared_nodes(const PairMerge& m) {
  int n = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) n += m.merged_a.col(i) == m.merged_b.col(j);
  return n;
}

void expect_valid_merge(const PairMerge& m) {
  ASSERT_EQ(m.status, MergeStatus::merged);
  EXPECT_EQ(shared_nodes(m), 4);
  EXPECT_FALSE(hex_is_inverted(m.merged_a));
  EXPECT_FALSE(hex_is_inverted(m.merged_b));
  EXPECT_TRUE(gauss_points_positive(m.merged_a));
  EXPECT_TRUE(gauss_points_positive(m.merged_b));
  EXPECT_TRUE(converged(m.cg.status)) << to_string(m.cg.status);
  // The chosen pairing is the minimum of the 24, and the CG only lowered it.
  for (double e : m.pairing_energies) EXPECT_LE(m.pairing_energies[m.pairing], e);
  ASSERT_FALSE(m.cg.history.empty());
  // (The CG sums the same terms in another order, so equal up to rounding.)
  EXPECT_NEAR(m.cg.history.front(), m.pairing_energies[m.pairing],
              1e-12 * m.pairing_energies[m.pairing]);
}
}  // namespace

TEST(StrainEnergy, AnalyticGradientMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int t = 0; t < 200; ++t) {
    const HexPoints X = test::random_valid_hex(rng, 0.15);
    const double size = (X.col(0) - X.col(6)).norm();
    HexPoints x = X;
    for (int i = 0; i < 8; ++i) x.col(i) += 0.1 * size * Vec3(u(rng), u(rng), u(rng));
    const auto ref = make_reference_cell(X);
    ASSERT_TRUE(ref);
    HexPoints g;
    if (strain_energy_and_gradient(*ref, x, g) == kMaxEnergy) continue;
    const HexPoints fd = fd_gradient(*ref, x, 1e-5 * size);
    EXPECT_LE((g - fd).norm(), 1e-6 * g.norm()) << "case " << t;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(StrainEnergy, MovingSubsetGradientMatchesCentralDifferences) {
  // Fixed nodes already displaced (as inside a mesh); only nodes 1, 2, 6 move.
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  const int moving[3] = {1, 2, 6};
  for (int t = 0; t < 50; ++t) {
    const HexPoints X = test::random_valid_hex(rng, 0.1);
    const double size = (X.col(0) - X.col(6)).norm();
    HexPoints x = X;
    for (int i = 0; i < 8; ++i) x.col(i) += 0.05 * size * Vec3(u(rng), u(rng), u(rng));
    const auto ref = make_reference_cell(X);
    const CellEnergy energy(*ref, x, moving, 3);
    HexPoints g;
    ASSERT_LT(energy.energy_and_gradient(x, g), kMaxEnergy);
    EXPECT_NEAR(energy.energy(x), strain_energy(*ref, x), 1e-12 * std::abs(strain_energy(*ref, x)));
    const HexPoints fd = fd_gradient(*ref, x, 1e-5 * size);
    for (int i : {0, 3, 4, 5, 7}) EXPECT_EQ(g.col(i).norm(), 0.0);
    for (int i : moving) EXPECT_LE((g.col(i) - fd.col(i)).norm(), 1e-6 * g.norm());
  }
}

TEST(StrainEnergy, CurvatureAlongADirectionMatchesDifferencesOfTheGradient) {
  // d²U/dα² along v = the central difference of ∇U·v; only nodes 0, 3, 5, 6 move.
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1, 1);
  const int moving[4] = {0, 3, 5, 6};
  int checked = 0;
  for (int t = 0; t < 100; ++t) {
    const HexPoints X = test::random_valid_hex(rng, 0.15);
    const double size = (X.col(0) - X.col(6)).norm();
    HexPoints x = X, v = HexPoints::Zero();
    for (int i = 0; i < 8; ++i) x.col(i) += 0.1 * size * Vec3(u(rng), u(rng), u(rng));
    for (int i : moving) v.col(i) = Vec3(u(rng), u(rng), u(rng));
    const auto ref = make_reference_cell(X);
    ASSERT_TRUE(ref);
    const CellEnergy energy(*ref, x, moving, 4);
    const double h = 1e-5 * size;
    HexPoints g, g_up, g_down;
    GaussState state;
    if (energy.energy_and_gradient(x + h * v, g_up) == kMaxEnergy ||
        energy.energy_and_gradient(x - h * v, g_down) == kMaxEnergy)
      continue;
    ASSERT_LT(energy.energy_and_gradient(x, g, &state), kMaxEnergy);
    const double fd = ((g_up - g_down).cwiseProduct(v)).sum() / (2 * h);
    const double analytic = energy.curvature(state, v);
    EXPECT_NEAR(analytic, fd, 1e-6 * std::abs(fd)) << "case " << t;
    ++checked;
  }
  EXPECT_GT(checked, 80);
}

TEST(StrainEnergy, ZeroForRigidMotionAndUniformScaling) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 100; ++t) {
    const HexPoints X = test::random_valid_hex(rng, 0.2);
    const auto ref = make_reference_cell(X);
    const Mat3 R = rotation(3 * u(rng), Vec3(u(rng), u(rng), u(rng)));
    const double s = std::exp(u(rng));
    const Vec3 shift(u(rng), u(rng), u(rng));
    HexPoints x;
    for (int i = 0; i < 8; ++i) x.col(i) = s * (R * X.col(i)) + shift;
    const double volume = hex_volume(X);
    EXPECT_NEAR(strain_energy(*ref, x), 0.0, 1e-9 * volume);
    EXPECT_NEAR(strain_energy(*ref, X), 0.0, 1e-12 * volume);
    // A shear is not free.
    HexPoints sheared = X;
    for (int i = 0; i < 8; ++i) sheared(0, i) += 0.2 * (X(2, i) - X(2, 0));
    EXPECT_GT(strain_energy(*ref, sheared), 1e-4 * volume);
  }
}

TEST(StrainEnergy, InvalidConfigurationsGetMaxEnergy) {
  const HexPoints X = unit_cube();
  const auto ref = make_reference_cell(X);
  HexPoints x = X;
  x.col(6) = Vec3(-0.4, -0.4, -0.4);  // pushed through the cell: corners invert
  EXPECT_EQ(strain_energy(*ref, x), kMaxEnergy);
  HexPoints mirrored = X;
  mirrored.row(0) *= -1;
  EXPECT_FALSE(make_reference_cell(mirrored).has_value());
}

TEST(StrainEnergy, CornerGuardAgreesWithEachCornerJacobian) {
  // corners_positive evaluates the 8 corners in SIMD lanes with fixed shuffles; compare it with
  // the plain per-corner determinant on hexes distorted enough that about half have a bad corner.
  std::mt19937 rng(7);
  int positive = 0, negative = 0;
  for (int n = 0; n < 4000; ++n) {
    const HexPoints x = test::random_distorted_hex(rng, 0.45);
    bool expected = true;
    for (int c = 0; c < 8; ++c) expected &= corner_jacobian(x, c).determinant() > 0;
    ASSERT_EQ(corners_positive(x), expected) << x;
    (expected ? positive : negative)++;
  }
  EXPECT_GT(positive, 400);
  EXPECT_GT(negative, 400);
}

TEST(FaceChoice, CentreLineSignalPicksTheFacingFaces) {
  const HexPoints a = unit_cube();
  EXPECT_EQ(choose_faces(a, unit_cube(Vec3(1.3, 0.1, 0))).face_a, 1);   // ξ = +1
  EXPECT_EQ(choose_faces(a, unit_cube(Vec3(1.3, 0.1, 0))).face_b, 0);   // ξ = −1
  EXPECT_EQ(choose_faces(a, unit_cube(Vec3(0, -1.2, 0.2))).face_a, 2);  // η = −1
  EXPECT_EQ(choose_faces(a, unit_cube(Vec3(0.1, 0, 1.4))).face_a, 5);   // ζ = +1
  const FacePair p = choose_faces(a, unit_cube(Vec3(1.3, 0.1, 0)));
  EXPECT_EQ(p.choice, FaceChoice::signal);
}

TEST(FaceChoice, CoincidentCentresFallBackToClosestFaceCentres) {
  const HexPoints a = unit_cube();
  const HexPoints b = unit_cube(Vec3(1e-6, 0, 0), rotation(0.3, Vec3(0, 0, 1)));
  const FacePair p = choose_faces(a, b);
  EXPECT_EQ(p.choice, FaceChoice::closest_centres);
  EXPECT_GE(p.face_a, 0);
  EXPECT_GE(p.face_b, 0);
}

// The paper's three examples (Figs. 5–7): nearby, rotated, intersecting.
TEST(MergePair, NearbyCells) {
  const PairMerge m = merge_hex_pair(unit_cube(), unit_cube(Vec3(1.3, 0.05, -0.1)));
  expect_valid_merge(m);
  EXPECT_EQ(m.faces.face_a, 1);
  EXPECT_EQ(m.faces.face_b, 0);
}

TEST(MergePair, RotatedCells) {
  const Mat3 r = rotation(0.5, Vec3(0.2, 0.3, 1));
  expect_valid_merge(merge_hex_pair(unit_cube(), unit_cube(Vec3(1.2, 0.3, 0.1), r)));
}

TEST(MergePair, IntersectingCells) {
  const Mat3 r = rotation(0.3, Vec3(1, 1, 0));
  expect_valid_merge(merge_hex_pair(unit_cube(), unit_cube(Vec3(0.6, 0.2, 0.1), r)));
}

TEST(MergePair, AlignedCubesMergeBackToTheSharedFace) {
  // Two unit cubes 1.2 apart: the merged face sits half-way and both become 1.1-long boxes,
  // whose energy (pure stretch) the CG cannot remove, but the face stays flat and centred.
  const PairMerge m = merge_hex_pair(unit_cube(), unit_cube(Vec3(1.2, 0, 0)));
  expect_valid_merge(m);
  for (const Vec3& p : m.merged_nodes) EXPECT_NEAR(p.x(), 0.6, 1e-6);
}

TEST(MergePair, TwistedPairingsGetMaxEnergy) {
  const PairMerge m = merge_hex_pair(unit_cube(), unit_cube(Vec3(1.1, 0, 0)));
  ASSERT_EQ(m.status, MergeStatus::merged);
  ASSERT_EQ(m.faces.face_a, 1);  // ξ = +1: nodes 1 2 6 5
  ASSERT_EQ(m.faces.face_b, 0);  // ξ = −1: nodes 0 4 7 3
  // Facing nodes 1↔0, 2↔3, 6↔7, 5↔4 are, in face_b's order, the pairing {0, 3, 2, 1}.
  EXPECT_EQ(face_pairings()[m.pairing], (std::array<int, 4>{0, 3, 2, 1}));
  // Only bijections that reverse the face's cycle (q_i = k − i mod 4) can be valid; the other
  // 20 twist the merged face and must be MAX ENERGY.
  for (int p = 0; p < 24; ++p) {
    const auto& q = face_pairings()[p];
    bool reverses_cycle = true;
    for (int i = 0; i < 4; ++i) reverses_cycle &= q[i] == (q[0] - i + 4) % 4;
    if (!reverses_cycle) {
      EXPECT_EQ(m.pairing_energies[p], kMaxEnergy) << "pairing " << p;
    }
  }
}

// Cells a and b with the face nodes merged at the pair means of pairing p (paper eq. 20).
std::pair<HexPoints, HexPoints> merged_at_means(const HexPoints& a, const HexPoints& b,
                                                const FacePair& faces, int p) {
  HexPoints xa = a, xb = b;
  const auto& fa = kHexFaces[faces.face_a];
  const auto& fb = kHexFaces[faces.face_b];
  const auto& q = face_pairings()[p];
  for (int i = 0; i < 4; ++i) xa.col(fa[i]) = xb.col(fb[q[i]]) = 0.5 * (a.col(fa[i]) + b.col(fb[q[i]]));
  return {xa, xb};
}

TEST(MergePair, PairingCornerMaskAgreesWithEachMergedCell) {
  // The 8-lanes-at-once corner test of the 24 pairings against corners_positive on each merged
  // cell, for every face pair of random cells in all three placements.
  std::mt19937 rng(16);
  int valid = 0, checked = 0;
  for (int t = 0; t < 150; ++t) {
    const auto [a, b] = test::random_hex_pair(rng, static_cast<test::Placement>(t % 3));
    for (int fa = 0; fa < 6; ++fa)
      for (int fb = 0; fb < 6; ++fb) {
        const FacePair faces{fa, fb};
        const std::uint32_t mask = pairings_with_positive_corners(a, b, faces);
        for (int p = 0; p < 24; ++p) {
          const auto [xa, xb] = merged_at_means(a, b, faces, p);
          const bool expected = corners_positive(xa) && corners_positive(xb);
          ASSERT_EQ(bool(mask >> p & 1), expected) << "pair " << t << " faces " << fa << fb << " pairing " << p;
          valid += expected, ++checked;
        }
      }
  }
  EXPECT_GT(valid, checked / 50);  // both outcomes are exercised
  EXPECT_LT(valid, checked / 2);
}

TEST(MergePair, PairingEnergiesAreTheMergedCellsEnergies) {
  std::mt19937 rng(17);
  for (int t = 0; t < 150; ++t) {
    const auto [a, b] = test::random_hex_pair(rng, static_cast<test::Placement>(t % 3));
    const PairMerge m = merge_hex_pair(a, b);
    ASSERT_EQ(m.status, MergeStatus::merged);
    const auto ref_a = make_reference_cell(a), ref_b = make_reference_cell(b);
    for (int p = 0; p < 24; ++p) {
      const auto [xa, xb] = merged_at_means(a, b, m.faces, p);
      const double ua = strain_energy(*ref_a, xa), ub = strain_energy(*ref_b, xb);
      if (ua == kMaxEnergy || ub == kMaxEnergy)
        EXPECT_EQ(m.pairing_energies[p], kMaxEnergy) << "pair " << t << " pairing " << p;
      else
        EXPECT_NEAR(m.pairing_energies[p], ua + ub, 1e-12 * (ua + ub)) << "pair " << t << " pairing " << p;
    }
  }
}

TEST(MergePair, RandomPairsAreValidAndCgNeverRaisesTheEnergy) {
  std::mt19937 rng(14);
  for (int t = 0; t < 600; ++t) {
    const auto [a, b] = test::random_hex_pair(rng, static_cast<test::Placement>(t % 3));
    const PairMerge m = merge_hex_pair(a, b);
    expect_valid_merge(m);
    for (std::size_t k = 1; k < m.cg.history.size(); ++k)
      ASSERT_LE(m.cg.history[k], m.cg.history[k - 1]) << "pair " << t << " step " << k;
  }
}

TEST(MergePair, FiniteDifferenceGradientReachesTheSameMinimum) {
  std::mt19937 rng(15);
  MergeOptions fd;
  fd.finite_difference_gradient = true;
  for (int t = 0; t < 30; ++t) {
    const auto [a, b] = test::random_hex_pair(rng, test::Placement::nearby);
    const PairMerge exact = merge_hex_pair(a, b), approx = merge_hex_pair(a, b, fd);
    EXPECT_EQ(exact.pairing, approx.pairing);
    EXPECT_NEAR(exact.cg.history.back(), approx.cg.history.back(),
                1e-6 * exact.cg.history.front());
  }
}

TEST(MergePair, InvalidInputIsReported) {
  HexPoints inverted = unit_cube();
  inverted.row(1) *= -1;
  EXPECT_EQ(merge_hex_pair(inverted, unit_cube(Vec3(1.2, 0, 0))).status, MergeStatus::invalid_input);
}

TEST(OptimiseNodes, NodeSharedByFourCellsReturnsToItsRestPosition) {
  // A 2×2×1 block of unit cubes; its top-centre node (shared by all 4 cells) is displaced.
  // Measured against the undeformed cells, the energy minimum puts it back, which needs the
  // gradient summed over all four cells (paper eq. 41).
  const HexMesh grid = test::grid_mesh(2, 2, 1);
  std::vector<ReferenceCell> references;
  for (std::size_t c = 0; c < grid.hexes.size(); ++c)
    references.push_back(*make_reference_cell(hex_points(grid, c)));
  const int centre_top = 4 + 9;  // (1, 1, 1) in the grid's numbering
  ASSERT_EQ(grid.points[centre_top], Vec3(1, 1, 1));
  std::vector<Vec3> points = grid.points;
  points[centre_top] += Vec3(0.2, -0.15, 0.1);
  const CgResult r = optimise_nodes(points, grid.hexes, references, std::vector<int>{centre_top});
  EXPECT_TRUE(converged(r.status)) << to_string(r.status);
  EXPECT_LT((points[centre_top] - Vec3(1, 1, 1)).norm(), 1e-4);
  EXPECT_LT(r.history.back(), 1e-8 * r.history.front());
  for (std::size_t k = 1; k < r.history.size(); ++k) EXPECT_LE(r.history[k], r.history[k - 1]);
}

TEST(OptimiseNodes, NeverAcceptsAnInvalidStep) {
  // Start next to an inversion: every accepted point must keep all cells valid.
  const HexMesh grid = test::grid_mesh(2, 2, 1);
  std::vector<ReferenceCell> references;
  for (std::size_t c = 0; c < grid.hexes.size(); ++c)
    references.push_back(*make_reference_cell(hex_points(grid, c)));
  std::vector<Vec3> points = grid.points;
  const int centre_top = 13;
  points[centre_top] = Vec3(1.9, 1.0, 1.0);  // nearly on the far edge of two cells
  optimise_nodes(points, grid.hexes, references, std::vector<int>{centre_top});
  HexMesh result{points, grid.hexes};
  EXPECT_EQ(summarize_quality(result).inverted, 0u);
}

TEST(FletcherReeves, NewtonStartMeetsWolfeAtOnceOnAQuadratic) {
  // f = ½ xᵀAx − bᵀx, A SPD: Newton's step along d is the exact line minimiser, so every line
  // search accepts its first trial (evaluations = 1 + iterations) and x reaches A⁻¹b. Without the
  // curvature the search needs more evaluations for the same minimiser.
  std::mt19937 rng(15);
  std::normal_distribution<double> n(0, 1);
  const int size = 12;
  Eigen::MatrixXd B(size, size);
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) B(i, j) = n(rng);
  const Eigen::MatrixXd A = B * B.transpose() + Eigen::MatrixXd::Identity(size, size);
  Eigen::VectorXd b(size);
  for (int i = 0; i < size; ++i) b(i) = n(rng);
  const auto f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g = A * x - b;
    return 0.5 * x.dot(A * x) - b.dot(x);
  };
  const auto curvature = [&](const Eigen::VectorXd& d) { return d.dot(A * d); };
  const Eigen::VectorXd solution = A.ldlt().solve(b);
  CgOptions options;
  options.plateau = 1e-14;

  Eigen::VectorXd x = Eigen::VectorXd::Zero(size);
  const CgResult newton = minimise_fletcher_reeves(f, x, options, curvature);
  EXPECT_TRUE(converged(newton.status)) << to_string(newton.status);
  EXPECT_EQ(newton.evaluations, newton.iterations + 1);
  EXPECT_LE((x - solution).norm(), 1e-5 * solution.norm());

  Eigen::VectorXd y = Eigen::VectorXd::Zero(size);
  const CgResult previous_step = minimise_fletcher_reeves(f, y, options);
  EXPECT_TRUE(converged(previous_step.status)) << to_string(previous_step.status);
  EXPECT_GT(previous_step.evaluations, previous_step.iterations + 1);
  EXPECT_LE((y - solution).norm(), 1e-5 * solution.norm());
}
