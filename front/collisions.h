// Element collisions: pairs of hexes that overlap, found with an AABB tree (BVH) over their boxes.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <cstddef>
#include <vector>

namespace plaster::front {

/// Two hexes that overlap and share no node: `a` from the range that was checked, `b` any other.
struct HexCollision {
  int a, b;
};

/// The pairs of hexes that overlap, at least one of them in mesh.hexes[first, end), each pair
/// once, in order of `a`, then `b`. Broad phase: a CGAL AABB tree over the bounding boxes of all the hexes, queried with the
/// box of each checked hex. Narrow phase: a triangle of one hex's faces (each quad split in two)
/// intersects one of the other's (CGAL, exact predicates), or one hex's centre or a node lies
/// inside the other (inverse trilinear map) — a hex swallowed whole, or a corner poking through
/// a warped face between its two triangles. Hexes sharing a
/// node touch by construction and are not paired; an overlap between them shows as an inverted
/// corner, which the caller checks anyway.
std::vector<HexCollision> find_collisions(const HexMesh& mesh, std::size_t first);

}  // namespace plaster::front
