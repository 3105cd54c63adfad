// Reading closed input surfaces (STL ascii/binary, OFF, OBJ, PLY) with their topology checked.
#pragma once

#include "mesher/core/surface_mesh.h"

#include <filesystem>
#include <string>
#include <vector>

namespace plaster::io {

/// What reading repaired, for the user to see.
struct SurfaceReadReport {
  std::size_t merged_vertices = 0;    ///< exact duplicate vertices merged into one
  std::size_t dropped_degenerate = 0; ///< faces that repeated a vertex (after merging), dropped
  std::size_t dropped_duplicates = 0; ///< faces that repeated another face (either way round), dropped
  std::vector<std::string> warnings;  ///< one line per repair, naming the file
};

/// Reads a triangle or polygon surface as a polygon soup (CGAL's readers; format by extension,
/// any case), merges exactly coincident vertices, drops faces that repeat a vertex when they are
/// few (≤ 1% of the faces) and second copies of a face (CGAL's
/// merge_duplicate_polygons_in_polygon_soup), each with a warning, then checks the topology on
/// the soup, removes triangles of zero area (collinear corners, filling T-junctions) with CGAL's
/// remove_degenerate_faces, and builds the OpenMesh surface.
/// Throws InputError naming the file and the defect: missing, empty, unknown extension,
/// unparsable, no faces, non-finite coordinates, bad vertex ids, a part outside 1e-15 to 1e15
/// across or more than 1e10 of its diagonals from the origin, too many degenerate faces, every
/// face of zero area, non-manifold edges ("N edges shared by more than two faces"), non-manifold
/// vertices, boundary edges ("not closed: N boundary edges in M holes"), inconsistently oriented
/// faces.
/// Several components are accepted; orientation as a whole and self-intersections are the
/// surface preparation's business (front/).
SurfaceMesh read_surface(const std::filesystem::path& path, SurfaceReadReport* report = nullptr);

/// Writes a surface; format by extension (.off .stl .obj .ply), atomically.
void write_surface(const std::filesystem::path& path, const SurfaceMesh& mesh);

}  // namespace plaster::io
