// Surface reading with topology checks on the polygon soup, and writing (see surface_io.h).
#include "io/surface_io.h"

#include "io/atomic_file.h"
#include "io/file_names.h"
#include "mesher/core/error.h"
#include "mesher/core/float_spacing.h"
#include "mesher/core/point_text.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
#include <tuple>
#include <sstream>

namespace plaster::io {

namespace {
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
using Polygon = std::vector<std::size_t>;

void check_surface_extension(const std::filesystem::path& path) {
  static const std::set<std::string> known = {".stl", ".off", ".obj", ".ply"};
  if (!known.count(lower_extension(path)))
    throw InputError(fmt::format("{}: unsupported surface format '{}' (use .stl .off .obj .ply)",
                                 path.string(), path.extension().string()));
}

bool read_soup(const std::filesystem::path& path, std::vector<Point>& points,
               std::vector<Polygon>& polygons) {
  const std::string ext = lower_extension(path), name = path.string();
  const auto quiet = CGAL::parameters::verbose(false);
  try {
    if (ext == ".stl") return CGAL::IO::read_STL(name, points, polygons, quiet);
    if (ext == ".off") return CGAL::IO::read_OFF(name, points, polygons, quiet);
    if (ext == ".obj") return CGAL::IO::read_OBJ(name, points, polygons, quiet);
    return CGAL::IO::read_PLY(name, points, polygons, quiet);
  } catch (const std::exception&) {  // includes bad_alloc on an absurd per-face vertex count
    return false;
  }
}

// Element counts in OFF and PLY headers decide how much the readers allocate; a count the file
// cannot possibly hold (an ASCII vertex takes ≥ 6 bytes, a face ≥ 8, any PLY element ≥ 1) is
// refused before reading. CGAL 5.5's PLY reader also crashes on a property declared before any
// element, so the header's structure is checked too.
void check_header(const std::filesystem::path& path, const std::string& file) {
  const std::string ext = lower_extension(path);
  const auto size = static_cast<double>(std::filesystem::file_size(path));
  std::ifstream in(path, std::ios::binary);
  if (ext == ".off") {
    std::string magic;
    in >> magic;
    if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF") return;  // the reader will say
    std::string token;
    std::vector<double> counts;
    while (counts.size() < 2 && in >> token) {
      if (token[0] == '#') {
        std::getline(in, token);
        continue;
      }
      if (token == "BINARY") continue;
      try {
        counts.push_back(std::stod(token));
      } catch (const std::exception&) {
        return;
      }
    }
    if (counts.size() == 2 && (counts[0] < 0 || counts[1] < 0 || 6 * counts[0] + 8 * counts[1] > size))
      throw InputError(fmt::format("{}: declares {:.0f} vertices and {:.0f} faces, more than the file's {} bytes "
                                   "can hold (truncated or corrupt)",
                                   file, counts[0], counts[1], size));
    if (counts.size() != 2 || magic.find("BINARY") != std::string::npos) return;
    // Each ASCII face line starts with its vertex count, which the reader also allocates.
    std::getline(in, token);  // rest of the counts line (the edge count)
    for (double v = 0; v < counts[0] && std::getline(in, token);)
      if (!token.empty() && token[0] != '#') ++v;
    for (double f = 0; f < counts[1] && std::getline(in, token); ++f) {
      std::istringstream face(token);
      double k = 0;
      if ((face >> k) && (k < 0 || 2 * k > size))
        throw InputError(fmt::format("{}: face {:.0f} declares {:.0f} vertices, more than the file can hold",
                                     file, f, k));
    }
  } else if (ext == ".ply") {
    std::string line;
    std::getline(in, line);
    if (line.rfind("ply", 0) != 0) throw InputError(fmt::format("{}: not a PLY file (no 'ply' magic)", file));
    double elements = 0;
    bool in_element = false;
    for (int n = 0; std::getline(in, line) && n < 10000; ++n) {
      std::istringstream words(line);
      std::string word;
      words >> word;
      if (word == "end_header") {
        if (elements > size)
          throw InputError(fmt::format("{}: declares {:.0f} elements, more than the file's {} bytes can hold",
                                       file, elements, size));
        return;
      }
      if (word == "element") {
        std::string name;
        double count = -1;
        words >> name >> count;
        if (!words || count < 0) throw InputError(fmt::format("{}: malformed PLY header line '{}'", file, line));
        elements += count;
        in_element = true;
      } else if (word == "property" && !in_element) {
        throw InputError(fmt::format("{}: malformed PLY header: a property before any element", file));
      }
    }
    throw InputError(fmt::format("{}: malformed PLY header (no end_header)", file));
  }
}

// Whether a text file holds a "nan" or "inf" token: the readers only say they failed.
bool has_non_finite_token(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string token;
  while (in >> token) {
    std::transform(token.begin(), token.end(), token.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (!token.empty() && (token[0] == '-' || token[0] == '+')) token.erase(0, 1);
    if (token == "nan" || token == "inf" || token == "infinity") return true;
  }
  return false;
}

std::string at(const Point& p) { return point_text(Vec3(p.x(), p.y(), p.z())); }

// Union–find root with path halving.
std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Checks that the soup is a closed 2-manifold, throwing InputError with counts and a location
// when not; returns the number of edges whose two faces disagree in orientation.
std::size_t check_topology(const std::string& file, const std::vector<Point>& points,
                           const std::vector<Polygon>& polygons) {
  // Every directed edge use as (smaller end, larger end, +1 for a→b with a < b, −1 the reverse),
  // sorted so the uses of one undirected edge are adjacent (a map of vectors took 6 s for a
  // 1.2 M-triangle scan).
  struct EdgeUse {
    std::size_t a, b;
    int direction;
  };
  std::vector<EdgeUse> uses;
  for (const Polygon& f : polygons)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t a = f[k], b = f[(k + 1) % f.size()];
      uses.push_back({std::min(a, b), std::max(a, b), a < b ? 1 : -1});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.a, x.b, x.direction) < std::tie(y.a, y.b, y.direction);
  });
  std::size_t non_manifold = 0, boundary = 0, misoriented = 0;
  const EdgeUse* first_non_manifold = nullptr;
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::size_t> boundary_vertices;
  for (std::size_t i = 0, j = 0; i < uses.size(); i = j) {
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    if (j - i > 2) {
      if (!non_manifold++) first_non_manifold = &uses[i];
    } else if (j - i == 1) {
      ++boundary;
      parent[root(parent, uses[i].a)] = root(parent, uses[i].b);
      boundary_vertices.push_back(uses[i].a);
      boundary_vertices.push_back(uses[i].b);
    } else if (uses[i].direction == uses[i + 1].direction) {
      ++misoriented;
    }
  }
  if (non_manifold)
    throw InputError(fmt::format("{}: non-manifold: {} edges shared by more than two faces "
                                 "(first between {} and {})",
                                 file, non_manifold, at(points[first_non_manifold->a]),
                                 at(points[first_non_manifold->b])));
  if (boundary) {
    std::set<std::size_t> loops;
    for (std::size_t v : boundary_vertices) loops.insert(root(parent, v));
    throw InputError(fmt::format("{}: not closed: {} boundary edges in {} hole{} (first near {})", file,
                                 boundary, loops.size(), loops.size() == 1 ? "" : "s",
                                 at(points[*std::min_element(boundary_vertices.begin(), boundary_vertices.end())])));
  }
  // Non-manifold vertices: the faces around each vertex must form one fan, i.e. be connected
  // through the edges they share at that vertex. Faces by vertex in one array (offsets per vertex).
  std::vector<std::size_t> offset(points.size() + 1, 0), faces_at;
  for (const Polygon& f : polygons)
    for (std::size_t v : f) ++offset[v + 1];
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  faces_at.resize(offset.back());
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (std::size_t f = 0; f < polygons.size(); ++f)
      for (std::size_t v : polygons[f]) faces_at[fill[v]++] = f;
  }
  std::size_t pinched = 0, first_pinched = 0;
  std::vector<std::pair<std::size_t, std::size_t>> by_neighbour;  // (other end, face index at v)
  std::vector<std::size_t> fan;
  for (std::size_t v = 0; v < points.size(); ++v) {
    const std::size_t begin = offset[v], count = offset[v + 1] - begin;
    if (count == 0) continue;
    // Each face at v contributes its two edges at v; a fan links faces sharing such an edge.
    by_neighbour.clear();
    for (std::size_t i = 0; i < count; ++i) {
      const Polygon& f = polygons[faces_at[begin + i]];
      const std::size_t k = std::find(f.begin(), f.end(), v) - f.begin();
      by_neighbour.emplace_back(f[(k + 1) % f.size()], i);
      by_neighbour.emplace_back(f[(k + f.size() - 1) % f.size()], i);
    }
    std::sort(by_neighbour.begin(), by_neighbour.end());
    fan.resize(count);
    std::iota(fan.begin(), fan.end(), 0);
    std::size_t fans = count;
    for (std::size_t j = 1; j < by_neighbour.size(); ++j)
      if (by_neighbour[j].first == by_neighbour[j - 1].first) {
        const std::size_t x = root(fan, by_neighbour[j].second), y = root(fan, by_neighbour[j - 1].second);
        if (x != y) fan[x] = y, --fans;
      }
    if (fans > 1 && !pinched++) first_pinched = v;
  }
  if (pinched)
    throw InputError(fmt::format("{}: non-manifold: {} vertices where separate sheets touch "
                                 "(first at {})",
                                 file, pinched, at(points[first_pinched])));
  return misoriented;
}

