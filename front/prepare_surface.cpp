// Surface preparation with CGAL Polygon Mesh Processing (see prepare_surface.h). All CGAL use of
// the front stage lives in this file, because these headers take long to compile.
#include "front/prepare_surface.h"

#include "mesher/core/error.h"
#include "mesher/core/float_spacing.h"
#include "mesher/core/point_text.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <boost/iterator/function_output_iterator.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace plaster::front {

namespace {
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using CgalMesh = CGAL::Surface_mesh<Point>;
using CVertex = CgalMesh::Vertex_index;
using CEdge = CgalMesh::Edge_index;
using CFace = CgalMesh::Face_index;
// An AABB tree over a mesh's triangles (closest points, ray hits).
// The triangles are cached in the primitives: without that, every box a query reaches looks its
// triangle up through the mesh (a third of the cost of a closest point).
using FaceTree = CGAL::AABB_tree<CGAL::AABB_traits<
    Kernel, CGAL::AABB_face_graph_triangle_primitive<CgalMesh, CGAL::Default, CGAL::Tag_true, CGAL::Tag_true>>>;

// q (a point on triangle t, to rounding) with each coordinate that t's three vertices share set
// to that value: the exact projection's. A CAD part's faces in coordinate planes then keep their
// nodes on them. A computed projection leaves them ulps off (±1e-17 on a cube's x = 0 face), a
// projection of a projection only shrinks that (to 1e-240 on a knife blade's y = 0 face, after
// the remesher's), and TetGen, exact, filled the dents between such points of one face with
// flat tetrahedra (that blade failed at h 1.28, the size its thin-wall warning suggested).
bool shares_coordinate(const Kernel::Triangle_3& t, int k) { return t[0][k] == t[1][k] && t[1][k] == t[2][k]; }

Point on_shared_coordinates(const Kernel::Triangle_3& t, const Point& q) {
  std::array<double, 3> c{q.x(), q.y(), q.z()};
  for (int k = 0; k < 3; ++k)
    if (shares_coordinate(t, k)) c[k] = t[0][k];
  return {c[0], c[1], c[2]};
}

Kernel::Triangle_3 face_triangle(const CgalMesh& m, CFace f) {
  const auto h = m.halfedge(f);
  return {m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))};
}

// OpenMesh → CGAL, vertex i ↔ vertex i; polygons are triangulated.
CgalMesh to_cgal(const SurfaceMesh& m) {
  CgalMesh out;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out.add_vertex(Point(p[0], p[1], p[2]));
  }
  std::vector<CVertex> face;
  for (auto f : m.faces()) {
    face.clear();
    for (auto v : m.fv_range(f)) face.push_back(CVertex(static_cast<CgalMesh::size_type>(v.idx())));
    if (out.add_face(face) == CgalMesh::null_face())
      throw std::runtime_error("surface conversion: CGAL refused a face");
  }
  if (!CGAL::is_triangle_mesh(out)) PMP::triangulate_faces(out);
  return out;
}

// Marks on `target` (whose vertex i is m's vertex i) the edges flagged in `feature`.
std::vector<char> edge_flags(const CgalMesh& m, const CgalMesh::Property_map<CEdge, bool>& feature,
                             const SurfaceMesh& target) {
  std::vector<char> flags(target.n_edges(), 0);
  for (CEdge e : m.edges()) {
    if (!feature[e]) continue;
    const auto h = target.find_halfedge(SurfaceMesh::VertexHandle(m.vertex(e, 0).idx()),
                                        SurfaceMesh::VertexHandle(m.vertex(e, 1).idx()));
    if (h.is_valid()) flags[target.edge_handle(h).idx()] = 1;
  }
  return flags;
}

// CGAL → OpenMesh (garbage collected first, so vertex i ↔ vertex i).
SurfaceMesh to_openmesh(CgalMesh& m) {
  m.collect_garbage();
  SurfaceMesh out;
  for (CVertex v : m.vertices()) {
    const Point& p = m.point(v);
    out.add_vertex({p.x(), p.y(), p.z()});
  }
  std::vector<SurfaceMesh::VertexHandle> face;
  for (CFace f : m.faces()) {
    face.clear();
    for (CVertex v : CGAL::vertices_around_face(m.halfedge(f), m))
      face.push_back(SurfaceMesh::VertexHandle(v.idx()));
    if (!out.add_face(face).is_valid())
      throw std::runtime_error("surface conversion: OpenMesh refused a face");
  }
  return out;
}

Point face_centroid(const CgalMesh& m, CFace f) {
  const auto h = m.halfedge(f);
  return CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
}

SelfIntersections crossing_faces(const CgalMesh& m) {
  std::vector<std::pair<CFace, CFace>> pairs;
  PMP::self_intersections(m, std::back_inserter(pairs));
  SelfIntersections s{pairs.size()};
  if (!pairs.empty()) {
    const Point p = face_centroid(m, pairs.front().first);
    s.first_near = Vec3(p.x(), p.y(), p.z());
  }
  return s;
}

void refuse_self_intersections(const CgalMesh& m, const std::string& name) {
  if (!PMP::does_self_intersect(m)) return;
  const SelfIntersections s = crossing_faces(m);
  std::vector<Vec3> points;
  for (CVertex v : m.vertices()) points.emplace_back(m.point(v).x(), m.point(v).y(), m.point(v).z());
  throw InputError(fmt::format("{}: self-intersecting: {} pairs of faces intersect (first near {}){}", name, s.pairs,
                               point_text(s.first_near), coarse_float_hint(points)));
}

// Per face, the smallest vertex id in its cyclic order and the one after it: enough to tell
// whether the face's orientation was reversed.
std::vector<std::pair<std::size_t, std::size_t>> face_orders(const CgalMesh& m) {
  std::vector<std::pair<std::size_t, std::size_t>> orders;
  for (CFace f : m.faces()) {
    std::vector<std::size_t> ids;
    for (CVertex v : CGAL::vertices_around_face(m.halfedge(f), m)) ids.push_back(v.idx());
    const auto it = std::min_element(ids.begin(), ids.end());
    orders.emplace_back(*it, ids[(it - ids.begin() + 1) % ids.size()]);
  }
  return orders;
}

