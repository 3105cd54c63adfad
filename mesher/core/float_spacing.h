// Coordinates stored as floats too far from the origin for the part's size: why such a binary STL folds or collapses.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <string>
#include <vector>

namespace plaster {

/// For an input refused for crossing or degenerate faces: "; its coordinates are floats …, S
/// apart that far from the origin: export …" where every coordinate of `points` is a float
/// (binary STL stores them so) and their spacing S at the farthest coordinate is over 1e-4 of the
/// bounding box's diagonal (a sphere of radius 1.25 at (1e6, 2e6, −3e6): 0.25); else "".
std::string coarse_float_hint(const std::vector<Vec3>& points);

}  // namespace plaster
