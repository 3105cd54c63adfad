// Surface preparation: remeshing quality measured here (not by the remesher), features kept,
// topology unchanged, orientation repaired, self-intersections refused; the quad front.
#include "front/prepare_surface.h"
#include "front/quad_front.h"
#include "io/surface_io.h"
#include "mesher/core/error.h"
#include "tests/support/cad_exports.h"
#include "tests/support/coordinate_planes.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

using namespace plaster;

namespace {
Vec3 point(const SurfaceMesh& m, SurfaceMesh::VertexHandle v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}

struct RemeshStats {
  double edges_in_band = 0;      // fraction of edges with length in [0.7h, 1.4h]
  double good_angles_30 = 0;     // fraction of triangles with min angle ≥ 30°
  double good_angles_25 = 0;
  double distance = 0;           // two-sided distance to the input
  double diagonal = 0;           // bounding-box diagonal of the input
  long euler = 0;
};

double bbox_diagonal(const SurfaceMesh& m) {
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (auto v : m.vertices()) lo = lo.cwiseMin(point(m, v)), hi = hi.cwiseMax(point(m, v));
  return (hi - lo).norm();
}

// The angles of triangle f of m, in degrees.
std::array<double, 3> angles(const SurfaceMesh& m, SurfaceMesh::FaceHandle f) {
  std::vector<Vec3> p;
  for (auto v : m.fv_range(f)) p.push_back(point(m, v));
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
    out[k] = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / std::numbers::pi;
  }
  return out;
}

// The smallest angle of triangle f of m, in degrees.
double smallest_angle(const SurfaceMesh& m, SurfaceMesh::FaceHandle f) {
  const std::array<double, 3> a = angles(m, f);
  return *std::min_element(a.begin(), a.end());
}

// The smallest angle of any triangle of m, in degrees.
double smallest_angle(const SurfaceMesh& m) {
  double least = 180;
  for (auto f : m.faces()) least = std::min(least, smallest_angle(m, f));
  return least;
}

RemeshStats measure(const SurfaceMesh& input, const front::PreparedSurface& s) {
  RemeshStats r;
  const SurfaceMesh& m = s.mesh;
  std::size_t in_band = 0;
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    const double l = (point(m, m.to_vertex_handle(h)) - point(m, m.from_vertex_handle(h))).norm();
    in_band += l >= 0.7 * s.size && l <= 1.4 * s.size;
  }
  r.edges_in_band = double(in_band) / m.n_edges();
  std::size_t good30 = 0, good25 = 0;
  for (auto f : m.faces()) {
    const double min_angle = smallest_angle(m, f);
    good30 += min_angle >= 30;
    good25 += min_angle >= 25;
  }
  r.good_angles_30 = double(good30) / m.n_faces();
  r.good_angles_25 = double(good25) / m.n_faces();
  r.diagonal = bbox_diagonal(input);
  r.distance = front::two_sided_distance(input, m, 0.05 * s.size);
  r.euler = long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces());
  return r;
}

long euler(const SurfaceMesh& m) { return long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces()); }

struct ModelCase {
  std::string file;
  double size_factor;  // h as a multiple of the bounding-box diagonal
  bool cad;            // many sharp features: the angle goal is 25°
};

class Remeshing : public ::testing::TestWithParam<ModelCase> {};
}  // namespace