// How thick the part's walls are, seen from its surface: from each face's centre (a stride
// sample of at most ~20k faces) along the inward normal to the next face the ray hits, with an
// AABB tree. Returns the area-weighted 5th percentile and median, and the area fraction thinner
// than `size`.
struct WallThickness {
  double p05 = std::numeric_limits<double>::infinity(), median = std::numeric_limits<double>::infinity();
  double fraction_below_size = 0;
};
WallThickness wall_thickness(const CgalMesh& m, double size) {
  const FaceTree tree(faces(m).first, faces(m).second, m);
  const std::size_t stride = std::max<std::size_t>(1, m.number_of_faces() / 20000);
  std::vector<std::pair<double, double>> samples;  // (thickness, area)
  double total = 0;
  std::size_t k = 0;
  for (CFace f : m.faces()) {
    if (k++ % stride) continue;
    const auto h = m.halfedge(f);
    const Point &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
    const Kernel::Vector_3 normal = CGAL::cross_product(b - a, c - a);
    const double area = 0.5 * std::sqrt(normal.squared_length());
    if (!(area > 0)) continue;
    total += area;
    const Point centre = CGAL::centroid(a, b, c);
    const auto hit = tree.first_intersection(Kernel::Ray_3(centre, -normal), [f](CFace g) { return g == f; });
    const Point* p = hit ? boost::get<Point>(&hit->first) : nullptr;
    if (p) samples.emplace_back(std::sqrt(CGAL::squared_distance(centre, *p)), area);
  }
  WallThickness w;
  if (!(total > 0)) return w;
  std::sort(samples.begin(), samples.end());
  double below = 0;
  for (const auto& [thickness, area] : samples) {
    if (w.p05 == std::numeric_limits<double>::infinity() && below + area >= 0.05 * total) w.p05 = thickness;
    if (w.median == std::numeric_limits<double>::infinity() && below + area >= 0.5 * total) w.median = thickness;
    if (thickness < size) w.fraction_below_size += area / total;
    below += area;
  }
  return w;
}

// Whether a feature curve turns by more than 45° from direction `in` to `out`: a corner, as a
// part's edges bend smoothly at the scale of its mesh (or meet at junctions); a noisy crease zigzags.
bool turns_sharply(const Kernel::Vector_3& in, const Kernel::Vector_3& out) {
  return in * out < std::cos(CGAL_PI / 4) * std::sqrt(in.squared_length() * out.squared_length());
}

// The feature curves of m: chains of feature edges between vertices with other than two
// feature edges (or closed loops), also ended where they turn sharply.
std::vector<std::vector<CEdge>> feature_chains(const CgalMesh& m, const CgalMesh::Property_map<CEdge, bool>& feature) {
  std::vector<int> degree(m.number_of_vertices(), 0);
  for (CEdge e : m.edges())
    if (feature[e]) ++degree[m.vertex(e, 0)], ++degree[m.vertex(e, 1)];
  std::vector<std::vector<CEdge>> chains;
  std::vector<char> seen(m.number_of_edges(), 0);
  for (CEdge start : m.edges()) {
    if (!feature[start] || seen[start]) continue;
    // Walk both ways from `start` through vertices of feature degree 2.
    std::vector<CEdge>& chain = chains.emplace_back(1, start);
    seen[start] = 1;
    for (int side = 0; side < 2; ++side) {
      auto h = side == 0 ? m.halfedge(start) : m.opposite(m.halfedge(start));
      while (degree[m.target(h)] == 2) {
        // The other feature edge at target(h).
        auto next = CgalMesh::null_halfedge();
        for (auto g : CGAL::halfedges_around_source(m.target(h), m))
          if (feature[m.edge(g)] && m.edge(g) != m.edge(h)) next = g;
        if (next == CgalMesh::null_halfedge() || seen[m.edge(next)]) break;  // closed loop
        if (turns_sharply(m.point(m.target(h)) - m.point(m.source(h)), m.point(m.target(next)) - m.point(m.source(next))))
          break;
        seen[m.edge(next)] = 1;
        chain.push_back(m.edge(next));
        h = next;
      }
    }
  }
  return chains;
}

double chain_length(const CgalMesh& m, const std::vector<CEdge>& chain) {
  double length = 0;
  for (CEdge e : chain) length += PMP::edge_length(e, m);
  return length;
}

// Unmarks the feature curves (feature_chains) shorter than `min_length`, measured again after
// each pass so that a short spur removed from a junction lets the chains through it join.
// Returns how many edges were unmarked. (For noise: see prepare_surface.)
std::size_t drop_short_feature_curves(const CgalMesh& m, CgalMesh::Property_map<CEdge, bool>& feature,
                                      double min_length) {
  std::size_t dropped = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (const std::vector<CEdge>& chain : feature_chains(m, feature)) {
      if (chain_length(m, chain) >= min_length) continue;
      for (CEdge e : chain) feature[e] = false;
      dropped += chain.size();
      changed = true;
    }
  }
  return dropped;
}

// The midpoints of the edges drop_short_feature_curves unmarks (run on a copy of the flags),
// and with `unmark` those edges unmarked in `feature` too.
std::vector<Vec3> short_feature_curve_points(CgalMesh& m, CgalMesh::Property_map<CEdge, bool>& feature,
                                             double min_length, bool unmark) {
  auto probe = m.add_property_map<CEdge, bool>("e:short_probe", false).first;
  for (CEdge e : m.edges()) probe[e] = feature[e];
  drop_short_feature_curves(m, probe, min_length);
  std::vector<Vec3> points;
  for (CEdge e : m.edges())
    if (feature[e] && !probe[e]) {
      const Point p = CGAL::midpoint(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1)));
      points.emplace_back(p.x(), p.y(), p.z());
      if (unmark) feature[e] = false;
    }
  m.remove_property_map(probe);
  return points;
}

constexpr double kCloseCurveGap = 0.3;  ///< × h: closer feature curves make slivers (atan 0.3 = 17°)
constexpr double kStripTurn = 100 * CGAL_PI / 180;  ///< most a dropped strip's two curves turn together

