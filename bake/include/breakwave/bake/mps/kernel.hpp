// The MPS weight function and the initial-lattice constants n0 and lambda.
#pragma once

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace breakwave::bake::mps {

// Koshizuka & Oka 1996 eq. (1): w(r) = re/r - 1 for 0 < r < re, else 0.
inline double weight(double r, double re) { return (r > 0.0 && r < re) ? re / r - 1.0 : 0.0; }

// 1/r of the pair (dx, dy), and 0 for r = 0 (two particles on one spot have no weight).
inline double inverse_distance(double dx, double dy) {
  const double r2 = dx * dx + dy * dy;
  return r2 > 0.0 ? 1.0 / std::sqrt(r2) : 0.0;
}

// The same weight from 1/r, without a branch on r < re: re/r - 1 <= 0 from r = re on, and
// inv_r = 0 (r = 0) gives 0. Hot loops use it, where half the pairs lie beyond re.
// With SSE2 it is one maxsd: std::max keeps the sign of a zero, so GCC makes it a branch.
inline double weight_inverse(double inv_r, double re) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(re * inv_r - 1.0), _mm_setzero_pd()));
#else
  return std::max(re * inv_r - 1.0, 0.0);
#endif
}

#if defined(__SSE2__)
// The two above for two pairs at once (GCC does not vectorise the scalar loops: sqrt may set
// errno and a division under r > 0 may trap). The lanes do the scalar operations, IEEE-exact,
// so either lane's value is the scalar function's, except that a pair closer than 1e-150
// (r^2 < 1e-300, never met at particle spacings) gets 1e150 instead of 1/r.
inline __m128d inverse_distance(__m128d dx, __m128d dy) {
  const __m128d r2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
  // The max keeps the division finite where r = 0; the mask then gives 0 there.
  const __m128d inv = _mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd(_mm_max_pd(r2, _mm_set1_pd(1e-300))));
  return _mm_and_pd(inv, _mm_cmpgt_pd(r2, _mm_setzero_pd()));
}
inline __m128d weight_inverse(__m128d inv_r, double re) {
  return _mm_max_pd(_mm_sub_pd(_mm_mul_pd(_mm_set1_pd(re), inv_r), _mm_set1_pd(1.0)), _mm_setzero_pd());
}
#endif

// Constants of a particle inside a full square lattice of spacing l0.
struct LatticeConstants {
  double n0_density = 0.0;    // sum of w(re_density) over the lattice neighbours
  double n0_laplacian = 0.0;  // sum of w(re_laplacian)
  double lambda = 0.0;        // eq. (4): sum w r^2 / sum w, with re_laplacian
  int neighbours_density = 0; // lattice neighbours inside re_density
};

LatticeConstants lattice_constants(double l0, double re_density, double re_laplacian);

}  // namespace breakwave::bake::mps
