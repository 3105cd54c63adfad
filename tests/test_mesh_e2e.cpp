// End to end: `plaster mesh` on every closed model in models/, re-read and checked here with an
// independent checker (VTK's reader and Verdict, face sharing counted in this file).
#include "front/prepare_surface.h"
#include "io/surface_io.h"
#include "mesher/core/surface_mesh.h"
#include "tests/support/cad_exports.h"
#include "tests/support/coordinate_planes.h"
#include "tests/support/run_command.h"
#include "tests/support/vtk_reference.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <fstream>
#include <map>
#include <numbers>

using namespace plaster;
namespace fs = std::filesystem;

namespace {
// VTK hexahedron faces, written out here rather than taken from plaster's core.
constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

struct Independent {
  std::size_t hexes = 0, non_positive = 0, overshared_faces = 0, boundary_faces = 0,
              open_boundary_edges = 0;
  double min_sj = 1, mean_sj = 0, volume = 0;
  std::vector<std::array<Vec3, 4>> boundary;  // the boundary quads' corners
};

Independent check_file(const std::string& path) {
  const test::VtkGrid grid = test::vtk_read_grid(path);
  Independent r;
  EXPECT_EQ(grid.other_cells, 0u) << "not all-hex";
  const HexMesh& m = grid.mesh;
  r.hexes = m.hexes.size();
  std::map<std::array<int, 4>, int> faces;
  std::map<std::array<int, 4>, std::array<int, 4>> oriented;
  for (std::size_t c = 0; c < m.hexes.size(); ++c) {
    const HexPoints x = hex_points(m, c);
    const double sj = test::vtk_hex_scaled_jacobian(x);
    r.min_sj = std::min(r.min_sj, sj);
    r.mean_sj += sj;
    r.non_positive += !(sj > 0);
    for (const auto& f : kFaces) {
      std::array<int, 4> q = {m.hexes[c][f[0]], m.hexes[c][f[1]], m.hexes[c][f[2]], m.hexes[c][f[3]]}, s = q;
      std::sort(s.begin(), s.end());
      ++faces[s];
      oriented[s] = q;
    }
  }
  r.mean_sj /= r.hexes;
  std::map<std::pair<int, int>, int> edges;
  for (const auto& [key, count] : faces) {
    r.overshared_faces += count > 2;
    if (count != 1) continue;
    ++r.boundary_faces;
    const auto& q = oriented[key];
    // Divergence theorem on the boundary quads: the flux through a bilinear quad is exactly the
    // mean of its two diagonal triangulations.
    // (Tets from the first node, not the origin: a part far from it cancels to noise.)
    const auto p = [&](int i) { return Vec3(m.points[q[i]] - m.points[0]); };
    const auto tri = [&](int a, int b, int c) { return p(a).dot(p(b).cross(p(c))) / 6.0; };
    r.volume += 0.5 * (tri(0, 1, 2) + tri(0, 2, 3) + tri(0, 1, 3) + tri(1, 2, 3));
    r.boundary.push_back({m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]});
    for (int i = 0; i < 4; ++i) ++edges[{std::min(q[i], q[(i + 1) % 4]), std::max(q[i], q[(i + 1) % 4])}];
  }
  for (const auto& [e, count] : edges) r.open_boundary_edges += count != 2;
  return r;
}

// Valid as re-read: every hex positive, no face in more than two hexes, the boundary closed.
void expect_valid(const Independent& ind) {
  EXPECT_EQ(ind.non_positive, 0u);
  EXPECT_EQ(ind.overshared_faces, 0u);
  EXPECT_EQ(ind.open_boundary_edges, 0u);
}

// Two-sided distance between a re-read mesh's boundary and the input, with CGAL's AABB tree
// rather than plaster's sampler: each side sampled at its vertices, edge midpoints and face
// centres; a bilinear quad taken as the 4 triangles through its centre.
double boundary_distance(const Independent& ind, const SurfaceMesh& input) {
  using K = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<K::Triangle_3>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>>>;
  const auto point = [](const Vec3& p) { return K::Point_3(p.x(), p.y(), p.z()); };
  std::vector<std::vector<Vec3>> polygons;  // both sides' faces, input first
  for (auto f : input.faces()) {
    polygons.emplace_back();
    for (auto v : input.fv_range(f)) polygons.back().push_back({input.point(v)[0], input.point(v)[1], input.point(v)[2]});
  }
  const std::size_t input_faces = polygons.size();
  for (const auto& q : ind.boundary) polygons.push_back({q.begin(), q.end()});
  Triangles sides[2];
  std::vector<Vec3> samples[2];
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    const int side = f < input_faces ? 0 : 1;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& x : p) centre += x / static_cast<double>(p.size());
    samples[side].push_back(centre);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 &a = p[i], &b = p[(i + 1) % p.size()];
      samples[side].push_back(a);
      samples[side].push_back(0.5 * (a + b));
      sides[side].emplace_back(point(a), point(b), point(centre));
    }
  }
  double distance = 0;
  for (int side = 0; side < 2; ++side) {
    Tree tree(sides[1 - side].begin(), sides[1 - side].end());
    tree.accelerate_distance_queries();
    for (const Vec3& x : samples[side]) distance = std::max(distance, std::sqrt(tree.squared_distance(point(x))));
  }
  return distance;
}

// The re-read mesh's boundary nodes, each once (by its coordinates).
std::vector<Vec3> boundary_nodes(const Independent& ind) {
  std::set<std::array<double, 3>> nodes;
  for (const auto& quad : ind.boundary)
    for (const Vec3& p : quad) nodes.insert({p.x(), p.y(), p.z()});
  std::vector<Vec3> out;
  for (const auto& n : nodes) out.emplace_back(n[0], n[1], n[2]);
  return out;
}

double bounding_diagonal(const SurfaceMesh& s) {
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (auto v : s.vertices()) {
    const Vec3 p(s.point(v)[0], s.point(v)[1], s.point(v)[2]);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

double surface_volume(const SurfaceMesh& s) {
  if (s.n_vertices() == 0) return 0;
  const OpenMesh::Vec3d apex = s.point(*s.vertices_begin());  // not the origin: a part far from it
  double v = 0;
  for (auto f : s.faces()) {
    std::vector<OpenMesh::Vec3d> p;
    for (auto u : s.fv_range(f)) p.push_back(s.point(u) - apex);
    for (std::size_t k = 1; k + 1 < p.size(); ++k) v += OpenMesh::dot(p[0], OpenMesh::cross(p[k], p[k + 1])) / 6.0;
  }
  return v;
}

// Issue 6's accuracy goals, on a re-read mesh: the input's volume within 1%, the boundary within
// 0.5% of the diagonal of the input.
void expect_follows_input(const Independent& ind, const SurfaceMesh& input) {
  EXPECT_NEAR(ind.volume, std::abs(surface_volume(input)), 0.01 * ind.volume);
  EXPECT_LE(boundary_distance(ind, input), 0.005 * bounding_diagonal(input));
}

// `plaster mesh INPUT ARGS -o NAME.vtu --report NAME.json` in the scratch directory: the run, the
// mesh written and its report (null when the run wrote none).
struct MeshRun {
  test::CommandResult run;
  fs::path out;
  nlohmann::json report;
};
MeshRun run_mesh(const std::string& input, const std::string& args, const std::string& name) {
  MeshRun m{{}, test::scratch(name + ".vtu"), nullptr};
  const fs::path report = test::scratch(name + ".json");
  fs::remove(report);
  m.run = test::run_command(test::bin("plaster") + " mesh " + input + " " + args + " -o " + m.out.string() +
                            " --report " + report.string());
  if (fs::exists(report)) m.report = nlohmann::json::parse(std::ifstream(report));
  return m;
}

// Meshes `input` (run_mesh) and checks that a poor first mesh's remedy was kept: its warning
// (containing `warned`), the report's "remedies" seconds and its "remedy_trials", one of them
// kept and with the mesh's minimum, and a valid mesh on the input whose minimum scaled Jacobian
// is over `min_sj`.
// Returns the report (empty if the run failed).
nlohmann::json expect_remedy_kept(const std::string& input, const std::string& args, const std::string& name,
                                  const std::string& warned, double min_sj) {
  const auto [r, out, j] = run_mesh(input, args, name);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  const std::string warnings = j["warnings"].dump();
  EXPECT_NE(warnings.find(warned), std::string::npos) << warnings;
  EXPECT_TRUE(j["seconds"].contains("remedies"));
  int kept = 0;
  for (const nlohmann::json& trial : j.value("remedy_trials", nlohmann::json::array())) {
    EXPECT_GT(trial["seconds"].get<double>(), 0);
    EXPECT_NEAR(trial["size"].get<double>(), j["size"].get<double>(), 1e-12);
    // Each one not kept says why; the one kept, nothing.
    EXPECT_EQ(trial["outcome"].get<std::string>().empty(), trial["kept"].get<bool>()) << trial;
    if (!trial["kept"].get<bool>()) continue;
    ++kept;
    EXPECT_NEAR(trial["min_scaled_jacobian"].get<double>(), j["min_scaled_jacobian"].get<double>(), 1e-12);
  }
  EXPECT_EQ(kept, 1) << j.value("remedy_trials", nlohmann::json()).dump();
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.min_sj, min_sj);
  // No mesh is above what the feature curves it follows allow.
  EXPECT_LE(ind.min_sj, j["surface"]["scaled_jacobian_ceiling"].get<double>());
  expect_follows_input(ind, io::read_surface(input));
  return j;
}

struct Model {
  std::string file;
  double size;
  double min_sj = 0.3;  ///< floor of the minimum scaled Jacobian (the optimiser aims at 0.35)
};
class MeshModels : public ::testing::TestWithParam<Model> {};

std::string fmt_command(const Model& c, const fs::path& out, const fs::path& report) {
  return test::bin("plaster") + " mesh " + test::source(c.file) + " -o " + out.string() + " --size " +
         std::to_string(c.size) + " --report " + report.string() + " -q";
}
}  // namespace

