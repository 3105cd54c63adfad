// Test helpers: reproducible random distorted hexahedra and small meshes.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <random>

namespace plaster::test {

/// A unit cube with every node moved by up to `jitter` per coordinate, then rotated, scaled and
/// translated at random. With jitter ≤ 0.25 most results are valid; see random_valid_hex.
HexPoints random_distorted_hex(std::mt19937& rng, double jitter);

/// random_distorted_hex, repeated until every corner Jacobian is positive.
HexPoints random_valid_hex(std::mt19937& rng, double jitter);

/// An axis-aligned grid of nx × ny × nz unit hexes starting at the origin.
HexMesh grid_mesh(int nx, int ny, int nz);

}  // namespace plaster::test
