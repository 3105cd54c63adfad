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

/// Where the second cell of a random pair sits relative to the first (the paper's situations).
enum class Placement { nearby, touching, intersecting };

/// Two valid distorted hexes of similar size: b randomly rotated, its centre placed along a random
/// direction from a's at a distance (in a's edge lengths) of 1.1–1.5 (nearby), 0.95–1.05
/// (touching) or 0.5–0.9 (intersecting); then both moved by one random similarity transform.
std::pair<HexPoints, HexPoints> random_hex_pair(std::mt19937& rng, Placement placement);

/// An axis-aligned grid of nx × ny × nz unit hexes starting at the origin.
HexMesh grid_mesh(int nx, int ny, int nz);

}  // namespace plaster::test
