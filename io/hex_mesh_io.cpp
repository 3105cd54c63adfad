// Hex mesh VTK input and output (see hex_mesh_io.h).
#include "io/hex_mesh_io.h"

#include "io/atomic_file.h"
#include "io/file_names.h"
#include "mesher/core/error.h"
#include "mesher/core/hex_faces.h"

#include <fmt/format.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkDoubleArray.h>
#include <vtkExodusIIWriter.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace plaster::io {

namespace {
template <class T>
using Ptr = vtkSmartPointer<T>;

// Collects VTK error and warning messages of one algorithm instead of printing them.
struct VtkMessages {
  std::string text;
  Ptr<vtkCallbackCommand> command = Ptr<vtkCallbackCommand>::New();
  explicit VtkMessages(vtkObject* object) {
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
      auto& t = static_cast<VtkMessages*>(self)->text;
      if (message && t.size() < 2000) t += (t.empty() ? "" : "; ") + std::string(static_cast<char*>(message));
    });
    object->AddObserver(vtkCommand::ErrorEvent, command);
    object->AddObserver(vtkCommand::WarningEvent, command);
  }
};

// Trims VTK's "ERROR: In file, line N\nvtkClass (0x...): " prefix to the message itself.
std::string first_vtk_message(const std::string& text) {
  const auto colon = text.find("): ");
  std::string m = colon == std::string::npos ? text : text.substr(colon + 3);
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  const auto newline = m.find('\n');
  return newline == std::string::npos ? m : m.substr(0, newline);
}

// VTK's legacy reader allocates what POINTS and CELLS declare and trusts them: refuse counts that
// are not whole numbers (VTK 9.1 crashes on "CELLS 2 0.38", a fuzzer finding), a cell list too
// short for its cells (each takes ≥ 2 entries), or counts the file cannot hold (an ASCII point
// takes ≥ 6 bytes, a cell-list entry ≥ 2).
void check_legacy_counts(const std::filesystem::path& path) {
  const auto size = static_cast<double>(std::filesystem::file_size(path));
  const auto whole = [](const std::string& token, double& value) {
    if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos) return false;
    value = std::stod(token);
    return true;
  };
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword, first, second;
    words >> keyword >> first >> second;
    double a = 0, b = 0;
    if (keyword == "POINTS" && (!whole(first, a) || 6 * a > size))
      throw InputError(fmt::format("{}: bad point count '{}' (not a whole number, or more than the file's {} "
                                   "bytes can hold)", path.string(), first, size));
    if (keyword == "CELLS" && (!whole(first, a) || !whole(second, b) || b < 2 * a || 2 * b > size))
      throw InputError(fmt::format("{}: bad cell list size '{} {}' (not whole numbers, too short for its "
                                   "cells, or more than the file's {} bytes can hold)",
                                   path.string(), first, second, size));
  }
}

Ptr<vtkUnstructuredGrid> read_grid(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  Ptr<vtkUnstructuredGrid> grid;
  std::string messages;
  if (ext == ".vtu") {
    auto reader = Ptr<vtkXMLUnstructuredGridReader>::New();
    VtkMessages capture(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    grid = reader->GetOutput();
    messages = capture.text;
    if (reader->GetErrorCode() != 0 && messages.empty()) messages = "unreadable XML";
  } else if (ext == ".vtk") {
    auto reader = Ptr<vtkUnstructuredGridReader>::New();
    VtkMessages capture(reader);
    reader->SetFileName(path.c_str());
    check_legacy_counts(path);
    if (!reader->IsFileUnstructuredGrid()) {
      throw InputError(fmt::format("{}: not a legacy VTK unstructured grid", path.string()));
    }
    reader->Update();
    grid = reader->GetOutput();
    messages = capture.text;
  } else {
    throw InputError(fmt::format("{}: unsupported mesh format '{}' (use .vtu or .vtk)",
                                 path.string(), path.extension().string()));
  }
  if (!messages.empty() || !grid)
    throw InputError(fmt::format("{}: cannot read: {}", path.string(),
                                 first_vtk_message(messages)));
  return grid;
}
}  // namespace

