// The plastering front's starting quads: every triangle split into 3 quads, patches remembered.
#pragma once

#include "mesher/core/hex_mesh.h"
#include "mesher/core/surface_mesh.h"

#include <array>
#include <vector>

namespace plaster::front {

/// Quads with the patch structure of their triangles. Quad 3t + k is the quad of triangle t at
/// its corner k: (corner k, mid of edge k→k+1, centre, mid of edge k−1→k), oriented like the
/// triangle (right-hand normal out of the solid).
struct QuadFront {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> quads;
  std::vector<std::array<int, 3>> patch_corners;  ///< per triangle: its corner nodes
  std::vector<std::array<int, 3>> patch_mids;     ///< per triangle: mid node of edge k→k+1
  std::vector<int> patch_centres;                 ///< per triangle: its centre node
};

/// Splits each triangle through its edge midpoints and centroid. Corner nodes keep the surface's
/// vertex ids (0 … n_vertices−1), then one mid node per edge, then one centre per triangle; a
/// mid node is shared by the two triangles of its edge, so the quads are conforming.
/// Throws std::invalid_argument if a face is not a triangle.
QuadFront split_into_quads(const SurfaceMesh& triangles);

/// The quads as an OpenMesh polygon surface (for writing).
SurfaceMesh quad_surface(const QuadFront& front);

}  // namespace plaster::front
