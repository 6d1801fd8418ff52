// SPDX-License-Identifier: BSD-3-Clause
#include "flSvmKernel.h"

#include "flSimd.h"

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>

namespace fl
{

namespace
{
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

#if defined(__SSE2__)
/// exp(x) of two lanes with x <= 0 (the RBF kernel's range): Cody-Waite
/// reduction by ln 2 and a degree-12 Taylor polynomial, within 4e-16 of
/// std::exp, 0 below -708. Several times faster than std::exp (the
/// exponentials are half the cost of prediction).
inline __m128d expNonPositive(__m128d x)
{
  const __m128d lowest = _mm_set1_pd(-708.0);
  const __m128d inRange = _mm_cmpge_pd(x, lowest);
  x = _mm_max_pd(x, lowest);
  const __m128i n32 = _mm_cvtpd_epi32(_mm_mul_pd(x, _mm_set1_pd(1.4426950408889634)));
  const __m128d n = _mm_cvtepi32_pd(n32);
  __m128d r = _mm_sub_pd(x, _mm_mul_pd(n, _mm_set1_pd(6.93145751953125e-1)));
  r = _mm_sub_pd(r, _mm_mul_pd(n, _mm_set1_pd(1.42860682030941723212e-6)));
  static constexpr double taylor[13] = { 1.0, 1.0, 1.0 / 2, 1.0 / 6, 1.0 / 24, 1.0 / 120, 1.0 / 720,
    1.0 / 5040, 1.0 / 40320, 1.0 / 362880, 1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600 };
  __m128d p = _mm_set1_pd(taylor[12]);
  for (int k = 11; k >= 0; --k)
  {
    p = _mm_add_pd(_mm_mul_pd(p, r), _mm_set1_pd(taylor[k]));
  }
  // 2^n built in the exponent bits: n + 1023 widened to 64 bits, shifted.
  const __m128i biased = _mm_add_epi32(n32, _mm_set1_epi32(1023));
  const __m128i bits = _mm_slli_epi64(_mm_unpacklo_epi32(biased, _mm_setzero_si128()), 52);
  return _mm_and_pd(_mm_mul_pd(p, _mm_castsi128_pd(bits)), inRange);
}
#endif

/// sum_s coefficients[s] exp(-gamma max(0, |x|^2 + |s|^2 - 2 dots[s])),
/// always in the same order of operations (two interleaved partial sums).
double kernelSum(const double* dots, const double* svNorms, const double* coefficients,
  std::size_t m, double xNorm, double gamma)
{
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d two = _mm_set1_pd(2.0);
  const __m128d negGamma = _mm_set1_pd(-gamma);
  const __m128d norm = _mm_set1_pd(xNorm);
  __m128d sum = zero;
  std::size_t s = 0;
  for (; s + 2 <= m; s += 2)
  {
    const __m128d d2 = _mm_sub_pd(
      _mm_add_pd(norm, _mm_loadu_pd(svNorms + s)), _mm_mul_pd(two, _mm_loadu_pd(dots + s)));
    const __m128d k = expNonPositive(_mm_mul_pd(negGamma, _mm_max_pd(d2, zero)));
    sum = _mm_add_pd(sum, _mm_mul_pd(_mm_loadu_pd(coefficients + s), k));
  }
  double lanes[2];
  _mm_storeu_pd(lanes, sum);
  double total = lanes[0] + lanes[1];
  if (s < m) // the odd last one, through the same exp
  {
    const double d2 = std::max(0.0, xNorm + svNorms[s] - 2.0 * dots[s]);
    _mm_storeu_pd(lanes, expNonPositive(_mm_set1_pd(-gamma * d2)));
    total += coefficients[s] * lanes[0];
  }
  return total;
#else
  double total = 0.0;
  for (std::size_t s = 0; s < m; ++s)
  {
    total += coefficients[s] * std::exp(-gamma * std::max(0.0, xNorm + svNorms[s] - 2.0 * dots[s]));
  }
  return total;
#endif
}
#if defined(FL_SIMD_AVX2)
/// The support vectors feature-major in float, padded with zero vectors of
/// zero coefficient to a multiple of 16, for the AVX2 kernel; their squared
/// norms and coefficients in double.
struct TransposedSupportVectors
{
  std::size_t padded = 0;
  std::vector<float> features; ///< [feature * padded + vector]
  std::vector<double> norms;   ///< of the float-rounded vectors
  std::vector<double> coefficients;