TEST_P(Remeshing, MeetsEdgeLengthAngleAndDistanceGoals) {
  const ModelCase& c = GetParam();
  const SurfaceMesh input = io::read_surface(test::source(c.file));
  front::SurfaceOptions o;
  o.size = c.size_factor * bbox_diagonal(input);
  const front::PreparedSurface s = front::prepare_surface(input, o, c.file);
  const RemeshStats r = measure(input, s);
  RecordProperty("edges_in_band", std::to_string(r.edges_in_band));
  std::printf("%s h=%.3g: edges in band %.4f, angles>=30 %.4f, >=25 %.4f, distance %.4g (limit %.4g)\n",
              c.file.c_str(), s.size, r.edges_in_band, r.good_angles_30, r.good_angles_25, r.distance,
              std::max(0.002 * r.diagonal, 0.25 * s.size));
  EXPECT_GE(r.edges_in_band, 0.95);
  EXPECT_GE(c.cad ? r.good_angles_25 : r.good_angles_30, 0.99);
  EXPECT_LE(r.distance, std::max(0.002 * r.diagonal, 0.25 * s.size));
  EXPECT_EQ(r.euler, euler(input)) << "genus changed";
  EXPECT_EQ(front::self_intersections(s.mesh).pairs, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Models, Remeshing,
    ::testing::Values(ModelCase{"models/sphere.stl", 0.06, false},
                      ModelCase{"models/torus.stl", 0.05, false},
                      ModelCase{"models/cube.stl", 0.05, true},
                      ModelCase{"models/lbracket.stl", 0.04, true},
                      ModelCase{"models/plate.stl", 0.05, true},
                      ModelCase{"models/cad_cylinder.stl", 0.05, true},
                      ModelCase{"models/bracket_cad.stl", 0.03, true}),
    [](const auto& info) { return std::filesystem::path(info.param.file).stem().string(); });

namespace {
// Input feature segments from dihedral angles computed here with OpenMesh (not CGAL).
std::vector<std::pair<Vec3, Vec3>> feature_segments(SurfaceMesh m, double angle_degrees) {
  m.request_face_normals();
  m.update_face_normals();
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    const auto n0 = m.normal(m.face_handle(h)), n1 = m.normal(m.opposite_face_handle(h));
    const double deviation = std::acos(std::clamp(OpenMesh::dot(n0, n1), -1.0, 1.0)) * 180 / std::numbers::pi;
    if (deviation > angle_degrees)
      segments.emplace_back(point(m, m.from_vertex_handle(h)), point(m, m.to_vertex_handle(h)));
  }
  return segments;
}

double distance_to_segments(const Vec3& p, const std::vector<std::pair<Vec3, Vec3>>& segments) {
  double best = 1e300;
  for (const auto& [a, b] : segments) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}
}  // namespace

TEST(SurfacePreparation, CadPartKeepsItsSharpEdges) {
  const SurfaceMesh input = io::read_surface(test::source("models/bracket_cad.stl"));
  const auto input_features = feature_segments(input, 40);
  ASSERT_GT(input_features.size(), 50u);
  front::SurfaceOptions o;
  o.size = 1.0;
  const front::PreparedSurface s = front::prepare_surface(input, o, "bracket_cad");
  const double diagonal = bbox_diagonal(input);
  // Every output feature vertex lies on an input feature curve ...
  std::size_t output_features = 0;
  for (auto e : s.mesh.edges()) {
    if (!s.feature_edge[e.idx()]) continue;
    ++output_features;
    const auto h = s.mesh.halfedge_handle(e, 0);
    for (auto v : {s.mesh.from_vertex_handle(h), s.mesh.to_vertex_handle(h)})
      EXPECT_LT(distance_to_segments(point(s.mesh, v), input_features), 1e-6 * diagonal);
  }
  // ... and the input's feature curves are covered: every input feature segment's midpoint is
  // within the output's feature polylines' chord error of an output feature edge.
  std::vector<std::pair<Vec3, Vec3>> output_segments;
  for (auto e : s.mesh.edges())
    if (s.feature_edge[e.idx()]) {
      const auto h = s.mesh.halfedge_handle(e, 0);
      output_segments.emplace_back(point(s.mesh, s.mesh.from_vertex_handle(h)),
                                   point(s.mesh, s.mesh.to_vertex_handle(h)));
    }
  for (const auto& [a, b] : input_features)
    EXPECT_LT(distance_to_segments(0.5 * (a + b), output_segments), 0.05 * o.size);
  EXPECT_GT(output_features, 100u);
}

TEST(SurfacePreparation, TheSameInputGivesTheSameSurfaceWhateverTheHeap) {
  // bracket_cad's long CAD edges are cut evenly and their faces triangulated again; CGAL's
  // constrained Delaunay triangulation broke the ties of those cocircular points by the heap
  // layout, and four preparations in one process, each after a differently sized allocation,
  // gave 1214, 1220, 1222 and 1220 triangles (the CLI's result changed with the output path).
  const SurfaceMesh input = io::read_surface(test::source("models/bracket_cad.stl"));
  front::SurfaceOptions options;
  options.size = 2.0;
  std::vector<std::vector<double>> points;
  std::vector<std::vector<char>> held;  // kept, so that each preparation starts on another heap
  for (int k = 0; k < 4; ++k) {
    held.emplace_back(4099 * (k + 1));
    const front::PreparedSurface s = front::prepare_surface(input, options, "bracket_cad");
    points.emplace_back();
    for (auto v : s.mesh.vertices())
      for (int a = 0; a < 3; ++a) points.back().push_back(s.mesh.point(v)[a]);
  }
  for (int k = 1; k < 4; ++k) EXPECT_EQ(points[k], points[0]) << "preparation " << k;
}