TEST_P(MeshModels, WritesAValidConformingAllHexMesh) {
  const Model& c = GetParam();
  const std::string name = fs::path(c.file).stem().string();
  const fs::path out = test::scratch(name + ".vtu"), report = test::scratch(name + ".json");
  const auto r = test::run_command(fmt_command(c, out, report));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Independent ind = check_file(out);
  EXPECT_GT(ind.hexes, 100u);
  expect_valid(ind);
  // The hexes fill what their boundary encloses (no overlaps, no gaps) ...
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(report));
  EXPECT_NEAR(j["volume"].get<double>(), ind.volume, 1e-9 * std::abs(ind.volume));
  // ... and that is the input's volume.
  const SurfaceMesh input = io::read_surface(test::source(c.file));
  const double input_volume = std::abs(surface_volume(input));
  EXPECT_NEAR(ind.volume, input_volume, 0.01 * input_volume);
  // Quality floor of this version (see README for the measured values; the wedge's is its 15° edge).
  EXPECT_GT(ind.min_sj, c.min_sj);
  EXPECT_GT(ind.mean_sj, 0.5);
  EXPECT_NEAR(j["min_scaled_jacobian"].get<double>(), ind.min_sj, 1e-9);
  // No mesh does better than the part's sharpest feature allows (the report's ceiling).
  EXPECT_LE(ind.min_sj, j["surface"]["scaled_jacobian_ceiling"].get<double>());
  EXPECT_TRUE(j["check"]["ok"].get<bool>());
  EXPECT_LE(j["check"]["boundary_distance_over_diagonal"].get<double>(), 0.005);
  EXPECT_LE(boundary_distance(ind, input), 0.005 * bounding_diagonal(input));
  // Boundary nodes on a face in a coordinate plane have its coordinate, to the bit (a solver's
  // node sets picked by coordinate find them all).
  EXPECT_EQ(test::on_coordinate_planes(input, boundary_nodes(ind), 1e-9 * bounding_diagonal(input)).off, 0u);
}

