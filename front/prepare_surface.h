// Surface preparation: self-intersection check, outward orientation, remeshing to size h with
// sharp features kept (CGAL Polygon Mesh Processing behind a plain interface).
#pragma once

#include "mesher/core/hex_mesh.h"
#include "mesher/core/surface_mesh.h"

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace plaster::front {

struct SurfaceOptions {
  double size = 0;            ///< target edge length h; 0 = default_size(input)
  double feature_angle = 40;  ///< dihedral angle (degrees) above which an edge is a sharp feature
  int iterations = 10;        ///< isotropic remeshing iterations
  bool remesh = true;         ///< false: keep the input triangles (still checked and oriented)
  /// Treat as smooth the feature curves that bound strips narrower than 0.3 h (chamfers, edge
  /// breaks; see PreparedSurface::close_curve_edges), which the remesher fills with slivers.
  bool drop_close_curves = false;
  /// Remesh finer, at twice their height within [h/4, h/2], the patches within h/2 of the
  /// triangles left with a corner under 30° not between two feature edges (PreparedSurface::
  /// sliver_triangles): narrow strips and thin walls, whose triangles at h are slivers.
  bool refine_slivers = false;
  /// Treat as smooth the feature curves shorter than h between their ends or junctions (details
  /// below h: a small step, boss or notch, a scan's noise; see PreparedSurface::short_curve_points).
  bool drop_short_curves = false;
};

/// A closed, outward-oriented, non-self-intersecting triangle surface and its sharp features.
struct PreparedSurface {
  SurfaceMesh mesh;                ///< triangles only
  std::vector<char> feature_edge;  ///< per edge of `mesh`: 1 on a sharp feature curve
  double size = 0;                 ///< the h used
  std::size_t components = 0;      ///< connected components (bodies and cavities)
  std::size_t flipped_components = 0;  ///< components whose orientation was reversed
  double volume = 0;  ///< enclosed by the oriented input (cavities subtracted), before remeshing
  /// Sharp edges of the input on strips narrower than 0.3 h between two feature curves that bend
  /// the surface the same way, together by at most 100° (chamfers, edge breaks): those
  /// SurfaceOptions::drop_close_curves treats as smooth (or would, when it is off).
  std::size_t close_curve_edges = 0;
  /// Triangles of the surface remeshed at h with a corner under 30° not between two feature
  /// edges: those SurfaceOptions::refine_slivers remeshes finer around (counted before it does).
  std::size_t sliver_triangles = 0;
  /// Midpoints of the sharp edges of the input kept in feature curves shorter than h: those
  /// SurfaceOptions::drop_short_curves would treat as smooth (none when they were).
  std::vector<Vec3> short_curve_points;
  std::vector<std::string> warnings;
};

/// The median length of the surface's edges.
double median_edge_length(const SurfaceMesh& mesh);

/// The length of the diagonal of the surface's axis-aligned bounding box.
double bounding_diagonal(const SurfaceMesh& mesh);

/// Volume enclosed by a closed surface, signed: positive when its faces are oriented outward.
double enclosed_volume(const SurfaceMesh& surface);

/// Upper-end estimate of the hex count of a closed surface's mesh at size h: the enclosed volume
/// in tets of edge h (h³/(6√2) each), 4 hexes per tet.
double estimated_hexes(const SurfaceMesh& input, double size);

/// The most hexes a default size asks for by itself (to resolve thin walls, see default_size).
constexpr double kDefaultHexBudget = 1e6;

/// The h used when none is given: the median edge length, but not below 1/60 of the bounding
/// box's diagonal — a finely scanned surface would otherwise ask for millions of hexes — nor
/// above 1/10 of it (a coarsely exported CAD box), and not
/// above the median (area-weighted) thickness of the part's walls where that is under half of
/// it, so that a plate or a bar gets hexes across it, unless that would be more than
/// kDefaultHexBudget hexes.
double default_size(const SurfaceMesh& mesh);

/// Triangulates polygons, refuses self-intersections (exact predicates; InputError with the
/// number of intersecting face pairs and a location), orients every component so the surface
/// bounds a volume (outer shells outward, nested cavities inward: an inside-out input is flipped,
/// not refused), detects sharp edges, and remeshes isotropically to h keeping feature curves
/// (feature vertices slide along them, feature corners stay). `name` prefixes messages.
/// Throws SizeTooCoarse if the remeshed surface self-intersects (h too coarse for the part).
PreparedSurface prepare_surface(const SurfaceMesh& input, const SurfaceOptions& options,
                                const std::string& name);

/// The face pairs of a closed triangle surface that intersect (exact predicates): how many, and
/// the centroid of the first pair's first face (for a message naming the place).
struct SelfIntersections {
  std::size_t pairs = 0;
  Vec3 first_near = Vec3::Zero();
};
SelfIntersections self_intersections(const SurfaceMesh& triangles);

/// True when a face of one triangle surface intersects a face of the other (exact predicates;
/// whether one surface encloses the other is not considered).
bool surfaces_intersect(const SurfaceMesh& a, const SurfaceMesh& b);

/// Symmetric (two-sided) distance between two triangle surfaces, sampled on both (CGAL's
/// approximate Hausdorff distance with the given sample spacing, from a fixed seed: the same
/// every run).
double two_sided_distance(const SurfaceMesh& a, const SurfaceMesh& b, double spacing);

/// What SurfaceProjector::closest_point(p, near, reach) keeps between one point's queries: its
/// last answer, and the faces that meet a ball (its bounding box) around the query that found it.
struct SurfaceNeighbourhood {
  static constexpr int kCapacity = 32;
  Vec3 answer = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  ///< NaN: no query yet
  int answer_face = -1;  ///< the face `answer` lies on; < 0: no query yet
  Vec3 centre = Vec3::Zero();
  double radius = -1;    ///< of the ball; < 0: no faces kept
  bool crowded = false;  ///< too many faces near: none are kept, the tree answers every query
  int count = 0;
  std::array<int, kCapacity> faces{};
};

/// Closest points on a triangle surface for many queries: a CGAL AABB tree built once (with its
/// distance-query accelerator), so concurrent queries are safe.
class SurfaceProjector {
 public:
  explicit SurfaceProjector(const SurfaceMesh& triangles);
  ~SurfaceProjector();
  Vec3 closest_point(const Vec3& p) const;
  /// The same for one of a sequence of nearby queries (a node the optimiser moves), `near` kept
  /// from the one before. Where the ball around p through the closest of the kept faces lies in
  /// the kept ball, no other face can be closer and the kept faces answer; otherwise the tree
  /// does, from the last answer's distance, and the faces meeting the ball about p reaching
  /// `reach` beyond its answer are kept (less far where more than kCapacity meet it).
  Vec3 closest_point(const Vec3& p, SurfaceNeighbourhood& near, double reach) const;
  /// How thick the part is through p: along the normal of the face closest to p, the distance
  /// between the faces a line through p hits first on either side — infinity where p is not
  /// inside (on the surface, or its ray crosses the surface an even number of times) or a side
  /// hits nothing.
  double thickness_through(const Vec3& p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};


/// Edges of `mesh` whose dihedral angle exceeds `angle` degrees (1 = sharp), parallel to edges.
std::vector<char> sharp_edges(const SurfaceMesh& triangles, double angle);

}  // namespace plaster::front