  TransposedSupportVectors(const SvmDecisionFunction& f, std::size_t n)
  {
    const std::size_t m = f.size();
    this->padded = (m + 15) / 16 * 16;
    this->features.assign(n * this->padded, 0.0f);
    this->norms.assign(this->padded, 0.0);
    this->coefficients.assign(this->padded, 0.0);
    for (std::size_t s = 0; s < m; ++s)
    {
      double norm = 0.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        const float v = static_cast<float>(f.supportVectors[s * n + i]);
        this->features[i * this->padded + s] = v;
        norm += static_cast<double>(v) * v;
      }
      this->norms[s] = norm;
      this->coefficients[s] = f.coefficients[s];
    }
  }
};

/// sum_s coefficients[s] exp(-gamma max(0, |x|^2 + |s|^2 - 2 x.s)) of rows
/// rows[0..3] (n features each), four rows against sixteen support vectors
/// at a time with the dot products in registers: the dot products of the
/// float-rounded rows and vectors in float (eight lanes, the bulk of the
/// work), the rest in double; rowFloats (4 n floats) is the caller's
/// buffer for the rounded rows. Each row's sum depends on that row alone.
__attribute__((target("avx2,fma"))) void kernelSums4(const std::array<const double*, 4>& rows,
  std::size_t n, const TransposedSupportVectors& sv, double gamma, float* rowFloats, double* sums)
{
  std::array<double, 4> rowNorms{};
  for (int k = 0; k < 4; ++k)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const float v = static_cast<float>(rows[k][i]);
      rowFloats[k * n + i] = v;
      rowNorms[k] += static_cast<double>(v) * v;
    }
  }
  const __m256d zero = _mm256_setzero_pd();
  const __m256d negGamma = _mm256_set1_pd(-gamma);
  const __m256d two = _mm256_set1_pd(2.0);
  __m256d total[4] = { zero, zero, zero, zero };
  for (std::size_t s = 0; s < sv.padded; s += 16)
  {
    __m256 dot[8];
    for (__m256& d : dot)
    {
      d = _mm256_setzero_ps();
    }
    const float* column = sv.features.data() + s;
    for (std::size_t i = 0; i < n; ++i, column += sv.padded)
    {
      const __m256 a0 = _mm256_loadu_ps(column);
      const __m256 a1 = _mm256_loadu_ps(column + 8);
      for (int k = 0; k < 4; ++k)
      {
        const __m256 b = _mm256_broadcast_ss(&rowFloats[k * n + i]);
        dot[2 * k] = _mm256_fmadd_ps(b, a0, dot[2 * k]);
        dot[2 * k + 1] = _mm256_fmadd_ps(b, a1, dot[2 * k + 1]);
      }
    }
    for (int half = 0; half < 2; ++half)
    {
      const std::size_t first = s + 8 * static_cast<std::size_t>(half);
      const __m256d svNorms[2] = { _mm256_loadu_pd(sv.norms.data() + first),
        _mm256_loadu_pd(sv.norms.data() + first + 4) };
      const __m256d coefficients[2] = { _mm256_loadu_pd(sv.coefficients.data() + first),
        _mm256_loadu_pd(sv.coefficients.data() + first + 4) };
      for (int k = 0; k < 4; ++k)
      {
        // -gamma |x - s|^2 in double (the norms cancel), then the
        // exponentials of eight in float.
        const __m256 eight = dot[2 * k + half];
        __m128 exponents[2];
        for (int q = 0; q < 2; ++q)
        {
          const __m256d dots = _mm256_cvtps_pd(
            q == 0 ? _mm256_castps256_ps128(eight) : _mm256_extractf128_ps(eight, 1));
          const __m256d d2 =
            _mm256_fnmadd_pd(two, dots, _mm256_add_pd(_mm256_set1_pd(rowNorms[k]), svNorms[q]));
          exponents[q] = _mm256_cvtpd_ps(_mm256_mul_pd(negGamma, _mm256_max_pd(d2, zero)));
        }
        const __m256 kernels = simd::expNonPositive8(
          _mm256_insertf128_ps(_mm256_castps128_ps256(exponents[0]), exponents[1], 1));
        total[k] = _mm256_fmadd_pd(
          coefficients[0], _mm256_cvtps_pd(_mm256_castps256_ps128(kernels)), total[k]);
        total[k] = _mm256_fmadd_pd(
          coefficients[1], _mm256_cvtps_pd(_mm256_extractf128_ps(kernels, 1)), total[k]);
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    sums[k] = simd::sumLanes(total[k]);
  }
}

/// evaluate() with the AVX2 kernel.
void evaluateAvx2(const SvmDecisionFunction& f, std::size_t n, const double* scaledRows,
  std::size_t rows, double* out)
{
  const TransposedSupportVectors sv(f, n);
  const std::vector<double> zeroRow(n, 0.0);
  std::vector<float> rowFloats(4 * n);
  for (std::size_t first = 0; first < rows; first += 4)
  {
    std::array<const double*, 4> group;
    for (std::size_t k = 0; k < 4; ++k)
    {
      group[k] = first + k < rows ? scaledRows + (first + k) * n : zeroRow.data();
    }
    std::array<double, 4> sums;
    kernelSums4(group, n, sv, f.gamma, rowFloats.data(), sums.data());
    for (std::size_t k = 0; k < 4 && first + k < rows; ++k)
    {
      out[first + k] = sums[k] - f.rho;
    }
  }
}
#endif
} // namespace