INSTANTIATE_TEST_SUITE_P(Models, MeshModels,
                         ::testing::Values(Model{"models/sphere.stl", 1.2}, Model{"models/cube.stl", 1.5},
                                           Model{"models/torus.stl", 1.0}, Model{"models/lbracket.stl", 2.0},
                                           Model{"models/plate.stl", 1.5}, Model{"models/cad_cylinder.stl", 1.5},
                                           Model{"models/bracket_cad.stl", 2.0}, Model{"models/cube.off", 1.5},
                                           Model{"models/cube_quads.off", 1.5}, Model{"models/torus.off", 1.0},
                                           Model{"models/wedge.stl", 1.0, 0.12}, Model{"models/cone.stl", 0.4}),
                         [](const auto& info) {
                           std::string n = fs::path(info.param.file).filename().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(MeshCommand, BadInputExitsTwoAndWritesNothing) {
  for (const char* bad : {"open.off", "nonmanifold_vertex.off", "garbage.stl"}) {
    const fs::path out = test::scratch("never.vtu");
    const auto r = test::run_command(test::bin("plaster") + " mesh " +
                                     test::source(std::string("tests/data/bad/") + bad) + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(Outputs, AFileThatFillsTheDiskIsAnErrorAndLeavesNothing) {
  // A file-size limit of 64 KiB (with SIGXFSZ ignored a write past it fails, as on a full disk).
  // Found by hand: OpenMesh's surface writers reported success and left the first 64 KiB as the
  // output (exit 0), and VTK's XML writer freed an array twice and aborted, leaving its temporary.
  const fs::path dir = test::scratch("full_disk");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto limited = [](const std::string& args) {
    return test::run_command("ulimit -f 64; trap '' XFSZ; " + test::bin("plaster") + " " + args);
  };
  const std::string hexes = test::source("models/sphere_hex.vtk"), torus = test::source("models/torus.stl");
  for (const std::string ext : {".vtu", ".vtk", ".msh", ".inp", ".exo"}) {
    const fs::path out = dir / ("hexes" + ext);
    const auto r = limited("quality " + hexes + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 1) << ext << "\n" << r.err;
    EXPECT_NE(r.err.find("plaster: error: cannot write " + out.string()), std::string::npos) << r.err;
  }
  for (const std::string ext : {".off", ".stl", ".obj", ".ply", ".vtu"}) {
    const fs::path out = dir / ("surface" + ext);
    const auto r = limited("surface " + torus + " --size 0.5 -o " + out.string());
    EXPECT_EQ(r.exit_code, 1) << ext << "\n" << r.err;
    EXPECT_NE(r.err.find("cannot write " + out.string() + ": File too large"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "outputs or temporaries left behind";
  // Under the limit everything is written as usual.
  const auto small = limited("surface " + torus + " --size 2 -o " + (dir / "small.off").string());
  EXPECT_EQ(small.exit_code, 0) << small.err;
}

TEST(MeshCommand, AnOutputThatCannotBeWrittenABadSizeOrADirectoryAsInputIsRefused) {
  // Found by hand: -o into a missing directory meshed the part and then failed as an "internal
  // error" after VTK's own log; --size nan meant the default size.
  const std::string cube = test::source("models/cube.stl");
  const std::string nowhere = test::scratch("no_such_dir").string() + "/out";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"mesh " + cube + " -o " + nowhere + ".vtu", "--output: cannot write " + nowhere + ".vtu: no directory"},
           {"mesh " + cube + " -o " + test::scratch("ok.vtu").string() + " --report " + nowhere + ".json",
            "--report: cannot write " + nowhere + ".json: no directory"},
           {"mesh " + cube + " -o " + test::scratch("").string(), "it is a directory"},
           {"surface " + cube + " -o " + nowhere + ".off", "--output: cannot write"},
           {"quality " + cube + " -o " + nowhere + ".vtu", "--output: cannot write"},
           {"mesh " + cube + " -o " + test::scratch("ok.vtu").string() + " --size nan", "--size: must be a positive number, not 'nan'"},
           {"mesh " + cube + " -o " + test::scratch("ok.vtu").string() + " --size -1", "--size: must be a positive number"},
           {"surface " + cube + " -o " + test::scratch("ok.off").string() + " --size 0", "--size: must be a positive number"},
           {"mesh " + test::scratch("").string() + " -o " + test::scratch("ok.vtu").string(), "a directory, not a file"},
           {"quality " + test::scratch("").string(), "a directory, not a file"},
       }) {
    const auto r = test::run_command(test::bin("plaster") + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(test::scratch("ok.vtu")));
  EXPECT_FALSE(fs::exists(test::scratch("ok.off")));
}

class ShellModels : public ::testing::TestWithParam<const char*> {};

TEST_P(ShellModels, ShellOnlyWritesTheLayers) {
  const std::string name = fs::path(GetParam()).stem().string();
  const fs::path out = test::scratch(name + "_shell.vtu"), report = test::scratch(name + "_shell.json");
  const auto r = test::run_command(test::bin("plaster") + " mesh " + test::source(GetParam()) +
                                   " -o " + out.string() + " --size 1.2 --layers 3 --shell-only --report " +
                                   report.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(report));
  EXPECT_EQ(j["front"]["layers"].get<int>(), 3);
  const Independent ind = check_file(out);
  EXPECT_EQ(ind.non_positive, 0u);
  EXPECT_EQ(ind.overshared_faces, 0u);
  EXPECT_EQ(ind.hexes, 3 * j["front"]["hexes_per_layer"][0].get<std::size_t>());
  // A shell: outer and inner boundary, so its enclosed volume is the layers' volume — overlapping
  // hexes would count twice in the report's sum, so this also shows none overlap.
  EXPECT_NEAR(j["volume"].get<double>(), ind.volume, 1e-9 * ind.volume);
  EXPECT_EQ(ind.open_boundary_edges, 0u);  // outer surface and inner front both closed
  // Neither boundary (the surface, the inner front) intersects itself or the other.
  const test::VtkGrid grid = test::vtk_read_grid(out);
  SurfaceMesh boundary;
  std::vector<SurfaceMesh::VertexHandle> handle(grid.mesh.points.size());
  for (std::size_t v = 0; v < grid.mesh.points.size(); ++v)
    handle[v] = boundary.add_vertex({grid.mesh.points[v].x(), grid.mesh.points[v].y(), grid.mesh.points[v].z()});
  std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> faces;
  for (const Hex& h : grid.mesh.hexes)
    for (const auto& f : kFaces) {
      std::array<int, 4> q = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]}, key = q;
      std::sort(key.begin(), key.end());
      auto& e = faces[key];
      ++e.first;
      e.second = q;
    }
  for (const auto& [key, e] : faces)
    if (e.first == 1) {
      const auto& q = e.second;
      boundary.add_face(handle[q[0]], handle[q[1]], handle[q[2]]);
      boundary.add_face(handle[q[0]], handle[q[2]], handle[q[3]]);
    }
  boundary.garbage_collection();
  EXPECT_EQ(front::self_intersections(boundary).pairs, 0u);
}

INSTANTIATE_TEST_SUITE_P(Shells, ShellModels, ::testing::Values("models/sphere.stl", "models/cube.stl"),
                         [](const auto& info) { return fs::path(info.param).stem().string(); });

TEST(MeshCommand, ProgressOnATerminalOnlyAndNotWithQuiet) {
  const std::string mesh = test::bin("plaster") + " mesh " + test::source("models/torus.stl") + " --size 1.5 -o ";
  // Not a terminal (a pipe): only the one-line summary.
  const auto piped = test::run_command(mesh + test::scratch("progress_pipe.vtu").string());
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find("optimise"), std::string::npos) << piped.err;
  // A terminal (util-linux `script` gives the command a pseudo-terminal): stage, percent, seconds.
  const auto tty = test::run_command("script -qec '" + mesh + test::scratch("progress_tty.vtu").string() +
                                     "' /dev/null");
  ASSERT_EQ(tty.exit_code, 0) << tty.out;
  for (const char* stage : {"surface", "layers", "core", "optimise", "check"})
    EXPECT_NE(tty.out.find(std::string("plaster: ") + stage), std::string::npos) << stage << "\n" << tty.out;
  // The optimiser's percent rises through the sweeps.
  std::vector<int> percents;
  const std::regex optimise_percent("optimise +([0-9]+)%");
  for (auto it = std::sregex_iterator(tty.out.begin(), tty.out.end(), optimise_percent); it != std::sregex_iterator(); ++it)
    percents.push_back(std::stoi((*it)[1]));
  EXPECT_GE(std::set<int>(percents.begin(), percents.end()).size(), 3u) << tty.out;
  EXPECT_TRUE(std::is_sorted(percents.begin(), percents.end())) << tty.out;
  const auto quiet = test::run_command("script -qec '" + mesh + test::scratch("progress_quiet.vtu").string() +
                                       " -q' /dev/null");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("plaster:"), std::string::npos) << quiet.out;
}

TEST(MeshCommand, TightCurvesWithoutLayersStayValid) {
  // With no layers the core meets the surface front, whose mid and centre nodes sit on the curved
  // input; at the cone's Ø0.6 top they would invert split hexes, so they stay on the triangles.
  // (Its default size, given: without --size the nodes left on the triangles put the boundary 1%
  // of the diagonal off the input, and a finer size is taken.) That mesh's minimum is 0.184, and
  // the one made again with the tip's short rim curves treated as smooth is kept, so the warning
  // said is that one's or, should it not be kept, the first mesh's.
  const std::string cone = test::source("models/cone.stl");
  const double size = front::default_size(io::read_surface(cone));
  const fs::path out = test::scratch("cone_no_layers.vtu");
  const auto r = test::run_command(test::bin("plaster") + " mesh " + cone + fmt::format(" --layers 0 --size {:.17g} -o ", size) +
                                   out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.find("surface nodes left on the remeshed triangles") != std::string::npos ||
              r.err.find("feature curves shorter than h") != std::string::npos)
      << r.err;
  const Independent ind = check_file(out);
  expect_valid(ind);
}

TEST(MeshCommand, TheFirstLayerFormsOnARoundedFlange) {
  // The flange's fillets (r 0.4) are strips one long triangle wide. At h 0.75 three hexes of the
  // first layer were inverted with the surface nodes held where the surface split put them: no
  // layers, the tet split met the surface (min SJ 0.243, mean 0.571). Smoothed with the surface
  // nodes sliding on the input, the layer is valid and kept.
  const std::string input = test::source("models/flange.stl");
  const auto [r, out, j] = run_mesh(input, "--size 0.75 -q", "flange_layers");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(j["front"]["layers"].get<int>(), 1) << j["front"];
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.min_sj, 0.29);
  EXPECT_GT(ind.mean_sj, 0.62);
  expect_follows_input(ind, io::read_surface(input));
}

TEST(MeshCommand, WhereTheFrontsLeaveAThinCoreFewerLayersAreKept) {
  // The dumbbell's neck (Ø4, h 1.5): after 4 layers the front there is a thin tube, and the tets
  // that fill it split into hexes no better than about 0.2 (0.16 or 0.2, as rounding in the
  // layers' smoothing goes). The mesher then tries fewer layers (the same layers, only the core
  // and what follows again) and keeps the better mesh.
  const std::string input = test::source("models/dumbbell.stl");
  const auto [r, out, j] = run_mesh(input, "--size 1.5 -q", "dumbbell");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json& trials = j["front"]["layer_trials"];
  ASSERT_GE(trials.size(), 2u) << j["front"];
  const int reached = trials[0]["layers"].get<int>(), kept = j["front"]["layers"].get<int>();
  const double min_reached = trials[0]["min_scaled_jacobian"].get<double>();
  EXPECT_LT(kept, reached);
  EXPECT_GE(kept, 1);  // the first layer always stays
  EXPECT_LT(min_reached, 0.25) << trials;
  EXPECT_NE(j["front"]["stop_reason"].get<std::string>().find("kept"), std::string::npos) << j["front"];
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.min_sj, min_reached + 0.05);
  EXPECT_EQ(static_cast<std::size_t>(kept), j["front"]["hexes_per_layer"].size());
  expect_follows_input(ind, io::read_surface(input));

  // With the layer count chosen (--layers) it stands: the mesh of all the layers, nothing retried
  // (its minimum is the trial's, from the optimiser's first phases, or higher: the last phase
  // never lowers it and raises the worst corners further, 0.222 → 0.231, but not to what the
  // fewer layers give).
  const auto [chosen, chosen_out, chosen_j] =
      run_mesh(input, fmt::format("--size 1.5 --layers {} -q", reached), "dumbbell_chosen");
  ASSERT_EQ(chosen.exit_code, 0) << chosen.err;
  EXPECT_EQ(chosen_j["front"]["layers"].get<int>(), reached);
  EXPECT_FALSE(chosen_j["front"].contains("layer_trials"));
  const double chosen_min = check_file(chosen_out).min_sj;
  EXPECT_GE(chosen_min, min_reached - 1e-12);
  EXPECT_LT(chosen_min, ind.min_sj - 0.02) << min_reached;
}