// Unmarks feature curves that run closer than `gap` to another curve (they do not meet) over at
// least half their length, bounding a strip narrower than the remesher's edges whose triangles
// would span it as slivers: a chamfer or an edge break (a 40 × 30 × 10 block's 0.3 chamfers at
// h 2.27: 87 triangles under 10°, the mesh's minimum scaled Jacobian 0.013). Only strips whose
// two curves bend the surface the same way and together by at most kStripTurn (a step's bend
// opposite ways, a thin blade's end 180°), and not a curve with close curves on both sides:
// that is a band of narrow strips, the part's shape at h (a coarse tube's facets). Of a pair the
// curve that bends the surface least goes first; the other, no longer close, stays. Dropping a
// curve moves the surface by about half the strip's width. Returns the edges of the curves to
// treat as smooth (the caller unmarks them, or only counts them).
std::vector<CEdge> strip_curve_edges(const CgalMesh& m, const CgalMesh::Property_map<CEdge, bool>& feature,
                                     double gap) {
  using Segment = Kernel::Segment_3;
  const std::vector<std::vector<CEdge>> chains = feature_chains(m, feature);
  std::vector<Segment> segments;
  std::vector<int> chain_of_segment;
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (CEdge e : chains[c]) {
      segments.emplace_back(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1)));
      chain_of_segment.push_back(static_cast<int>(c));
    }
  std::vector<CEdge> edges;
  if (segments.empty()) return edges;
  using Primitive = CGAL::AABB_segment_primitive<Kernel, std::vector<Segment>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  const Tree tree(segments.cbegin(), segments.cend());
  // Chains that share a vertex meet at a corner, where they are close by nature: not counted.
  std::vector<std::vector<int>> chains_at(m.number_of_vertices());
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (CEdge e : chains[c])
      for (int k = 0; k < 2; ++k) {
        auto& at = chains_at[m.vertex(e, k)];
        if (std::find(at.begin(), at.end(), static_cast<int>(c)) == at.end()) at.push_back(static_cast<int>(c));
      }
  // The surface's turn at e: positive where it is convex (outward normals).
  const auto turn = [&](CEdge e) {
    const auto h = m.halfedge(e);
    const auto first = PMP::compute_face_normal(m.face(h), m);
    const auto second = PMP::compute_face_normal(m.face(m.opposite(h)), m);
    const double angle = std::acos(std::clamp(first * second, -1.0, 1.0));
    const auto apex = m.point(m.target(m.next(m.opposite(h)))) - m.point(m.source(h));
    return apex * first < 0 ? angle : -angle;
  };
  std::vector<double> mean_turn(chains.size(), 0);
  std::vector<std::pair<double, std::size_t>> order;  // (mean |turn|, chain)
  for (std::size_t c = 0; c < chains.size(); ++c) {
    for (CEdge e : chains[c]) mean_turn[c] += turn(e);
    mean_turn[c] /= static_cast<double>(chains[c].size());
    order.emplace_back(std::abs(mean_turn[c]), c);
  }
  std::sort(order.begin(), order.end());
  std::vector<char> dropped(chains.size(), 0);
  std::vector<Tree::Primitive_id> near;
  for (const auto& [least_turn, c] : order) {
    std::vector<int> met;  // chains with a vertex on c (c among them)
    for (CEdge e : chains[c])
      for (int k = 0; k < 2; ++k) {
        const std::vector<int>& at = chains_at[m.vertex(e, k)];
        met.insert(met.end(), at.begin(), at.end());
      }
    std::sort(met.begin(), met.end());
    met.erase(std::unique(met.begin(), met.end()), met.end());
    // Length of c with another curve close on one side of it, and on both: a curve between two
    // narrow strips is inside a band of them (a coarse tube's facets, a fillet's middle crease),
    // which is the part's shape at h and stays; one with a wide face on its other side bounds
    // a strip narrower than h (a chamfer, an edge break) that the remesher fills with slivers.
    double close = 0, close_both = 0;
    for (CEdge e : chains[c]) {
      const Point a = m.point(m.vertex(e, 0)), b = m.point(m.vertex(e, 1)), p = CGAL::midpoint(a, b);
      // Directions into the two faces of e, across it.
      const auto across = [&](CgalMesh::Halfedge_index g) {
        const auto along = b - a, to_apex = m.point(m.target(m.next(g))) - a;
        return to_apex - along * ((to_apex * along) / along.squared_length());
      };
      const auto into_first = across(m.halfedge(e)), into_second = across(m.opposite(m.halfedge(e)));
      near.clear();
      tree.all_intersected_primitives(
          Kernel::Iso_cuboid_3(p.x() - gap, p.y() - gap, p.z() - gap, p.x() + gap, p.y() + gap, p.z() + gap),
          std::back_inserter(near));
      // Sides with a close curve, counting those already dropped (a band stays a band), and
      // whether one that stays is close.
      bool first_side = false, second_side = false, kept_close = false;
      for (const auto& id : near) {
        const int other = chain_of_segment[static_cast<std::size_t>(id - segments.cbegin())];
        if (std::binary_search(met.begin(), met.end(), other)) continue;
        // A chamfer's or edge break's two curves bend the same way and together by less than
        // about a right angle; a step's bend opposite ways and a thin blade's end by 180°.
        if (mean_turn[other] * mean_turn[c] <= 0 || std::abs(mean_turn[other] + mean_turn[c]) > kStripTurn) continue;
        if (!(CGAL::squared_distance(p, *id) < gap * gap)) continue;
        const auto to_other = CGAL::midpoint(id->source(), id->target()) - p;
        (to_other * into_first / std::sqrt(into_first.squared_length()) >=
                 to_other * into_second / std::sqrt(into_second.squared_length())
             ? first_side
             : second_side) = true;
        kept_close = kept_close || !dropped[other];
      }
      if (kept_close) close += PMP::edge_length(e, m);
      if (first_side && second_side) close_both += PMP::edge_length(e, m);
    }
    const double length = chain_length(m, chains[c]);
    if (close < 0.5 * length || close_both >= 0.5 * length) continue;
    dropped[c] = 1;
    edges.insert(edges.end(), chains[c].begin(), chains[c].end());
  }
  return edges;
}

// The angle at p between the directions to a and b, in radians.
double angle_at(const Point& p, const Point& a, const Point& b) {
  const Kernel::Vector_3 u = a - p, v = b - p;
  return std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v);
}

// Smallest angle of the triangle (a, b, c), in radians.
double smallest_angle(const Point& a, const Point& b, const Point& c) {
  return std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)});
}

// Triangulates face f, a triangle with points split onto its sides, by cutting off, one at a
// time, the ear whose smallest angle is largest (the first in the face's order on a tie), never
// along an edge the mesh already has nor so that the rest is flat (a corner between the two ends
// of one split side). The same face always gets the same triangles: CGAL's triangulate_faces (a
// constrained Delaunay triangulation in the face's plane) broke the ties of these cocircular
// points by the heap layout, so bracket_cad at h 2 gave 16180 or 16416 hexes with the output
// path's length.
void triangulate_by_ears(CgalMesh& m, CFace f) {
  const auto cross = [&](CVertex a, CVertex b) {
    return CGAL::cross_product(m.point(a) - CGAL::ORIGIN, m.point(b) - CGAL::ORIGIN);
  };
  while (m.degree(f) > 3) {
    std::vector<CgalMesh::Halfedge_index> cycle;  // ear i: the corner at the target of cycle[i]
    Kernel::Vector_3 area = CGAL::NULL_VECTOR;     // twice the face's vector area
    for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      cycle.push_back(h);
      area = area + cross(m.source(h), m.target(h));
    }
    std::size_t best = cycle.size();
    double best_angle = -1;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      const CVertex before = m.source(cycle[i]), apex = m.target(cycle[i]), after = m.target(m.next(cycle[i]));
      if (CGAL::halfedge(before, after, m).second) continue;
      const Kernel::Vector_3 rest_area = area - cross(before, apex) - cross(apex, after) - cross(after, before);
      if (!(rest_area.squared_length() > 1e-18 * area.squared_length())) continue;
      const double a = smallest_angle(m.point(before), m.point(apex), m.point(after));
      if (a > best_angle) best_angle = a, best = i;
    }
    if (best == cycle.size())
      throw std::runtime_error("surface preparation: a face with split long edges could not be triangulated");
    // The new edge runs from the ear's first corner to its last; the rest of the face keeps prev.
    const auto rest = m.prev(cycle[best]);
    CGAL::Euler::split_face(rest, m.next(cycle[best]), m);
    f = m.face(rest);
  }
}