// Refuses a part whose size or place the pipeline's arithmetic does not keep. Measured on a
// sphere 35 across, scaled: 1e-18 to 1e35 meshed as at 1; 1e-20 and 1e-35 failed a CGAL
// assertion (a ray too short to leave its source), 1e40 lost 5 of its 12 layers, 1e60 crashed in
// GMP on an infinite distance and 1e-300 hung. Moved away from the origin: at 1.7e11 as at it, at
// 1.7e12 (5e10 of its diagonals) it ended at 0.254 instead of 0.350.
void check_scale(const std::vector<Point>& points, const std::vector<Polygon>& polygons, const std::string& file) {
  Eigen::AlignedBox3d box;
  for (const Polygon& f : polygons)
    for (std::size_t v : f) box.extend(Eigen::Vector3d(points[v].x(), points[v].y(), points[v].z()));
  const double diagonal = box.diagonal().norm();
  const double farthest = box.min().cwiseAbs().cwiseMax(box.max().cwiseAbs()).norm();
  constexpr double kSmallest = 1e-15, kLargest = 1e15, kFarthest = 1e10;
  if (!(diagonal >= kSmallest && diagonal <= kLargest))
    throw InputError(fmt::format("{}: the part is {:.3g} across (its bounding box's diagonal), outside the {:g} "
                                 "to {:g} plaster meshes: scale it to other units",
                                 file, diagonal, kSmallest, kLargest));
  if (farthest > kFarthest * diagonal)
    throw InputError(fmt::format("{}: the part is {:.3g} across but {:.3g} from the origin, more than {:g} times its "
                                 "size: its coordinates keep too few digits across it; move it nearer the origin",
                                 file, diagonal, farthest, kFarthest));
}

