// Quasi neo-Hookean strain energy of a hex and its analytic gradient (see strain_energy.h).
#include "merge/strain_energy.h"

#include "mesher/core/hex_element.h"

#include <cstdint>
#include <cstring>

namespace plaster::merge {

std::optional<ReferenceCell> make_reference_cell(const HexPoints& X) {
  if (!corners_positive(X)) return std::nullopt;
  ReferenceCell ref;
  ref.X = X;
  for (int g = 0; g < 8; ++g) {
    const Eigen::Matrix<double, 8, 3> dn = shape_derivatives(gauss_points()[g]);
    const Mat3 J = X * dn;
    const double det = J.determinant();
    if (!(det > 0)) return std::nullopt;
    const Eigen::Matrix<double, 8, 3> G = dn * J.inverse();  // row i = (∂N_i/∂X)ᵀ
    for (int i = 0; i < 8; ++i)
      for (int b = 0; b < 3; ++b) ref.gradients[i][b](g) = G(i, b);
    ref.weights(g) = det;
  }
  return ref;
}

bool corners_positive(const HexPoints& x) {
  // Inlined corner_jacobian(x, c).determinant() > 0: this guard runs on every energy evaluation.
  for (int c = 0; c < 8; ++c) {
    const auto& n = kHexCornerNeighbours[c];
    const Vec3 a = x.col(n[0]) - x.col(c), b = x.col(n[1]) - x.col(c), d = x.col(n[2]) - x.col(c);
    if (!(a.dot(b.cross(d)) > 0)) return false;
  }
  return true;
}

namespace {
// J^(−1/3) for J > 0 without libm (cbrt was a third of the CG time): the single-precision
// exponent trick y₀ = bits⁻¹(K − bits(J)/3) (≤ 3.5% off; 32-bit lanes vectorise) refined by four
// Newton steps y ← y (4 − J y³)/3, each squaring the relative error, to below 1e-16.
GaussLanes inverse_cube_root(const GaussLanes& J) {
  const Eigen::Array<float, 8, 1> j = J.max(1e-30).min(1e30).cast<float>();
  alignas(64) std::int32_t bits[8];
  std::memcpy(bits, j.data(), sizeof bits);
  for (int g = 0; g < 8; ++g) bits[g] = 0x54a237fa - bits[g] / 3;
  Eigen::Array<float, 8, 1> guess;
  std::memcpy(guess.data(), bits, sizeof bits);
  GaussLanes y = guess.cast<double>();
  for (int k = 0; k < 4; ++k) y = y * (4.0 - J * y * y * y) * (1.0 / 3.0);
  return y;
}
}  // namespace

CellEnergy::CellEnergy(const ReferenceCell& ref, const HexPoints& x, const int* moving,
                       int n_moving, double c1)
    : ref_(&ref), n_moving_(n_moving), c1_(c1) {
  std::array<bool, 8> is_moving{};
  for (int m = 0; m < n_moving; ++m) moving_[m] = moving[m], is_moving[moving[m]] = true;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) fixed_part_[3 * a + b] = GaussLanes::Constant(a == b ? 1.0 : 0.0);
  for (int i = 0; i < 8; ++i) {
    if (is_moving[i]) continue;
    const Vec3 u = x.col(i) - ref.X.col(i);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) fixed_part_[3 * a + b] += u(a) * ref.gradients[i][b];
  }
}

template <bool kWithGradient>
double CellEnergy::evaluate(const HexPoints& x, HexPoints* gradient) const {
  if (!corners_positive(x)) return kMaxEnergy;
  std::array<GaussLanes, 9> F = fixed_part_;
  for (int m = 0; m < n_moving_; ++m) {
    const int i = moving_[m];
    const Vec3 u = x.col(i) - ref_->X.col(i);  // displacements keep precision far from the origin
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) F[3 * a + b] += u(a) * ref_->gradients[i][b];
  }
  // Cofactors cof_ab = ∂(det F)/∂F_ab, so det F = Σ_b F_0b cof_0b and F⁻ᵀ = cof / det F.
  const std::array<GaussLanes, 9> cof = {
      F[4] * F[8] - F[5] * F[7], F[5] * F[6] - F[3] * F[8], F[3] * F[7] - F[4] * F[6],
      F[2] * F[7] - F[1] * F[8], F[0] * F[8] - F[2] * F[6], F[1] * F[6] - F[0] * F[7],
      F[1] * F[5] - F[2] * F[4], F[2] * F[3] - F[0] * F[5], F[0] * F[4] - F[1] * F[3]};
  const GaussLanes J = F[0] * cof[0] + F[1] * cof[1] + F[2] * cof[2];
  if (!(J > 0.0).all()) return kMaxEnergy;
  const GaussLanes r = inverse_cube_root(J);
  const GaussLanes j23 = r * r;  // J^(−2/3)
  GaussLanes trace = F[0] * F[0];
  for (int k = 1; k < 9; ++k) trace += F[k] * F[k];
  const double U = c1_ * (ref_->weights * (j23 * trace - 3.0)).sum();
  if constexpr (kWithGradient) {
    gradient->setZero();
    // w P_ab = w c1 J^(−2/3) (2 F_ab − ⅔ tr / J cof_ab), then ∂U/∂x_ka = Σ_g Σ_b w P_ab G_kb.
    const GaussLanes s = 2.0 * c1_ * ref_->weights * j23;
    const GaussLanes t = s * (trace / (3.0 * J));
    for (int a = 0; a < 3; ++a) {
      std::array<GaussLanes, 3> wP;
      for (int b = 0; b < 3; ++b) wP[b] = s * F[3 * a + b] - t * cof[3 * a + b];
      for (int m = 0; m < n_moving_; ++m) {
        const auto& G = ref_->gradients[moving_[m]];
        (*gradient)(a, moving_[m]) = (wP[0] * G[0] + wP[1] * G[1] + wP[2] * G[2]).sum();
      }
    }
  }
  return U;
}

double CellEnergy::energy(const HexPoints& x) const { return evaluate<false>(x, nullptr); }

double CellEnergy::energy_and_gradient(const HexPoints& x, HexPoints& gradient) const {
  return evaluate<true>(x, &gradient);
}

namespace {
constexpr int kAllNodes[8] = {0, 1, 2, 3, 4, 5, 6, 7};
}

double strain_energy(const ReferenceCell& ref, const HexPoints& x, double c1) {
  return CellEnergy(ref, x, kAllNodes, 8, c1).energy(x);
}

double strain_energy_and_gradient(const ReferenceCell& ref, const HexPoints& x,
                                  HexPoints& gradient, double c1) {
  return CellEnergy(ref, x, kAllNodes, 8, c1).energy_and_gradient(x, gradient);
}

}  // namespace plaster::merge