// Splits every edge longer than 8 × `length` into even pieces of about `length` and triangulates
// the faces around it again (triangulate_by_ears); the pieces of a feature edge stay marked. The
// geometry is unchanged. CAD exports are full of long, thin triangles (a cylinder's side as
// strips of two), and the remesher splits a long edge by fanning each piece to the opposite
// corner: a shaft 400 h long got corners of valence ~400, and every collapse next to one walks
// its whole ring (31 s for 12k triangles). Shorter edges are left to the remesher, whose fans of
// a few edges cost nothing.
void split_long_edges_evenly(CgalMesh& m, CgalMesh::Property_map<CEdge, bool> feature, double length) {
  // The triangulation of a large face split on its sides has long chords across it: those are
  // split in the next round, until none is left (a 100 h cube of 12 triangles: 4 rounds).
  for (int round = 0; round < 16; ++round) {
    std::vector<CEdge> long_edges;
    for (CEdge e : m.edges())
      if (PMP::edge_length(e, m) > 8.0 * length) long_edges.push_back(e);
    if (long_edges.empty()) return;
    for (CEdge e : long_edges) {
      const auto h = m.halfedge(e);
      const Point a = m.point(m.source(h)), b = m.point(m.target(h));
      const int pieces = static_cast<int>(std::ceil(std::sqrt(CGAL::squared_distance(a, b)) / length));
      for (int k = 1; k < pieces; ++k) {
        // g runs from the previous point to the new vertex; h keeps the rest, up to b.
        const auto g = CGAL::Euler::split_edge(h, m);
        m.point(m.target(g)) = a + (b - a) * (static_cast<double>(k) / pieces);
        feature[m.edge(g)] = feature[e];
      }
    }
    std::vector<CFace> split_faces;
    for (CFace f : m.faces())
      if (m.degree(f) > 3) split_faces.push_back(f);
    for (CFace f : split_faces) triangulate_by_ears(m, f);
  }
}

// Flips every edge that is not marked in `feature` and not locally Delaunay (the two angles
// opposite it sum to more than π) to the other diagonal of its two triangles, where that one is
// Delaunay and the flip makes no crease sharper than `feature_angle` nor folds a triangle over
// (Lawson's flips on a surface). CGAL's isotropic remeshing flips for valence only, and
// angle_and_area_smoothing flips only together with area smoothing: a strip narrower than h
// between two feature curves (a chamfer) kept diagonals running along it, triangles with a 170°
// angle whose 6° corners became hexes of scaled Jacobian 0.125 (a block with 0.8 chamfers at
// h 3.96). The vertices stay on the input, and a flip moves the surface only inside the quad of
// its two triangles (not at all where they are coplanar, as on a chamfer).
void flip_to_delaunay(CgalMesh& m, const CgalMesh::Property_map<CEdge, bool>& feature, double feature_angle) {
  const double crease = std::cos(feature_angle * CGAL_PI / 180);
  const auto delaunay = [](double opposite_sum) { return opposite_sum <= CGAL_PI + 1e-9; };
  std::vector<CEdge> stack(m.edges().begin(), m.edges().end());
  std::vector<char> stacked(m.num_edges(), 1);  // by index, removed edges included
  // Each flip strictly raises the smallest angle of a planar quad; on a curved one a cap
  // guarantees the end.
  for (std::size_t budget = 10 * stack.size(); !stack.empty() && budget > 0; --budget) {
    const CEdge e = stack.back();
    stack.pop_back();
    stacked[e.idx()] = 0;
    if (feature[e] || m.is_border(e)) continue;
    // Faces (v0, v1, v2) and (v1, v0, v3); flipped: (v2, v0, v3) and (v3, v1, v2).
    const auto h = m.halfedge(e), o = m.opposite(h);
    const CVertex v0 = m.source(h), v1 = m.target(h), v2 = m.target(m.next(h)), v3 = m.target(m.next(o));
    if (v2 == v3 || CGAL::halfedge(v2, v3, m).second) continue;
    const Point &p0 = m.point(v0), &p1 = m.point(v1), &p2 = m.point(v2), &p3 = m.point(v3);
    if (delaunay(angle_at(p2, p0, p1) + angle_at(p3, p1, p0)) || !delaunay(angle_at(p0, p3, p2) + angle_at(p1, p2, p3)))
      continue;
    const Kernel::Vector_3 old_normal = CGAL::cross_product(p1 - p0, p2 - p0) + CGAL::cross_product(p0 - p1, p3 - p1);
    const Kernel::Vector_3 c = CGAL::cross_product(p0 - p2, p3 - p2), d = CGAL::cross_product(p1 - p3, p2 - p3);
    if (!(c * old_normal > 0 && d * old_normal > 0 && c * d > crease * std::sqrt(c.squared_length() * d.squared_length())))
      continue;
    CGAL::Euler::flip_edge(h, m);
    for (auto g : {m.next(h), m.prev(h), m.next(o), m.prev(o)})
      if (const CEdge n = m.edge(g); !stacked[n.idx()]) {
        stacked[n.idx()] = 1;
        stack.push_back(n);
      }
  }
}

constexpr double kSliverAngle = 30 * CGAL_PI / 180;  ///< a corner this sharp caps its hexes' scaled Jacobian at 0.5

// The triangles with a corner under kSliverAngle that is not between two feature edges (that
// one is the part's own angle, which no remeshing changes), each with the edge length that
// would let the detail it spans have triangles without one: twice its height, within
// [h/4, h/2] — a strip narrower than h between two feature curves (a chamfer, a thin wall's end,
// a pipe's rim) cannot hold triangles of edge h whose corners are not that sharp, and each such
// corner becomes a hex corner of scaled Jacobian at most its sine.
std::vector<std::pair<CFace, double>> find_slivers(const CgalMesh& m, const CgalMesh::Property_map<CEdge, bool>& feature,
                                                   double size) {
  std::vector<std::pair<CFace, double>> slivers;
  for (CFace f : m.faces()) {
    const auto h = m.halfedge(f);
    const std::array<CgalMesh::Halfedge_index, 3> side{h, m.next(h), m.prev(h)};  // side[k] leaves corner k
    std::array<Point, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = m.point(m.source(side[k]));
    int sharpest = 0;
    double angle = CGAL_PI;
    for (int k = 0; k < 3; ++k)
      if (const double a = angle_at(p[k], p[(k + 1) % 3], p[(k + 2) % 3]); a < angle) angle = a, sharpest = k;
    if (!(angle < kSliverAngle) || (feature[m.edge(side[sharpest])] && feature[m.edge(side[(sharpest + 2) % 3])]))
      continue;
    double longest = 0;
    for (int k = 0; k < 3; ++k) longest = std::max(longest, std::sqrt(CGAL::squared_distance(p[k], p[(k + 1) % 3])));
    const double height = 2 * std::sqrt(CGAL::squared_area(p[0], p[1], p[2])) / longest;
    slivers.emplace_back(f, std::clamp(2 * height, 0.25 * size, 0.5 * size));
  }
  return slivers;
}

