// Eight doubles in SIMD lanes (a GCC/Clang vector) and the lane operations the merge shares.
#pragma once

#include <cstdint>
#ifdef __AVX512F__
#include <immintrin.h>
#endif

namespace plaster::merge {

/// One value per 2×2×2 Gauss point, per corner, or per node pairing, so the 8 are computed
/// together: the vector's arithmetic is lane-wise and fixed lane permutations compile to single
/// shuffles.
using GaussLanes = double __attribute__((vector_size(64)));
/// Lane indices for permute().
using LaneIndices = std::int64_t __attribute__((vector_size(64)));

inline GaussLanes broadcast(double v) { return GaussLanes{} + v; }

/// Bit k set when lane k is > 0 (false for NaN): one mask compare where AVX-512 has it (the
/// lane-by-lane loop compiles to 8 scalar compares, a tenth of an energy evaluation).
[[gnu::always_inline]] inline unsigned positive_lanes(GaussLanes v) {
#ifdef __AVX512F__
  return _mm512_cmp_pd_mask(v, __m512d{}, _CMP_GT_OQ);
#else
  unsigned mask = 0;
  for (int k = 0; k < 8; ++k) mask |= unsigned(v[k] > 0) << k;
  return mask;
#endif
}

/// Lane k of the result is lane index[k] of v (indices 0–7).
[[gnu::always_inline]] inline GaussLanes permute(GaussLanes v, LaneIndices index) {
#ifdef __AVX512F__
  // The zero-masked form: GCC 12's unmasked one warns about its own undefined source.
  return _mm512_maskz_permutexvar_pd(0xFF, __m512i(index), v);
#else
  GaussLanes r;
  for (int k = 0; k < 8; ++k) r[k] = v[index[k]];
  return r;
#endif
}

}  // namespace plaster::merge
