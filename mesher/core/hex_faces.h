// The faces of a hex mesh computed on demand: every use of a face by a hex, and the boundary.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <array>
#include <vector>

namespace plaster {

/// One hex's use of one of its faces.
struct FaceUse {
  std::array<int, 4> key;       ///< the face's node ids sorted: equal for every use of one face
  std::array<int, 4> oriented;  ///< the node ids in the hex's outward order (kHexFaces)
  int hex;                      ///< the hex using the face
  int face;                     ///< which of its faces, 0..5 as in kHexFaces
};

/// All 6·|hexes| face uses sorted by key, so the uses of one face are adjacent (ties by hex).
/// Input: hexes with node ids in range. Output size 6·|hexes|.
std::vector<FaceUse> sorted_face_uses(const HexMesh& mesh);

/// The face uses whose face belongs to exactly one hex: the boundary of a conforming mesh, in
/// sorted_face_uses order.
std::vector<FaceUse> boundary_faces(const HexMesh& mesh);

}  // namespace plaster