// Triangles whose corners are collinear (CGAL's exact predicate) have no area: exporters fill
// T-junctions with them, and CGAL's self-intersection test counts each as crossing its
// neighbours, so a sound part was refused as self-intersecting. In a closed, oriented triangle
// soup, CGAL's remove_degenerate_faces flips the longest edge of each (its neighbour is then
// split at the middle corner) or removes the middle corner where it has three faces, which
// leaves the surface where it was. Returns how many it removed, 0 for a soup with other polygons
// (left as it is); any it cannot remove are refused later, as self-intersections.
std::size_t remove_zero_area_triangles(std::vector<Point>& points, std::vector<Polygon>& polygons) {
  const auto zero_area = [&] {
    std::size_t n = 0;
    for (const Polygon& f : polygons) n += f.size() == 3 && CGAL::collinear(points[f[0]], points[f[1]], points[f[2]]);
    return n;
  };
  const std::size_t flat = zero_area();
  if (flat == 0 || !std::all_of(polygons.begin(), polygons.end(), [](const Polygon& f) { return f.size() == 3; }))
    return 0;
  CGAL::Surface_mesh<Point> m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  CGAL::Polygon_mesh_processing::remove_degenerate_faces(m);
  m.collect_garbage();
  points.clear();
  polygons.clear();
  CGAL::Polygon_mesh_processing::polygon_mesh_to_polygon_soup(m, points, polygons);
  return flat - zero_area();
}
}  // namespace

