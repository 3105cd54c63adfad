// The input's sharp feature curves, for mesh nodes that slide along them.
#pragma once

#include "mesher/core/hex_mesh.h"
#include "mesher/core/surface_mesh.h"

#include <array>
#include <memory>
#include <vector>

namespace plaster::front {

/// The sharp edges of a triangle surface (dihedral angle above `angle` degrees) chained into
/// curves: runs of edges through vertices with exactly two sharp edges that turn there by less
/// than 30°. A vertex where three curves meet, or where a curve turns, ends them (a corner of
/// the part). A CGAL AABB tree over all segments answers which curve a point is on and the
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

}  // namespace plaster::front