// Remeshes the faces within h/2 of each of `slivers` (find_slivers) again, each connected patch
// at the finest edge length its slivers want. CGAL 5.5's remesher has no sizing field, so this
// is a second pass over the patches only; it splits their border edges, and the Delaunay flips
// after it spread that into the triangles outside.
void refine_around_slivers(CgalMesh& m, CgalMesh::Property_map<CEdge, bool> feature,
                           CgalMesh::Property_map<CVertex, bool> corner,
                           const std::vector<std::pair<CFace, double>>& slivers, double size,
                           const SurfaceOptions& options) {
  // The faces reached across edges from a sliver with their centroid within h/2 of its own; the
  // finest length wanted wins where two overlap.
  auto wanted = m.add_property_map<CFace, double>("f:refine", 0.0).first;
  const double radius = 0.5 * size;
  std::vector<CFace> reached, seen_faces;
  std::vector<char> seen(m.num_faces(), 0);
  for (const auto& [seed, length] : slivers) {
    const Point centre = face_centroid(m, seed);
    reached.assign(1, seed);
    seen_faces.assign(1, seed);
    seen[seed.idx()] = 1;
    for (std::size_t i = 0; i < reached.size(); ++i) {
      if (wanted[reached[i]] == 0 || length < wanted[reached[i]]) wanted[reached[i]] = length;
      for (auto g : CGAL::halfedges_around_face(m.halfedge(reached[i]), m))
        if (const CFace n = m.face(m.opposite(g)); n != CgalMesh::null_face() && !seen[n.idx()]) {
          seen[n.idx()] = 1;
          seen_faces.push_back(n);
          if (CGAL::squared_distance(face_centroid(m, n), centre) < radius * radius) reached.push_back(n);
        }
    }
    for (CFace f : seen_faces) seen[f.idx()] = 0;
  }
  // The connected patches (CGAL's components, cut at every edge with a side outside them), each
  // with the finest length wanted in it.
  auto outside = m.add_property_map<CEdge, bool>("e:outside_patch", false).first;
  for (CEdge e : m.edges())
    for (int k = 0; k < 2; ++k)
      if (const CFace f = m.face(m.halfedge(e, k)); f == CgalMesh::null_face() || wanted[f] == 0) outside[e] = true;
  auto component = m.add_property_map<CFace, std::size_t>("f:patch", 0).first;
  const std::size_t components =
      PMP::connected_components(m, component, CGAL::parameters::edge_is_constrained_map(outside));
  std::vector<std::pair<std::vector<CFace>, double>> patches(components, {{}, 0.0});
  for (CFace f : m.faces())
    if (wanted[f] > 0) {
      auto& [patch, length] = patches[component[f]];
      patch.push_back(f);
      length = patch.size() == 1 ? wanted[f] : std::min(length, wanted[f]);
    }
  m.remove_property_map(outside);
  m.remove_property_map(component);
  m.remove_property_map(wanted);
  // The same settings as the pass at h; a patch's remeshing leaves the faces of the others be.
  for (const auto& [patch, length] : patches)
    if (!patch.empty())
      PMP::isotropic_remeshing(patch, 1.05 * length, m,
                               CGAL::parameters::number_of_iterations(options.iterations)
                                   .edge_is_constrained_map(feature)
                                   .vertex_is_constrained_map(corner)
                                   .number_of_relaxation_steps(3));
  flip_to_delaunay(m, feature, options.feature_angle);
}

