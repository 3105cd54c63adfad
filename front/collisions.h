// Element collisions: pairs of hexes that overlap, found with AABB trees (a BVH) over their boxes.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace plaster::front {

/// Two hexes that overlap and share no node: `a` from the batch that was checked, `b` from it or an earlier one.
struct HexCollision {
  int a, b;
};

/// A BVH over the hexes of a mesh that grows in batches (the front's layers): one CGAL AABB tree
/// over the bounding boxes of each batch, built when the batch is added and kept, so checking a
/// layer costs its own size rather than the whole mesh's (a sphere's 12 layers: 0.17 s with one
/// tree rebuilt over every hex for each layer). The nodes of an added batch must stay where they
/// are (a layer never moves the nodes of the layers before it).
class CollisionTrees {
 public:
  CollisionTrees();
  ~CollisionTrees();

  /// Adds mesh.hexes[hexes(), end) as the next batch and returns the pairs of hexes that overlap,
  /// `a` from the batch and `b` from it or an earlier one, each pair once, in order of `a`, then
  /// `b`. Broad phase: the box of each new hex queried in every batch's tree. Narrow phase: a
  /// triangle of one hex's faces (each quad split in two) intersects one of the other's (CGAL,
  /// exact predicates), or one hex's centre or a node lies inside the other (inverse trilinear
  /// map) — a hex swallowed whole, or a corner poking through a warped face between its two
  /// triangles. Hexes sharing a node touch by construction and are not paired; an overlap
  /// between them shows as an inverted corner, which the caller checks anyway.
  std::vector<HexCollision> add_batch(const HexMesh& mesh);

  /// The hexes added so far (those of mesh.hexes before the next batch).
  std::size_t hexes() const;

 private:
  struct Batch;
  std::vector<std::unique_ptr<Batch>> batches_;
};

}  // namespace plaster::front