// A CAD export of a shaft: 48 sides, each one strip of two triangles 160 h long.
TEST(SurfacePreparation, LongThinInputTrianglesAreRemeshedToTheSize) {
  constexpr int kSides = 48;
  constexpr double kRadius = 0.5, kLength = 40;
  const SurfaceMesh rod = test::faceted_cylinder(kRadius, kLength, kSides);
  front::SurfaceOptions o;
  o.size = 0.25;
  const front::PreparedSurface s = front::prepare_surface(rod, o, "rod");
  const RemeshStats r = measure(rod, s);
  EXPECT_GE(r.edges_in_band, 0.95);
  EXPECT_GE(r.good_angles_25, 0.99);
  EXPECT_LE(r.distance, 0.25 * s.size);
  EXPECT_EQ(r.euler, euler(rod));
  EXPECT_EQ(front::self_intersections(s.mesh).pairs, 0u);
  // The two rims stay feature curves: every feature vertex is on one, and both are covered.
  std::array<double, 2> rim_length{};
  for (auto e : s.mesh.edges()) {
    if (!s.feature_edge[e.idx()]) continue;
    const auto h = s.mesh.halfedge_handle(e, 0);
    const Vec3 a = point(s.mesh, s.mesh.from_vertex_handle(h)), b = point(s.mesh, s.mesh.to_vertex_handle(h));
    for (const Vec3& p : {a, b}) {
      EXPECT_NEAR(std::hypot(p.x(), p.y()), kRadius, 1e-9);
      EXPECT_TRUE(std::abs(p.z()) < 1e-9 || std::abs(p.z() - kLength) < 1e-9) << p.transpose();
    }
    rim_length[a.z() > 0.5 * kLength] += (b - a).norm();
  }
  // Chords of about h on the input's 48-gon: 2% shorter at most; a missing edge would be 8%.
  const double polygon = 2 * kSides * kRadius * std::sin(std::numbers::pi / kSides);
  for (double l : rim_length) EXPECT_NEAR(l, 0.99 * polygon, 0.01 * polygon);
}

TEST(SurfacePreparation, DefaultSizeIsTheMedianEdgeButNotFinerThanADiagonalSixtieth) {
  const SurfaceMesh sphere = io::read_surface(test::source("models/sphere.stl"));
  EXPECT_EQ(front::default_size(sphere), front::median_edge_length(sphere));  // a coarse surface
  // The unit cube's faces cut into 60 × 60 squares: edges of 1/60 and their diagonals, finer than
  // the diagonal √3 / 60 allows.
  SurfaceMesh cube;
  const int n = 60;
  std::map<std::array<int, 3>, SurfaceMesh::VertexHandle> vertex;
  const auto at = [&](std::array<int, 3> g) {
    auto [it, inserted] = vertex.try_emplace(g);
    if (inserted) it->second = cube.add_vertex({g[0] / double(n), g[1] / double(n), g[2] / double(n)});
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const auto corner = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[axis] = side * n, g[(axis + 1) % 3] = i + di, g[(axis + 2) % 3] = j + dj;
            return at(g);
          };
          // Outward: (u, v, axis) is right-handed, so u→v winds counter-clockwise seen from +axis.
          if (side)
            cube.add_face(corner(0, 0), corner(1, 0), corner(1, 1)), cube.add_face(corner(0, 0), corner(1, 1), corner(0, 1));
          else
            cube.add_face(corner(0, 0), corner(1, 1), corner(1, 0)), cube.add_face(corner(0, 0), corner(0, 1), corner(1, 1));
        }
  ASSERT_EQ(cube.n_faces(), 6u * 2 * n * n);
  EXPECT_LT(front::median_edge_length(cube), std::sqrt(3.0) / 60);
  EXPECT_NEAR(front::default_size(cube), std::sqrt(3.0) / 60, 1e-12);
}