// Remeshes m isotropically to `size` in place, keeping the sharp edges marked in `feature`
// (marked again on the result). With options.drop_short_curves, feature curves shorter than
// `size` are treated as smooth first, and with options.drop_close_curves those on strips narrower
// than kCloseCurveGap·size (strip_curve_edges); with options.refine_slivers it is remeshed finer
// around the slivers left (refine_around_slivers). Returns how many edges and triangles each
// concerns.
struct Remeshed {
  std::vector<Vec3> short_curve_points;  ///< edges in curves shorter than `size` (unmarked if asked)
  std::size_t close_curve_edges = 0;  ///< on strips narrower than kCloseCurveGap h (unmarked if asked)
  std::size_t sliver_triangles = 0;   ///< found by find_slivers at h (refined around if asked)
};
Remeshed remesh_to_size(CgalMesh& m, CgalMesh::Property_map<CEdge, bool> feature, double size,
                        const SurfaceOptions& options) {
  Remeshed r;
  r.short_curve_points = short_feature_curve_points(m, feature, size, options.drop_short_curves);
  const std::vector<CEdge> strips = strip_curve_edges(m, feature, kCloseCurveGap * size);
  r.close_curve_edges = strips.size();
  if (options.drop_close_curves)
    for (CEdge e : strips) feature[e] = false;
  // Feature edges are constrained: split and collapsed along their curve but never flipped or
  // smoothed, and feature corners (see below) stay. Long feature edges are split first so the
  // remesher can treat them like others. (relax_constraints, which slides feature vertices,
  // moved them off a CAD cylinder's rims by 0.5 h in CGAL 5.5.)
  // CGAL splits edges above 4/3 and collapses below 4/5 of its target. Aiming it at 1.05 h puts
  // the split threshold at 1.4 h, the top of the band users judge ([0.7 h, 1.4 h]); at h itself
  // the uncollapsible short edges left 6% of a CAD part's edges below 0.7 h.
  const double target = 1.05 * size;
  split_long_edges_evenly(m, feature, target);
  auto corner = m.add_property_map<CVertex, bool>("v:corner", false).first;
  // Corners stay: where curves meet, and where one turns sharply between edges of at least h/2
  // — collapsing such a vertex along its curve cuts the part's corner (a block's 0.3 chamfers
  // meeting at a corner, at h 1.59: the corner of the top face gone, the mesh 0.38 from it, 0.74%
  // of the diagonal). Shorter edges are a detail below h, as on a small round's coarse polygon
  // (a cone's Ø0.6 tip at h 2.6), whose every vertex turns sharply: held, they left the hexes
  // there poor (min scaled Jacobian 0.222 → 0.119).
  const auto long_enough = [&](const Kernel::Vector_3& e) { return e.squared_length() >= 0.25 * size * size; };
  for (CVertex v : m.vertices()) {
    int n = 0;
    std::array<Kernel::Vector_3, 2> in;  // the first two feature edges into v
    for (auto h : CGAL::halfedges_around_target(v, m))
      if (feature[m.edge(h)] && n++ < 2) in[n - 1] = m.point(v) - m.point(m.source(h));
    corner[v] = n > 0 && (n != 2 || (turns_sharply(in[0], -in[1]) && long_enough(in[0]) && long_enough(in[1])));
  }
  std::vector<CEdge> feature_edges;
  for (CEdge e : m.edges())
    if (feature[e]) feature_edges.push_back(e);
  PMP::split_long_edges(feature_edges, target, m, CGAL::parameters::edge_is_constrained_map(feature));
  PMP::isotropic_remeshing(faces(m), target, m,
                           CGAL::parameters::number_of_iterations(options.iterations)
                               .edge_is_constrained_map(feature)
                               .vertex_is_constrained_map(corner)
                               .number_of_relaxation_steps(3));
  // Feature vertices never move, so interior vertices can end up close to a feature curve and
  // leave slivers along it (a cube at h = 1: 1.5% of triangles under 30°, the worst 11°).
  // Delaunay flips, then angle smoothing (projected back onto the input) remove them.
  flip_to_delaunay(m, feature, options.feature_angle);
  const auto slivers = find_slivers(m, feature, size);
  r.sliver_triangles = slivers.size();
  if (options.refine_slivers && !slivers.empty()) refine_around_slivers(m, feature, corner, slivers, size, options);
  auto on_feature = m.add_property_map<CVertex, bool>("v:on_feature", false).first;
  for (CEdge e : m.edges())
    if (feature[e]) on_feature[m.vertex(e, 0)] = on_feature[m.vertex(e, 1)] = true;
  PMP::angle_and_area_smoothing(faces(m), m,
                                CGAL::parameters::number_of_iterations(3)
                                    .use_area_smoothing(false)
                                    .use_safety_constraints(true)
                                    .vertex_is_constrained_map(on_feature)
                                    .edge_is_constrained_map(feature));
  m.collect_garbage();
  // Feature details far below h (a CAD step of 0.01 h between two feature corners) survive the
  // remesher as needles and caps, and the hexes next to them are nearly flat (a scaled
  // Jacobian of 4e-6 on a CAD housing). Needles (longest/shortest edge > 4) lose their short
  // edge if it is at most 0.2 h and caps (an angle > 160°) of height up to 0.05 h are flipped,
  // features or not — the surface moves by no more than that — and sharp edges are found again.
  PMP::experimental::remove_almost_degenerate_faces(
      faces(m), m, std::cos(160.0 * CGAL_PI / 180.0), 4.0, 0.2 * size,
      CGAL::parameters::flip_triangle_height_threshold(0.05 * size));
  m.collect_garbage();
  PMP::detect_sharp_edges(m, options.feature_angle, feature);
  if (options.drop_short_curves) drop_short_feature_curves(m, feature, size);
  return r;
}

// The remesher's vertices, which lie on the input to rounding, with on_shared_coordinates of the
// input's face in a coordinate plane they are within 1e-9 h of (a tree of those faces alone:
// none on a part without any).
void put_on_coordinate_planes(CgalMesh& m, const CgalMesh& input, double size) {
  std::vector<Kernel::Triangle_3> planar;
  for (CFace f : input.faces()) {
    const Kernel::Triangle_3 t = face_triangle(input, f);
    if (shares_coordinate(t, 0) || shares_coordinate(t, 1) || shares_coordinate(t, 2)) planar.push_back(t);
  }
  if (planar.empty()) return;
  using TriangleTree = CGAL::AABB_tree<CGAL::AABB_traits<
      Kernel, CGAL::AABB_triangle_primitive<Kernel, std::vector<Kernel::Triangle_3>::const_iterator>>>;
  TriangleTree tree(planar.cbegin(), planar.cend());
  tree.accelerate_distance_queries();
  for (CVertex v : m.vertices()) {
    const auto [q, t] = tree.closest_point_and_primitive(m.point(v));
    if (CGAL::squared_distance(q, m.point(v)) <= 1e-18 * size * size) m.point(v) = on_shared_coordinates(*t, m.point(v));
  }
}

// The volume a closed mesh bounds, signed by its orientation: PMP::volume, its tets from a vertex
// of the mesh instead of the origin. From the origin the terms of a part far from it cancel to
// noise: a sphere of radius 10 centred at (1e6, 2e6, −3e6) came out 15% too large, and the
// automatic size retried down to 0.31 of itself (5.6M hexes, 171 s) to match it.
double signed_volume(const CgalMesh& m) {
  if (m.is_empty()) return 0;
  const Kernel::Vector_3 shift = m.point(*m.vertices().begin()) - CGAL::ORIGIN;
  const auto shifted = boost::make_function_property_map<CVertex>([&](CVertex v) { return m.point(v) - shift; });
  return PMP::volume(m, CGAL::parameters::vertex_point_map(shifted));
}
}  // namespace

