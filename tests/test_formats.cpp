// Output formats: every format plaster writes is read back by meshio (Debian python3-meshio) and,
// where one exists, by the matching native reader, with the same hexes and node positions.
#include "tests/support/run_command.h"
#include "tests/support/vtk_reference.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace plaster;
namespace fs = std::filesystem;

namespace {
// meshio's view of a file: points and hexahedra, as JSON on stdout.
nlohmann::json meshio_read(const fs::path& path) {
  const auto r = test::run_command(
      "/usr/bin/python3 -W ignore -c \"import meshio, json, sys; m = meshio.read(sys.argv[1]); "
      "h = [c.data.tolist() for c in m.cells if c.type == 'hexahedron']; "
      "print(json.dumps({'points': m.points.tolist(), 'hexes': [x for b in h for x in b]}))\" " + path.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}
}  // namespace

TEST(Formats, EveryOutputFormatReadsBackWithTheSameMesh) {
  const fs::path reference = test::scratch("cube.vtu");
  const std::string mesh = test::bin("plaster") + " mesh " + test::source("models/cube.stl") + " --size 3 -q -o ";
  ASSERT_EQ(test::run_command(mesh + reference.string()).exit_code, 0);
  const HexMesh expected = test::vtk_read_grid(reference).mesh;
  ASSERT_GT(expected.hexes.size(), 500u);
  for (const char* ext : {".vtu", ".vtk", ".exo", ".msh", ".inp"}) {
    const fs::path out = test::scratch(std::string("cube") + ext);
    const auto r = test::run_command(mesh + out.string());
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    const nlohmann::json m = meshio_read(out);
    ASSERT_EQ(m["hexes"].size(), expected.hexes.size()) << ext;
    ASSERT_EQ(m["points"].size(), expected.points.size()) << ext;
    for (std::size_t i = 0; i < expected.points.size(); i += 7)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(m["points"][i][a].get<double>(), expected.points[i](a), 1e-12 * (1 + std::abs(expected.points[i](a)))) << ext;
    for (std::size_t c = 0; c < expected.hexes.size(); c += 11)
      for (int k = 0; k < 8; ++k) EXPECT_EQ(m["hexes"][c][k].get<int>(), expected.hexes[c][k]) << ext;
  }
  // Native readers: VTK for .vtk, gmsh for .msh (converted back to VTK by gmsh itself).
  EXPECT_EQ(test::vtk_read_grid(test::scratch("cube.vtk")).mesh.hexes, expected.hexes);
  const fs::path via_gmsh = test::scratch("cube_from_gmsh.vtk");
  ASSERT_EQ(test::run_command("gmsh " + test::scratch("cube.msh").string() + " -0 -format vtk -v 1 -o " + via_gmsh.string()).exit_code, 0);
  const test::VtkGrid g = test::vtk_read_grid(via_gmsh);
  EXPECT_EQ(g.mesh.hexes.size(), expected.hexes.size());
  EXPECT_EQ(g.mesh.points.size(), expected.points.size());
}

TEST(Formats, ExodusCarriesTheBoundaryAsSideSetAndNodeSet) {
  const fs::path out = test::scratch("lbracket.exo");
  ASSERT_EQ(test::run_command(test::bin("plaster") + " mesh " + test::source("models/lbracket.stl") +
                              " --size 2 -q -o " + out.string()).exit_code, 0);
  const auto r = test::run_command("/usr/bin/python3 -W ignore " + test::source("tests/support/exodus_sets.py") +
                                   " " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json sets = nlohmann::json::parse(r.out);
  EXPECT_GT(sets["surface_quads"].get<int>(), 100);
  EXPECT_EQ(sets["side_set_faces"], sets["surface_quads"]);
  EXPECT_TRUE(sets["same_faces"].get<bool>()) << "side set faces differ from the mesh's external surface";
  EXPECT_EQ(sets["node_set"], sets["surface_nodes"]);
}

TEST(Formats, UnknownOutputFormatIsRefusedBeforeMeshing) {
  const auto r = test::run_command(test::bin("plaster") + " mesh " + test::source("models/cube.stl") + " -o " +
                                   test::scratch("cube.xyz").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unsupported output format"), std::string::npos) << r.err;
}
