// The mesher's self-check accepts a valid mesh and names each kind of broken one.
#include "mesher/self_check.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/hex_faces.h"
#include "tests/support/random_hex.h"

#include <gtest/gtest.h>

using namespace plaster;

TEST(SelfCheck, AcceptsAGridAndCountsItsFaces) {
  const mesher::SelfCheck r = mesher::check_mesh(test::grid_mesh(3, 2, 2));
  EXPECT_TRUE(r.ok) << r.reason;
  // 3×2×2 cells: interior faces 2·2·2 + 3·1·2 + 3·2·1 = 20; boundary 2·(3·2 + 3·2 + 2·2) = 32.
  EXPECT_EQ(r.interior_faces, 20u);
  ASSERT_EQ(r.boundary.size(), 32u);
  EXPECT_NEAR(r.volume, 12.0, 1e-12);
  const std::vector<FaceUse> listed = boundary_faces(test::grid_mesh(3, 2, 2));  // the same list
  ASSERT_EQ(listed.size(), r.boundary.size());
  for (std::size_t i = 0; i < listed.size(); ++i) {
    EXPECT_EQ(r.boundary[i].oriented, listed[i].oriented);
    EXPECT_EQ(r.boundary[i].hex, listed[i].hex);
  }
}

TEST(SelfCheck, NamesTheFirstDefectiveHexOfAMeshCheckedInParallel) {
  // 8000 hexes, checked in parallel blocks: of two inverted hexes the first is named, whichever
  // thread reaches it.
  HexMesh m = test::grid_mesh(20, 20, 20);
  for (std::size_t c : {7000u, 5000u})
    std::swap_ranges(m.hexes[c].begin(), m.hexes[c].begin() + 4, m.hexes[c].begin() + 4);
  const mesher::SelfCheck r = mesher::check_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason.rfind("hex 5000 has a non-positive corner Jacobian", 0), 0u) << r.reason;
  EXPECT_NEAR(mesher::check_mesh(test::grid_mesh(20, 20, 20)).volume, 8000.0, 1e-9);
}

TEST(HexFaces, BoundaryFacesOfAGridLieOnItsBox) {
  const HexMesh m = test::grid_mesh(3, 2, 2);  // the box [0,3]×[0,2]×[0,2]
  const std::vector<FaceUse> boundary = boundary_faces(m);
  ASSERT_EQ(boundary.size(), 32u);
  const Vec3 box(3, 2, 2);
  for (const FaceUse& f : boundary) {
    // Face 2a + s lies on ξ_a = ±1; on the box boundary its four nodes share coordinate a = 0 or max.
    const int a = f.face / 2;
    const double plane = f.face % 2 ? box(a) : 0.0;
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(f.oriented[k], m.hexes[f.hex][kHexFaces[f.face][k]]);
      EXPECT_DOUBLE_EQ(m.points[f.oriented[k]](a), plane);
    }
  }
  EXPECT_EQ(sorted_face_uses(m).size(), 6 * m.hexes.size());
}

TEST(SelfCheck, NamesEachDefect) {
  const auto reason = [](const HexMesh& m) {
    const mesher::SelfCheck r = mesher::check_mesh(m);
    EXPECT_FALSE(r.ok);
    return r.reason;
  };
  HexMesh inverted = test::grid_mesh(2, 1, 1);
  std::swap_ranges(inverted.hexes[1].begin(), inverted.hexes[1].begin() + 4, inverted.hexes[1].begin() + 4);
  EXPECT_NE(reason(inverted).find("non-positive corner Jacobian"), std::string::npos);

  // A cube sheared until its edges meet at 0.3° (scaled Jacobian 1/√(1 + 200²)) is positive but
  // flat: refused as such.
  HexMesh flat = test::grid_mesh(1, 1, 1);
  for (int k : {4, 5, 6, 7}) flat.points[flat.hexes[0][k]].x() += 200;
  EXPECT_NE(reason(flat).find("flat corner"), std::string::npos);
  HexMesh thin = test::grid_mesh(1, 1, 1);  // 0.05 thick: scaled Jacobian 1, an aspect ratio is no defect
  for (int k : {4, 5, 6, 7}) thin.points[thin.hexes[0][k]].z() = 0.05;
  EXPECT_TRUE(mesher::check_mesh(thin).ok);

  EXPECT_EQ(reason(HexMesh{}), "the mesh has no hexes");
  HexMesh orphan = test::grid_mesh(1, 1, 1);
  orphan.points.emplace_back(5, 5, 5);
  EXPECT_NE(reason(orphan).find("node 8 (5, 5, 5) belongs to no hex"), std::string::npos);

  HexMesh doubled = test::grid_mesh(1, 1, 1);
  doubled.hexes.push_back(doubled.hexes[0]);  // two hexes on the same spot
  EXPECT_NE(reason(doubled).find("not seen oppositely"), std::string::npos);

  HexMesh three = test::grid_mesh(2, 1, 1);
  three.hexes.push_back(three.hexes[1]);
  three.hexes.push_back(three.hexes[1]);
  EXPECT_NE(reason(three).find("shared by 3 hexes"), std::string::npos);

  HexMesh repeated = test::grid_mesh(1, 1, 1);
  repeated.hexes[0][7] = repeated.hexes[0][6];
  EXPECT_NE(reason(repeated).find("repeats a node"), std::string::npos);

  HexMesh missing = test::grid_mesh(1, 1, 1);
  missing.hexes[0][0] = 99;
  EXPECT_NE(reason(missing).find("missing node 99"), std::string::npos);

  // Two cubes touching along an edge only: the boundary is not a manifold surface there.
  HexMesh edge = test::grid_mesh(2, 2, 1);
  edge.hexes.erase(edge.hexes.begin() + 1, edge.hexes.begin() + 3);  // keep cells (0,0) and (1,1)
  EXPECT_NE(reason(edge).find("not a closed surface"), std::string::npos);
}
