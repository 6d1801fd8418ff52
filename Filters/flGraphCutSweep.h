// SPDX-License-Identifier: BSD-3-Clause
// ROC curve of a graph-cut labelling (paper section 6.3). The graph cut
// gives labels, not a score: its curve is traced by sweeping the data term's
// free parameter (the SVM bias over [-2, 1], theta_true over [0, pi]),
// re-solving the cut at each value (only the terminal capacities change,
// fl::GraphCutSolver) and taking one operating point (FPR, TPR) of the
// labels against the ground truth per value. docs/evaluation.md.
#ifndef flGraphCutSweep_h
#define flGraphCutSweep_h

#include "flGraphCut.h"
#include "flMath.h"
#include "flROC.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fl
{

/// The paper's sweeps: 200 values of the SVM bias in [-2, 1], of
/// theta_true in [0, pi] radians.
constexpr std::size_t PaperSweepValues = 200;
constexpr double PaperBiasFirst = -2.0;
constexpr double PaperBiasLast = 1.0;
constexpr double PaperThetaTrueFirst = 0.0;
constexpr double PaperThetaTrueLast = Pi;

/// count values evenly spaced from first to last, both included.
FEATURELINESFILTERS_EXPORT std::vector<double> linearSweep(
  double first, double last, std::size_t count);

/// linearSweep over the paper's ranges.
FEATURELINESFILTERS_EXPORT std::vector<double> paperBiasSweep(std::size_t count = PaperSweepValues);
FEATURELINESFILTERS_EXPORT std::vector<double> paperThetaTrueSweep(
  std::size_t count = PaperSweepValues);

/// Up to count biases that reach the decision values a bias sweep over
/// [first, last] cannot separate: those below -last (labelled feature only
/// when bias > -d) and above -first (labelled at every bias of the range).
/// The values, -d + 1e-9 at ranks of each side's decision values sorted
/// from the nearest to the range to the farthest, both ends included, spaced
/// geometrically (dense next to the range, where the low-FPR part of the
/// curve is decided), are shared between the two sides in proportion to
/// their sizes (at least one for a side that is not empty); sorted,
/// without repeats.
FEATURELINESFILTERS_EXPORT std::vector<double> biasesBeyond(
  const std::vector<double>& decision, double first, double last, std::size_t count);

struct FEATURELINESFILTERS_EXPORT GraphCutSweepOptions
{
  /// Values of the swept parameter over the paper's range, both ends
  /// included; at least 2.
  std::size_t values = PaperSweepValues;
  /// SVM term only: values / 2 more biases beyond the paper's range
  /// (fl::biasesBeyond), so that the curve reaches every decision value.
  bool extendBias = false;
  /// Upper end of the FPR interval of the partial AUC, in (0, 1].
  double maxFpr = 0.01;
};

struct FEATURELINESFILTERS_EXPORT GraphCutSweepRoc
{
  std::string error; ///< empty on success
  /// "Bias" (SVM term) or "ThetaTrue" (dihedral term).
  std::string parameter;
  /// The swept values in increasing order: biases, or theta_true in radians.
  std::vector<double> values;
  /// Ends of the swept range in the threshold's unit (bias, or degrees).
  double first = 0.0;
  double last = 0.0;
  /// fl::rocFromOperatingPoints of the operating points; threshold = the
  /// swept value (the bias, or theta_true in degrees). positives and
  /// negatives count the ground truth.
  RocCurve curve;
  double auc = 0.0;        ///< fl::rocArea over FPR in [0, 1]
  double partialAuc = 0.0; ///< over [0, maxFpr], divided by maxFpr
  /// With extendBias on the SVM term: the areas of the paper's points alone.
  bool extended = false;
  double paperAuc = 0.0;
  double paperPartialAuc = 0.0;
  /// The best F1 over the swept values, threshold = its swept value.
  BestF1 best;
  double seconds = 0.0; ///< wall clock of the cuts
};

/// Sweeps p's data term over the paper's range (and beyond, see options)
/// on input, the other parameters fixed, and scores each labelling against
/// truth (0/1 per edge). progress (calling thread) gets the fraction of
/// values solved after each one; it may throw (e.g. fl::Cancelled) to stop.
FEATURELINESFILTERS_EXPORT GraphCutSweepRoc sweepGraphCutRoc(const GraphCutInput& input,
  const GraphCutParameters& p, const std::vector<std::uint8_t>& truth,
  const GraphCutSweepOptions& options = {}, const std::function<void(double)>& progress = {});

} // namespace fl

#endif
