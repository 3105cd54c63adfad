// Quasi neo-Hookean strain energy of a trilinear hex relative to its reference shape (paper §2–3).
#pragma once

#include "merge/lanes.h"
#include "mesher/core/hex_mesh.h"

#include <array>
#include <limits>
#include <optional>

namespace plaster::merge {

/// The paper's MAX ENERGY: the energy of a configuration in which a cell is invalid.
inline constexpr double kMaxEnergy = std::numeric_limits<double>::max();

/// A cell's reference configuration X, precomputed: at each Gauss point g the shape-function
/// gradients G_i = ∂N_i/∂X = J_ref⁻ᵀ ∂N_i/∂ξ and the quadrature weight det J_ref (Gauss weights 1).
struct ReferenceCell {
  HexPoints X;
  std::array<std::array<GaussLanes, 3>, 8> gradients;  ///< [node i][axis b] = ∂N_i/∂X_b
  GaussLanes weights;
};

/// Precomputes the reference data of X; nothing if X is not valid (det J_ref ≤ 0 at a Gauss point
/// or a corner), because the energy is defined only relative to a valid shape.
std::optional<ReferenceCell> make_reference_cell(const HexPoints& X);

/// What a gradient evaluation leaves at each Gauss point, so that the curvature of U along a
/// direction at the same x costs about a third of another evaluation.
struct GaussState {
  std::array<GaussLanes, 9> F, cofactors;  ///< F and cof F = J F⁻ᵀ, row-major
  GaussLanes inverse_J;                    ///< 1 / det F
  GaussLanes weighted_j23;                 ///< c1 det J_ref J^(−2/3)
  GaussLanes trace;                        ///< I₁ = tr(FᵀF)
};

/// The strain energy of one cell while only some of its nodes move. With u = x − X,
/// F = I + Σ_i u_i ⊗ G_i, J = det F, W = c1 (J^(−2/3) tr(FᵀF) − 3) and U = Σ_g W_g det J_ref,g;
/// the fixed nodes' part of F is computed once, so a CG step costs only the moving nodes.
class CellEnergy {
 public:
  /// `moving` lists the local node ids (0–7) that will move; the others stay where `x` has them.
  CellEnergy(const ReferenceCell& ref, const HexPoints& x, const int* moving, int n_moving,
             double c1 = 1.0);

  /// U at x (x's fixed nodes must be those given to the constructor). kMaxEnergy when x is
  /// invalid: det F ≤ 0 at a Gauss point (paper eq. 7) or a corner Jacobian ≤ 0 (stronger guard).
  double energy(const HexPoints& x) const;

  /// energy(x) for an x whose corner Jacobians the caller has already found positive (a merge
  /// checks its 24 pairings 8 at a time): only the Gauss-point guard is applied.
  double energy_with_positive_corners(const HexPoints& x) const;

  /// energy(x) and ∂U/∂x_k for the moving nodes k (columns of `gradient`; the others are zero):
  /// ∂U/∂x_k = Σ_g det J_ref,g P_g G_k,g with P = ∂W/∂F = c1 J^(−2/3) (2F − ⅔ tr(FᵀF) F⁻ᵀ).
  /// `gradient` is unspecified when the result is kMaxEnergy. When `state` is given, the Gauss-point
  /// state at x is written into it for curvature().
  double energy_and_gradient(const HexPoints& x, HexPoints& gradient, GaussState* state = nullptr) const;

  /// d²/dα² U(x + α v) at α = 0, where x is the point of the (finite) energy_and_gradient that wrote
  /// `state` and v holds displacements of the moving nodes (other columns are ignored). Per Gauss
  /// point, with ΔF = Σ_k v_k ⊗ G_k, M = F⁻¹ΔF, a = tr M, c = tr M², b = F:ΔF, e = ΔF:ΔF:
  /// W'' = c1 J^(−2/3) [(4/9) a² I₁ − (8/3) a b + (2/3) c I₁ + 2 e].
  double curvature(const GaussState& state, const HexPoints& v) const;

 private:
  template <bool kWithGradient, bool kCheckCorners = true>
  double evaluate(const HexPoints& x, HexPoints* gradient, GaussState* state) const;

  const ReferenceCell* ref_;
  std::array<GaussLanes, 9> fixed_part_;  ///< F0 = I + Σ_{fixed i} u_i ⊗ G_i, row-major
  std::array<int, 8> moving_{};
  int n_moving_;
  double c1_;
};

/// U of x with every node free (see CellEnergy). Zero for rigid motions and uniform scaling.
double strain_energy(const ReferenceCell& ref, const HexPoints& x, double c1 = 1.0);

/// strain_energy and its gradient with respect to all 8 node positions.
double strain_energy_and_gradient(const ReferenceCell& ref, const HexPoints& x,
                                  HexPoints& gradient, double c1 = 1.0);

/// True when every corner Jacobian determinant of x is positive.
bool corners_positive(const HexPoints& x);

}  // namespace plaster::merge
