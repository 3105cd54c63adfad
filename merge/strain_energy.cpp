// Quasi neo-Hookean strain energy of a hex and its analytic gradient (see strain_energy.h).
#include "merge/strain_energy.h"

#include "mesher/core/hex_element.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace plaster::merge {

namespace {
// The neighbours kHexCornerNeighbours[c][k] of every corner c at once: lane c of the result holds
// lane kHexCornerNeighbours[c][k] of v.
GaussLanes neighbour0(GaussLanes v) { return __builtin_shufflevector(v, v, 1, 2, 3, 0, 7, 4, 5, 6); }
GaussLanes neighbour1(GaussLanes v) { return __builtin_shufflevector(v, v, 3, 0, 1, 2, 5, 6, 7, 4); }
GaussLanes neighbour2(GaussLanes v) { return __builtin_shufflevector(v, v, 4, 5, 6, 7, 0, 1, 2, 3); }

double sum(GaussLanes v) {
  const auto h = __builtin_shufflevector(v, v, 4, 5, 6, 7, 0, 1, 2, 3) + v;
  const auto q = __builtin_shufflevector(h, h, 2, 3, 0, 1, 2, 3, 0, 1) + h;
  return q[0] + q[1];
}

[[gnu::always_inline]] inline bool all_positive(GaussLanes v) { return positive_lanes(v) == 0xFF; }

// The lane sums of 8 vectors at once (a transpose-and-add tree): lane k of the result is
// sum(v[k]). Replaces 8 horizontal sums by 7 adds and 14 shuffles.
GaussLanes lane_sums(const GaussLanes (&v)[8]) {
  GaussLanes r[4], s[2];
  for (int k = 0; k < 4; ++k)  // r[k]: lanes 0–3 partial sums of v[k], lanes 4–7 of v[k + 4]
    r[k] = __builtin_shufflevector(v[k], v[k + 4], 0, 1, 2, 3, 8, 9, 10, 11) +
           __builtin_shufflevector(v[k], v[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  for (int k = 0; k < 2; ++k)  // s[k]: pairs of partial sums of v[k], v[k+2], v[k+4], v[k+6]
    s[k] = __builtin_shufflevector(r[k], r[k + 2], 0, 1, 8, 9, 4, 5, 12, 13) +
           __builtin_shufflevector(r[k], r[k + 2], 2, 3, 10, 11, 6, 7, 14, 15);
  // s[0] holds v0 v2 v4 v6, s[1] holds v1 v3 v5 v7 (two lanes each): interleave the final adds.
  return __builtin_shufflevector(s[0], s[1], 0, 8, 2, 10, 4, 12, 6, 14) +
         __builtin_shufflevector(s[0], s[1], 1, 9, 3, 11, 5, 13, 7, 15);
}

// Cofactors cof_ab = ∂(det M)/∂M_ab of a row-major 3×3 matrix per lane, so det M = Σ_b M_0b cof_0b
// and M⁻¹ = cofᵀ / det M.
[[gnu::always_inline]] inline std::array<GaussLanes, 9> cofactors(const std::array<GaussLanes, 9>& M) {
  return {M[4] * M[8] - M[5] * M[7], M[5] * M[6] - M[3] * M[8], M[3] * M[7] - M[4] * M[6],
          M[2] * M[7] - M[1] * M[8], M[0] * M[8] - M[2] * M[6], M[1] * M[6] - M[0] * M[7],
          M[1] * M[5] - M[2] * M[4], M[2] * M[3] - M[0] * M[5], M[0] * M[4] - M[1] * M[3]};
}
}  // namespace

bool corners_positive(const HexPoints& x) {
  // All 8 corner determinants at once, corner c in lane c: e_k = x_{n_k(c)} − x_c, det = e0·(e1×e2).
  // This guard runs on every energy evaluation, so it is written for SIMD lanes.
  // x is stored x0 y0 z0 x1 …: three 8-lane loads, de-interleaved into rows by shuffles.
  GaussLanes m[3];
  std::memcpy(m, x.data(), sizeof m);
  const GaussLanes xy = __builtin_shufflevector(m[0], m[1], 0, 3, 6, 9, 12, 15, 1, 4);    // x0–x5 y0 y1
  const GaussLanes yz = __builtin_shufflevector(m[0], m[1], 7, 10, 13, 2, 5, 8, 11, 14);  // y2–y4 z0–z4
  const GaussLanes y5 = __builtin_shufflevector(xy, yz, 6, 7, 8, 9, 10, 0, 0, 0);         // y0–y4
  const GaussLanes p[3] = {__builtin_shufflevector(xy, m[2], 0, 1, 2, 3, 4, 5, 10, 13),
                       __builtin_shufflevector(y5, m[2], 0, 1, 2, 3, 4, 8, 11, 14),
                       __builtin_shufflevector(yz, m[2], 3, 4, 5, 6, 7, 9, 12, 15)};
  GaussLanes e0[3], e1[3], e2[3];
  for (int a = 0; a < 3; ++a) {
    e0[a] = neighbour0(p[a]) - p[a];
    e1[a] = neighbour1(p[a]) - p[a];
    e2[a] = neighbour2(p[a]) - p[a];
  }
  const GaussLanes det = e0[0] * (e1[1] * e2[2] - e1[2] * e2[1]) + e0[1] * (e1[2] * e2[0] - e1[0] * e2[2]) +
                     e0[2] * (e1[0] * e2[1] - e1[1] * e2[0]);
  return all_positive(det);
}

std::optional<ReferenceCell> make_reference_cell(const HexPoints& X) {
  if (!corners_positive(X)) return std::nullopt;
  // ∂N_i/∂ξ_c at the 8 Gauss points (one per lane), the same for every cell.
  static const auto derivatives = [] {
    std::array<std::array<GaussLanes, 3>, 8> d;
    for (int g = 0; g < 8; ++g) {
      const Eigen::Matrix<double, 8, 3> dn = shape_derivatives(gauss_points()[g]);
      for (int i = 0; i < 8; ++i)
        for (int c = 0; c < 3; ++c) d[i][c][g] = dn(i, c);
    }
    return d;
  }();
  // All Gauss points at once: J_ref = X ∂N/∂ξ, then G_i = J_ref⁻ᵀ ∂N_i/∂ξ with J⁻¹ = cofᵀ/det.
  std::array<GaussLanes, 9> J{};
  for (int i = 0; i < 8; ++i)
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) J[3 * a + c] += X(a, i) * derivatives[i][c];
  const std::array<GaussLanes, 9> cof = cofactors(J);
  const GaussLanes det = J[0] * cof[0] + J[1] * cof[1] + J[2] * cof[2];
  if (!all_positive(det)) return std::nullopt;
  ReferenceCell ref;
  ref.X = X;
  ref.weights = det;
  const GaussLanes inverse_det = 1.0 / det;
  for (int i = 0; i < 8; ++i)
    for (int b = 0; b < 3; ++b)
      ref.gradients[i][b] = (derivatives[i][0] * cof[3 * b] + derivatives[i][1] * cof[3 * b + 1] +
                             derivatives[i][2] * cof[3 * b + 2]) * inverse_det;
  return ref;
}

namespace {
// J^(−1/3) for J > 0 without libm (cbrt was a third of the CG time): the exponent trick on the
// float bits, y₀ = bits⁻¹(K − bits(J)/3) (≤ 3.5% off), then Newton steps y ← y (4 − J y³)/3, each
// about squaring the relative error: two in float lanes (to ~1e-6), two in double (to ≤ 1e-15,
// checked from 1e-8 to 1e8).
GaussLanes inverse_cube_root(GaussLanes J) {
  using FloatLanes = float __attribute__((vector_size(32)));
  using IntLanes = std::int32_t __attribute__((vector_size(32)));
  const GaussLanes clamped = J < 1e-30 ? broadcast(1e-30) : (J > 1e30 ? broadcast(1e30) : J);
  const FloatLanes j = __builtin_convertvector(clamped, FloatLanes);
  IntLanes bits;
  std::memcpy(&bits, &j, sizeof bits);
  bits = 0x54a237fa - __builtin_convertvector(__builtin_convertvector(bits, FloatLanes) * (1.0f / 3.0f), IntLanes);
  FloatLanes y;
  std::memcpy(&y, &bits, sizeof y);
  for (int k = 0; k < 2; ++k) y = y * (4.0f - j * y * y * y) * (1.0f / 3.0f);
  GaussLanes z = __builtin_convertvector(y, GaussLanes);
  for (int k = 0; k < 2; ++k) z = z * (4.0 - J * z * z * z) * (1.0 / 3.0);
  return z;
}
}  // namespace

CellEnergy::CellEnergy(const ReferenceCell& ref, const HexPoints& x, const int* moving,
                       int n_moving, double c1)
    : ref_(&ref), n_moving_(n_moving), c1_(c1) {
  std::array<bool, 8> is_moving{};
  for (int m = 0; m < n_moving; ++m) moving_[m] = moving[m], is_moving[moving[m]] = true;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) fixed_part_[3 * a + b] = broadcast(a == b ? 1.0 : 0.0);
  for (int i = 0; i < 8; ++i) {
    if (is_moving[i]) continue;
    const Vec3 u = x.col(i) - ref.X.col(i);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) fixed_part_[3 * a + b] += u(a) * ref.gradients[i][b];
  }
}

