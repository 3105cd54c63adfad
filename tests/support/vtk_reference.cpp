// Test oracle through VTK (see vtk_reference.h).
#include "tests/support/vtk_reference.h"

#include <vtkCellArray.h>
#include <vtkHexahedron.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <stdexcept>

namespace plaster::test {

namespace {
template <class F>
double with_vtk_hex(const HexPoints& x, F metric) {
  vtkNew<vtkHexahedron> hex;
  for (int i = 0; i < 8; ++i) {
    hex->GetPointIds()->SetId(i, i);
    hex->GetPoints()->SetPoint(i, x(0, i), x(1, i), x(2, i));
  }
  return metric(hex.GetPointer());
}
}  // namespace

double vtk_hex_scaled_jacobian(const HexPoints& x) {
  return with_vtk_hex(x, [](vtkCell* c) { return vtkMeshQuality::HexScaledJacobian(c); });
}

double vtk_hex_condition(const HexPoints& x) {
  return with_vtk_hex(x, [](vtkCell* c) { return vtkMeshQuality::HexCondition(c); });
}

VtkGrid vtk_read_grid(const std::string& path) {
  vtkUnstructuredGrid* grid = nullptr;
  vtkNew<vtkXMLUnstructuredGridReader> xml;
  vtkNew<vtkUnstructuredGridReader> legacy;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".vtu") {
    xml->SetFileName(path.c_str());
    xml->Update();
    grid = xml->GetOutput();
  } else {
    legacy->SetFileName(path.c_str());
    legacy->Update();
    grid = legacy->GetOutput();
  }
  if (!grid) throw std::runtime_error("VTK could not read " + path);
  VtkGrid out;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double p[3];
    grid->GetPoint(i, p);
    out.mesh.points.emplace_back(p[0], p[1], p[2]);
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    if (grid->GetCellType(c) != VTK_HEXAHEDRON) {
      ++out.other_cells;
      continue;
    }
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(c, n, ids);
    Hex h;
    for (int i = 0; i < 8; ++i) h[i] = static_cast<int>(ids[i]);
    out.mesh.hexes.push_back(h);
  }
  return out;
}

void vtk_write_legacy(const std::string& path, const HexMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : mesh.points) points->InsertNextPoint(p.x(), p.y(), p.z());
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  for (const Hex& h : mesh.hexes) {
    vtkIdType ids[8];
    for (int i = 0; i < 8; ++i) ids[i] = h[i];
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  vtkNew<vtkUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  if (!writer->Write()) throw std::runtime_error("VTK could not write " + path);
}

}  // namespace plaster::test

#include <vtkCellData.h>
#include <vtkDataArray.h>

namespace plaster::test {

std::vector<double> vtk_read_cell_array(const std::string& path, const std::string& name) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkDataArray* array = reader->GetOutput()->GetCellData()->GetArray(name.c_str());
  if (!array) throw std::runtime_error(path + " has no cell array " + name);
  std::vector<double> values(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i) values[i] = array->GetTuple1(i);
  return values;
}

}  // namespace plaster::test