SurfaceMesh read_surface(const std::filesystem::path& path, SurfaceReadReport* report) {
  const std::string file = path.string();
  check_input_file(path);
  check_surface_extension(path);
  check_header(path, file);

  std::vector<Point> points;
  std::vector<Polygon> polygons;
  if (!read_soup(path, points, polygons)) {
    if (has_non_finite_token(path))
      throw InputError(fmt::format("{}: a coordinate is not a finite number (NaN or infinity)", file));
    throw InputError(fmt::format("{}: cannot parse as {} surface", file,
                                 lower_extension(path).substr(1)));
  }
  if (polygons.empty())
    throw InputError(fmt::format("{}: no faces could be read (none in the file, or malformed {} data)",
                                 file, lower_extension(path).substr(1)));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) ||
        !std::isfinite(points[i].z()))
      throw InputError(fmt::format("{}: vertex {} has a non-finite coordinate", file, i));
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3)
      throw InputError(fmt::format("{}: face {} has {} vertices", file, f, polygons[f].size()));
    for (std::size_t v : polygons[f])
      if (v >= points.size())
        throw InputError(fmt::format("{}: face {} refers to missing vertex {}", file, f, v));
  }
  check_scale(points, polygons, file);

  // Merge exactly coincident vertices (raw STL repeats every vertex; other exports do too).
  SurfaceReadReport local;
  SurfaceReadReport& r = report ? *report : local;
  // Points sorted by coordinates (ties by index), so each run of equal points starts at its first
  // occurrence; merged vertices are numbered in order of first occurrence.
  const auto less = [](const Point& a, const Point& b) {
    return std::make_tuple(a.x(), a.y(), a.z()) < std::make_tuple(b.x(), b.y(), b.z());
  };
  std::vector<std::size_t> order(points.size()), first(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return less(points[a], points[b]); });
  for (std::size_t k = 0; k < order.size(); ++k)
    first[order[k]] = k > 0 && !less(points[order[k - 1]], points[order[k]]) ? first[order[k - 1]] : order[k];
  std::vector<std::size_t> new_id(points.size());
  std::vector<Point> merged;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (first[i] == i) merged.push_back(points[i]);
    new_id[i] = first[i] == i ? merged.size() - 1 : new_id[first[i]];
  }
  r.merged_vertices = points.size() - merged.size();
  // Unreferenced points are dropped too, so every vertex of the surface belongs to a face.
  std::vector<Polygon> kept;
  std::vector<std::size_t> sorted;
  for (Polygon f : polygons) {
    for (std::size_t& v : f) v = new_id[v];
    sorted.assign(f.begin(), f.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      ++r.dropped_degenerate;
      continue;
    }
    kept.push_back(std::move(f));
  }
  if (r.dropped_degenerate > std::max<std::size_t>(1, polygons.size() / 100)) {
    // Coarse floats far from the origin merge a small part's vertices (see coarse_float_hint).
    std::vector<Vec3> used;
    for (const Polygon& f : polygons)
      for (std::size_t v : f) used.emplace_back(points[v].x(), points[v].y(), points[v].z());
    throw InputError(fmt::format("{}: {} of {} faces are degenerate (repeat a vertex){}", file, r.dropped_degenerate,
                                 polygons.size(), coarse_float_hint(used)));
  }
  if (kept.empty()) throw InputError(fmt::format("{}: no faces", file));
  if (r.merged_vertices && lower_extension(path) != ".stl")
    r.warnings.push_back(fmt::format("{}: merged {} duplicate vertices", file, r.merged_vertices));
  if (r.dropped_degenerate)
    r.warnings.push_back(fmt::format("{}: dropped {} degenerate faces", file, r.dropped_degenerate));
  // A face written twice (exporters do) makes its edges look shared by four faces. One copy goes,
  // whichever way round it is; where the copies are the common face of two parts in contact,
  // their edges are still shared by three and the topology check below refuses them.
  r.dropped_duplicates = CGAL::Polygon_mesh_processing::merge_duplicate_polygons_in_polygon_soup(merged, kept);
  if (r.dropped_duplicates)
    r.warnings.push_back(fmt::format("{}: dropped {} faces that repeated another face", file, r.dropped_duplicates));

  // A closed manifold whose faces disagree in orientation (common in STL exports) is repaired by
  // CGAL's orient_polygon_soup; one that cannot be oriented at all is refused.
  if (const std::size_t misoriented = check_topology(file, merged, kept)) {
    const std::vector<Polygon> before = kept;
    if (!CGAL::Polygon_mesh_processing::orient_polygon_soup(merged, kept) || check_topology(file, merged, kept))
      throw InputError(fmt::format("{}: non-orientable: {} edges are traversed the same way by both "
                                   "their faces and no choice of face orientations fixes that",
                                   file, misoriented));
    std::size_t reversed = 0;
    for (std::size_t f = 0; f < kept.size(); ++f) reversed += kept[f] != before[f];
    r.warnings.push_back(fmt::format("{}: reversed {} faces whose orientation disagreed with their "
                                     "neighbours'", file, reversed));
  }

  if (const std::size_t flat = remove_zero_area_triangles(merged, kept)) {
    // CGAL clears a mesh whose every face is degenerate (four points on a line, as a tetrahedron).
    if (kept.empty()) throw InputError(fmt::format("{}: every face has zero area (its corners are collinear)", file));
    check_topology(file, merged, kept);  // checked again, not assumed: what follows relies on it
    r.warnings.push_back(fmt::format("{}: removed {} faces of zero area (collinear corners, as exporters leave at "
                                     "T-junctions) by flipping edges and removing vertices in line",
                                     file, flat));
  }

  SurfaceMesh mesh;
  std::vector<SurfaceMesh::VertexHandle> handles(merged.size());
  std::vector<bool> used(merged.size(), false);
  for (const Polygon& f : kept)
    for (std::size_t v : f) used[v] = true;
  for (std::size_t i = 0; i < merged.size(); ++i)
    if (used[i]) handles[i] = mesh.add_vertex({merged[i].x(), merged[i].y(), merged[i].z()});
  std::vector<SurfaceMesh::VertexHandle> face;
  for (const Polygon& f : kept) {
    face.clear();
    for (std::size_t v : f) face.push_back(handles[v]);
    if (!mesh.add_face(face).is_valid())
      throw std::runtime_error(fmt::format("{}: OpenMesh refused a face the checks accepted", file));
  }
  return mesh;
}

