// Reading closed input surfaces (STL ascii/binary, OFF, OBJ, PLY) through OpenMesh.
#pragma once

#include "mesher/core/surface_mesh.h"

#include <filesystem>

namespace plaster::io {

/// Reads a triangle or polygon surface. Format by extension (.stl .off .obj .ply, any case).
/// Identical vertices are merged by OpenMesh's readers where the format repeats them (STL).
/// Throws InputError naming the file and the defect: missing, empty, unknown extension,
/// unparsable, no faces, non-finite coordinates.
SurfaceMesh read_surface(const std::filesystem::path& path);

/// Writes a surface; format by extension (.off .stl .obj .ply), atomically.
void write_surface(const std::filesystem::path& path, const SurfaceMesh& mesh);

}  // namespace plaster::io
