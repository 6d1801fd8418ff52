// SPDX-License-Identifier: BSD-3-Clause
// The SVM's kernel sum: the RBF decision function of a two-class libsvm
// model evaluated on blocks of scaled rows (the cost of prediction).
#ifndef flSvmKernel_h
#define flSvmKernel_h

#include "FeatureLinesFiltersModule.h"

#include <array>
#include <cstddef>
#include <vector>

namespace fl
{

/// The largest difference of a decision value of the AVX2 kernel from the
/// portable one that the tests allow (6e-7 measured on the shipped model
/// over random rows of the training range; docs/svm.md).
constexpr double VectorisedKernelTolerance = 1e-5;

/// A two-class libsvm RBF decision function, in scaled feature space:
/// f(x) = sum_i coefficients[i] exp(-gamma |x - sv_i|^2) - rho, f > 0 meaning
/// labels[0] (libsvm's convention: the first label is the first class met in
/// the training data).
struct FEATURELINESFILTERS_EXPORT SvmDecisionFunction
{
  double gamma = 0.0;
  double rho = 0.0;
  std::array<int, 2> labels = { 0, 0 };
  std::array<std::size_t, 2> classSupportVectors = { 0, 0 };
  std::vector<double> coefficients;   ///< one per support vector, libsvm's order
  std::vector<double> supportVectors; ///< row-major, support vectors x features

  /// Rows of a prediction block: every block is padded to this many rows so
  /// that its arithmetic does not depend on where thread chunks begin.
  static constexpr std::size_t BlockRows = 64;

  std::size_t size() const { return coefficients.size(); }

  /// f of every row of scaledRows (row-major, rows x features, already
  /// scaled), libsvm's sign, on the calling thread. Rows are taken in
  /// blocks of BlockRows from the first one, each block computed the same way
  /// wherever it lies, so a caller that splits its rows at multiples of BlockRows
  /// gets the same numbers however it splits them.
  ///
  /// On a processor with AVX2 and FMA (checked at run time) the dot
  /// products and the exponentials run eight float lanes wide, the
  /// distances and the sums in double: within VectorisedKernelTolerance of
  /// the portable SSE2 path (which agrees with libsvm to 1e-12); each row's
  /// value still depends on that row alone. The environment variable
  /// FEATURELINES_SIMD=portable selects the portable path everywhere
  /// (flSimd.h).
  void evaluate(const double* scaledRows, std::size_t rows, double* out) const;

  /// True when evaluate() takes the AVX2 path.
  bool vectorised() const;

  /// Forces the portable path (tests and benchmarks compare the two).
  bool portable = false;
};

} // namespace fl

#endif
