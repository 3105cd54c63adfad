// Trilinear hexahedron maths: shape functions, Gauss points, Jacobians, inverse map, corners.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <array>
#include <optional>

namespace plaster {

/// Local coordinates of the 8 nodes in VTK order, each component ±1.
extern const std::array<Vec3, 8> kHexNodeLocal;

/// The three edge neighbours of each corner, ordered so that for an undistorted hex
/// [x_j − x_i, x_k − x_i, x_l − x_i] is right-handed (the order Verdict uses).
extern const std::array<std::array<int, 3>, 8> kHexCornerNeighbours;

/// The six faces as node ids, each ordered so its right-hand normal points out of the cell;
/// face 2a + s lies on ξ_a = −1 (s = 0) or ξ_a = +1 (s = 1).
extern const std::array<std::array<int, 4>, 6> kHexFaces;

/// Trilinear shape functions N_i(ξ) = ⅛ Π (1 + ξ_a ξ_a^i), ξ ∈ [−1,1]³.
Eigen::Matrix<double, 8, 1> shape_functions(const Vec3& xi);

/// ∂N_i/∂ξ_a as an 8×3 matrix (row i = node i).
Eigen::Matrix<double, 8, 3> shape_derivatives(const Vec3& xi);

/// The 2×2×2 Gauss points ±1/√3 (all weights 1), in VTK node order of their signs.
const std::array<Vec3, 8>& gauss_points();

/// x(ξ) = Σ N_i(ξ) x_i.
Vec3 map_to_global(const HexPoints& x, const Vec3& xi);

/// J(ξ) = ∂x/∂ξ (columns are ∂x/∂ξ_a).
Mat3 jacobian(const HexPoints& x, const Vec3& xi);

/// Inverse isoparametric map (paper eqs. 17–19): Newton on x(ξ) − X = 0 from ξ₀ = 0, stopping at
/// |δξ| < tol. Returns nothing when the Jacobian becomes singular or Newton does not converge.
/// Points outside the element map to |ξ_a| > 1; that is not an error.
std::optional<Vec3> map_to_local(const HexPoints& x, const Vec3& X, double tol = 1e-12,
                                 int max_iterations = 50);

/// Corner (node) Jacobian matrix A_i = [x_j − x_i, x_k − x_i, x_l − x_i] (Knupp), j,k,l from
/// kHexCornerNeighbours.
Mat3 corner_jacobian(const HexPoints& x, int corner);

/// Centroid: mean of the 8 nodes, which is also x(0).
Vec3 hex_centre(const HexPoints& x);

/// Volume by 2×2×2 Gauss quadrature of det J (exact for a trilinear hex).
double hex_volume(const HexPoints& x);

}  // namespace plaster