HexMeshFile read_hex_mesh(const std::filesystem::path& path) {
  check_input_file(path);

  Ptr<vtkUnstructuredGrid> grid;
  try {
    grid = read_grid(path);
  } catch (const std::bad_alloc&) {
    throw InputError(fmt::format("{}: cannot read: it declares more data than fits in memory", path.string()));
  }
  HexMeshFile out;
  const vtkIdType n_points = grid->GetNumberOfPoints();
  out.mesh.points.resize(n_points);
  for (vtkIdType i = 0; i < n_points; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(fmt::format("{}: point {} has a non-finite coordinate", path.string(), i));
    out.mesh.points[i] = Vec3(p[0], p[1], p[2]);
  }
  // VTK_VOXEL orders its nodes lexicographically; this is the VTK hexahedron order of them.
  static constexpr std::array<int, 8> kVoxelToHex = {0, 1, 3, 2, 4, 5, 7, 6};
  const vtkIdType n_cells = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < n_cells; ++c) {
    const int type = grid->GetCellType(c);
    if (type != VTK_HEXAHEDRON && type != VTK_VOXEL) {
      ++out.other_cells[vtkCellTypes::GetClassNameFromTypeId(type)];
      continue;
    }
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, n, ids);
    if (n != 8) throw InputError(fmt::format("{}: hexahedron {} has {} nodes", path.string(), c, n));
    Hex hex;
    for (int i = 0; i < 8; ++i) {
      const vtkIdType id = ids[type == VTK_VOXEL ? kVoxelToHex[i] : i];
      if (id < 0 || id >= n_points)
        throw InputError(fmt::format("{}: cell {} refers to missing point {}", path.string(), c, id));
      hex[i] = static_cast<int>(id);
    }
    out.mesh.hexes.push_back(hex);
  }
  if (out.mesh.hexes.empty())
    throw InputError(fmt::format("{}: no hexahedra ({} cells of other types)", path.string(),
                                 n_cells));
  return out;
}

namespace {
Ptr<vtkDoubleArray> to_vtk_array(const NamedArray& a, std::size_t expected, const char* what) {
  if (a.values.size() != expected)
    throw std::invalid_argument(fmt::format("{} array '{}' has {} values for {} {}", what, a.name,
                                            a.values.size(), expected, what));
  auto array = Ptr<vtkDoubleArray>::New();
  array->SetName(a.name.c_str());
  array->SetNumberOfValues(static_cast<vtkIdType>(a.values.size()));
  for (std::size_t i = 0; i < a.values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), a.values[i]);
  return array;
}

Ptr<vtkUnstructuredGrid> to_vtk_grid(const HexMesh& mesh, const std::vector<NamedArray>& cell_arrays,
                                     const std::vector<NamedArray>& point_arrays) {
  auto points = Ptr<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());

  auto offsets = Ptr<vtkIdTypeArray>::New();
  auto connectivity = Ptr<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.hexes.size() + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(8 * mesh.hexes.size()));
  for (std::size_t c = 0; c <= mesh.hexes.size(); ++c) offsets->SetValue(c, 8 * c);
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c)
    for (int i = 0; i < 8; ++i) connectivity->SetValue(8 * c + i, mesh.hexes[c][i]);
  auto cells = Ptr<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);

  auto grid = Ptr<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_HEXAHEDRON, cells);
  for (const NamedArray& a : cell_arrays)
    grid->GetCellData()->AddArray(to_vtk_array(a, mesh.hexes.size(), "cell"));
  for (const NamedArray& a : point_arrays)
    grid->GetPointData()->AddArray(to_vtk_array(a, mesh.points.size(), "point"));
  return grid;
}
}  // namespace

namespace {
// VTK 9.1's Exodus writer allocates its node and element id maps (when it writes sets) and never
// frees them (LeakSanitizer: 0.7 MB per 10k hexes); this subclass frees them.
class ExodusWriter : public vtkExodusIIWriter {
 public:
  static ExodusWriter* New();
  vtkTypeMacro(ExodusWriter, vtkExodusIIWriter);

