// The bad-input corpus (tests/data/bad, see make_bad.py) through every command that reads a
// surface: a clear message and exit 2, or success where the defect is repairable and documented,
// never a crash or hang (each run under a time limit), never an output file on failure.
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

using namespace plaster;
namespace fs = std::filesystem;

namespace {
struct BadCase {
  std::string file;
  int exit_code;        // 0: repaired and meshed
  std::string message;  // expected in stderr when exit_code != 0
};

class BadInputs : public ::testing::TestWithParam<BadCase> {};

}  // namespace

TEST_P(BadInputs, MeshAndSurfaceRefuseOrRepair) {
  const BadCase& c = GetParam();
  const std::string input = test::source("tests/data/bad/" + c.file);
  for (const std::string command : {"mesh", "surface"}) {
    const fs::path out = test::scratch(command == "mesh" ? "out.vtu" : "out.off");
    fs::remove(out);
    // `timeout` turns a hang into exit code 124, a crash shows as a signal (−1 here).
    const auto r = test::run_command("timeout 60 " + test::bin("plaster") + " " + command + " " + input +
                                     " -o " + out.string());
    EXPECT_EQ(r.exit_code, c.exit_code) << command << " " << c.file << ": " << r.err;
    if (c.exit_code == 0) {
      EXPECT_TRUE(fs::exists(out)) << command << " " << c.file;
    } else {
      EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(out)) << command << " " << c.file;
    }
  }
  // `plaster quality` wants a hex mesh: a surface file is refused by its extension.
  const auto q = test::run_command("timeout 60 " + test::bin("plaster") + " quality " + input);
  EXPECT_EQ(q.exit_code, 2);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadInputs,
    ::testing::Values(BadCase{"empty.stl", 2, "empty file"},
                      BadCase{"nofaces.off", 2, "no faces"},
                      BadCase{"truncated.stl", 2, "cannot parse as stl"},
                      BadCase{"garbage.stl", 2, "no faces could be read"},
                      BadCase{"wrong_counts.off", 2, "more than the file"},
                      BadCase{"huge_count.off", 2, "declares 3 vertices and 2000000000 faces"},
                      BadCase{"fuzz_ply_property_first.ply", 2, "malformed PLY header"},
                      BadCase{"nan.off", 2, "not a finite number"},
                      BadCase{"open.off", 2, "not closed: 3 boundary edges in 1 hole ("},
                      BadCase{"nonmanifold_edge.off", 2, "edges shared by more than two faces"},
                      BadCase{"nonmanifold_vertex.off", 2, "vertices where separate sheets touch"},
                      BadCase{"nonorientable.off", 2, "non-orientable"},
                      BadCase{"overlapping.off", 2, "self-intersecting"},
                      BadCase{"collinear.off", 2, "every face has zero area (its corners are collinear)"},
                      BadCase{"t_junction.off", 0, ""},
                      BadCase{"duplicate_face.off", 0, ""},
                      BadCase{"shared_face.off", 2, "3 edges shared by more than two faces"},
                      BadCase{"inside_out.off", 0, ""},
                      BadCase{"misoriented.off", 0, ""},
                      BadCase{"duplicate_vertices.off", 0, ""},
                      BadCase{"degenerate_face.off", 0, ""},
                      BadCase{"tet_1e12.off", 0, ""},
                      BadCase{"tet_1e-12.off", 0, ""},
                      BadCase{"tet_1e20.off", 2, "across (its bounding box's diagonal), outside the 1e-15 to 1e+15"},
                      BadCase{"tet_1e-20.off", 2, "across (its bounding box's diagonal), outside the 1e-15 to 1e+15"},
                      BadCase{"tet_far.off", 2, "from the origin, more than 1e+10 times its size"}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(BadHexMeshes, FuzzerFindingsAreRefused) {
  // Files libFuzzer produced that once crashed a reader or exhausted memory.
  const auto q = test::run_command("timeout 60 " + test::bin("plaster") + " quality " +
                                   test::source("tests/data/bad/fuzz_vtk_huge_cells.vtk"));
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_NE(q.err.find("bad cell list size"), std::string::npos) << q.err;
  const auto fractional = test::run_command("timeout 60 " + test::bin("plaster") + " quality " +
                                            test::source("tests/data/bad/fuzz_vtk_fractional_cells.vtk"));
  EXPECT_EQ(fractional.exit_code, 2);
  EXPECT_NE(fractional.err.find("bad cell list size"), std::string::npos) << fractional.err;
  const auto s = test::run_command("timeout 60 " + test::bin("plaster") + " surface " +
                                   test::source("tests/data/bad/fuzz_off_huge_polygon.off") + " -o " +
                                   test::scratch("never.off").string());
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("more than the file can hold"), std::string::npos) << s.err;
}

TEST(Determinism, SameInputGivesByteIdenticalOutput) {
  const fs::path a = test::scratch("a.vtu"), b = test::scratch("b.vtu");
  std::vector<nlohmann::json> checks;
  for (const fs::path& out : {a, b}) {
    const fs::path report = out.string() + ".json";
    // A curved part, so that the boundary distance depends on where the samples fall.
    const auto r = test::run_command(test::bin("plaster") + " mesh " + test::source("models/torus.stl") +
                                     " -o " + out.string() + " --size 1.5 -q --report " + report.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    checks.push_back(nlohmann::json::parse(std::ifstream(report))["check"]);
    // CGAL seeds unseeded generators from the clock in seconds: the second run starts in
    // another second, so a sampled quantity (the boundary distance) would differ.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  }
  const auto cmp = test::run_command("cmp " + a.string() + " " + b.string());
  EXPECT_EQ(cmp.exit_code, 0) << cmp.out;
  EXPECT_EQ(checks[0], checks[1]);
}

TEST(Limits, MaxHexesRefusesRunawaySizesUpFront) {
  const fs::path out = test::scratch("huge.vtu");
  fs::remove(out);
  const auto r = test::run_command("timeout 60 " + test::bin("plaster") + " mesh " + test::source("models/cube.stl") +
                                   " -o " + out.string() + " --size 0.01 --max-hexes 1000000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("more than the limit of 1000000 (--max-hexes)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
