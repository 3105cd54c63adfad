// `plaster quality` end to end: agreement with an independent computation on gmsh's hex meshes,
// with and without inverted elements, and exit codes on bad input.
#include "tests/support/random_hex.h"
#include "tests/support/run_command.h"
#include "tests/support/vtk_reference.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

using namespace plaster;
namespace fs = std::filesystem;

namespace {
// Quality of a mesh computed without plaster's core: Verdict (through VTK) per hex, and the mean
// corner condition number from singular values, with corners found from the local coordinates
// of the VTK hexahedron rather than from plaster's corner table.
struct Reference {
  std::size_t hexes = 0, inverted = 0;
  double min_sj = 1e300, mean_sj = 0, mean_kappa = 0, max_kappa = 0;
  std::size_t worst_hex = 0;  // the first hex with min_sj
};

Reference reference_quality(const HexMesh& m) {
  static const int local[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  Reference r;
  r.hexes = m.hexes.size();
  double kappa_sum = 0;
  std::size_t kappa_count = 0;
  for (std::size_t c = 0; c < m.hexes.size(); ++c) {
    const HexPoints x = hex_points(m, c);
    const double sj = test::vtk_hex_scaled_jacobian(x);
    if (sj < r.min_sj) r.min_sj = sj, r.worst_hex = c;
    r.mean_sj += sj;
    bool inverted = false;
    for (int i = 0; i < 8; ++i) {
      Mat3 a;
      int parity = 1;
      for (int axis = 0; axis < 3; ++axis) {
        for (int j = 0; j < 8; ++j) {
          bool neighbour = local[j][axis] != local[i][axis];
          for (int b = 0; b < 3; ++b) neighbour &= b == axis || local[j][b] == local[i][b];
          if (neighbour) a.col(axis) = x.col(j) - x.col(i);
        }
        parity *= local[i][axis] ? -1 : 1;
      }
      if (!(parity * a.determinant() > 0)) {
        inverted = true;
        continue;
      }
      const Vec3 s = Eigen::JacobiSVD<Mat3>(a).singularValues();
      const double kappa = s.norm() * s.cwiseInverse().norm();
      kappa_sum += kappa;
      ++kappa_count;
      r.max_kappa = std::max(r.max_kappa, kappa);
    }
    r.inverted += inverted;
  }
  r.mean_sj /= r.hexes;
  r.mean_kappa = kappa_sum / kappa_count;
  return r;
}

nlohmann::json quality_json_of(const std::string& mesh) {
  const auto r = test::run_command(test::bin("plaster") + " quality --json " + mesh);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_agreement(const nlohmann::json& j, const Reference& ref) {
  EXPECT_EQ(j["hexes"].get<std::size_t>(), ref.hexes);
  EXPECT_EQ(j["inverted"].get<std::size_t>(), ref.inverted);
  EXPECT_NEAR(j["min_scaled_jacobian"].get<double>(), ref.min_sj, 1e-9);
  EXPECT_EQ(j["worst_hex"]["id"].get<std::size_t>(), ref.worst_hex);
  EXPECT_NEAR(j["mean_scaled_jacobian"].get<double>(), ref.mean_sj, 1e-9);
  EXPECT_NEAR(j["mean_corner_condition"].get<double>(), ref.mean_kappa, 1e-9);
  EXPECT_NEAR(j["max_corner_condition"].get<double>(), ref.max_kappa, 1e-9 * ref.max_kappa);
  std::size_t total = 0;
  for (auto c : j["histogram"]["scaled_jacobian"]["counts"]) total += c.get<std::size_t>();
  EXPECT_EQ(total, ref.hexes);
}

}  // namespace

TEST(QualityCommand, AgreesWithIndependentComputationOnGmshHexMesh) {
  const std::string mesh = test::source("models/sphere_hex.vtk");
  const nlohmann::json j = quality_json_of(mesh);
  const test::VtkGrid grid = test::vtk_read_grid(mesh);
  ASSERT_GT(grid.mesh.hexes.size(), 1000u);
  expect_agreement(j, reference_quality(grid.mesh));
  EXPECT_EQ(j["nodes"].get<std::size_t>(), grid.mesh.points.size());
  EXPECT_EQ(j["inverted"].get<int>(), 0);
}

TEST(QualityCommand, AgreesOnAMeshWithInvertedElements) {
  // gmsh's hex mesh with a few interior nodes pushed far enough to invert their hexes.
  test::VtkGrid grid = test::vtk_read_grid(test::source("models/sphere_hex.vtk"));
  HexMesh& m = grid.mesh;
  for (int k = 0; k < 5; ++k) {
    const Hex& h = m.hexes[k * 997];
    m.points[h[6]] = m.points[h[0]] + 0.3 * (m.points[h[0]] - m.points[h[6]]);
  }
  const fs::path path = test::scratch("inverted.vtk");
  test::vtk_write_legacy(path, m);
  const Reference ref = reference_quality(test::vtk_read_grid(path).mesh);  // as stored in the file
  ASSERT_GE(ref.inverted, 5u);
  const nlohmann::json j = quality_json_of(path);
  expect_agreement(j, ref);
  EXPECT_LT(j["min_scaled_jacobian"].get<double>(), 0);
  EXPECT_GT(j["inverted_corners"].get<int>(), 0);
}

TEST(QualityCommand, TextOutputNamesTheKeyNumbers) {
  const auto r = test::run_command(test::bin("plaster") + " quality " +
                                   test::source("models/sphere_hex.vtk"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("scaled Jacobian"), std::string::npos);
  EXPECT_NE(r.out.find("corner condition"), std::string::npos);
}

TEST(QualityCommand, WarnsAboutCellsThatAreNotHexahedra) {
  const fs::path path = test::scratch("mixed.vtk");
  std::ofstream(path) << "# vtk DataFile Version 2.0\nmixed\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                         "POINTS 9 double\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0\n"
                         "CELLS 2 14\n8 0 1 2 3 4 5 6 7\n4 1 8 2 5\nCELL_TYPES 2\n12\n10\n";
  const auto r = test::run_command(test::bin("plaster") + " quality --json " + path.string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("vtkTetra"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(r.out)["other_cell_count"].get<int>(), 1);
}

TEST(QualityCommand, BadInputExitsTwoNamingFileAndDefect) {
  const std::string plaster = test::bin("plaster");
  auto r = test::run_command(plaster + " quality /no/such/mesh.vtu");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/no/such/mesh.vtu: no such file"), std::string::npos) << r.err;

  const fs::path garbage = test::scratch("garbage.vtu");
  std::ofstream(garbage) << "\x01\x02 not a mesh";
  r = test::run_command(plaster + " quality " + garbage.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("garbage.vtu"), std::string::npos) << r.err;

  const fs::path surface = test::source("models/cube.stl");
  r = test::run_command(plaster + " quality " + surface.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unsupported mesh format"), std::string::npos) << r.err;

  r = test::run_command(plaster + " quality");
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_command(plaster + " frobnicate");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(QualityCommand, HelpExitsZero) {
  const auto r = test::run_command(test::bin("plaster") + " quality --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--json"), std::string::npos);
}

TEST(QualityCommand, OutputCarriesPerHexQualityArrays) {
  const fs::path out = test::scratch("annotated.vtu");
  const std::string mesh = test::source("models/sphere_hex.vtk");
  const auto r = test::run_command(test::bin("plaster") + " quality " + mesh + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::VtkGrid grid = test::vtk_read_grid(out);
  const std::vector<double> sj = test::vtk_read_cell_array(out, "scaled_jacobian");
  const std::vector<double> condition = test::vtk_read_cell_array(out, "condition");
  ASSERT_EQ(sj.size(), grid.mesh.hexes.size());
  for (std::size_t c = 0; c < sj.size(); c += 37) {
    const HexPoints x = hex_points(grid.mesh, c);
    EXPECT_NEAR(sj[c], test::vtk_hex_scaled_jacobian(x), 1e-9);
    EXPECT_NEAR(condition[c], test::vtk_hex_condition(x), 1e-9 * condition[c]);
  }
}

namespace {
HexMesh two_hexes(const HexPoints& a, const HexPoints& b) {
  HexMesh m;
  for (int c = 0; c < 2; ++c) {
    Hex h;
    for (int i = 0; i < 8; ++i) {
      h[i] = static_cast<int>(m.points.size());
      m.points.push_back((c == 0 ? a : b).col(i));
    }
    m.hexes.push_back(h);
  }
  return m;
}
}  // namespace

TEST(MergeCommand, WritesTwoValidHexesSharingFourNodesAndReportsEnergies) {
  std::mt19937 rng(21);
  for (int t = 0; t < 6; ++t) {
    const auto [a, b] = test::random_hex_pair(rng, static_cast<test::Placement>(t % 3));
    const fs::path pair = test::scratch("pair.vtk"), out = test::scratch("merged.vtu");
    fs::remove(out);
    test::vtk_write_legacy(pair, two_hexes(a, b));
    const auto r = test::run_command(test::bin("plaster") + " merge " + pair.string() + " -o " +
                                     out.string() + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["pairing_energies"].size(), 24u);
    const double chosen = j["pairing_energies"][j["pairing"].get<int>()].get<double>();
    for (const auto& e : j["pairing_energies"])
      if (!e.is_null()) {
        EXPECT_LE(chosen, e.get<double>());
      }
    const auto& history = j["cg_energy_history"];
    ASSERT_GE(history.size(), 1u);
    for (std::size_t k = 1; k < history.size(); ++k)
      EXPECT_LE(history[k].get<double>(), history[k - 1].get<double>());
    // Independent check of the written file: 2 hexes, 12 nodes, 4 shared, Verdict SJ > 0.
    const test::VtkGrid grid = test::vtk_read_grid(out);
    ASSERT_EQ(grid.mesh.hexes.size(), 2u);
    EXPECT_EQ(grid.mesh.points.size(), 12u);
    int shared = 0;
    for (int x : grid.mesh.hexes[0])
      shared += std::count(grid.mesh.hexes[1].begin(), grid.mesh.hexes[1].end(), x);
    EXPECT_EQ(shared, 4);
    for (std::size_t c = 0; c < 2; ++c)
      EXPECT_GT(test::vtk_hex_scaled_jacobian(hex_points(grid.mesh, c)), 0.0);
  }
}

TEST(MergeCommand, AnythingButTwoValidHexesExitsTwoWithoutOutput) {
  const std::string plaster = test::bin("plaster");
  const fs::path out = test::scratch("never.vtu");
  fs::remove(out);
  // Three hexes.
  const fs::path three = test::scratch("three.vtk");
  test::vtk_write_legacy(three, test::grid_mesh(3, 1, 1));
  auto r = test::run_command(plaster + " merge " + three.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("exactly two hexahedra"), std::string::npos) << r.err;
  // One inverted hex.
  HexMesh pair = test::grid_mesh(2, 1, 1);
  std::swap_ranges(pair.hexes[1].begin(), pair.hexes[1].begin() + 4, pair.hexes[1].begin() + 4);
  const fs::path inverted = test::scratch("inverted_pair.vtk");
  test::vtk_write_legacy(inverted, pair);
  r = test::run_command(plaster + " merge " + inverted.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inverted"), std::string::npos) << r.err;
  r = test::run_command(plaster + " merge /no/such/pair.vtu -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(QualityCommand, CompareRatesTwoMeshesSideBySide) {
  const std::string a = test::source("models/sphere_hex.vtk");
  HexMesh grid = test::grid_mesh(2, 2, 2);
  const fs::path b = test::scratch("grid.vtk");
  test::vtk_write_legacy(b, grid);
  auto r = test::run_command(test::bin("plaster") + " quality " + a + " --compare " + b.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[a]["hexes"].get<int>(), 5740);
  EXPECT_EQ(j[b.string()]["hexes"].get<int>(), 8);
  EXPECT_DOUBLE_EQ(j[b.string()]["mean_corner_condition"].get<double>(), 3.0);
  r = test::run_command(test::bin("plaster") + " quality " + a + " --compare " + b.string());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("sphere_hex.vtk"), std::string::npos);
  EXPECT_NE(r.out.find("grid.vtk"), std::string::npos);
  EXPECT_NE(r.out.find("mean corner condition"), std::string::npos);
  r = test::run_command(test::bin("plaster") + " quality " + a + " --compare /no/such.vtu");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(QualityCommand, HtmlReportIsSelfContainedAndListsTheWorstHexes) {
  const std::string mesh = test::source("models/sphere_hex.vtk");
  const fs::path html = test::scratch("report.html");
  const auto r = test::run_command(test::bin("plaster") + " quality " + mesh + " --html " + html.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = test::file_text(html);
  EXPECT_GT(std::count(page.begin(), page.end(), '\n'), 20);
  for (const char* external : {"src=", "href=", "<link", "@import", "url("})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  EXPECT_EQ(test::count_substrings(page, "<svg"), 2u);
  // The worst hex by Verdict's scaled Jacobian, computed here, heads the table.
  const test::VtkGrid grid = test::vtk_read_grid(mesh);
  std::size_t worst = 0;
  double worst_sj = 2;
  for (std::size_t c = 0; c < grid.mesh.hexes.size(); ++c) {
    const double sj = test::vtk_hex_scaled_jacobian(hex_points(grid.mesh, c));
    if (sj < worst_sj) worst_sj = sj, worst = c;
  }
  const auto table = page.find("worst hexes");
  ASSERT_NE(table, std::string::npos);
  EXPECT_NE(page.find("<tr><td>" + std::to_string(worst) + "</td>", table), std::string::npos);
  EXPECT_EQ(test::count_substrings(page.substr(table), "<tr><td>"), 20u);
}
