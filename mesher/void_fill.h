// Void fill: TetGen tetrahedra inside the inner front, each split into 4 hexes conformally.
#pragma once

#include "front/layers.h"
#include "mesher/core/hex_mesh.h"

#include <array>
#include <string>
#include <vector>

namespace plaster::mesher {

/// The quality bounds TetGen refines the core's tetrahedra to (its -q switch).
struct TetQuality {
  double radius_edge = 1.3;  ///< largest circumradius over shortest edge
  double min_dihedral = 15;  ///< smallest dihedral angle, degrees
};

/// What fill_void produced.
struct VoidFill {
  std::size_t tetrahedra = 0;
  std::size_t hexes = 0;     ///< 4 per tetrahedron, appended to the mesh
  std::size_t voids = 0;     ///< enclosed regions filled (bodies), cavities excluded
  std::string switches;      ///< the TetGen command line used
  std::size_t peeled = 0;    ///< tets lying flat on the boundary, left out (no layers only)
  std::size_t steiner_points = 0;  ///< points TetGen added inside the front
  std::size_t steiner_limit = 0;   ///< the most it may add (its -S switch); reached: refinement stopped there
};

/// Tetrahedralises the region enclosed by `inner` (a closed, outward-oriented, non-self-
/// intersecting patch front over mesh.points) with TetGen's library API: `-pY` so every front
/// triangle stays a tet face, `quality` (q1.3/15 by default) with optimisation O7/7 of dihedrals
/// above 130° (o/130), a volume bound from the front's mean edge length, at most kSteinerPerTet ×
/// (the tets of that bound's size the front encloses + its corner nodes) added points (S, see
/// VoidFill::steiner_limit), quiet. Cavity shells (front components of negative volume) get a hole point. Each
/// tet (a,b,c,d) becomes 4 hexes (corner, 3 edge mids, 3 face centres, tet centre); on front
/// triangles the front's own mid and centre nodes are used, so the result conforms to the layers;
/// interior edges and faces get one node each. Appends points and hexes to `mesh`.
/// When `mesh` has no hexes yet (no layers), the front is the mesh's boundary, and tets lying
/// flat on it (two front faces at a non-feature edge with a dihedral above 160°) are left out:
/// the boundary then takes the other diagonal of those two triangles, whose new boundary nodes
/// are interior-numbered, and the front's mid and centre nodes of the two triangles and of their
/// shared edge are left unused (the caller lets the new ones slide and drops the unused ones).
/// Throws MeshingFailure naming TetGen's reason (and where, when it says) on failure.
VoidFill fill_void(HexMesh& mesh, const front::Front& inner, const std::string& name, const TetQuality& quality = {});

/// Added points TetGen may insert per tet of the volume bound's size inside the front and per
/// front corner node. Its refinement need not end (the -q bounds are below the ratio 2 it is
/// proven to end at, and -Y forbids splitting the front): at q1.1/20, on the L-bracket's surface
/// at h 1.5, it was still adding points after 90 s. At q1.3/15 it ended in all 237 runs over the
/// 72 unseen parts (tests/bench/unseen_parts.sh), adding at most 0.32 per tet and node (median
/// 0.11); 2 leaves a margin of 6 and bounds the time a non-ending refinement takes.
inline constexpr double kSteinerPerTet = 2.0;

/// How long TetGen may take (it runs in a child process, see run_tetgen): kTetGenSeconds plus
/// kTetGenSecondsPerPoint per front corner node and per point it may add. Its boundary recovery
/// can loop: on the front of a 500 × 2 bar whose surface kept nearly flat, nearly touching faces
/// (tests/data/tetgen_loop_front.off) it was still flipping after 5 minutes, and after 30 s with
/// its flips bounded (fliplinklevel 1 or 3, flipstarsize 10 to 1000). A sound front takes about
/// 5e-6 s per point of that bound (the flange: 0.11 s for 3711 + 16500), 20 times under it.
inline constexpr double kTetGenSeconds = 60, kTetGenSecondsPerPoint = 1e-4;

/// Interior dihedral angle above which a tet with two faces on a boundary front is left out.
inline constexpr double kFlatDihedral = 160.0;

/// The tets (node ids into `points`) of a tetrahedralisation of the region inside `front` that
/// lie flat on it, one flag per tet: two faces on the front, meeting at a front edge (v, a) that
/// is not a feature, with an interior dihedral there above kFlatDihedral. Without such a tet the
/// boundary takes the other diagonal (b, c) of its two front triangles, within the tet's
/// thickness of the old one; a tet is flagged only when (b, c) is not a front edge already, so
/// the boundary stays a 2-manifold, and the tets each removal uncovers are tested in turn.
std::vector<char> tets_flat_on_front(const std::vector<std::array<int, 4>>& tets, const std::vector<Vec3>& points,
                                     const front::Front& front);

/// With no layers the core meets the surface front, whose mid and centre nodes lie on the curved
/// input. Where the curve is tight for h that can invert a split hex, or flatten one (a corner
/// below the self-check's kMinCornerScaledJacobian: projected mids and centres lined up in one
/// plane of the input with their corner, as on OpenCASCADE's propeller at h 6, scaled Jacobian
/// 1e-16). Puts the front's mid and centre nodes of every such hex among mesh.hexes[first, end)
/// back at their edge midpoint or centroid, where the split of a positive tet is positive,
/// repeating until none is left; returns how many nodes moved.
std::size_t flatten_front_nodes_of_poor_hexes(HexMesh& mesh, const front::Front& front, std::size_t first);

}  // namespace plaster::mesher
