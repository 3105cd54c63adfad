// Mesh optimisation: untangling, then smoothing of free nodes that never lowers the minimum scaled Jacobian.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace plaster {

struct OptimiseOptions {
  int untangle_sweeps = 20;     ///< passes freeing inverted corners (only when there are any)
  int smoothing_sweeps = 4;     ///< Gauss–Seidel passes of smart Laplacian smoothing
  int condition_sweeps = 8;     ///< passes of per-node condition-number descent
  int worst_sweeps = 8;         ///< passes raising the worst corners (local max–min ascent)
  double worst_target = 0.3;    ///< … at the nodes of hexes with scaled Jacobian below this
  /// … making no corner's condition number larger than this (or the node's largest before): a
  /// scaled Jacobian sees angles only, so raising it can shrink an edge towards nothing; the
  /// descent after it undoes most of that, but not all (the mesh pipeline's last raising
  /// passes are bounded).
  double worst_max_kappa = std::numeric_limits<double>::infinity();
  double descent_floor = 0.4;   ///< the descent may lower a free node's corners down to this (≥ 1: never)
};

struct OptimiseResult {
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;
  std::size_t moves = 0;  ///< accepted node moves over all sweeps
};

/// How the optimiser may move a node (values of the `mobility` array).
enum NodeMobility : char {
  kFree = 0,    ///< anywhere
  kFixed = 1,   ///< not at all
  kSlides = 2,  ///< along a surface or curve: every trial position is mapped by `project`
};

/// Quality of the corners whose Jacobian moves with node v (its own corner and the 3 corners it is
/// an edge neighbour of) in each of `hexes` (those holding v): their minimum scaled Jacobian, Σκ,
/// Σκ² and largest κ, and with `gradient` ∂(Σκ²)/∂x_v, from ∂κ²/∂A = 2A|A⁻¹|² − 2|A|² A⁻ᵀA⁻¹A⁻ᵀ for
/// A = [x_j−x_i, x_k−x_i, x_l−x_i], computed from the cross products of A's columns (adj A) without
/// inverting A, four corners at a time in SIMD lanes (the sums' rounding follows the lanes). An inverted corner makes the sums infinite, but the scan goes on, so min_sj is the
/// true minimum (what untangling raises); one below `reject_below` scaled Jacobian (for a trial
/// position) ends the scan, with infinite sums and min_sj below reject_below. With a positive
/// `untangled_volume`, `shortfall` is Σ max(0, untangled_volume − det A)² over the corners scanned
/// (else 0): how far they are from a positive volume, what untangling lowers (det A, unlike a
/// scaled Jacobian, has a gradient at a perfectly inverted corner: scaled Jacobian −1 is a
/// stationary point of every scale-invariant measure).
struct NodeQuality {
  double min_sj = std::numeric_limits<double>::infinity();
  double kappa = 0, kappa2 = 0;
  double max_kappa = 0;  ///< the largest corner κ
  double shortfall = 0;
};
NodeQuality node_quality(const HexMesh& mesh, std::span<const int> hexes, int v, Vec3* gradient = nullptr,
                         double reject_below = -std::numeric_limits<double>::infinity(),
                         double untangled_volume = 0);

/// Improves node positions: in a tangled mesh first untangling (at the nodes of inverted corners,
/// descent of node_quality's shortfall from a tenth of the cubed local edge length), then three phases:
/// smart Laplacian smoothing (towards the centroid of the hex-edge neighbours, steps 1, ½, ¼);
/// raising the worst corners (nodes of hexes below worst_target step along the gradient of their
/// local minimum scaled Jacobian, no corner κ made above worst_max_kappa); then per-node descent
/// of Σ κ² over the corners the node takes part in (analytic gradient, backtracking).
/// A move is kept only if its phase's local objective improves and the minimum scaled Jacobian
/// of the corners it moves does not drop (in the descent, at a free node, it may, but not below
/// descent_floor nor the mesh's minimum when the descent starts), so the mesh's minimum scaled
/// Jacobian can only rise, and no corner can invert (κ² is a barrier at det A → 0). A sliding
/// node v is put back on its surface or curve by `project(v, p)` (e.g. the closest point on the
/// input) at every trial, so it moves tangentially; `project` may be called from several threads
/// at once. `progress(f)` is told the fraction f of the sweeps done after each sweep.
OptimiseResult optimise(HexMesh& mesh, const std::vector<char>& mobility, const OptimiseOptions& options = {},
                        const std::function<Vec3(int node, const Vec3& p)>& project = {},
                        const std::function<void(double)>& progress = {});

}  // namespace plaster
