// Reading and writing hexahedral meshes as VTK files (.vtu XML, .vtk legacy) through VTK, and
// writing polygon surfaces as .vtu for viewing.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace plaster::io {

/// A hex mesh as read from a file, with the cells that were not hexahedra counted by VTK type
/// name (e.g. "vtkTetra" → 12) so callers can report them instead of dropping them silently.
struct HexMeshFile {
  HexMesh mesh;
  std::map<std::string, std::size_t> other_cells;
};

/// Reads .vtu (XML) or .vtk (legacy) unstructured grids; VTK_HEXAHEDRON cells are kept, and
/// VTK_VOXEL cells converted to hex node order. Throws InputError naming the file and the defect
/// (missing, empty, unparsable, no hexahedra, node ids out of range, non-finite coordinates).
HexMeshFile read_hex_mesh(const std::filesystem::path& path);

/// A named per-cell or per-node array of doubles for output.
struct NamedArray {
  std::string name;
  std::vector<double> values;
};

/// Writes `mesh`, format by extension, atomically (temporary file, then rename): .vtu (binary,
/// zlib-compressed) and .vtk (legacy binary) with the given cell and point arrays, .exo (Exodus II
/// through VTK: one element block, the cell and point arrays as variables, the boundary faces as
/// side set 1 and the boundary nodes as node set 1, both named "boundary ID: 1"), .msh (Gmsh 4.1 ASCII,
/// 8-node hexahedra) and .inp (Abaqus, C3D8 elements). All use the VTK node order, which is also
/// Gmsh's and Abaqus's for 8-node bricks.
void write_hex_mesh(const std::filesystem::path& path, const HexMesh& mesh,
                    const std::vector<NamedArray>& cell_arrays = {},
                    const std::vector<NamedArray>& point_arrays = {});

/// Throws InputError unless the extension is one write_hex_mesh knows (call before long work).
void check_hex_mesh_extension(const std::filesystem::path& path);

/// Writes triangles and quads (each polygon a list of point ids) as a .vtu, atomically.
void write_polygons_vtu(const std::filesystem::path& path, const std::vector<Vec3>& points,
                        const std::vector<std::vector<int>>& polygons,
                        const std::vector<NamedArray>& cell_arrays = {});

}  // namespace plaster::io
