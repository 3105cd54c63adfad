// The input's sharp feature curves, for mesh nodes that slide along them.
#pragma once

#include "mesher/core/hex_mesh.h"
#include "mesher/core/surface_mesh.h"

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace plaster::front {

/// The sharp edges of a triangle surface (dihedral angle above `angle` degrees) chained into
/// curves: runs of edges through vertices with exactly two sharp edges that turn there by less
/// than 5°. A vertex where three curves meet, or where a curve turns more (a corner of the part,
/// or a vertex of a coarse polygon standing for a round edge), ends them. A CGAL AABB tree over all segments answers which curve a point is on and the
/// closest point of a given curve; queries from several threads at once are safe.
class FeatureCurves {
 public:
  FeatureCurves(const SurfaceMesh& triangles, double angle);
  ~FeatureCurves();
  FeatureCurves(const FeatureCurves&) = delete;
  FeatureCurves& operator=(const FeatureCurves&) = delete;

  /// The curve within `tolerance` of p, or −1: none, or p within `tolerance` of a curve's end.
  int curve_at(const Vec3& p, double tolerance) const;
  /// The closest point to p on curve `curve` (from curve_at).
  Vec3 closest_point(int curve, const Vec3& p) const;
  std::size_t curves() const { return segments_of_curve_.size(); }

 private:
  struct Tree;
  std::vector<std::array<Vec3, 2>> segments_;
  std::vector<int> curve_of_segment_;
  std::vector<std::vector<int>> segments_of_curve_;
  std::vector<std::vector<Vec3>> ends_of_curve_;  ///< none for a closed loop
  std::unique_ptr<Tree> tree_;
};

class SurfaceProjector;

/// × h: how close to one of the input's feature curves a surface node must be to slide along it
/// (the remesher's repair of needles moves the surface by no more).
inline constexpr double kOnCurve = 0.05;

/// How the optimiser moves the surface nodes [0, on_feature.size()) of `points`: a node on a
/// sharp feature within kOnCurve h of one of the input's feature curves slides along it, other
/// feature nodes (at the curves' ends, where they meet or turn) stay, the rest slide on the
/// input. Sets those nodes' `mobility` and returns the projection of a sliding node (safe to call
/// from several threads for different nodes, as the optimiser does; it refers to `input` and
/// `curves`, and keeps each node's input faces near its last answer for its next queries).
std::function<Vec3(int, const Vec3&)> slide_on_input(const std::vector<Vec3>& points,
                                                     const std::vector<char>& on_feature,
                                                     const SurfaceProjector& input, const FeatureCurves& curves,
                                                     double size, std::vector<char>& mobility);

}  // namespace plaster::front
