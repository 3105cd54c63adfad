// Test oracle: VTK's own quality filter (Verdict) and readers, independent of plaster's code.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <string>
#include <vector>

namespace plaster::test {

/// vtkMeshQuality::HexScaledJacobian of one hex.
double vtk_hex_scaled_jacobian(const HexPoints& x);

/// vtkMeshQuality::HexCondition of one hex.
double vtk_hex_condition(const HexPoints& x);

/// A hex mesh read with VTK readers directly (no plaster IO): points, hex cells, other cells.
struct VtkGrid {
  HexMesh mesh;
  std::size_t other_cells = 0;
};
VtkGrid vtk_read_grid(const std::string& path);

/// Writes a mesh as legacy ASCII .vtk with VTK's writer directly (no plaster IO).
void vtk_write_legacy(const std::string& path, const HexMesh& mesh);

}  // namespace plaster::test

namespace plaster::test {

/// The named cell-data array of a .vtu file, read with VTK's XML reader directly.
std::vector<double> vtk_read_cell_array(const std::string& path, const std::string& name);

}  // namespace plaster::test
