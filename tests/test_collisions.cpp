// Element collisions: none in a conforming grid; a shifted copy and a swallowed hex are found;
// every overlap a brute-force point sampling sees among random hexes is found by the BVH, and
// the same pairs whether the hexes come in one batch or several.
#include "front/collisions.h"
#include "mesher/core/hex_element.h"
#include "tests/support/random_hex.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace plaster;

namespace {
// Appends hex x with its own 8 new nodes.
void add_hex(HexMesh& m, const HexPoints& x) {
  Hex h;
  for (int i = 0; i < 8; ++i) {
    h[i] = static_cast<int>(m.points.size());
    m.points.push_back(x.col(i));
  }
  m.hexes.push_back(h);
}

// `count` random valid hexes (test::random_valid_hex), each with its own nodes, their centres
// scattered uniformly over [0, extent]³.
HexMesh scattered_hexes(unsigned seed, int count, double extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> where(0.0, extent);
  HexMesh m;
  for (int i = 0; i < count; ++i) {
    HexPoints x = test::random_valid_hex(rng, 0.2);
    x.colwise() += Vec3(where(rng), where(rng), where(rng)) - hex_centre(x);
    add_hex(m, x);
  }
  return m;
}

// The pairs as (smaller, larger) hex index.
std::set<std::pair<int, int>> unordered_pairs(const std::vector<front::HexCollision>& found) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& c : found) pairs.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
  return pairs;
}

HexPoints unit_cell(const Vec3& lo, double side) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x.col(i) = lo + side * 0.5 * (kHexNodeLocal[i] + Vec3::Ones());
  return x;
}
}  // namespace

TEST(Collisions, NoneInAConformingGrid) {
  front::CollisionTrees trees;
  EXPECT_TRUE(trees.add_batch(test::grid_mesh(4, 4, 4)).empty());
}

TEST(Collisions, AShiftedCellOverlapsExactlyItsEightNeighbours) {
  HexMesh m = test::grid_mesh(4, 4, 4);
  front::CollisionTrees trees;
  ASSERT_TRUE(trees.add_batch(m).empty());
  const std::size_t first = m.hexes.size();
  add_hex(m, unit_cell(Vec3(0.5, 0.5, 0.5), 1.0));  // [0.5, 1.5]³ straddles cells 0–1 on each axis
  const auto found = trees.add_batch(m);
  std::set<int> hit;
  for (const auto& c : found) {
    EXPECT_EQ(c.a, static_cast<int>(first));
    hit.insert(c.b);
  }
  ASSERT_EQ(hit.size(), 8u);
  for (int c : hit) {
    const Vec3 centre = hex_centre(hex_points(m, c));
    EXPECT_TRUE((centre.array() < 2.0).all()) << c;
  }
}

TEST(Collisions, AHexSwallowedWholeIsFound) {
  HexMesh m = test::grid_mesh(3, 3, 3);
  front::CollisionTrees trees;
  ASSERT_TRUE(trees.add_batch(m).empty());
  add_hex(m, unit_cell(Vec3(1.4, 1.4, 1.4), 0.2));  // inside cell (1, 1, 1), touching none of its faces
  const auto found = trees.add_batch(m);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(hex_centre(hex_points(m, found[0].b)), Vec3(1.5, 1.5, 1.5));
}

TEST(Collisions, FindsEveryOverlapThatPointSamplingSees) {
  const HexMesh m = scattered_hexes(13, 60, 6.0);
  front::CollisionTrees trees;
  const auto found = trees.add_batch(m);
  EXPECT_EQ(trees.hexes(), m.hexes.size());
  const std::set<std::pair<int, int>> pairs = unordered_pairs(found);
  EXPECT_EQ(pairs.size(), found.size()) << "a pair reported twice";
  // Brute force: a grid of interior points of one hex found inside the other.
  std::size_t sampled = 0;
  for (int a = 0; a < 60; ++a)
    for (int b = a + 1; b < 60; ++b) {
      const HexPoints xa = hex_points(m, a), xb = hex_points(m, b);
      bool inside = false;
      for (int i = 0; i < 5 && !inside; ++i)
        for (int j = 0; j < 5 && !inside; ++j)
          for (int k = 0; k < 5 && !inside; ++k) {
            const Vec3 xi(-0.8 + 0.4 * i, -0.8 + 0.4 * j, -0.8 + 0.4 * k);
            const auto local = map_to_local(xb, map_to_global(xa, xi));
            inside = local && (local->array().abs() < 1.0).all();
          }
      if (!inside) continue;
      ++sampled;
      EXPECT_TRUE(pairs.count({a, b})) << a << " " << b;
    }
  EXPECT_GT(sampled, 5u);  // the scatter is dense enough to test something
}

TEST(Collisions, BatchesFindTheSamePairsAsOneTree) {
  const HexMesh all = scattered_hexes(29, 90, 5.0);
  front::CollisionTrees one;
  const auto expected = one.add_batch(all);
  ASSERT_GT(expected.size(), 10u);
  // The same hexes in batches of 40, 1 and 49, the mesh growing as a front's does.
  front::CollisionTrees batches;
  HexMesh growing{all.points, {}};
  std::vector<front::HexCollision> found;
  for (std::size_t end : {40u, 41u, 90u}) {
    growing.hexes.assign(all.hexes.begin(), all.hexes.begin() + static_cast<std::ptrdiff_t>(end));
    const std::size_t first = batches.hexes();
    for (const auto& c : batches.add_batch(growing)) {
      EXPECT_GE(c.a, static_cast<int>(first));  // `a` is from the batch just added
      EXPECT_LT(c.a, static_cast<int>(end));
      found.push_back(c);
    }
    EXPECT_EQ(batches.hexes(), end);
  }
  EXPECT_TRUE(batches.add_batch(growing).empty());  // a batch of no hexes: an empty tree, no pairs
  EXPECT_EQ(batches.hexes(), all.hexes.size());
  // One tree pairs a with a later b; batches pair the newer hex (a) with an older one.
  const std::set<std::pair<int, int>> got = unordered_pairs(found);
  EXPECT_EQ(got.size(), found.size()) << "a pair reported twice";
  EXPECT_EQ(got, unordered_pairs(expected));
}