template <bool kWithGradient, bool kCheckCorners>
double CellEnergy::evaluate(const HexPoints& x, HexPoints* gradient, GaussState* state) const {
  if (kCheckCorners && !corners_positive(x)) return kMaxEnergy;
  std::array<GaussLanes, 9> F;  // lane by lane: as an array copy, a memcpy call per evaluation
  for (int k = 0; k < 9; ++k) F[k] = fixed_part_[k];
  for (int m = 0; m < n_moving_; ++m) {
    const int i = moving_[m];
    const Vec3 u = x.col(i) - ref_->X.col(i);  // displacements keep precision far from the origin
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) F[3 * a + b] += u(a) * ref_->gradients[i][b];
  }
  const std::array<GaussLanes, 9> cof = cofactors(F);  // F⁻ᵀ = cof / det F
  const GaussLanes J = F[0] * cof[0] + F[1] * cof[1] + F[2] * cof[2];
  if (!all_positive(J)) return kMaxEnergy;
  const GaussLanes r = inverse_cube_root(J);
  const GaussLanes j23 = r * r;  // J^(−2/3)
  GaussLanes trace = F[0] * F[0];
  for (int k = 1; k < 9; ++k) trace += F[k] * F[k];
  const double U = c1_ * sum(ref_->weights * (j23 * trace - 3.0));
  if constexpr (kWithGradient) {
    gradient->setZero();
    // w P_ab = w c1 J^(−2/3) (2 F_ab − ⅔ tr / J cof_ab), then ∂U/∂x_ka = Σ_g Σ_b w P_ab G_kb.
    const GaussLanes s = 2.0 * c1_ * ref_->weights * j23;
    const GaussLanes inverse_J = 1.0 / J;
    const GaussLanes t = s * trace * inverse_J * (1.0 / 3.0);
    if (state) {
      // Lane by lane: as array assignments these were two memcpy calls per evaluation (see the
      // loop-distribution flag in CMakeLists.txt, which keeps GCC from making them calls again).
      for (int k = 0; k < 9; ++k) state->F[k] = F[k], state->cofactors[k] = cof[k];
      state->inverse_J = inverse_J, state->weighted_j23 = 0.5 * s, state->trace = trace;
    }
    // The per-Gauss-point terms of every (node, axis) entry, summed over the lanes 8 at a time.
    const int n = 3 * n_moving_, padded = (n + 7) / 8 * 8;
    GaussLanes terms[24];
    for (int a = 0; a < 3; ++a) {
      GaussLanes wP[3];
      for (int b = 0; b < 3; ++b) wP[b] = s * F[3 * a + b] - t * cof[3 * a + b];
      for (int m = 0; m < n_moving_; ++m) {
        const auto& G = ref_->gradients[moving_[m]];
        terms[3 * m + a] = wP[0] * G[0] + wP[1] * G[1] + wP[2] * G[2];
      }
    }
    for (int k = n; k < padded; ++k) terms[k] = GaussLanes{};
    alignas(64) double sums[24];
    for (int chunk = 0; chunk < padded; chunk += 8) {
      const GaussLanes v = lane_sums(reinterpret_cast<const GaussLanes(&)[8]>(terms[chunk]));
      std::memcpy(sums + chunk, &v, sizeof v);
    }
    for (int m = 0; m < n_moving_; ++m) gradient->col(moving_[m]) = Eigen::Map<const Vec3>(sums + 3 * m);
  }
  return U;
}