TEST(SurfacePreparation, DefaultSizeIsAtMostTheWallThicknessWithinAHexBudget) {
  // Plates of 12 triangles, whose median edge spans the plate: the rays from the large faces
  // meet the opposite face at exactly the thickness, whichever way the faces are turned.
  const SurfaceMesh plate = test::faceted_box(40, 30, 1);
  EXPECT_NEAR(front::default_size(plate), 1.0, 1e-9);
  EXPECT_NEAR(front::default_size(test::turned_inside_out(plate)), 1.0, 1e-9);
  // A cube is thicker than its median edge, which spans a face: a tenth of the diagonal stays.
  const SurfaceMesh cube = test::faceted_box(10, 10, 10);
  EXPECT_GE(front::median_edge_length(cube), 10.0);
  EXPECT_NEAR(front::default_size(cube), std::sqrt(300.0) / 10, 1e-12);
  // 1000 × 1000 × 1 at h 1 would be 34 M hexes: the default stops at the budget.
  const SurfaceMesh sheet = test::faceted_box(1000, 1000, 1);
  const double size = front::default_size(sheet);
  EXPECT_GT(size, 1.0);
  EXPECT_NEAR(front::estimated_hexes(sheet, size), front::kDefaultHexBudget, 1e-6 * front::kDefaultHexBudget);
}

TEST(SurfacePreparation, InsideOutSurfaceIsFlipped) {
  const SurfaceMesh input = io::read_surface(test::source("tests/data/bad/inside_out.off"));
  front::SurfaceOptions o;
  o.remesh = false;
  const front::PreparedSurface s = front::prepare_surface(input, o, "inside_out");
  EXPECT_EQ(s.flipped_components, 1u);
  // (A second warning says the tet is thinner than the default size.)
  EXPECT_EQ(std::count_if(s.warnings.begin(), s.warnings.end(),
                          [](const std::string& w) { return w.find("inside-out") != std::string::npos; }),
            1);
  // Signed volume from the divergence theorem is now positive.
  double volume = 0;
  for (auto f : s.mesh.faces()) {
    std::vector<Vec3> p;
    for (auto v : s.mesh.fv_range(f)) p.push_back(point(s.mesh, v));
    volume += p[0].dot(p[1].cross(p[2])) / 6;
  }
  EXPECT_NEAR(volume, 1.0 / 6, 1e-12);
  EXPECT_NEAR(s.volume, 1.0 / 6, 1e-12);  // the volume the mesh is measured against
}

TEST(SurfacePreparation, NestedCavityIsKeptPointingIntoTheCavity) {
  // A sphere inside a sphere, both written outward: the inner one bounds a cavity and is flipped.
  SurfaceMesh outer = io::read_surface(test::source("models/sphere.stl"));
  const SurfaceMesh copy = outer;
  std::vector<SurfaceMesh::VertexHandle> inner;
  for (auto v : copy.vertices()) inner.push_back(outer.add_vertex(0.5 * copy.point(v)));
  for (auto f : copy.faces()) {
    std::vector<SurfaceMesh::VertexHandle> face;
    for (auto v : copy.fv_range(f)) face.push_back(inner[v.idx()]);
    outer.add_face(face);
  }
  front::SurfaceOptions o;
  o.remesh = false;
  const front::PreparedSurface s = front::prepare_surface(outer, o, "hollow");
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.flipped_components, 1u);
  // The solid between the spheres: 1 − ½³ of the outer one's volume.
  const front::PreparedSurface solid = front::prepare_surface(copy, o, "sphere");
  EXPECT_NEAR(s.volume, 0.875 * solid.volume, 1e-9 * solid.volume);
}