TEST(MeshCommand, TwoLayersFewerAreKeptPastOneThatDidNotHelpWhenTheyGainMore) {
  // tests/data/filleted_block.stl (gmsh's tessellation of cad_parts/filleted_block.geo: a 30 ×
  // 20 × 10 block, every edge filleted 2) at h 0.9559, the size its default retries end at: 8
  // layers, deeper than the fillets, fold at their axes (0.233 after the optimiser's first
  // phases), 7 do worse (0.203), 6 much better (0.312; the final mesh 0.344, where 8 ended at
  // 0.283). At h 0.956 the trials already went 8, 7, 6 one by one: which counts help moves with
  // the last digits of h, so the kept count is checked against the rule applied to the trials
  // the report lists: one layer fewer than the mesh kept so far needs 0.01 more (or to reach
  // 0.3), two fewer 0.05.
  const std::string input = test::source("tests/data/filleted_block.stl");
  const auto [r, out, j] = run_mesh(input, "--size 0.9559 -q", "filleted_block");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json& trials = j["front"]["layer_trials"];
  ASSERT_GE(trials.size(), 2u) << j["front"];
  int kept = trials[0]["layers"].get<int>();
  double kept_min = trials[0]["min_scaled_jacobian"].get<double>();
  for (std::size_t t = 1; t < trials.size(); ++t) {
    const int layers = trials[t]["layers"].get<int>();
    const double min = trials[t]["min_scaled_jacobian"].get<double>(), gain = min - kept_min;
    if (kept - layers >= 2 ? gain >= 0.05 : gain >= 0.01 || (gain > 0 && min >= 0.3)) kept = layers, kept_min = min;
  }
  EXPECT_EQ(j["front"]["layers"].get<int>(), kept) << trials;
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.min_sj, 0.3) << trials;
  expect_follows_input(ind, io::read_surface(input));
}

// Meshes `input` without --size. Where the accuracy retries end depends on the last bits of the
// arithmetic, so the mesh must not be poor (under 0.25) in any build; where the warning says a
// finer size was used (0.7 or 0.49 of a coarser one), the size and minimum it states are checked
// against the mesh written, and the mesh must reach 0.3.
namespace {
// A mesh (report `j`, re-read `ind`) the finer-size trial made at `factor` of a size `coarser`
// whose mesh had minimum `coarser_min`.
void expect_kept_finer_mesh(const nlohmann::json& j, const Independent& ind, double coarser, double coarser_min,
                            double factor) {
  EXPECT_LT(coarser_min, 0.3);  // the trial waits for less than issue 6's goal
  EXPECT_NEAR(j["size"].get<double>(), factor * coarser, factor * 5e-4 * coarser);  // the warning's 4 digits
  EXPECT_TRUE(j["seconds"].contains("retries"));
  EXPECT_GE(ind.min_sj, coarser_min + 0.05 - 5e-4);
  EXPECT_GT(ind.min_sj, 0.3);
}

void expect_not_poor_finer_where_warned(const std::string& input, const std::string& name) {
  const auto [r, out, j] = run_mesh(input, "-q", name);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GE(ind.min_sj, 0.25);
  expect_follows_input(ind, io::read_surface(input));
  const std::string warnings = j["warnings"].dump();
  std::smatch m;
  if (!std::regex_search(warnings, m, std::regex("at size ([0-9.]+) its minimum scaled Jacobian was ([0-9.]+), "
                                                 "so (0.7|0.49) of it was used")))
    return;
  expect_kept_finer_mesh(j, ind, std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
}

// The finer-size trial on a part whose default size meshes within the accuracy limits but below
// 0.3 and whose trial goes two steps: runs `plaster mesh` on `input` without --size, checks that
// the mesh kept is at 0.49 of the default size and reaches 0.3, and returns the report of a run
// at the trial's first step, 0.7 of the default size (for the test to check why the trial went
// on past it).
nlohmann::json expect_kept_two_steps_finer(const std::string& input, const std::string& name) {
  const auto [r, out, j] = run_mesh(input, "-q", name);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const Independent ind = check_file(out);
  expect_valid(ind);
  expect_follows_input(ind, io::read_surface(input));
  std::smatch m;
  const std::string warnings = j["warnings"].dump();
  EXPECT_TRUE(std::regex_search(warnings, m, std::regex("meshed at size ([0-9.]+): the default size ([0-9.]+) was too "
                                                        "coarse \\(its minimum scaled Jacobian was ([0-9.]+)\\)")))
      << warnings;
  if (m.empty()) return {};
  const double size = std::stod(m[1]), first = std::stod(m[2]), first_min = std::stod(m[3]);
  EXPECT_NEAR(size, 0.49 * first, 0.49 * 5e-4 * first);  // two steps of 0.7, to the warning's 4 digits
  EXPECT_NEAR(j["size"].get<double>(), size, 5e-4 * size);
  expect_kept_finer_mesh(j, ind, first, first_min, 0.49);
  // The first step's size from the kept one's, in full: the trial multiplied by 0.7 twice.
  const auto [r7, out7, j7] =
      run_mesh(input, fmt::format("--size {} -q", j["size"].get<double>() / 0.7), name + "_first_step");
  EXPECT_EQ(r7.exit_code, 0) << r7.err;
  return j7;
}
}  // namespace

TEST(MeshCommand, APartStillPoorAfterTheRemediesIsMeshedAtAFinerSize) {
  // tests/data/block_with_thin_fin.stl (gmsh's tessellation of a 30 × 30 × 10 block with a fin
  // 0.4 thick, 26 long and 8 tall on top). In the -march=native build the default 4.14 is
  // retried for accuracy down to 1.33, where the hexes across the fin end at 0.255 (no remedy
  // runs: they wait for 0.25); at 0.7 of that size they reach 0.310 (a binary whose trial waited
  // for 0.25 too wrote the 0.255 mesh).
  expect_not_poor_finer_where_warned(test::source("tests/data/block_with_thin_fin.stl"), "block_with_thin_fin");
}

TEST(MeshCommand, AFinerSizeOutsideTheAccuracyLimitsGoesOnePastIt) {
  // tests/data/occt_solid.stl: gmsh 4.8.4's tessellation of OpenCASCADE's sample
  // data/occ/solid.brep (Debian occt-misc, LGPL-2.1 with the OCCT exception), a 240 × 60 × 20 bar
  // with rounded ends and holes. In the -march=native build the default 15.05 is within the
  // accuracy limits at 0.284; at 0.7 of it the mesh reaches 0.350 but is 0.79% of the diagonal
  // from the input, so it is refused as less accurate and the trial goes on as the default size's
  // retries would; 0.49 of it (7.375) reaches 0.337 at 0.28%.
  const nlohmann::json first_step = expect_kept_two_steps_finer(test::source("tests/data/occt_solid.stl"), "occt_solid");
  ASSERT_FALSE(first_step.is_null());
  const double distance = first_step["check"]["boundary_distance_over_diagonal"].get<double>();
  const double volume = std::abs(first_step["check"]["volume_error"].get<double>());
  EXPECT_TRUE(distance > 0.005 || volume > 0.01) << distance << " " << volume;  // outside the accuracy limits
}

TEST(MeshCommand, AFinerSizeKeptButStillPoorGoesOnePastIt) {
  // tests/data/block_with_fin_0.45.stl (gmsh's tessellation of a 12 × 12 × 3 block with a fin
  // 0.45 thick, 10 long and 3 tall on top). In the -march=native build the default 1.70 ends at
  // 0.193 across the fin, 0.7 of it at 0.250 — kept (0.05 higher) but below issue 6's 0.3 — and
  // 0.49 of it (0.833) at 0.350 (a binary that stopped at the first kept size wrote 0.250).
  const nlohmann::json first_step =
      expect_kept_two_steps_finer(test::source("tests/data/block_with_fin_0.45.stl"), "block_with_fin");
  ASSERT_FALSE(first_step.is_null());
  EXPECT_LT(first_step["min_scaled_jacobian"].get<double>(), 0.3);  // kept, but still below the goal
  EXPECT_LE(first_step["check"]["boundary_distance_over_diagonal"].get<double>(), 0.005);
  EXPECT_LE(std::abs(first_step["check"]["volume_error"].get<double>()), 0.01);
}

TEST(MeshCommand, BoundaryNodesOnSharpEdgesStayOnThem) {
  // The optimiser slides feature nodes along the input's feature curves: on the L-bracket's
  // straight edges every boundary node near one (within 0.05 h) must still lie on it.
  const std::string input = test::source("models/lbracket.stl");
  const auto [r, out, j] = run_mesh(input, "--size 2 -q", "lbracket_edges");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SurfaceMesh surface = io::read_surface(input);
  const std::vector<char> sharp = front::sharp_edges(surface, 40);
  std::vector<std::pair<Vec3, Vec3>> edges;
  for (auto e : surface.edges())
    if (sharp[e.idx()]) {
      const auto h = surface.halfedge_handle(e, 0);
      const auto a = surface.point(surface.from_vertex_handle(h)), b = surface.point(surface.to_vertex_handle(h));
      edges.push_back({Vec3(a[0], a[1], a[2]), Vec3(b[0], b[1], b[2])});
    }
  ASSERT_GT(edges.size(), 20u);
  std::size_t near_edges = 0;
  for (const Vec3& p : boundary_nodes(check_file(out))) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : edges) {
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * (b - a) - p).norm());
    }
    if (d > 0.1) continue;
    ++near_edges;
    EXPECT_LT(d, 1e-9 * bounding_diagonal(surface)) << "node (" << p.transpose() << ") off the edge";
  }
  EXPECT_GT(near_edges, 100u);
}

