// SPDX-License-Identifier: BSD-3-Clause
// ROC curves, (partial) areas under them, and binary classification scores.
#ifndef flROC_h
#define flROC_h

#include "FeatureLinesFiltersModule.h"

#include <cstdint>
#include <vector>

namespace fl
{

/// Points of an ROC curve in increasing FPR, from (0, 0) to (1, 1).
/// threshold[i] is the score at or above which edges count as features at
/// point i (+inf for the first point).
struct FEATURELINESFILTERS_EXPORT RocCurve
{
  std::vector<double> fpr;
  std::vector<double> tpr;
  std::vector<double> threshold;
  std::size_t positives = 0;
  std::size_t negatives = 0;
};

/// ROC of a score (higher = more likely positive) against 0/1 labels. Tied
/// scores form one point (no optimistic or pessimistic ordering); NaN
/// scores rank last.
FEATURELINESFILTERS_EXPORT RocCurve computeRoc(
  const std::vector<double>& scores, const std::vector<std::uint8_t>& labels);

/// ROC from operating points (fpr, tpr) of a method swept over a parameter
/// (e.g. re-solving a graph cut for each bias): points are sorted, (0, 0) and
/// (1, 1) added, and the curve made monotone by keeping the best TPR reached
/// at or below each FPR (the ROC convex in steps, as a user could choose).
FEATURELINESFILTERS_EXPORT RocCurve rocFromOperatingPoints(const std::vector<double>& fpr,
  const std::vector<double>& tpr, const std::vector<double>& parameter);

/// Area under the curve for FPR in [0, maxFpr] by the trapezoid rule, the
/// curve interpolated linearly at maxFpr. With normalize, divided by maxFpr
/// so that a perfect classifier scores 1 on any interval.
FEATURELINESFILTERS_EXPORT double rocArea(
  const RocCurve& curve, double maxFpr = 1.0, bool normalize = true);

struct FEATURELINESFILTERS_EXPORT BinaryScores
{
  std::size_t truePositives = 0, falsePositives = 0, falseNegatives = 0, trueNegatives = 0;
  double precision = 0.0; ///< 1 when nothing is predicted positive and nothing is positive
  double recall = 0.0;    ///< 1 when there is no positive
  double f1 = 0.0;
  /// FP / (FP + TN), 0 when there is no negative (the TPR is the recall).
  double falsePositiveRate() const
  {
    const std::size_t negatives = falsePositives + trueNegatives;
    return negatives > 0 ? static_cast<double>(falsePositives) / static_cast<double>(negatives)
                         : 0.0;
  }
};

FEATURELINESFILTERS_EXPORT BinaryScores scoreLabels(
  const std::vector<std::uint8_t>& predicted, const std::vector<std::uint8_t>& truth);

struct FEATURELINESFILTERS_EXPORT BestF1
{
  double f1 = 0.0;
  double threshold = 0.0; ///< features are scores >= threshold
};

/// The best F1 over every threshold of the score.
FEATURELINESFILTERS_EXPORT BestF1 bestF1(
  const std::vector<double>& scores, const std::vector<std::uint8_t>& labels);

} // namespace fl

#endif