bool SvmDecisionFunction::vectorised() const
{
#if defined(FL_SIMD_AVX2)
  return !this->portable && simd::avx2();
#else
  return false;
#endif
}

void SvmDecisionFunction::evaluate(const double* scaledRows, std::size_t rows, double* out) const
{
  const std::size_t m = this->size();
  if (m == 0 || rows == 0)
  {
    std::fill(out, out + rows, -this->rho);
    return;
  }
#if defined(FL_SIMD_AVX2)
  if (this->vectorised())
  {
    evaluateAvx2(*this, this->supportVectors.size() / m, scaledRows, rows, out);
    return;
  }
#endif
  const std::size_t n = this->supportVectors.size() / m;
  const Eigen::Map<const RowMatrix> sv(
    this->supportVectors.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  const Eigen::RowVectorXd svNorms = sv.rowwise().squaredNorm().transpose();
  // One set of buffers for all the blocks of this call.
  RowMatrix x(BlockRows, n);
  RowMatrix kernel(BlockRows, m);
  for (std::size_t first = 0; first < rows; first += BlockRows)
  {
    const std::size_t count = std::min(BlockRows, rows - first);
    x.setZero();
    std::copy(scaledRows + first * n, scaledRows + (first + count) * n, x.data());
    // |x - s|^2 = |x|^2 + |s|^2 - 2 x.s with the dot products as one matrix
    // product: the cost of prediction is there.
    kernel.noalias() = x * sv.transpose();
    for (std::size_t r = 0; r < count; ++r)
    {
      out[first + r] = kernelSum(kernel.row(r).data(), svNorms.data(), this->coefficients.data(), m,
                         x.row(r).squaredNorm(), this->gamma) -
                       this->rho;
    }
  }
}

} // namespace fl