TEST(MeshCommand, ThinPlateFrontsStopWhereTheirHexesWouldOverlap) {
  // The plate is thinner than 2h: a second layer from each side would cross the other side's.
  // The front stops, the report counts the overlapping hex pairs the BVH found in that layer, and
  // the mesh written is valid and fills the plate.
  const auto [r, out, j] = run_mesh(test::source("models/plate.stl"), "-q", "plate_front");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The layer that would cross the other side is refused — for its inverted or flat hexes (what
  // its smoothing could not untangle), its front or its overlapping hexes, whichever is checked
  // first — and its overlaps are counted.
  const std::string stop = j["front"]["stop_reason"].get<std::string>();
  EXPECT_TRUE(stop.find("collide") != std::string::npos || stop.find("overlap") != std::string::npos ||
              stop.find("inverted") != std::string::npos || stop.find("scaled Jacobian") != std::string::npos)
      << j["front"];
  EXPECT_LE(j["front"]["layers"].get<int>(), 2) << j["front"];
  EXPECT_GT(j["front"]["collisions"].get<int>(), 100) << j["front"];
  const Independent ind = check_file(out);
  EXPECT_EQ(ind.non_positive, 0u);
  EXPECT_EQ(ind.overshared_faces, 0u);
  EXPECT_NEAR(ind.volume, std::abs(surface_volume(io::read_surface(test::source("models/plate.stl")))),
              0.01 * ind.volume);
}

TEST(MeshCommand, APartTooThinForALayerIsToldTheSizeThatGivesItOne) {
  // A 30 × 30 × 2 slab at h 3: the two sides' first fronts cross (over 100 pairs of faces, in
  // builds with and without -march=native; at 2.4, near the threshold, one of them had a
  // layer), so no layer forms; the warning gives the slab's thickness where they meet and 0.7 of
  // it as a size, and at that size the slab has a layer.
  const fs::path input = test::scratch("slab_2.stl");
  io::write_surface(input, test::faceted_box(30, 30, 2));
  const auto [r, out, j] = run_mesh(input.string(), "--size 3 -q", "slab_coarse");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(j["front"]["layers"].get<int>(), 0) << j["front"];
  EXPECT_NE(j["warnings"].dump().find("(the part is 2 thick there: a --size of 1.4 or less may let a layer form)"),
            std::string::npos)
      << j["warnings"];
  const auto [r2, out2, j2] = run_mesh(input.string(), "--size 1.4 -q", "slab_advised");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_GE(j2["front"]["layers"].get<int>(), 1) << j2["front"];
  expect_valid(check_file(out2));
}

TEST(MeshCommand, WithoutSizeRetriesSmallerWhereTheDefaultIsTooCoarse) {
  // Two bodies far apart make the default size (from the bounding box) too coarse for the cone's
  // Ø0.6 tip; without --size the mesher must find a size that works and say which.
  const std::string input = test::source("tests/data/cone_and_cube.stl");
  const double default_size = front::default_size(io::read_surface(input));
  const auto [r, out, j] = run_mesh(input, "", "cone_and_cube");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double size = j["size"].get<double>();
  EXPECT_LT(size, default_size);
  EXPECT_NE(r.err.find(fmt::format("meshed at size {:.4g}", size)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too coarse"), std::string::npos) << r.err;
  // The default size is given up on its front, before any hex is made.
  EXPECT_NE(r.err.find("before any hex"), std::string::npos) << r.err;
  // The report's stage seconds are the kept size's; the sizes given up are "retries", and each
  // size tried is in "size_trials": the default first, refused there, and one kept, the size used.
  EXPECT_GT(j["seconds"].value("retries", 0.0), 0.0) << j["seconds"];
  const nlohmann::json& sizes = j["size_trials"];
  ASSERT_GE(sizes.size(), 2u) << sizes;
  EXPECT_NEAR(sizes[0]["size"].get<double>(), default_size, 1e-12);
  EXPECT_TRUE(sizes[0]["min_scaled_jacobian"].is_null());
  EXPECT_NE(sizes[0]["outcome"].get<std::string>().find("before any hex"), std::string::npos) << sizes[0];
  int kept = 0;
  double given_up = 0;
  for (const nlohmann::json& trial : sizes) {
    if (!trial["kept"].get<bool>()) {
      given_up += trial["seconds"].get<double>();
      EXPECT_FALSE(trial["outcome"].get<std::string>().empty()) << trial;  // why it was given up
      continue;
    }
    ++kept;
    EXPECT_EQ(trial["size"].get<double>(), size);
    EXPECT_NEAR(trial["min_scaled_jacobian"].get<double>(), j["min_scaled_jacobian"].get<double>(), 1e-12);
  }
  EXPECT_EQ(kept, 1) << sizes;
  EXPECT_LE(given_up, j["seconds"]["retries"].get<double>() + 1e-6) << sizes;
  double stages = 0;
  for (const auto& [stage, seconds] : j["seconds"].items())
    if (stage != "total") stages += seconds.get<double>();
  EXPECT_LE(stages, j["seconds"]["total"].get<double>()) << j["seconds"];
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_NEAR(ind.volume, std::abs(surface_volume(io::read_surface(input))), 0.01 * ind.volume);
  // On a terminal the progress line says that it is retrying, and at which size.
  const auto tty = test::run_command("script -qec '" + test::bin("plaster") + " mesh " + input + " -o " +
                                     test::scratch("cone_and_cube_tty.vtu").string() + "' /dev/null");
  ASSERT_EQ(tty.exit_code, 0) << tty.out;
  EXPECT_NE(tty.out.find(fmt::format("(retry at h {:.4g})", size)), std::string::npos) << tty.out;
}

TEST(MeshCommand, WithoutSizeRetriesUntilTheVolumeOfAThinShaftIsWithinOnePercent) {
  // A CAD-style shaft Ø1 × 60: the default size (diagonal / 60 = 1) fails, and meshes at the
  // sizes below it lose 7% and 2.7% of the volume to chords across the round; three tries of
  // 0.7 each ended 1.1% off. The retries must end within 1%, checked on the written file.
  constexpr double kRadius = 0.5, kLength = 60;
  constexpr int kSides = 48;
  const fs::path input = test::scratch("shaft.stl");
  io::write_surface(input, test::faceted_cylinder(kRadius, kLength, kSides));
  const auto [r, out, j] = run_mesh(input.string(), "-q", "shaft");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(j["warnings"].dump().find("volume is"), std::string::npos) << j["warnings"].dump();
  const Independent ind = check_file(out);
  expect_valid(ind);
  const double prism = 0.5 * kSides * kRadius * kRadius * std::sin(2 * std::numbers::pi / kSides) * kLength;
  EXPECT_NEAR(ind.volume, prism, 0.01 * prism);
}

TEST(MeshCommand, WithoutSizeRetriesUntilTheBoundaryIsWithinHalfAPercentOfTheDiagonal) {
  // The CAD cylinder's default size (1.855, a tenth of its diagonal: its median edge is 5) leaves
  // the boundary 0.9% of the diagonal from the round (at 5 it lost 4.8% of its volume).
  // Without --size both of issue 6's accuracy goals must hold on the written file.
  const std::string input = test::source("models/cad_cylinder.stl");
  const auto [r, out, j] = run_mesh(input, "-q", "cad_cylinder_default");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(j["warnings"].dump().find("from the input;"), std::string::npos) << j["warnings"].dump();
  const Independent ind = check_file(out);
  expect_valid(ind);
  expect_follows_input(ind, io::read_surface(input));
}

TEST(MeshCommand, WithoutSizeAFacetedPlateIsMeshedWithHexesAcrossItsThickness) {
  // A 30 × 30 × 1 plate exported as 12 triangles: its median edge (30) made the default size;
  // the retries ended at 2.7 with min scaled Jacobian 0.17 and mean 0.43, hexes spanning the
  // plate. The default is now the plate's thickness.
  const fs::path input = test::scratch("faceted_plate.stl");
  io::write_surface(input, test::faceted_box(30, 30, 1));
  const auto [r, out, j] = run_mesh(input.string(), "-q", "faceted_plate");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LE(j["size"].get<double>(), 1.0 + 1e-9);
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.min_sj, 0.25);
  EXPECT_GT(ind.mean_sj, 0.55);
  expect_follows_input(ind, io::read_surface(input.string()));
}

TEST(MeshCommand, WithoutSizeABoxExportedAsTwelveTrianglesIsMeshedWithLayers) {
  // A 10 mm cube exported as 12 triangles: from its median edge (10) the default size was the
  // cube, one hex across — 96 split tetrahedra, no layer. At most a tenth of the diagonal: layers
  // follow its faces.
  const fs::path input = test::scratch("faceted_cube.stl");
  io::write_surface(input, test::faceted_box(10, 10, 10));
  const auto [r, out, j] = run_mesh(input.string(), "-q", "faceted_cube");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LE(j["size"].get<double>(), std::sqrt(300.0) / 10 + 1e-9);
  EXPECT_GE(j["front"]["layers"].get<int>(), 1) << j["front"];
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.hexes, 1000u);
  EXPECT_GT(ind.min_sj, 0.3);
  expect_follows_input(ind, io::read_surface(input.string()));
}

TEST(MeshCommand, AChamferNarrowerThanTheSizeEndsAboveTheTargetMinimum) {
  // A 40 × 10 × 40 block with one edge chamfered 0.3 (a strip 0.42 wide) at h 3: the remesher's
  // slivers along the strip left hexes at scaled Jacobian 0.063. With the strip's triangles
  // flipped to cross it, the first mesh is over 0.3 with its chamfer kept (where rounding makes
  // it come out under 0.25, as without -march=native, the strips trial smooths the strip over and
  // lifts it); either way the mesh is valid, over 0.29 and within 0.5% of the diagonal.
  const fs::path input = test::scratch("chamfered_block.off");
  io::write_surface(input, test::extruded_polygon({{0, 0}, {40, 0}, {40, 9.7}, {39.7, 10}, {0, 10}}, 40));
  const auto [r, out, j] = run_mesh(input.string(), "--size 3 -q", "chamfered_block");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_GT(ind.min_sj, 0.29);
  expect_follows_input(ind, io::read_surface(input.string()));
}

TEST(MeshCommand, ABracketPoorAtItsChamfersIsMeshedAgainWithTheirCurvesSmooth) {
  // tests/data/lbracket_chamfered.stl: an L-bracket 60 × 40 × 40, 6 thick, every edge chamfered
  // 0.5 (tests/bench/cad_parts/lbracket_chamfer_0.5.geo, tessellated by gmsh), at h 2.75. Where
  // three chamfer strips (0.71 wide, 0.26 h) meet at a corner, the triangles between their curves
  // are slivers and the first mesh's minimum is 0.16 (0.18 without -march=native), so the strips
  // trial meshes it again with those curves smooth (0.26) and keeps that mesh with a warning. A
  // first mesh that gets over 0.25 with the chamfers kept would not take the trial and fail here:
  // then this part no longer tests it. (At h 3 the first mesh came out 0.20 or 0.14 with the
  // layers' mids and centres left where their smoothing put them or not; at 2.75, 0.16 either way.)
  // Over 0.21: the first mesh's 0.16 plus the trial's required gain of 0.05.
  expect_remedy_kept(test::source("tests/data/lbracket_chamfered.stl"), "--size 2.75 -q", "lbracket_chamfered",
                     "were treated as smooth", 0.21);
}

TEST(MeshCommand, TheCeilingCountsOnlyTheFeatureCurvesTheMeshFollows) {
  // The same block at h 5.54: its mesh with the strips' curves treated as smooth is kept (0.234
  // from 0.150). Its remeshed surface still has sharp edges there, laid across the strips, one
  // 11.9° from a chamfer's curve: counted as features they gave a ceiling of 0.206, under the
  // mesh's minimum, as the mesh's nodes on them slide on the surface, not along a curve.
  // (At that size the boundary may be 0.3 h off, over 0.5% of the diagonal.)
  const auto [r, out, j] = run_mesh(test::source("tests/data/block_chamfered_0.8.stl"), "--size 5.54 -q",
                                    "block_chamfered_08_coarse");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(j["warnings"].dump().find("were treated as smooth"), std::string::npos) << j["warnings"].dump();
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_LE(ind.min_sj, j["surface"]["scaled_jacobian_ceiling"].get<double>());
}

TEST(MeshCommand, APyramidsNarrowTipCapsItsMeshAtWhatThreeEdgesInItsConeSpan) {
  // A triangular pyramid 12 high, its side edges at atan(1/3) = 18.4° from its axis (a pencil's
  // point), at h 2: its tip's faces meet at 31.8°, which sin 31.8° = 0.527 would allow, but every
  // hex corner at the tip has its edges in the tip's cone, and three unit vectors there span at
  // most what its edges do: (3√3 / 2) sin² 18.4° cos 18.4° = 0.246. The split hex at the tip has
  // the tip's three edges as its own, so the mesh reaches that, and no more.
  const double half_angle = std::atan(1.0 / 3), radius = 12 * std::tan(half_angle);
  std::vector<Vec3> points{{0, 0, 12}};
  for (int i = 0; i < 3; ++i)
    points.emplace_back(radius * std::cos(2 * M_PI * i / 3), radius * std::sin(2 * M_PI * i / 3), 0);
  const fs::path input = test::scratch("pyramid.off");
  io::write_surface(input, triangle_surface(points, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}));
  const auto [r, out, j] = run_mesh(input.string(), "--size 2 -q", "pyramid");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double cone = 1.5 * std::sqrt(3.0) * std::pow(std::sin(half_angle), 2) * std::cos(half_angle);
  const nlohmann::json& tip = j["surface"]["narrowest_corner_cone"];
  EXPECT_NEAR(tip["scaled_jacobian_ceiling"].get<double>(), cone, 1e-12);
  EXPECT_NEAR(j["surface"]["scaled_jacobian_ceiling"].get<double>(), cone, 1e-12);
  EXPECT_NEAR(tip["at"][2].get<double>(), 12, 1e-12);
  // cos 31.8° = cos² 18.4° + sin² 18.4° cos 120° = 0.85: the angle alone would allow more.
  EXPECT_NEAR(j["surface"]["sharpest_feature_corner"]["degrees"].get<double>(), std::acos(0.85) * 180 / M_PI, 1e-9);
  EXPECT_NE(j["warnings"].dump().find("(0, 0, 12) fit in a narrow cone"), std::string::npos) << j["warnings"].dump();
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_NEAR(ind.min_sj, cone, 1e-9);
}