PreparedSurface prepare_surface(const SurfaceMesh& input, const SurfaceOptions& options,
                                const std::string& name) {
  PreparedSurface out;
  CgalMesh m = to_cgal(input);
  refuse_self_intersections(m, name);

  // Orientation: each component bounds a volume (cavities nested inside point into them).
  auto component = m.add_property_map<CFace, std::size_t>("f:component", 0).first;
  out.components = PMP::connected_components(m, component);
  const auto before = face_orders(m);
  PMP::orient_to_bound_a_volume(m);
  const auto after = face_orders(m);
  std::vector<char> flipped(out.components, 0);
  for (CFace f : m.faces())
    if (before[f.idx()] != after[f.idx()]) flipped[component[f]] = 1;
  out.flipped_components = std::count(flipped.begin(), flipped.end(), 1);
  // The input's own signed volume is negative for an inside-out part, which made every mesh of
  // one look 200% off and the automatic size retry three times, ever finer.
  out.volume = signed_volume(m);
  if (out.flipped_components)
    out.warnings.push_back(fmt::format("{}: {} of {} components were inside-out and were flipped",
                                       name, out.flipped_components, out.components));

  out.size = options.size > 0 ? options.size : default_size(input);
  // Walls thinner than h get hexes that span them, flat or folded; say so before the work when
  // it is more than a fringe (the thinnest 5% of the surface below 0.8 h), with a size for them.
  if (const WallThickness w = wall_thickness(m, out.size); w.p05 < 0.8 * out.size)
    out.warnings.push_back(fmt::format(
        "{}: {:.0f}% of the surface is on walls or gaps thinner than the size {:.4g} (5% of it thinner "
        "than {:.3g}): the hexes across them will be poor; a --size of {:.3g} or less resolves most of them",
        name, 100 * w.fraction_below_size, out.size, w.p05, w.p05));
  auto feature = m.add_property_map<CEdge, bool>("e:feature", false).first;
  PMP::detect_sharp_edges(m, options.feature_angle, feature);
  if (options.remesh) {
    // A scan's noise bends edges past the feature angle in short runs, and as constraints they
    // keep the remesher from smoothing it out: the surface folds at every size (a bumpy blob
    // failed from h 3.4 down to 1.2). If the surface self-intersects, it is remeshed again with
    // the feature curves shorter than h treated as smooth. Not on the first try: on CAD parts
    // those are real short edges between corners, and smoothing them let the remesher cut a
    // corner of OpenCASCADE's `shape` by 1.6× the boundary tolerance (the mesher tries it where
    // a mesh came out poor, and keeps it only as accurate).
    const CgalMesh unremeshed = m;
    const Remeshed first = remesh_to_size(m, feature, out.size, options);
    out.close_curve_edges = first.close_curve_edges;
    out.sliver_triangles = first.sliver_triangles;
    if (!options.drop_short_curves) out.short_curve_points = first.short_curve_points;
    bool folded = PMP::does_self_intersect(m);
    if (folded && !options.drop_short_curves) {
      CgalMesh retry = unremeshed;
      auto retry_feature = retry.property_map<CEdge, bool>("e:feature").first;
      SurfaceOptions smooth_short = options;
      smooth_short.drop_short_curves = true;
      if (const Remeshed remeshed = remesh_to_size(retry, retry_feature, out.size, smooth_short);
          !remeshed.short_curve_points.empty() && !PMP::does_self_intersect(retry)) {
        const std::size_t smoothed = remeshed.short_curve_points.size();
        out.close_curve_edges = remeshed.close_curve_edges;
        out.sliver_triangles = remeshed.sliver_triangles;
        out.short_curve_points.clear();
        m = std::move(retry);
        feature = m.property_map<CEdge, bool>("e:feature").first;
        folded = false;
        out.warnings.push_back(fmt::format("{}: remeshed with {} sharp edges in curves shorter than the size {:.4g} "
                                           "treated as smooth (noise or details below h): with them the surface "
                                           "self-intersected", name, smoothed, out.size));
      }
    }
    if (folded)
      throw SizeTooCoarse(fmt::format(
          "{}: remeshing to size {:.4g} made the surface self-intersect (thin walls or gaps "
          "below the size); use a smaller --size",
          name, out.size));
    // At a size near the part's own, the collapses can fold a whole component through itself: a
    // sphere 17.3 across at h 8 came out as a tetrahedron turned inside out, which the void fill
    // took for a cavity (TetGen then produced no tetrahedra). PMP::does_bound_a_volume accepts
    // it (a lone component turned inside out bounds the space outside it); its volume does not.
    if (!(signed_volume(m) > 0))
      throw SizeTooCoarse(fmt::format("{}: remeshing to size {:.4g} turned the surface inside out (the part is {:.3g} "
                                      "across); use a smaller --size",
                                      name, out.size, bounding_diagonal(input)));
    put_on_coordinate_planes(m, unremeshed, out.size);
  }
  out.mesh = to_openmesh(m);
  out.feature_edge = edge_flags(m, feature, out.mesh);
  return out;
}