void write_surface(const std::filesystem::path& path, const SurfaceMesh& mesh) {
  check_surface_extension(path);
  // As a polygon soup through CGAL's writers, the readers' counterparts, with all 17 digits:
  // OpenMesh's writers round points to floats, 0.14 off for a torus at (1e6, 2e6, −3e6). STL
  // holds floats and triangles by its format (binary; polygons as fans).
  const std::string ext = lower_extension(path);
  std::vector<Point> points;
  points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) points.emplace_back(mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]);
  std::vector<Polygon> polygons;
  for (auto f : mesh.faces()) {
    Polygon p;
    for (auto v : mesh.fv_range(f)) p.push_back(static_cast<std::size_t>(v.idx()));
    if (ext != ".stl") polygons.push_back(std::move(p));
    else
      for (std::size_t k = 1; k + 1 < p.size(); ++k) polygons.push_back({p[0], p[k], p[k + 1]});
  }
  // Through a checked stream: a writer's success does not say that the disk took the bytes.
  write_stream_atomically(path, [&](std::ostream& out) {
    const auto digits = CGAL::parameters::stream_precision(17);
    if (ext == ".stl") CGAL::IO::set_mode(out, CGAL::IO::BINARY);  // a stream's writer reads the mode from it
    const bool ok = ext == ".stl"   ? CGAL::IO::write_STL(out, points, polygons, digits)
                    : ext == ".off" ? CGAL::IO::write_OFF(out, points, polygons, digits)
                    : ext == ".obj" ? CGAL::IO::write_OBJ(out, points, polygons, digits)
                                    : CGAL::IO::write_PLY(out, points, polygons, digits);
    // A stream that failed (a full disk) is write_stream_atomically's to report, with the reason.
    if (!ok && out) throw OutputError(fmt::format("cannot write surface {}", path.string()));
  });
}

}  // namespace plaster::io
