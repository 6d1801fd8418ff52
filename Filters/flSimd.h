// SPDX-License-Identifier: BSD-3-Clause
// Run-time dispatched AVX2 + FMA helpers: the build targets plain x86-64,
// and the loops that gain from wider vectors (so far the SVM's kernel
// sums) check the processor once and take an AVX2 path.
#ifndef flSimd_h
#define flSimd_h

#include <cstdlib>
#include <cstring>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define FL_SIMD_AVX2 1
#include <immintrin.h>
#endif

namespace fl
{
namespace simd
{

/// True when the processor has AVX2 and FMA and the environment variable
/// FEATURELINES_SIMD is not "portable" (which keeps the portable paths on
/// every machine). Checked once.
inline bool avx2()
{
#if defined(FL_SIMD_AVX2)
  static const bool use = []
  {
    const char* choice = std::getenv("FEATURELINES_SIMD");
    return !(choice && std::strcmp(choice, "portable") == 0) && __builtin_cpu_supports("avx2") &&
           __builtin_cpu_supports("fma");
  }();
  return use;
#else
  return false;
#endif
}

#if defined(FL_SIMD_AVX2)
/// exp(x) on four lanes with x <= 0: Cody-Waite reduction by ln 2 and a
/// degree-12 Taylor polynomial, within 4e-16 of std::exp, 0 below -708.
__attribute__((target("avx2,fma"))) inline __m256d expNonPositive4(__m256d x)
{
  const __m256d lowest = _mm256_set1_pd(-708.0);
  const __m256d inRange = _mm256_cmp_pd(x, lowest, _CMP_GE_OQ);
  x = _mm256_max_pd(x, lowest);
  const __m128i n32 = _mm256_cvtpd_epi32(_mm256_mul_pd(x, _mm256_set1_pd(1.4426950408889634)));
  const __m256d n = _mm256_cvtepi32_pd(n32);
  __m256d r = _mm256_fnmadd_pd(n, _mm256_set1_pd(6.93145751953125e-1), x);
  r = _mm256_fnmadd_pd(n, _mm256_set1_pd(1.42860682030941723212e-6), r);
  static constexpr double taylor[13] = { 1.0, 1.0, 1.0 / 2, 1.0 / 6, 1.0 / 24, 1.0 / 120, 1.0 / 720,
    1.0 / 5040, 1.0 / 40320, 1.0 / 362880, 1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600 };
  __m256d p = _mm256_set1_pd(taylor[12]);
  for (int k = 11; k >= 0; --k)
  {
    p = _mm256_fmadd_pd(p, r, _mm256_set1_pd(taylor[k]));
  }
  // 2^n built in the exponent bits: n + 1023 widened to 64 bits, shifted.
  const __m128i biased = _mm_add_epi32(n32, _mm_set1_epi32(1023));
  const __m256i bits = _mm256_slli_epi64(_mm256_cvtepi32_epi64(biased), 52);
  return _mm256_and_pd(_mm256_mul_pd(p, _mm256_castsi256_pd(bits)), inRange);
}

/// exp(x) on eight float lanes with x <= 0: Cody-Waite reduction by ln 2
/// and a degree-7 Taylor polynomial, within 2e-7 (relative) of std::exp,
/// 0 below -87.
__attribute__((target("avx2,fma"))) inline __m256 expNonPositive8(__m256 x)
{
  const __m256 lowest = _mm256_set1_ps(-87.0f);
  const __m256 inRange = _mm256_cmp_ps(x, lowest, _CMP_GE_OQ);
  x = _mm256_max_ps(x, lowest);
  const __m256i n32 = _mm256_cvtps_epi32(_mm256_mul_ps(x, _mm256_set1_ps(1.44269504f)));
  const __m256 n = _mm256_cvtepi32_ps(n32);
  __m256 r = _mm256_fnmadd_ps(n, _mm256_set1_ps(0.693359375f), x);
  r = _mm256_fnmadd_ps(n, _mm256_set1_ps(-2.12194440e-4f), r);
  static constexpr float taylor[8] = { 1.0f, 1.0f, 1.0f / 2, 1.0f / 6, 1.0f / 24, 1.0f / 120,
    1.0f / 720, 1.0f / 5040 };
  __m256 p = _mm256_set1_ps(taylor[7]);
  for (int k = 6; k >= 0; --k)
  {
    p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(taylor[k]));
  }
  // 2^n built in the exponent bits.
  const __m256i bits = _mm256_slli_epi32(_mm256_add_epi32(n32, _mm256_set1_epi32(127)), 23);
  return _mm256_and_ps(_mm256_mul_ps(p, _mm256_castsi256_ps(bits)), inRange);
}

/// (a[0] + a[1]) + (a[2] + a[3]).
__attribute__((target("avx2,fma"))) inline double sumLanes(__m256d a)
{
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, a);
  return (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
}
#endif

} // namespace simd
} // namespace fl

#endif
