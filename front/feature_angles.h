// The sharpest angles and narrowest corners of a surface's feature curves: the best minimum scaled Jacobian a hex mesh that follows them can have.
#pragma once

#include "front/feature_curves.h"
#include "front/prepare_surface.h"
#include "mesher/core/hex_mesh.h"
#include "mesher/core/surface_mesh.h"

#include <vector>

namespace plaster::front {

/// A feature edge's or corner's angle (degrees) and where it is.
struct FeatureAngle {
  double degrees = 360;  ///< 360: none
  Vec3 at = Vec3::Zero();
};

/// A vertex and the largest scaled Jacobian a hex corner there can have (corner_cone_ceiling).
struct ConeCeiling {
  double scaled_jacobian = 1;  ///< 1: none below
  Vec3 at = Vec3::Zero();
};

/// The largest scaled Jacobian of a hex corner at vertex v of a closed, outward-oriented triangle
/// surface, its three edges leading into the solid: the largest det[u₁ u₂ u₃] of unit vectors in
/// the cone of v's triangles, where v is convex (each neighbour behind each of v's triangles'
/// planes; then the solid near v is that cone) — found by block ascent (each uᵢ in turn the
/// cone's unit vector furthest along the cross product of the other two) from the best triple
/// of v's edges. 1 where v is not convex. A cone's point is the case the angles miss: a pencil's
/// point of three faces of 26.7°, 32.1° and 35.0° allows 0.231, not sin 26.7° = 0.449.
double corner_cone_ceiling(const SurfaceMesh& triangles, SurfaceMesh::VertexHandle v);

/// The sharpest convex feature edge and feature corner of a closed, outward-oriented triangle
/// surface whose sharp edges are flagged in `feature_edge` (per edge): `edge`, the smallest
/// interior angle between the two faces of a convex feature edge (180° less OpenMesh's dihedral
/// angle; at the edge's midpoint), and `corner`, the smallest angle at a vertex between two
/// feature edges that follow each other around it (the sum of its triangles' angles between
/// them; at the vertex). Concave edges and corners (over 180°) allow any quality. `cone`: the
/// lowest corner_cone_ceiling of the vertices where feature curves end, meet or turn by more
/// than 5° (those a mesh keeps as nodes where they are).
struct SharpestFeatures {
  FeatureAngle edge, corner;
  ConeCeiling cone;
};
SharpestFeatures sharpest_features(const SurfaceMesh& triangles, const std::vector<char>& feature_edge);

/// sharpest_features of a prepared surface's sharp edges that lie along the input's feature
/// curves `curves` (their midpoint within kOnCurve h): those a mesh follows, its nodes sliding
/// along the curves (slide_on_input) — not the curves of strips treated as smooth, nor edges the
/// remesher laid across such a strip, though they may be as sharp.
/// With `smoothed_near`, sharp edges whose midpoint is within h/2 of one of those points do not
/// count either (PreparedSurface::short_curve_points: what a mesh with the short curves treated
/// as smooth would no longer follow).
SharpestFeatures sharpest_followed_features(const PreparedSurface& surface, const FeatureCurves& curves,
                                            const std::vector<Vec3>& smoothed_near = {});

/// The largest minimum scaled Jacobian a hex mesh whose boundary follows those features can have:
/// the lowest of sin of the sharper angle (1 from 90° up) and the cone's ceiling. At a corner of
/// angle α between two feature curves some boundary quad has both curves as edges, so some hex
/// corner has two edges at α or less and a scaled Jacobian of at most sin α; at a convex edge of
/// angle β every edge of a hex corner there lies in the wedge, so some corner has an edge along a
/// face and one inside the wedge, at most β from that face's plane: at most sin β; at a convex
/// vertex the mesh keeps as a node, some hex has a corner there, its edges in the vertex's cone.
double scaled_jacobian_ceiling(const SharpestFeatures& sharpest);

}  // namespace plaster::front