TEST(SurfacePreparation, SelfIntersectionIsFoundAndRefusedWithCountAndLocation) {
  // Two overlapping spheres as one surface.
  SurfaceMesh m = io::read_surface(test::source("models/sphere.stl"));
  const SurfaceMesh copy = m;
  std::vector<SurfaceMesh::VertexHandle> shifted;
  for (auto v : copy.vertices()) shifted.push_back(m.add_vertex(copy.point(v) + OpenMesh::Vec3d(3, 0, 0)));
  for (auto f : copy.faces()) {
    std::vector<SurfaceMesh::VertexHandle> face;
    for (auto v : copy.fv_range(f)) face.push_back(shifted[v.idx()]);
    m.add_face(face);
  }
  // The first intersecting pair is found where the spheres cross: the centroid given for it is
  // within an edge length of both spheres.
  const front::SelfIntersections crossing = front::self_intersections(m);
  EXPECT_GT(crossing.pairs, 0u);
  double radius = 0, longest_edge = 0;
  for (auto v : copy.vertices()) radius += copy.point(v).norm() / static_cast<double>(copy.n_vertices());
  for (auto e : copy.edges()) longest_edge = std::max(longest_edge, static_cast<double>(copy.calc_edge_length(e)));
  EXPECT_LT(std::abs(crossing.first_near.norm() - radius), longest_edge) << crossing.first_near.transpose();
  EXPECT_LT(std::abs((crossing.first_near - Vec3(3, 0, 0)).norm() - radius), longest_edge);
  try {
    front::prepare_surface(m, {}, "two_spheres");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two_spheres: self-intersecting:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pairs of faces intersect (first near"), std::string::npos);
  }
}

TEST(QuadFront, EveryTriangleBecomesThreeConformingQuads) {
  const SurfaceMesh tri = io::read_surface(test::source("models/torus.off"));
  const front::QuadFront q = front::split_into_quads(tri);
  ASSERT_EQ(q.quads.size(), 3 * tri.n_faces());
  EXPECT_EQ(q.points.size(), tri.n_vertices() + tri.n_edges() + tri.n_faces());
  // Conforming and consistently oriented: every directed quad edge appears once, its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& quad : q.quads)
    for (int k = 0; k < 4; ++k) ++directed[{quad[k], quad[(k + 1) % 4]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  // Patch structure: each quad's mid nodes are the midpoints of its triangle's edges, the centre
  // is the centroid, and each quad's normal agrees with its triangle's.
  for (std::size_t t = 0; t < q.patch_corners.size(); ++t) {
    const auto& c = q.patch_corners[t];
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((q.points[q.patch_mids[t][k]] - 0.5 * (q.points[c[k]] + q.points[c[(k + 1) % 3]])).norm(), 1e-12);
    const Vec3 centroid = (q.points[c[0]] + q.points[c[1]] + q.points[c[2]]) / 3;
    EXPECT_LT((q.points[q.patch_centres[t]] - centroid).norm(), 1e-12);
    const Vec3 n = (q.points[c[1]] - q.points[c[0]]).cross(q.points[c[2]] - q.points[c[0]]);
    for (int k = 0; k < 3; ++k) {
      const auto& quad = q.quads[3 * t + k];
      const Vec3 nq = (q.points[quad[2]] - q.points[quad[0]]).cross(q.points[quad[3]] - q.points[quad[1]]);
      EXPECT_GT(nq.dot(n), 0);
    }
  }
}

TEST(SurfaceCommand, WritesPreparedTrianglesOrQuadsAndRefusesBadInput) {
  namespace fs = std::filesystem;
  const fs::path dir = test::scratch("surface");
  fs::create_directories(dir);
  const std::string plaster = test::bin("plaster");
  auto r = test::run_command(plaster + " surface " + test::source("models/lbracket.stl") + " -o " +
                             (dir / "l.off").string() + " --size 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SurfaceMesh l = io::read_surface(dir / "l.off");
  EXPECT_EQ(euler(l), 2);
  // The L-bracket's corners and edges are 90° (its inner edge concave): nothing to say.
  EXPECT_EQ(r.err.find("at most"), std::string::npos) << r.err;
  // The wedge's 15° edge: what a hex mesh of it can reach, as plaster mesh reports it.
  r = test::run_command(plaster + " surface " + test::source("models/wedge.stl") + " -o " + (dir / "w.off").string() +
                        " --size 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("a hex mesh following its feature curves has a minimum scaled Jacobian of at most 0.259"),
            std::string::npos)
      << r.err;
  r = test::run_command(plaster + " surface " + test::source("models/lbracket.stl") + " -o " +
                        (dir / "q.obj").string() + " --size 2 --quads");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SurfaceMesh q = io::read_surface(dir / "q.obj");
  EXPECT_EQ(q.n_faces(), 3 * l.n_faces());
  for (auto f : q.faces()) EXPECT_EQ(q.valence(f), 4u);
  for (const char* bad : {"open.off", "nonmanifold_edge.off", "nonorientable.off"}) {
    const fs::path out = dir / "never.off";
    r = test::run_command(plaster + " surface " + test::source(std::string("tests/data/bad/") + bad) +
                          " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(SurfacePreparation, WarnsAboutWallsThinnerThanTheSize) {
  // The plate is 1.5 thick: at h = 2 its faces (87% of the area) see the opposite face 1.5 away.
  const SurfaceMesh plate = io::read_surface(test::source("models/plate.stl"));
  front::SurfaceOptions o;
  o.remesh = false;
  const auto thin_warning = [&](double size) {
    o.size = size;
    for (const std::string& w : front::prepare_surface(plate, o, "plate").warnings)
      if (w.find("thinner than the size") != std::string::npos) return w;
    return std::string();
  };
  const std::string w = thin_warning(2.0);
  EXPECT_NE(w.find("87% of the surface"), std::string::npos) << w;
  EXPECT_NE(w.find("--size of 1.5 or less"), std::string::npos) << w;
  EXPECT_EQ(thin_warning(1.0), "");
}

TEST(SurfacePreparation, AScansNoiseIsNotKeptAsSharpEdges) {
  // tests/data/noisy_blob.stl (models/src/noisy_blob.py 6 0.004): 82k triangles whose random
  // radial noise bends 9% of the edges past the feature angle. Kept as feature curves they fold
  // the remeshed surface; as smooth, the surface is a clean blob with a few sharp edges left.
  const SurfaceMesh input = io::read_surface(test::source("tests/data/noisy_blob.stl"));
  const std::vector<char> input_features = front::sharp_edges(input, 40);
  const auto input_sharp = std::count(input_features.begin(), input_features.end(), 1);
  EXPECT_GT(input_sharp, 10000);
  const front::PreparedSurface s = front::prepare_surface(input, {}, "noisy_blob");
  EXPECT_EQ(front::self_intersections(s.mesh).pairs, 0u);
  EXPECT_LT(std::count(s.feature_edge.begin(), s.feature_edge.end(), 1), 100);
  EXPECT_EQ(std::count_if(s.warnings.begin(), s.warnings.end(),
                          [](const std::string& w) { return w.find("treated as smooth") != std::string::npos; }),
            1);
}

TEST(SurfacePreparation, AChamferNarrowerThanTheSizeIsSmoothedOverOnlyWhenAsked) {
  // A 40 × 10 × 40 block with one edge chamfered 0.3 × 0.3 (a strip 0.42 wide) at h 1.6: its two
  // feature curves are 0.26 h apart, and the remesher fills the strip with slivers. Asked to,
  // it treats one of them as smooth: no sliver is left, and the surface moves by less than the
  // strip's width.
  const SurfaceMesh block = test::extruded_polygon({{0, 0}, {40, 0}, {40, 9.7}, {39.7, 10}, {0, 10}}, 40);
  front::SurfaceOptions o;
  o.size = 1.6;
  const front::PreparedSurface kept = front::prepare_surface(block, o, "block");
  EXPECT_EQ(kept.close_curve_edges, 1u);  // one of the chamfer's two curves (a single input edge)
  EXPECT_LT(smallest_angle(kept.mesh), 15.0);
  o.drop_close_curves = true;
  const front::PreparedSurface smoothed = front::prepare_surface(block, o, "block");
  EXPECT_EQ(smoothed.close_curve_edges, 1u);
  EXPECT_GT(smallest_angle(smoothed.mesh), 20.0);
  EXPECT_LT(front::two_sided_distance(smoothed.mesh, block, 0.1), 0.42);
  EXPECT_EQ(front::self_intersections(smoothed.mesh).pairs, 0u);
}

TEST(SurfacePreparation, AFeatureCurveKeepsTheVertexWhereItTurnsSharply) {
  // A 40 × 30 × 10 block with every edge chamfered 0.3, at h 1.6: the curve around each face
  // turns 90° at the face's corners, where the corner triangles (35° from the chamfers) add no
  // feature edge. Collapsed along its curve, such a vertex cut the block's corner: a CAD export
  // of this block lost its corners' vertices (the nearest 1.2 away), its mesh 0.38 from them
  // (0.74% of the diagonal). Every vertex of the block is such a corner: each must stay.
  const SurfaceMesh block = test::chamfered_box(40, 30, 10, 0.3);
  front::SurfaceOptions o;
  o.size = 1.6;
  const front::PreparedSurface s = front::prepare_surface(block, o, "block");
  std::size_t lost = 0;
  for (auto v : block.vertices()) {
    double nearest = std::numeric_limits<double>::infinity();
    for (auto w : s.mesh.vertices()) nearest = std::min(nearest, (s.mesh.point(w) - block.point(v)).norm());
    lost += nearest > 1e-9;
  }
  EXPECT_EQ(lost, 0u);
  EXPECT_LT(front::two_sided_distance(s.mesh, block, 0.1), 0.05);
}

TEST(SurfacePreparation, AChamferNarrowerThanTheSizeIsCrossedByShortEdges) {
  // A 50 × 30 × 12 block with 0.8 chamfers (strips 1.13 wide) at h 3.96: the remesher left
  // diagonals running along the strips, in triangles with angles of 156° here and 170° on a CAD
  // export of the block, whose 6° corners made hexes of scaled Jacobian 0.125. Crossed by short
  // edges instead, a strip's triangles are the best its width and the curves' vertex spacing
  // allow (5.4 apart, staggered: 134°).
  const SurfaceMesh block = test::chamfered_box(50, 30, 12, 0.8);
  front::SurfaceOptions o;
  o.size = 3.96;
  const front::PreparedSurface s = front::prepare_surface(block, o, "block");
  double largest = 0;
  for (auto f : s.mesh.faces())
    for (double a : angles(s.mesh, f)) largest = std::max(largest, a);
  EXPECT_LT(largest, 140.0);
  EXPECT_LT(front::two_sided_distance(s.mesh, block, 0.1), 0.05);
}

TEST(SurfacePreparation, AskedToTheSurfaceIsRemeshedFinerAroundItsSlivers) {
  // The 50 × 30 × 12 block with 0.8 chamfers (strips 1.13 wide) at h 3.96: crossed by short
  // edges, the strips' triangles still have corners of 12° (the 0.212 hexes of
  // cad_block_chamfer_0.8). Remeshed finer around them (at twice their height), none is under
  // 20°, there are half as many triangles more or over, and the surface is where it was.
  const SurfaceMesh block = test::chamfered_box(50, 30, 12, 0.8);
  front::SurfaceOptions o;
  o.size = 3.96;
  const front::PreparedSurface at_h = front::prepare_surface(block, o, "block");
  EXPECT_GT(at_h.sliver_triangles, 20u);
  EXPECT_LT(smallest_angle(at_h.mesh), 15.0);
  o.refine_slivers = true;
  const front::PreparedSurface refined = front::prepare_surface(block, o, "block");
  EXPECT_EQ(refined.sliver_triangles, at_h.sliver_triangles);  // counted before refining
  EXPECT_GT(smallest_angle(refined.mesh), 20.0);
  EXPECT_GT(refined.mesh.n_faces(), at_h.mesh.n_faces() + at_h.mesh.n_faces() / 2);
  EXPECT_LT(front::two_sided_distance(refined.mesh, block, 0.1), 0.05);
  EXPECT_EQ(front::self_intersections(refined.mesh).pairs, 0u);
}

TEST(SurfacePreparation, AStepOrABandOfNarrowFacetsIsNotAStripToSmoothOver) {
  // A 0.3 step's two curves bend the surface opposite ways: smoothing one would turn the step
  // into a slope. An octagonal bar at h 8: every facet (2.3) is narrower than 0.3 h, but each
  // curve has one as close on both sides: the facets are the bar's shape at h, not a strip.
  front::SurfaceOptions o;
  o.drop_close_curves = true;
  o.size = 3;
  const SurfaceMesh stepped = test::extruded_polygon({{0, 0}, {40, 0}, {40, 10}, {16, 10}, {16, 9.7}, {0, 9.7}}, 40);
  EXPECT_EQ(front::prepare_surface(stepped, o, "step").close_curve_edges, 0u);
  o.size = 8;
  EXPECT_EQ(front::prepare_surface(test::faceted_cylinder(3, 30, 8), o, "bar").close_curve_edges, 0u);
}

TEST(SurfacePreparation, VerticesOnAFaceInACoordinatePlaneHaveItsCoordinate) {
  // The remesher projects its vertices onto the input again and again: on the flange's faces in
  // the planes z = const, 237 of its 708 vertices there were left ulps off them (TetGen, exact,
  // then saw those faces dented; a knife blade's core failed on a flat tetrahedron there).
  const SurfaceMesh input = io::read_surface(test::source("models/flange.stl"));
  front::SurfaceOptions o;
  o.size = 0.75;
  const front::PreparedSurface s = front::prepare_surface(input, o, "flange");
  std::vector<Vec3> vertices;
  for (auto v : s.mesh.vertices()) vertices.push_back(point(s.mesh, v));
  const test::OnCoordinatePlanes on = test::on_coordinate_planes(input, vertices, 1e-9);
  EXPECT_GT(on.near, 500u);
  EXPECT_EQ(on.off, 0u);
}
