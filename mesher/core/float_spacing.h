// Coordinates stored as floats too far from the origin for the part's size: why such a binary STL folds or collapses.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <string>
#include <vector>

namespace plaster {

/// Where every coordinate of `points` is a float (binary STL stores them so) and the part lies
/// far from the origin for its size — the floats' spacing at its farthest coordinate over 1e-4
/// of its bounding box's diagonal (a sphere of radius 1.25 at (1e6, 2e6, −3e6): 0.25) —, that
/// spacing; otherwise 0.
double coarse_float_spacing(const std::vector<Vec3>& points);

/// For an input refused for crossing or degenerate faces: "; its coordinates are floats …, S
/// apart that far from the origin: export …" when coarse_float_spacing(points) is S > 0, else "".
std::string coarse_float_hint(const std::vector<Vec3>& points);

}  // namespace plaster
