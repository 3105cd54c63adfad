// Void fill: which tets lie flat on a boundary front and are left out of the split.
#include "mesher/void_fill.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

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