TEST(MeshCommand, ABlockPoorAtItsNarrowChamfersIsMeshedAgainWithItsSurfaceRefinedThere) {
  // tests/data/block_chamfered_0.8.stl: a 50 × 30 × 12 block, every edge chamfered 0.8 (strips
  // 1.13 wide; tests/bench/cad_parts/block_chamfer_0.8.geo, tessellated by gmsh), at h 3.96, its
  // default size. The strips' triangles keep corners near 12° and the first mesh's minimum is
  // 0.232 (0.227 without -march=native); smoothing the strips over would put the boundary about
  // 1% of the diagonal off, so that trial is not kept, but the mesh with the surface remeshed
  // finer around the slivers is (0.345; 0.350), with a warning. The size is given: without it,
  // the sanitizer build's first mesh was 0.51% of the diagonal off and retried at 1.94, where
  // it is not poor. A first mesh over 0.25 would take no trial and fail here: then this part no
  // longer tests it.
  expect_remedy_kept(test::source("tests/data/block_chamfered_0.8.stl"), "--size 3.96 -q", "block_chamfered_08",
                     "remeshed finer around", 0.3);
}

TEST(MeshCommand, ACubePoorAtATinyBossIsMeshedAgainWithItsShortCurvesSmooth) {
  // A 20 mm cube with a 1 × 1 × 0.1 boss on top, at h 5: the boss's 12 sharp edges, in curves
  // shorter than h, stay features (the remeshed surface has a 5.7° edge along them), the first
  // layer cannot form at the boss's foot and the all-core mesh has a minimum of 0.073; with those
  // curves treated as smooth (the surface 0.1 off, 0.29% of the diagonal) it has layers and a
  // minimum over 0.35.
  const fs::path input = test::scratch("cube_with_boss.off");
  io::write_surface(input, test::cube_with_boss(20, 1, 0.1));
  const nlohmann::json j = expect_remedy_kept(input.string(), "--size 5 -q", "cube_with_boss", "shorter than h", 0.3);
  EXPECT_GT(j.value("/front/layers"_json_pointer, 0), 0);
}

