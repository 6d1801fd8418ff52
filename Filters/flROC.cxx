// SPDX-License-Identifier: BSD-3-Clause
#include "flROC.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fl
{

namespace
{
/// Indices sorted by decreasing score, NaN last, ties in index order.
std::vector<std::size_t> rankByScore(const std::vector<double>& scores)
{
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b)
    {
      const double sa =
        std::isnan(scores[a]) ? -std::numeric_limits<double>::infinity() : scores[a];
      const double sb =
        std::isnan(scores[b]) ? -std::numeric_limits<double>::infinity() : scores[b];
      return sa > sb;
    });
  return order;
}

double f1Of(std::size_t tp, std::size_t fp, std::size_t fn)
{
  const double denom = 2.0 * tp + fp + fn;
  return denom > 0 ? 2.0 * tp / denom : 1.0;
}

bool sameScore(double a, double b)
{
  return a == b || (std::isnan(a) && std::isnan(b));
}
} // namespace

RocCurve computeRoc(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels)
{
  RocCurve curve;
  for (std::uint8_t l : labels)
  {
    (l ? curve.positives : curve.negatives)++;
  }
  const double p = std::max<std::size_t>(curve.positives, 1);
  const double n = std::max<std::size_t>(curve.negatives, 1);
  curve.fpr.push_back(0.0);
  curve.tpr.push_back(0.0);
  curve.threshold.push_back(std::numeric_limits<double>::infinity());
  const std::vector<std::size_t> order = rankByScore(scores);
  std::size_t tp = 0, fp = 0;
  for (std::size_t k = 0; k < order.size();)
  {
    const double s = scores[order[k]];
    for (; k < order.size() && sameScore(scores[order[k]], s); ++k)
    {
      (labels[order[k]] ? tp : fp)++;
    }
    curve.fpr.push_back(fp / n);
    curve.tpr.push_back(tp / p);
    curve.threshold.push_back(s);
  }
  if (curve.fpr.back() < 1.0 || curve.tpr.back() < 1.0)
  {
    curve.fpr.push_back(1.0);
    curve.tpr.push_back(1.0);
    curve.threshold.push_back(-std::numeric_limits<double>::infinity());
  }
  return curve;
}

RocCurve rocFromOperatingPoints(const std::vector<double>& fpr, const std::vector<double>& tpr,
  const std::vector<double>& parameter)
{
  std::vector<std::size_t> order(fpr.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b)
    { return fpr[a] != fpr[b] ? fpr[a] < fpr[b] : tpr[a] < tpr[b]; });
  RocCurve curve;
  curve.fpr.push_back(0.0);
  curve.tpr.push_back(0.0);
  curve.threshold.push_back(std::numeric_limits<double>::infinity());
  for (std::size_t i : order)
  {
    const double best = std::max(tpr[i], curve.tpr.back());
    curve.fpr.push_back(fpr[i]);
    curve.tpr.push_back(best);
    curve.threshold.push_back(parameter[i]);
  }
  curve.fpr.push_back(1.0);
  curve.tpr.push_back(1.0);
  curve.threshold.push_back(-std::numeric_limits<double>::infinity());
  return curve;
}

double rocArea(const RocCurve& curve, double maxFpr, bool normalize)
{
  if (!(maxFpr > 0.0))
  {
    return 0.0;
  }
  maxFpr = std::min(maxFpr, 1.0);
  double area = 0.0;
  for (std::size_t i = 1; i < curve.fpr.size(); ++i)
  {
    const double x0 = curve.fpr[i - 1], x1 = curve.fpr[i];
    const double y0 = curve.tpr[i - 1], y1 = curve.tpr[i];
    if (x0 >= maxFpr)
    {
      break;
    }
    if (x1 <= maxFpr)
    {
      area += 0.5 * (x1 - x0) * (y0 + y1);
    }
    else
    {
      const double y = y0 + (y1 - y0) * (maxFpr - x0) / (x1 - x0);
      area += 0.5 * (maxFpr - x0) * (y0 + y);
    }
  }
  return normalize ? area / maxFpr : area;
}

BinaryScores scoreLabels(
  const std::vector<std::uint8_t>& predicted, const std::vector<std::uint8_t>& truth)
{
  BinaryScores s;
  for (std::size_t i = 0; i < truth.size(); ++i)
  {
    const bool p = predicted[i] != 0, t = truth[i] != 0;
    if (p && t)
      ++s.truePositives;
    else if (p)
      ++s.falsePositives;
    else if (t)
      ++s.falseNegatives;
    else
      ++s.trueNegatives;
  }
  const std::size_t predictedPositive = s.truePositives + s.falsePositives;
  const std::size_t positive = s.truePositives + s.falseNegatives;
  s.precision =
    predictedPositive ? double(s.truePositives) / predictedPositive : (positive ? 0.0 : 1.0);
  s.recall = positive ? double(s.truePositives) / positive : 1.0;
  s.f1 = f1Of(s.truePositives, s.falsePositives, s.falseNegatives);
  return s;
}

BestF1 bestF1(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels)
{
  std::size_t positives = 0;
  for (std::uint8_t l : labels)
  {
    positives += l != 0;
  }
  BestF1 best;
  best.f1 = f1Of(0, 0, positives);
  best.threshold = std::numeric_limits<double>::infinity();
  const std::vector<std::size_t> order = rankByScore(scores);
  std::size_t tp = 0, fp = 0;
  for (std::size_t k = 0; k < order.size();)
  {
    const double s = scores[order[k]];
    for (; k < order.size() && sameScore(scores[order[k]], s); ++k)
    {
      (labels[order[k]] ? tp : fp)++;
    }
    const double f1 = f1Of(tp, fp, positives - tp);
    if (f1 > best.f1)
    {
      best.f1 = f1;
      best.threshold = s;
    }
  }
  return best;
}

} // namespace fl
