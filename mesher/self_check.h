// The mesher's check of its own output before anything is written.
#pragma once

#include "mesher/core/hex_faces.h"
#include "mesher/core/hex_mesh.h"
#include "mesher/core/quality.h"

#include <string>
#include <vector>

namespace plaster::mesher {

struct SelfCheck {
  bool ok = true;
  std::string reason;          ///< the first failed property, when !ok
  std::size_t interior_faces = 0;
  std::vector<FaceUse> boundary;  ///< the boundary face uses, as boundary_faces(mesh) lists them
  double volume = 0;           ///< Σ hex volumes
};

/// Checks: every cell is a hexahedron with 8 distinct nodes; every corner Jacobian determinant is
/// positive and its scaled Jacobian at least kMinCornerScaledJacobian; every face is shared by one hex (boundary) or two (interior), never more, and an
/// interior face's two hexes see it with opposite orientation; the boundary quads form a closed
/// surface (each boundary edge in exactly two boundary quads); every node belongs to a hex.
SelfCheck check_mesh(const HexMesh& mesh);

}  // namespace plaster::mesher