double median_edge_length(const SurfaceMesh& mesh) {
  std::vector<double> lengths;
  lengths.reserve(mesh.n_edges());
  for (auto e : mesh.edges()) lengths.push_back(mesh.calc_edge_length(e));
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

double bounding_diagonal(const SurfaceMesh& mesh) {
  OpenMesh::Vec3d lo(1e300, 1e300, 1e300), hi = -lo;
  for (auto v : mesh.vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
  return (hi - lo).norm();
}

double enclosed_volume(const SurfaceMesh& surface) {
  if (surface.n_vertices() == 0) return 0;
  // Σ of the signed tets from a vertex of the surface to each face's triangle fan: from the origin,
  // the terms of a part far from it cancel to noise (see signed_volume).
  const OpenMesh::Vec3d apex = surface.point(*surface.vertices_begin());
  double volume = 0;
  for (auto f : surface.faces()) {
    OpenMesh::Vec3d first, previous;
    int k = 0;
    for (auto u : surface.fv_range(f)) {
      const OpenMesh::Vec3d p = surface.point(u) - apex;
      if (k == 0) first = p;
      else if (k >= 2) volume += OpenMesh::dot(first, OpenMesh::cross(previous, p)) / 6.0;
      previous = p, ++k;
    }
  }
  return volume;
}

double estimated_hexes(const SurfaceMesh& input, double size) {
  const double volume = enclosed_volume(input);
  return 4.0 * std::abs(volume) / (std::pow(size, 3) / (6.0 * std::sqrt(2.0)));
}

double default_size(const SurfaceMesh& mesh) {
  // Nor above 1/10 of the diagonal: a box exported as 12 triangles (median edge 10 on a 10 mm
  // cube) was one hex across, 96 split tetrahedra without a layer (1/10: 8808 hexes, 3 layers).
  const double diagonal = bounding_diagonal(mesh);
  const double coarse = std::clamp(median_edge_length(mesh), diagonal / 60.0, diagonal / 10.0);
  // A CAD export's plate or bar is a few long triangles: their median edge spans the part, and
  // h many times the thickness gave a 100 × 100 × 1 plate mean scaled Jacobian 0.20 and 3.8%
  // of its volume lost, a 200 × 1 × 1 bar 0.18, and failed outright on a finer tessellation of
  // the bar. The median, not a low percentile: the faces next to an acute edge are thin too (a
  // 15° wedge's thinnest 5% asked for 17 times its hexes, for corners no h makes better), and so
  // are a propeller's trailing edges (its 5th percentile, 3.57, within the budget 4.05, gave 571k
  // hexes in 56 s and a minimum scaled Jacobian of 0.06). Walls are rays along the inward
  // normal (wall_thickness), so the input is turned to bound a positive volume first;
  // read_surface has made each component's faces agree.
  CgalMesh m = to_cgal(mesh);
  if (signed_volume(m) < 0) PMP::reverse_face_orientations(m);
  // Walls of more than half h are left alone: that is a hex or two across them already, and a
  // size a little smaller perturbs more than it resolves (gmsh's boolean demo, walls 0.99 h,
  // lost its first layer at 0.6% smaller).
  const double walls = wall_thickness(m, coarse).median;
  if (!(walls < 0.5 * coarse)) return coarse;
  // Not finer than kDefaultHexBudget hexes: a 1000 × 1000 × 1 sheet at h 1 would be 34 M.
  const double budget = coarse * std::cbrt(estimated_hexes(mesh, coarse) / kDefaultHexBudget);
  return std::min(coarse, std::max(walls, budget));
}

SelfIntersections self_intersections(const SurfaceMesh& triangles) { return crossing_faces(to_cgal(triangles)); }

bool surfaces_intersect(const SurfaceMesh& a, const SurfaceMesh& b) {
  const CgalMesh ma = to_cgal(a), mb = to_cgal(b);
  return PMP::do_intersect(ma, mb, CGAL::parameters::do_overlap_test_of_bounded_sides(false),
                           CGAL::parameters::do_overlap_test_of_bounded_sides(false));
}

double two_sided_distance(const SurfaceMesh& a, const SurfaceMesh& b, double spacing) {
  const CgalMesh ma = to_cgal(a), mb = to_cgal(b);
  // CGAL 5.5 draws the sample points from generators seeded by the clock: the face samples
  // from one seeded by random_seed, the edge samples from its default generator, which ignores
  // it. Unseeded, a distance close to the tolerance passed or failed the self-check by chance;
  // seeded both ways it is the same every run.
  CGAL::get_default_random() = CGAL::Random(1);
  const auto np = CGAL::parameters::number_of_points_per_distance_unit(1.0 / spacing).random_seed(1);
  return PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(ma, mb, np, np);
}

struct SurfaceProjector::Tree {
  CgalMesh mesh;
  FaceTree tree;
  explicit Tree(const SurfaceMesh& input) : mesh(to_cgal(input)) {
    tree.insert(faces(mesh).first, faces(mesh).second, mesh);
    tree.build();
    tree.accelerate_distance_queries();  // built now, so concurrent queries only read
  }
  Kernel::Triangle_3 triangle(int face) const {
    return face_triangle(mesh, CFace(static_cast<CgalMesh::size_type>(face)));
  }
  // The tree's closest point and its face (from a hint: a point and the face it lies on, which
  // the answer is when nothing is closer), with the face's shared coordinates.
  FaceTree::Point_and_primitive_id closest_point(const Point& query,
                                                 const FaceTree::Point_and_primitive_id& hint) const {
    const auto [q, face] = tree.closest_point_and_primitive(query, hint);
    return {on_shared_coordinates(face_triangle(mesh, face), q), face};
  }
};

SurfaceProjector::SurfaceProjector(const SurfaceMesh& triangles) : tree_(std::make_unique<Tree>(triangles)) {}
SurfaceProjector::~SurfaceProjector() = default;

Vec3 SurfaceProjector::closest_point(const Vec3& p) const {
  const Point query(p.x(), p.y(), p.z());
  const Point q = tree_->closest_point(query, tree_->tree.best_hint(query)).first;
  return {q.x(), q.y(), q.z()};
}

Vec3 SurfaceProjector::closest_point(const Vec3& p, SurfaceNeighbourhood& near, double reach) const {
  const Point query(p.x(), p.y(), p.z());
  if (near.radius >= 0 && near.count > 0) {
    // The kept faces' closest point q: every face nearer p than q meets the ball B(p, |p − q|),
    // which lies in the kept ball when |p − centre| + |p − q| <= radius, so it is a kept face.
    const auto project = Kernel().construct_projected_point_3_object();
    Kernel::Triangle_3 best_triangle = tree_->triangle(near.faces[0]);
    Point best = project(best_triangle, query);
    double best_distance = CGAL::squared_distance(best, query);
    int best_face = near.faces[0];
    for (int i = 1; i < near.count; ++i) {
      const Kernel::Triangle_3 t = tree_->triangle(near.faces[i]);
      const Point q = project(t, query);
      if (const double d = CGAL::squared_distance(q, query); d < best_distance)
        best = q, best_distance = d, best_face = near.faces[i], best_triangle = t;
    }
    if ((p - near.centre).norm() + std::sqrt(best_distance) <= near.radius) {
      best = on_shared_coordinates(best_triangle, best);
      near.answer = {best.x(), best.y(), best.z()};
      near.answer_face = best_face;
      return near.answer;
    }
  }
  const auto hint = near.answer_face < 0
                        ? tree_->tree.best_hint(query)
                        : FaceTree::Point_and_primitive_id(Point(near.answer.x(), near.answer.y(), near.answer.z()),
                                                           CFace(static_cast<CgalMesh::size_type>(near.answer_face)));
  const auto [q, face] = tree_->closest_point(query, hint);
  near.answer = {q.x(), q.y(), q.z()};
  near.answer_face = static_cast<int>(face.idx());
  if (near.crowded) return near.answer;
  // Keep the faces meeting the ball's box (a few more than the ball's own: still every face that
  // meets the ball), a quarter as far beyond the answer where too many do, none where still too many.
  const double distance = (near.answer - p).norm();
  near.radius = -1;
  for (double beyond : {reach, reach / 4}) {
    const double r = distance + beyond;
    int count = 0;
    const auto keep = [&](CFace f) {
      if (count < SurfaceNeighbourhood::kCapacity) near.faces[count] = static_cast<int>(f.idx());
      ++count;
    };
    tree_->tree.all_intersected_primitives(CGAL::Bbox_3(p.x() - r, p.y() - r, p.z() - r, p.x() + r, p.y() + r, p.z() + r),
                                           boost::make_function_output_iterator(keep));
    if (count <= SurfaceNeighbourhood::kCapacity) {
      near.centre = p, near.radius = r, near.count = count;
      return near.answer;
    }
  }
  near.crowded = true;
  return near.answer;
}

double SurfaceProjector::thickness_through(const Vec3& p) const {
  const Point query(p.x(), p.y(), p.z());
  const auto [q, face] = tree_->tree.closest_point_and_primitive(query);
  const Kernel::Triangle_3 t = face_triangle(tree_->mesh, face);
  const Kernel::Vector_3 normal = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
  if (!(normal.squared_length() > 0) || q == query) return std::numeric_limits<double>::infinity();
  // Inside a closed surface a ray crosses it an odd number of times (whatever its orientation).
  if (tree_->tree.number_of_intersected_primitives(Kernel::Ray_3(query, normal)) % 2 == 0)
    return std::numeric_limits<double>::infinity();
  double thickness = 0;
  for (const Kernel::Vector_3& direction : {normal, -normal}) {
    const auto hit = tree_->tree.first_intersection(Kernel::Ray_3(query, direction));
    const Point* at = hit ? boost::get<Point>(&hit->first) : nullptr;
    if (!at) return std::numeric_limits<double>::infinity();
    thickness += std::sqrt(CGAL::squared_distance(query, *at));
  }
  return thickness;
}

std::vector<char> sharp_edges(const SurfaceMesh& triangles, double angle) {
  CgalMesh m = to_cgal(triangles);
  auto feature = m.add_property_map<CEdge, bool>("e:feature", false).first;
  PMP::detect_sharp_edges(m, angle, feature);
  return edge_flags(m, feature, triangles);
}

}  // namespace plaster::front