 protected:
  ExodusWriter() = default;
  ~ExodusWriter() override {
    delete LocalNodeIdMap;
    delete LocalElementIdMap;
    LocalNodeIdMap = LocalElementIdMap = nullptr;
  }
};
vtkStandardNewMacro(ExodusWriter);

// Gmsh 4.1 ASCII: one volume entity holding all nodes and all hexahedra (element type 5).
void write_gmsh(std::ostream& out, const HexMesh& mesh) {
  out.precision(17);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$Entities\n0 0 0 1\n1 0 0 0 0 0 0 0 0\n$EndEntities\n";
  const std::size_t n = mesh.points.size(), e = mesh.hexes.size();
  out << "$Nodes\n1 " << n << " 1 " << n << "\n3 1 0 " << n << "\n";
  for (std::size_t i = 1; i <= n; ++i) out << i << "\n";
  for (const Vec3& p : mesh.points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  out << "$EndNodes\n$Elements\n1 " << e << " 1 " << e << "\n3 1 5 " << e << "\n";
  for (std::size_t c = 0; c < e; ++c) {
    out << c + 1;
    for (int v : mesh.hexes[c]) out << " " << v + 1;
    out << "\n";
  }
  out << "$EndElements\n";
}

// Abaqus input: nodes and C3D8 elements, 1-based ids.
void write_abaqus(std::ostream& out, const HexMesh& mesh) {
  out.precision(17);
  out << "*HEADING\nplaster all-hex mesh\n*NODE\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    out << i + 1 << ", " << mesh.points[i].x() << ", " << mesh.points[i].y() << ", " << mesh.points[i].z() << "\n";
  out << "*ELEMENT, TYPE=C3D8, ELSET=PLASTER\n";
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    out << c + 1;
    for (int v : mesh.hexes[c]) out << ", " << v + 1;
    out << "\n";
  }
}

// Exodus II input for VTK's writer: the grid as one element block plus the boundary as side set 1
// (every boundary face as element + side) and node set 1 (every boundary node), in the
// multiblock layout vtkExodusIIReader produces and vtkExodusIIWriter turns back into sets:
// "Side Sets"/"Node Sets" children named "… ID: n", elements and nodes named by 1-based global ids.
Ptr<vtkMultiBlockDataSet> exodus_blocks(const HexMesh& mesh, Ptr<vtkUnstructuredGrid> grid) {
  const auto global_ids = [](std::size_t n) {
    auto ids = Ptr<vtkIdTypeArray>::New();
    ids->SetNumberOfValues(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) ids->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i + 1));
    return ids;
  };
  auto element_ids = global_ids(mesh.hexes.size()), node_ids = global_ids(mesh.points.size());
  element_ids->SetName("GlobalElementId");
  node_ids->SetName("GlobalNodeId");
  grid->GetCellData()->SetGlobalIds(element_ids);
  grid->GetPointData()->SetGlobalIds(node_ids);

  const std::vector<FaceUse> boundary = boundary_faces(mesh);
  auto sides = Ptr<vtkUnstructuredGrid>::New();
  sides->SetPoints(grid->GetPoints());
  auto source_element = Ptr<vtkIdTypeArray>::New(), source_side_ids = Ptr<vtkIdTypeArray>::New();
  auto source_side = Ptr<vtkIntArray>::New();
  source_element->SetName("SourceElementId");  // 0-based hex index
  source_side->SetName("SourceElementSide");   // VTK hex face index, which kHexFaces follows
  sides->Allocate(static_cast<vtkIdType>(boundary.size()));
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (const FaceUse& f : boundary) {
    const vtkIdType quad[4] = {f.oriented[0], f.oriented[1], f.oriented[2], f.oriented[3]};
    sides->InsertNextCell(VTK_QUAD, 4, quad);
    source_element->InsertNextValue(f.hex);
    source_side->InsertNextValue(f.face);
    for (int v : f.oriented) on_boundary[v] = 1;
  }
  sides->GetCellData()->AddArray(source_element);
  sides->GetCellData()->AddArray(source_side);

  auto nodes = Ptr<vtkUnstructuredGrid>::New();
  nodes->SetPoints(grid->GetPoints());
  nodes->GetPointData()->AddArray(node_ids);
  for (std::size_t v = 0; v < on_boundary.size(); ++v)
    if (on_boundary[v]) {
      const vtkIdType id = static_cast<vtkIdType>(v);
      nodes->InsertNextCell(VTK_VERTEX, 1, &id);
    }

  const auto named = [](vtkMultiBlockDataSet* parent, unsigned index, vtkDataObject* child, const char* name) {
    parent->SetBlock(index, child);
    parent->GetMetaData(index)->Set(vtkCompositeDataSet::NAME(), name);
  };
  auto elements = Ptr<vtkMultiBlockDataSet>::New(), side_sets = Ptr<vtkMultiBlockDataSet>::New(),
       node_sets = Ptr<vtkMultiBlockDataSet>::New(), root = Ptr<vtkMultiBlockDataSet>::New();
  named(elements, 0, grid, "hexahedra");
  named(side_sets, 0, sides, "boundary ID: 1");
  named(node_sets, 0, nodes, "boundary ID: 1");
  named(root, 0, elements, "Element Blocks");
  named(root, 1, side_sets, "Side Sets");
  named(root, 2, node_sets, "Node Sets");
  return root;
}