double CellEnergy::energy(const HexPoints& x) const { return evaluate<false>(x, nullptr, nullptr); }

double CellEnergy::energy_with_positive_corners(const HexPoints& x) const {
  return evaluate<false, false>(x, nullptr, nullptr);
}

double CellEnergy::energy_and_gradient(const HexPoints& x, HexPoints& gradient, GaussState* state) const {
  return evaluate<true>(x, &gradient, state);
}

double CellEnergy::curvature(const GaussState& state, const HexPoints& v) const {
  std::array<GaussLanes, 9> dF;  // zeroed lane by lane (as `dF{}` it was a memset call)
  for (int k = 0; k < 9; ++k) dF[k] = GaussLanes{};
  for (int m = 0; m < n_moving_; ++m) {
    const int i = moving_[m];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) dF[3 * a + b] += v(a, i) * ref_->gradients[i][b];
  }
  GaussLanes F_dF{}, dF_dF{};
  for (int k = 0; k < 9; ++k) {
    F_dF += state.F[k] * dF[k];
    dF_dF += dF[k] * dF[k];
  }
  // J M = cofᵀ ΔF, since F⁻¹ = cofᵀ / J.
  std::array<GaussLanes, 9> JM;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      JM[3 * i + j] = state.cofactors[i] * dF[j] + state.cofactors[3 + i] * dF[3 + j] +
                      state.cofactors[6 + i] * dF[6 + j];
  GaussLanes JJ_trace_M2{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) JJ_trace_M2 += JM[3 * i + j] * JM[3 * j + i];
  const GaussLanes a = (JM[0] + JM[4] + JM[8]) * state.inverse_J;  // tr M
  const GaussLanes c = JJ_trace_M2 * state.inverse_J * state.inverse_J;
  const GaussLanes I1 = state.trace;
  return sum(state.weighted_j23 *
             ((4.0 / 9.0) * a * a * I1 - (8.0 / 3.0) * a * F_dF + (2.0 / 3.0) * c * I1 + 2.0 * dF_dF));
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