TEST(MeshCommand, ARemedyWhoseMeshReachesTheGoalEndsTheRemedies) {
  // tests/data/cube_with_boss_0.3.off (a 20 mm cube with a 1 × 1 × 0.3 boss) at h 2: the first
  // mesh is poor at the boss; in the -march=native build the boss's short curves smoothed reach
  // 0.349 and the next remedy, the surface remeshed finer around its slivers (0.267 when it was
  // tried too), is not tried. (The smoothed boss leaves the boundary 0.19 off, 0.54% of the
  // diagonal: kept as no less accurate than the first mesh, the size being given. Without
  // -march=native it is 0.64% off and not kept; then there is no such remedy to stop at.)
  const auto [r, out, j] = run_mesh(test::source("tests/data/cube_with_boss_0.3.off"), "--size 2 -q", "cube_with_boss_goal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Independent ind = check_file(out);
  expect_valid(ind);
  ASSERT_TRUE(j.contains("remedy_trials")) << j.dump();
  const nlohmann::json& trials = j["remedy_trials"];
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const std::string outcome = trials[t]["outcome"].get<std::string>();
    const bool accepted = outcome.empty() || outcome.rfind("a later remedy", 0) == 0;
    if (accepted && trials[t]["min_scaled_jacobian"].get<double>() >= 0.3) {
      EXPECT_EQ(t + 1, trials.size()) << "a remedy was tried after one that reached 0.3: " << trials;
    }
  }
  if (trials.front()["kept"].get<bool>()) {
    EXPECT_EQ(trials.front()["remedy"], "short curves smoothed");
    EXPECT_NEAR(trials.front()["min_scaled_jacobian"].get<double>(), ind.min_sj, 1e-9);
    EXPECT_GE(ind.min_sj, 0.3);
  }
}