// VTK's XML and legacy writers fill a string that is then written through a checked stream: on
// a full disk VTK 9.1's XML writer frees its position arrays twice and aborts. Exodus goes
// through netCDF, which needs a file name (and fails cleanly).
void write_grid(const std::filesystem::path& path, vtkDataObject* grid) {
  const std::string ext = lower_extension(path);
  int ok = 0;
  std::string messages;
  // One VTK writer per format; `configure` sets its destination and format-specific options.
  const auto run = [&](auto writer, const auto& configure) {
    VtkMessages capture(writer);
    writer->SetInputData(grid);
    configure(*writer);
    ok = writer->Write();
    messages = capture.text;
  };
  const auto check = [&] {
    if (!ok || !messages.empty())
      throw OutputError(fmt::format("cannot write {}: {}", path.string(), first_vtk_message(messages)));
  };
  if (ext == ".vtu") {
    auto writer = Ptr<vtkXMLUnstructuredGridWriter>::New();
    run(writer, [](vtkXMLUnstructuredGridWriter& w) {
      w.WriteToOutputStringOn();
      // Raw binary after the XML (ParaView's own choice) rather than base64 inside it, and the
      // fastest zlib level: coordinates compress little at any level, so on the flange's 124k
      // hexes this wrote 8.4 MB in 0.27 s instead of 11.0 MB in 0.45 s.
      w.SetDataModeToAppended();
      w.EncodeAppendedDataOff();
      w.SetCompressorTypeToZLib();
      w.SetCompressionLevel(1);
    });
    check();
    const std::string text = writer->GetOutputString();
    write_stream_atomically(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
  } else if (ext == ".vtk") {
    auto writer = Ptr<vtkUnstructuredGridWriter>::New();
    run(writer, [](vtkUnstructuredGridWriter& w) {
      w.WriteToOutputStringOn();
      w.SetFileTypeToBinary();
    });
    check();
    write_stream_atomically(path, [&](std::ostream& out) {
      out.write(writer->GetOutputString(), static_cast<std::streamsize>(writer->GetOutputStringLength()));
    });
  } else {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
      run(Ptr<ExodusWriter>::New(), [&](vtkExodusIIWriter& w) {
        w.SetFileName(tmp.c_str());
        w.WriteAllTimeStepsOff();
      });
      check();
    });
  }
}
}  // namespace

void write_hex_mesh(const std::filesystem::path& path, const HexMesh& mesh,
                    const std::vector<NamedArray>& cell_arrays,
                    const std::vector<NamedArray>& point_arrays) {
  const std::string ext = lower_extension(path);
  if (ext == ".msh" || ext == ".inp") {
    write_stream_atomically(path, [&](std::ostream& out) { (ext == ".msh" ? write_gmsh : write_abaqus)(out, mesh); });
    return;
  }
  check_hex_mesh_extension(path);
  auto grid = to_vtk_grid(mesh, cell_arrays, point_arrays);
  if (ext == ".exo")
    write_grid(path, exodus_blocks(mesh, grid));
  else
    write_grid(path, grid);
}

void check_hex_mesh_extension(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".vtu" && ext != ".vtk" && ext != ".exo" && ext != ".msh" && ext != ".inp")
    throw InputError(fmt::format("{}: unsupported output format '{}' (use .vtu .vtk .exo .msh .inp)",
                                 path.string(), path.extension().string()));
}

void write_polygons_vtu(const std::filesystem::path& path, const std::vector<Vec3>& points,
                        const std::vector<std::vector<int>>& polygons,
                        const std::vector<NamedArray>& cell_arrays) {
  auto vtk_points = Ptr<vtkPoints>::New();
  vtk_points->SetDataTypeToDouble();
  for (const Vec3& p : points) vtk_points->InsertNextPoint(p.data());
  auto grid = Ptr<vtkUnstructuredGrid>::New();
  grid->SetPoints(vtk_points);
  std::vector<vtkIdType> ids;
  for (const auto& polygon : polygons) {
    ids.assign(polygon.begin(), polygon.end());
    const int type = polygon.size() == 3 ? VTK_TRIANGLE : polygon.size() == 4 ? VTK_QUAD : VTK_POLYGON;
    grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  }
  for (const NamedArray& a : cell_arrays)
    grid->GetCellData()->AddArray(to_vtk_array(a, polygons.size(), "cell"));
  if (lower_extension(path) != ".vtu")
    throw InputError(fmt::format("{}: surfaces are written as .vtu here", path.string()));
  write_grid(path, grid);
}

}  // namespace plaster::io
