// Mesh optimisation: smart smoothing of free nodes that never lowers the minimum scaled Jacobian.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <vector>

namespace plaster::mesher {

struct OptimiseOptions {
  int sweeps = 6;  ///< Gauss–Seidel passes over the free nodes
};

struct OptimiseResult {
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;
  double mean_condition_before = 0, mean_condition_after = 0;  ///< mean corner κ
  std::size_t moves = 0;  ///< accepted node moves over all sweeps
};

/// Moves each node with fixed[node] == 0 towards the centroid of its hex-edge neighbours (steps
/// 1, ½, ¼ of the way) and keeps a step only if the mean corner condition number of the hexes
/// around the node drops and their minimum scaled Jacobian does not: the mesh's minimum scaled
/// Jacobian can only rise, and no corner can invert.
OptimiseResult optimise(HexMesh& mesh, const std::vector<char>& fixed, const OptimiseOptions& options = {});

}  // namespace plaster::mesher
