// Sharp feature curves of a surface, with closest points on each (see feature_curves.h).
#include "front/feature_curves.h"

#include "front/prepare_surface.h"
#include "mesher/core/optimise.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace plaster::front {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Segment = Kernel::Segment_3;
using SegmentIterator = std::vector<Segment>::const_iterator;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, SegmentIterator>>>;

Kernel::Point_3 to_point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
Vec3 to_vec(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Closest point to p on segment [a, b].
Vec3 closest_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return a + t * d;
}
}  // namespace

struct FeatureCurves::Tree {
  std::vector<Segment> segments;
  SegmentTree tree;
};

FeatureCurves::FeatureCurves(const SurfaceMesh& triangles, double angle) : tree_(std::make_unique<Tree>()) {
  const std::vector<char> sharp = sharp_edges(triangles, angle);
  const auto position = [&](SurfaceMesh::VertexHandle v) { return to_vec3(triangles.point(v)); };
  // Sharp edges at each vertex, then the vertices where curves pass through (two sharp edges,
  // turning less than 5°). A node sliding past a vertex where the input's curve bends more would
  // cut that corner of the input: on a CAD cylinder's 48-gon rims (7.5° a vertex) that took the
  // boundary from 0.46% to 0.49–0.50% of the diagonal off the input.
  std::vector<std::vector<int>> at_vertex(triangles.n_vertices());
  for (auto e : triangles.edges()) {
    if (!sharp[e.idx()]) continue;
    const auto h = triangles.halfedge_handle(e, 0);
    at_vertex[triangles.from_vertex_handle(h).idx()].push_back(e.idx());
    at_vertex[triangles.to_vertex_handle(h).idx()].push_back(e.idx());
    segments_.push_back({position(triangles.from_vertex_handle(h)), position(triangles.to_vertex_handle(h))});
  }
  std::vector<int> segment_of_edge(triangles.n_edges(), -1);
  for (int e = 0, s = 0; e < static_cast<int>(triangles.n_edges()); ++e)
    if (sharp[e]) segment_of_edge[e] = s++;
  std::vector<std::size_t> parent(segments_.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> passes(triangles.n_vertices(), 0);
  for (auto v : triangles.vertices()) {
    const auto& edges = at_vertex[v.idx()];
    if (edges.size() != 2) continue;
    const auto other = [&](int e) {
      const auto h = triangles.halfedge_handle(triangles.edge_handle(e), 0);
      const auto a = triangles.from_vertex_handle(h);
      return position(a == v ? triangles.to_vertex_handle(h) : a);
    };
    const Vec3 p = position(v), u = (p - other(edges[0])).normalized(), w = (other(edges[1]) - p).normalized();
    if (u.dot(w) < std::cos(5.0 * M_PI / 180.0)) continue;
    passes[v.idx()] = 1;
    parent[root(parent, segment_of_edge[edges[1]])] = root(parent, segment_of_edge[edges[0]]);
  }
  std::vector<int> id(segments_.size(), -1);
  curve_of_segment_.resize(segments_.size());
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    int& c = id[root(parent, s)];
    if (c < 0) {
      c = static_cast<int>(segments_of_curve_.size());
      segments_of_curve_.emplace_back();
      ends_of_curve_.emplace_back();
    }
    curve_of_segment_[s] = c;
    segments_of_curve_[c].push_back(static_cast<int>(s));
  }
  for (auto v : triangles.vertices())
    if (!at_vertex[v.idx()].empty() && !passes[v.idx()])
      for (int e : at_vertex[v.idx()]) ends_of_curve_[curve_of_segment_[segment_of_edge[e]]].push_back(position(v));
  for (const auto& [a, b] : segments_) tree_->segments.emplace_back(to_point(a), to_point(b));
  if (!tree_->segments.empty()) {
    tree_->tree.insert(tree_->segments.cbegin(), tree_->segments.cend());
    tree_->tree.build();
    tree_->tree.accelerate_distance_queries();  // built now, so concurrent queries only read
  }
}

FeatureCurves::~FeatureCurves() = default;

int FeatureCurves::curve_at(const Vec3& p, double tolerance) const {
  if (segments_.empty()) return -1;
  const auto [closest, segment] = tree_->tree.closest_point_and_primitive(to_point(p));
  if ((to_vec(closest) - p).norm() > tolerance) return -1;
  const int c = curve_of_segment_[segment - tree_->segments.cbegin()];
  for (const Vec3& end : ends_of_curve_[c])
    if ((end - p).norm() <= tolerance) return -1;
  return c;
}

Vec3 FeatureCurves::closest_point(int curve, const Vec3& p) const {
  const auto [closest, segment] = tree_->tree.closest_point_and_primitive(to_point(p));
  if (curve_of_segment_[segment - tree_->segments.cbegin()] == curve) return to_vec(closest);
  // Nearer another curve (close to where they meet): the closest point on this one, segment by segment.
  Vec3 best = p;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int s : segments_of_curve_[curve]) {
    const Vec3 q = closest_on_segment(segments_[s][0], segments_[s][1], p);
    if (const double d = (q - p).squaredNorm(); d < best_distance) best = q, best_distance = d;
  }
  return best;
}

std::function<Vec3(int, const Vec3&)> slide_on_input(const std::vector<Vec3>& points,
                                                     const std::vector<char>& on_feature,
                                                     const SurfaceProjector& input, const FeatureCurves& curves,
                                                     double size, std::vector<char>& mobility) {
  std::vector<int> curve_of(on_feature.size(), -1);
  for (std::size_t v = 0; v < on_feature.size(); ++v) {
    if (on_feature[v]) curve_of[v] = curves.curve_at(points[v], kOnCurve * size);
    mobility[v] = on_feature[v] && curve_of[v] < 0 ? kFixed : kSlides;
  }
  // Each node keeps the input's faces near its last answer: its next query, a trial position
  // near it, is mostly answered by them without the tree; the rest start the tree's search from
  // the last answer's distance. One entry per node, and a node is moved by one thread at a time.
  // The faces kept reach 0.1 h beyond the answer: the optimiser's trial moves are small enough
  // that they answered 96% of the flange's 1.1M queries and 91–94% on four scan-like solids, from
  // 2–9 faces on average (the tree: about one query per node and optimiser call); keeping them
  // 0.25 h or 0.5 h beyond answered no more.
  auto near = std::make_shared<std::vector<SurfaceNeighbourhood>>(curve_of.size());
  return [curve_of = std::move(curve_of), near, &input, &curves, reach = 0.1 * size](int v, const Vec3& p) {
    if (static_cast<std::size_t>(v) >= curve_of.size()) return input.closest_point(p);
    if (curve_of[v] >= 0) return curves.closest_point(curve_of[v], p);
    return input.closest_point(p, (*near)[v], reach);
  };
}

}  // namespace plaster::front