TEST(MeshCommand, TheHtmlReportShowsTheWarningsAndTheRemediesTried) {
  // The cube with a tiny boss of the test above, its report as a page: the warning that names
  // the remedy kept, and the table of the remedies tried, the kept one marked.
  const fs::path input = test::scratch("cube_with_boss_html.off");
  io::write_surface(input, test::cube_with_boss(20, 1, 0.1));
  const fs::path out = test::scratch("cube_with_boss_html.vtu"), page = test::scratch("cube_with_boss.html");
  const auto r = test::run_command(test::bin("plaster") + " mesh " + input.string() + " -o " + out.string() +
                                   " --size 5 -q --report " + page.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = test::file_text(page);
  EXPECT_NE(html.find("<h2>Warnings</h2>"), std::string::npos);
  EXPECT_NE(html.find("shorter than h"), std::string::npos);
  const std::size_t table = html.find("<h2>Remedies tried</h2>");
  ASSERT_NE(table, std::string::npos);
  EXPECT_NE(html.find("<tr><td>short curves smoothed</td><td>5</td>", table), std::string::npos);
  EXPECT_NE(html.find("<td>yes</td>", table), std::string::npos);
  EXPECT_EQ(html.find("<h2>Sizes tried</h2>"), std::string::npos);  // --size given: one size
}

TEST(MeshCommand, AKnifeEdgeWhoseFirstLayerIsPoorIsMeshedWithoutLayers) {
  // A 40 × 4 bar with a 25° knife edge 9 long, extruded 20, as a CAD export (long triangles), at
  // h 3. At the knife edge the first layer's hexes end at 0.14 (one offset node per surface node
  // cannot follow a 25° edge); without the layer the core reaches 0.28 there (a hex at a 25°
  // edge cannot exceed sin 25° = 0.42).
  const fs::path input = test::scratch("knife_edge.off");
  io::write_surface(input, test::extruded_polygon({{0, 0}, {40, 0}, {40, 4}, {0, 4}, {-9, 2}}, 20));
  const nlohmann::json j = expect_remedy_kept(input.string(), "--size 3 -q", "knife_edge", "no hex layer was kept", 0.2);
  EXPECT_EQ(j.value("/front/layers"_json_pointer, -1), 0);
}

TEST(MeshCommand, AMeshThatWouldFailItsCheckWithItsLayersIsMadeWithoutThem) {
  // tests/data/cube_with_boss_0.3.off: a 20 mm cube with a 1 × 1 × 0.3 boss on top (28
  // triangles), at h 3. The core inside the one layer the front adds leaves split hexes inverted
  // at the boss's foot (19; 11 after untangling): that was a failed self-check, exit 1. Now the
  // mesh is made again without the layer, and that one is valid (min 0.220). Which split hexes
  // invert depends on the last bits of the arithmetic (this build's -march=native); where none
  // does, the layer stays and there is nothing to say.
  const std::string input = test::source("tests/data/cube_with_boss_0.3.off");
  const auto [r, out, j] = run_mesh(input, "--size 3 -q", "cube_with_tall_boss");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Independent ind = check_file(out);
  expect_valid(ind);
  expect_follows_input(ind, io::read_surface(input));
  if (j["front"]["layers"].get<int>() == 0 && j["front"].contains("layer_trials")) {
    EXPECT_NE(j["warnings"].dump().find("no hex layer kept"), std::string::npos) << j["warnings"].dump();
    EXPECT_LT(j["front"]["layer_trials"][0]["min_scaled_jacobian"].get<double>(), 0.01);
  }
}

TEST(MeshCommand, AnInsideOutInputMeshesLikeItsRightWayOutCopy) {
  // Every face of the cube reversed: flipped and meshed at the default size, the volume compared
  // with the oriented part's (it was compared with the input's negative one: "-200% off", and
  // three needless retries, each finer).
  const SurfaceMesh cube = io::read_surface(test::source("models/cube.stl"));
  const fs::path input = test::scratch("inside_out_cube.stl");
  io::write_surface(input, test::turned_inside_out(cube));
  const auto [r, out, j] = run_mesh(input.string(), "-q", "inside_out_cube");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string warnings = j["warnings"].dump();
  EXPECT_NE(warnings.find("inside-out"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("volume"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("too coarse"), std::string::npos) << warnings;
  EXPECT_EQ(j["size"].get<double>(), front::default_size(io::read_surface(input)));  // no retry
  EXPECT_LT(std::abs(j["check"]["volume_error"].get<double>()), 0.01);
  const Independent ind = check_file(out);
  expect_valid(ind);
  EXPECT_NEAR(ind.volume, std::abs(surface_volume(cube)), 0.01 * ind.volume);
}

TEST(MeshCommand, APartFarFromTheOriginMeshesLikeItsCopyAtIt) {
  // The sphere moved to (1e6, 2e6, -3e6) (a CAD part placed in plant coordinates), written with
  // 17 digits. Volumes summed over tets from the origin cancel there to noise: a sphere of radius
  // 10 at that place came out 15% too large, and the automatic size retried to 0.31 of itself
  // (5.6M hexes, 171 s) and still warned that the volume was 15% off; this one failed the test
  // after 30 s of retries.
  const SurfaceMesh sphere = io::read_surface(test::source("models/sphere.stl"));
  SurfaceMesh far = sphere;
  for (auto v : far.vertices()) far.set_point(v, far.point(v) + OpenMesh::Vec3d(1e6, 2e6, -3e6));
  const fs::path input = test::scratch("far_sphere.off");
  io::write_surface(input, far);
  const auto [r, out, j] = run_mesh(input.string(), "-q", "far_sphere");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto [r0, out0, j0] = run_mesh(test::source("models/sphere.stl"), "-q", "sphere_at_origin");
  ASSERT_EQ(r0.exit_code, 0) << r0.err;
  const std::string warnings = j["warnings"].dump();
  EXPECT_EQ(warnings.find("volume"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("too coarse"), std::string::npos) << warnings;
  EXPECT_NEAR(j["size"].get<double>(), j0["size"].get<double>(), 1e-6 * j0["size"].get<double>());
  EXPECT_LT(std::abs(j["check"]["volume_error"].get<double>()), 0.01);
  EXPECT_NEAR(j["hexes"].get<double>(), j0["hexes"].get<double>(), 0.02 * j0["hexes"].get<double>());
  const Independent ind = check_file(out);
  expect_valid(ind);
  expect_follows_input(ind, far);
  EXPECT_NEAR(ind.min_sj, j0["min_scaled_jacobian"].get<double>(), 0.02);
}

TEST(MeshCommand, ABinaryStlWhoseFloatsFoldAPartFarFromTheOriginSaysWhy) {
  // The sphere at 0.25 and at 0.2 of its size (radius 1.25 and 1), moved to (1e6, 2e6, -3e6) and
  // written as binary STL: its floats there are 0.25 apart, so at 0.25 some faces cross and at
  // 0.2 some lose a vertex to a neighbour's. Either refusal names that cause. (At 0.3 the only
  // defects are 2 faces repeating a vertex and 1 of zero area, which are repaired.)
  for (const auto& [scale, defect] :
       {std::pair{0.25, "self-intersecting"}, {0.2, "faces are degenerate (repeat a vertex)"}}) {
    SurfaceMesh far = io::read_surface(test::source("models/sphere.stl"));
    for (auto v : far.vertices()) far.set_point(v, scale * far.point(v) + OpenMesh::Vec3d(1e6, 2e6, -3e6));
    const fs::path input = test::scratch("far_float_sphere.stl");
    io::write_surface(input, far);
    const auto [r, out, j] = run_mesh(input.string(), "-q", "far_float_sphere");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(defect), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("its coordinates are floats (as binary STL stores them), 0.25 apart"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

namespace {
// `plaster mesh MODEL --size SIZE` refused as too coarse: exit 1, an error with `reason` that
// advises a smaller --size (not an internal error), and no file.
void expect_size_refused(const std::string& model, const std::string& size, const std::string& reason) {
  const fs::path out = test::scratch("refused_at_" + size + ".vtu");
  const auto r = test::run_command(test::bin("plaster") + " mesh " + test::source(model) + " --size " + size +
                                   " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("plaster: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("smaller --size"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
}  // namespace

TEST(MeshCommand, AChosenSizeTooCoarseIsAnErrorNotACrashAndWritesNothing) {
  // With --size the user's choice stands: no retry, exit 1 with the reason, no file.
  expect_size_refused("models/cone.stl", "1.2", "models/cone.stl");
}

TEST(MeshCommand, ASizeNearThePartsOwnIsAnErrorNamingWhatItDidToTheSurface) {
  // The sphere (17.3 across) at h 8 was remeshed to a tetrahedron turned inside out, which the void
  // fill took for a cavity: "TetGen produced no tetrahedra". Now the surface stage says so.
  expect_size_refused("models/sphere.stl", "8", "remeshing to size 8 turned the surface inside out");
}

TEST(MeshCommand, FewerLayersThanAskedForAreAWarningWithTheReason) {
  // --layers 2 on the wedge, whose 15° edge inverts the first layer: the core fills the part, and
  // the user is told why the layers asked for are not there.
  const auto [r, out, j] = run_mesh(test::source("models/wedge.stl"), "--size 1 --layers 2", "wedge_layers");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex warning(
      "0 of the 2 layers asked for \\(--layers\\) were added; layer 1: [0-9]+ hexes of the layer would be inverted");
  EXPECT_TRUE(std::regex_search(r.err, warning)) << r.err;
  EXPECT_TRUE(std::regex_search(j["warnings"].dump(), warning)) << j["warnings"].dump();
  expect_valid(check_file(out));
  // With the count automatic, a part left without any layer is a warning naming where the first failed.
  const auto [automatic, automatic_out, automatic_json] =
      run_mesh(test::source("models/wedge.stl"), "--size 1", "wedge_automatic");
  ASSERT_EQ(automatic.exit_code, 0) << automatic.err;
  EXPECT_TRUE(std::regex_search(automatic.err, std::regex("no hex layer follows the surface, every hex is a split "
                                                          "tetrahedron: .* near \\([-0-9.e]+, [-0-9.e]+, [-0-9.e]+\\)")))
      << automatic.err;
  // ... and its 15° edge is named as what bounds the minimum: sin 15° = 0.259.
  EXPECT_TRUE(std::regex_search(automatic.err, std::regex("its sharpest feature (edge|corner) is 15\\.0° at \\([-0-9.e, ]+\\): "
                                                          "no hex mesh .* above sin 15\\.0° = 0\\.259")))
      << automatic.err;
  EXPECT_NEAR(automatic_json["surface"]["scaled_jacobian_ceiling"].get<double>(), std::sin(15.0 * M_PI / 180), 2e-3);
  EXPECT_NEAR(automatic_json["surface"]["sharpest_feature_edge"]["degrees"].get<double>(), 15.0, 0.05);
  // Layers that all fit say nothing.
  const auto fits = test::run_command(test::bin("plaster") + " mesh " + test::source("models/sphere.stl") +
                                      " --size 1.2 --layers 2 -o " + test::scratch("sphere_layers.vtu").string());
  ASSERT_EQ(fits.exit_code, 0) << fits.err;
  EXPECT_EQ(fits.err.find("layers asked for"), std::string::npos) << fits.err;
}

TEST(MeshCommand, AShellWithoutAnyLayerIsAnErrorNotAnEmptyFile) {
  // The wedge's 15° edge inverts the first layer's hexes: --shell-only has nothing to write.
  const fs::path out = test::scratch("wedge_shell.vtu");
  const auto r = test::run_command(test::bin("plaster") + " mesh " + test::source("models/wedge.stl") +
                                   " --size 1 --shell-only -q -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // Where the worst hex's front corner has faces nearly back to back, the message also says so.
  EXPECT_TRUE(std::regex_search(r.err, std::regex("no hex layer could be added \\([0-9]+ hexes of the layer would be "
                                                  "inverted, the worst near \\([-0-9.e, ]+\\)(\\)|, where )")))
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}
