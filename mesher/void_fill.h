// Void fill: TetGen tetrahedra inside the inner front, each split into 4 hexes conformally.
#pragma once

#include "front/layers.h"
#include "mesher/core/hex_mesh.h"

#include <string>

namespace plaster::mesher {

/// What fill_void produced.
struct VoidFill {
  std::size_t tetrahedra = 0;
  std::size_t hexes = 0;     ///< 4 per tetrahedron, appended to the mesh
  std::size_t voids = 0;     ///< enclosed regions filled (bodies), cavities excluded
  std::string switches;      ///< the TetGen command line used
};

/// Tetrahedralises the region enclosed by `inner` (a closed, outward-oriented, non-self-
/// intersecting patch front over mesh.points) with TetGen's library API: `-pY` so every front
/// triangle stays a tet face, quality bounds q1.3/15 with optimisation O7/7 of dihedrals above 130° (o/130), a volume bound
/// from the front's mean edge length, quiet. Cavity shells (front components of negative volume) get a hole point. Each
/// tet (a,b,c,d) becomes 4 hexes (corner, 3 edge mids, 3 face centres, tet centre); on front
/// triangles the front's own mid and centre nodes are used, so the result conforms to the layers;
/// interior edges and faces get one node each. Appends points and hexes to `mesh`.
/// Throws MeshingFailure naming TetGen's reason (and where, when it says) on failure.
VoidFill fill_void(HexMesh& mesh, const front::Front& inner, const std::string& name);

}  // namespace plaster::mesher
