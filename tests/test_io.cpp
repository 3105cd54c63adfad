// IO: hex mesh VTU/VTK round trips, atomic writes, every surface format, and read errors.
#include "io/hex_mesh_io.h"
#include "io/surface_io.h"
#include "mesher/core/error.h"
#include "mesher/core/quality.h"
#include "tests/support/random_hex.h"
#include "tests/support/run_command.h"
#include "tests/support/thrown.h"
#include "tests/support/vtk_reference.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>

using namespace plaster;
namespace fs = std::filesystem;

namespace {
void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

HexMesh jittered_grid() {
  HexMesh m = test::grid_mesh(3, 3, 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (Vec3& p : m.points) p += Vec3(u(rng), u(rng), u(rng));
  return m;
}

// Euler characteristic V − E + F of a surface; 2 − 2g for one closed orientable component.
long euler_characteristic(const SurfaceMesh& m) {
  return static_cast<long>(m.n_vertices()) - static_cast<long>(m.n_edges()) +
         static_cast<long>(m.n_faces());
}

// The message of the InputError that `read` throws, or "no InputError".
bool is_closed(const SurfaceMesh& m) {
  for (auto h : m.halfedges())
    if (m.is_boundary(h)) return false;
  return true;
}
}  // namespace

TEST(HexMeshIo, VtuRoundTripKeepsPointsCellsAndArrays) {
  const HexMesh m = jittered_grid();
  const auto q = hex_quality_arrays(m);
  const fs::path path = test::scratch("grid.vtu");
  io::write_hex_mesh(path, m, {{"scaled_jacobian", q.scaled_jacobian}, {"condition", q.condition}});
  // Read back through VTK directly and through plaster's reader.
  for (const HexMesh& back : {test::vtk_read_grid(path).mesh, io::read_hex_mesh(path).mesh}) {
    ASSERT_EQ(back.points.size(), m.points.size());
    ASSERT_EQ(back.hexes, m.hexes);
    for (std::size_t i = 0; i < m.points.size(); ++i) EXPECT_EQ(back.points[i], m.points[i]);
  }
  EXPECT_EQ(test::vtk_read_cell_array(path, "scaled_jacobian"), q.scaled_jacobian);
  EXPECT_EQ(test::vtk_read_cell_array(path, "condition"), q.condition);
}

TEST(HexMeshIo, LegacyVtkRoundTrip) {
  const HexMesh m = jittered_grid();
  const fs::path path = test::scratch("grid.vtk");
  io::write_hex_mesh(path, m);
  const HexMesh back = test::vtk_read_grid(path).mesh;
  EXPECT_EQ(back.hexes, m.hexes);
  for (std::size_t i = 0; i < m.points.size(); ++i) EXPECT_EQ(back.points[i], m.points[i]);
}

TEST(HexMeshIo, FailedWriteLeavesNoFileAndKeepsTheOldOne) {
  const HexMesh m = jittered_grid();
  const fs::path path = test::scratch("kept.vtu");
  io::write_hex_mesh(path, m);
  const auto size_before = fs::file_size(path);
  // A cell array of the wrong length makes the write fail before anything reaches `path`.
  EXPECT_THROW(io::write_hex_mesh(path, m, {{"bad", {1.0, 2.0}}}), std::exception);
  EXPECT_EQ(fs::file_size(path), size_before);
  const fs::path fresh = test::scratch("never.vtu");
  EXPECT_THROW(io::write_hex_mesh(fresh, m, {{"bad", {1.0}}}), std::exception);
  EXPECT_FALSE(fs::exists(fresh));
  for (const auto& entry : fs::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  EXPECT_THROW(io::write_hex_mesh(test::scratch("no/such/dir/x.vtu"), m), OutputError);
}

TEST(HexMeshIo, OtherCellTypesAreCountedNotDropped) {
  const fs::path path = test::scratch("mixed.vtk");
  write_text(path,
             "# vtk DataFile Version 2.0\nmixed\nASCII\nDATASET UNSTRUCTURED_GRID\n"
             "POINTS 9 double\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0\n"
             "CELLS 2 14\n8 0 1 2 3 4 5 6 7\n4 1 8 2 5\nCELL_TYPES 2\n12\n10\n");
  const io::HexMeshFile f = io::read_hex_mesh(path);
  EXPECT_EQ(f.mesh.hexes.size(), 1u);
  ASSERT_EQ(f.other_cells.size(), 1u);
  EXPECT_EQ(f.other_cells.begin()->first, "vtkTetra");
  EXPECT_EQ(f.other_cells.begin()->second, 1u);
}

TEST(HexMeshIo, ReadErrorsNameTheDefect) {
  const auto message = [](const fs::path& p) {
    return test::thrown_message<InputError>([&] { io::read_hex_mesh(p); });
  };
  EXPECT_NE(message(test::scratch("missing.vtu")).find("no such file"), std::string::npos);
  write_text(test::scratch("empty.vtu"), "");
  EXPECT_NE(message(test::scratch("empty.vtu")).find("empty file"), std::string::npos);
  write_text(test::scratch("garbage.vtu"), "this is not XML at all\n");
  EXPECT_NE(message(test::scratch("garbage.vtu")).find("cannot read"), std::string::npos);
  write_text(test::scratch("garbage.vtk"), "# vtk DataFile Version 2.0\nnope\n");
  EXPECT_NE(message(test::scratch("garbage.vtk")).find("garbage.vtk"), std::string::npos);
  write_text(test::scratch("mesh.xyz"), "1 2 3\n");
  EXPECT_NE(message(test::scratch("mesh.xyz")).find("unsupported mesh format"), std::string::npos);
  const fs::path tets = test::scratch("tets.vtk");
  write_text(tets, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                   "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
                   "CELL_TYPES 1\n10\n");
  EXPECT_NE(message(tets).find("no hexahedra"), std::string::npos);
  const fs::path bad_id = test::scratch("bad_id.vtk");
  write_text(bad_id, "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                     "POINTS 2 double\n0 0 0 1 0 0\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\n"
                     "CELL_TYPES 1\n12\n");
  EXPECT_NE(message(bad_id).find("bad_id.vtk"), std::string::npos);
}

struct SurfaceCase {
  std::string file;
  long euler;
  bool quads;
};

class SurfaceFormats : public ::testing::TestWithParam<SurfaceCase> {};

TEST_P(SurfaceFormats, ReadsAClosedSurfaceOfTheRightTopology) {
  const SurfaceCase& c = GetParam();
  const SurfaceMesh m = io::read_surface(test::source(c.file));
  EXPECT_GT(m.n_faces(), 100u);
  EXPECT_TRUE(is_closed(m)) << c.file;
  EXPECT_EQ(euler_characteristic(m), c.euler) << c.file;
  for (auto f : m.faces()) ASSERT_EQ(m.valence(f), c.quads ? 4u : 3u);
}

INSTANTIATE_TEST_SUITE_P(
    ModelsAndData, SurfaceFormats,
    ::testing::Values(SurfaceCase{"models/cube.stl", 2, false},
                      SurfaceCase{"tests/data/cube_binary.stl", 2, false},
                      SurfaceCase{"models/cube.off", 2, false},
                      SurfaceCase{"models/cube_quads.off", 2, true},
                      SurfaceCase{"models/torus.off", 0, false},
                      SurfaceCase{"models/torus.stl", 0, false},
                      SurfaceCase{"tests/data/sphere.obj", 2, false},
                      SurfaceCase{"tests/data/sphere.ply", 2, false}),
    [](const auto& info) {
      std::string name = std::filesystem::path(info.param.file).filename().string();
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(SurfaceIo, AsciiAndBinaryStlOfTheSameModelAgree) {
  const SurfaceMesh ascii = io::read_surface(test::source("models/cube.stl"));
  const SurfaceMesh binary = io::read_surface(test::source("tests/data/cube_binary.stl"));
  EXPECT_EQ(ascii.n_faces(), binary.n_faces());
  EXPECT_EQ(ascii.n_vertices(), binary.n_vertices());
}

TEST(SurfaceIo, UpperCaseExtensionIsAccepted) {
  const fs::path upper = test::scratch("CUBE.STL");
  fs::copy_file(test::source("models/cube.stl"), upper, fs::copy_options::overwrite_existing);
  EXPECT_GT(io::read_surface(upper).n_faces(), 100u);
}

TEST(SurfaceIo, WriteThenReadKeepsTheSurface) {
  const SurfaceMesh m = io::read_surface(test::source("models/torus.off"));
  for (const char* name : {"t.off", "t.obj", "t.ply", "t.stl"}) {
    io::write_surface(test::scratch(name), m);
    const SurfaceMesh back = io::read_surface(test::scratch(name));
    EXPECT_EQ(back.n_faces(), m.n_faces()) << name;
    EXPECT_EQ(back.n_vertices(), m.n_vertices()) << name;
    if (std::string(name) == "t.stl") {  // binary: an 80-byte header, the count, 50 bytes a triangle
      EXPECT_EQ(fs::file_size(test::scratch(name)), 84 + 50 * back.n_faces());
    }
  }
}

TEST(SurfaceIo, WriteThenReadKeepsEveryDigitOfAPartFarFromTheOrigin) {
  // A part placed in plant coordinates: a float (7 digits) at 3e6 is 0.25 off, a whole edge of a
  // fine mesh. STL stores floats by its format; the others keep the doubles as they are.
  SurfaceMesh m = io::read_surface(test::source("models/torus.off"));
  for (auto v : m.vertices()) m.set_point(v, m.point(v) * (1 + 1e-7) + OpenMesh::Vec3d(1e6, 2e6, -3e6));
  for (const char* name : {"far.off", "far.obj", "far.ply"}) {
    io::write_surface(test::scratch(name), m);
    const SurfaceMesh back = io::read_surface(test::scratch(name));
    ASSERT_EQ(back.n_vertices(), m.n_vertices()) << name;
    double worst = 0;
    for (auto v : m.vertices()) worst = std::max(worst, (back.point(v) - m.point(v)).norm());
    EXPECT_EQ(worst, 0.0) << name;
  }
}

TEST(SurfaceIo, ReadErrorsNameTheDefect) {
  const auto message = [](const fs::path& p) { return test::thrown_message<InputError>([&] { io::read_surface(p); }); };
  EXPECT_NE(message(test::scratch("missing.stl")).find("no such file"), std::string::npos);
  write_text(test::scratch("empty.stl"), "");
  EXPECT_NE(message(test::scratch("empty.stl")).find("empty file"), std::string::npos);
  write_text(test::scratch("surface.xyz"), "1 2 3\n");
  EXPECT_NE(message(test::scratch("surface.xyz")).find("unsupported surface format"), std::string::npos);
  write_text(test::scratch("garbage.off"), "OFF\nthis is not a count\n");
  EXPECT_NE(message(test::scratch("garbage.off")).find("garbage.off"), std::string::npos);
  write_text(test::scratch("nofaces.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_NE(message(test::scratch("nofaces.off")).find("no faces"), std::string::npos);
  // Binary PLY keeps raw floats, so a NaN coordinate reaches the reader's own check.
  {
    std::ofstream ply(test::scratch("nan.ply"), std::ios::binary);
    ply << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
           "property float y\nproperty float z\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n";
    const float xyz[9] = {0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0, 0, 0, 1, 0};
    ply.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    const unsigned char n = 3;
    const std::int32_t ids[3] = {0, 1, 2};
    ply.write(reinterpret_cast<const char*>(&n), 1);
    ply.write(reinterpret_cast<const char*>(ids), sizeof ids);
  }
  EXPECT_NE(message(test::scratch("nan.ply")).find("non-finite"), std::string::npos);
}

// The hand-made defect corpus in tests/data/bad (see make_bad.py there).
struct BadSurface {
  std::string file, defect;
};

class BadSurfaces : public ::testing::TestWithParam<BadSurface> {};

TEST_P(BadSurfaces, AreRefusedWithAMessageNamingFileAndDefect) {
  const std::string path = test::source("tests/data/bad/" + GetParam().file);
  try {
    io::read_surface(path);
    FAIL() << GetParam().file << " was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(GetParam().file), std::string::npos) << m;
    EXPECT_NE(m.find(GetParam().defect), std::string::npos) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadSurfaces,
    ::testing::Values(BadSurface{"open.off", "not closed: 3 boundary edges in 1 hole ("},
                      BadSurface{"nonorientable.off", "non-orientable: 10 edges"},
                      BadSurface{"nonmanifold_edge.off", "1 edges shared by more than two faces"},
                      BadSurface{"shared_face.off", "3 edges shared by more than two faces"},
                      BadSurface{"nonmanifold_vertex.off", "1 vertices where separate sheets touch"},
                      BadSurface{"garbage.stl", "no faces could be read"},
                      BadSurface{"collinear.off", "every face has zero area (its corners are collinear)"},
                      BadSurface{"wrong_counts.off", "more than the file"},
                      BadSurface{"huge_count.off", "more than the file"}),
    [](const auto& info) {
      std::string name = std::filesystem::path(info.param.file).stem().string();
      return name;
    });

TEST(SurfaceIo, RepairableDefectsAreRepairedAndReported) {
  io::SurfaceReadReport report;
  const SurfaceMesh dup = io::read_surface(test::source("tests/data/bad/duplicate_vertices.off"), &report);
  EXPECT_EQ(dup.n_vertices(), 4u);
  EXPECT_EQ(report.merged_vertices, 8u);
  EXPECT_TRUE(is_closed(dup));
  report = {};
  const SurfaceMesh degenerate = io::read_surface(test::source("tests/data/bad/degenerate_face.off"), &report);
  EXPECT_EQ(degenerate.n_faces(), 4u);
  EXPECT_EQ(report.dropped_degenerate, 1u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("dropped 1 degenerate"), std::string::npos);
  // One face of the tetrahedron reversed: CGAL's orient_polygon_soup makes all four agree (which
  // way round the whole is, the surface preparation decides).
  report = {};
  const SurfaceMesh misoriented = io::read_surface(test::source("tests/data/bad/misoriented.off"), &report);
  EXPECT_TRUE(is_closed(misoriented));
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("reversed 1 faces"), std::string::npos) << report.warnings[0];
  // A face written twice, once each way round: the copy goes.
  report = {};
  const SurfaceMesh duplicate = io::read_surface(test::source("tests/data/bad/duplicate_face.off"), &report);
  EXPECT_EQ(duplicate.n_faces(), 4u);
  EXPECT_TRUE(is_closed(duplicate));
  EXPECT_EQ(report.dropped_duplicates, 1u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("dropped 1 faces that repeated another face"), std::string::npos)
      << report.warnings[0];
  // A face of zero area filling a T-junction, which CGAL's self-intersection test counts as
  // crossing its neighbours: removed, and the tetrahedron is whole again.
  report = {};
  const SurfaceMesh t_junction = io::read_surface(test::source("tests/data/bad/t_junction.off"), &report);
  EXPECT_TRUE(is_closed(t_junction));
  double volume = 0;
  for (auto f : t_junction.faces()) {
    std::vector<OpenMesh::Vec3d> p;
    for (auto v : t_junction.fv_range(f)) p.push_back(t_junction.point(v));
    ASSERT_EQ(p.size(), 3u);
    EXPECT_GT(OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm(), 0.1);  // the other faces' twice area: 1 or √3
    volume += OpenMesh::dot(p[0], OpenMesh::cross(p[1], p[2])) / 6;
  }
  EXPECT_NEAR(volume, 1.0 / 6.0, 1e-15);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("removed 1 faces of zero area"), std::string::npos) << report.warnings[0];
  // Inside-out is not a reading defect: the surface preparation flips it.
  EXPECT_EQ(io::read_surface(test::source("tests/data/bad/inside_out.off")).n_faces(), 4u);
}
