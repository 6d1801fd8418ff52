// SPDX-License-Identifier: BSD-3-Clause
#include "flGraphCutSweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

namespace fl
{

std::vector<double> linearSweep(double first, double last, std::size_t count)
{
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    values[i] = count == 1 ? first : first + (last - first) * static_cast<double>(i) / (count - 1);
  }
  return values;
}

std::vector<double> paperBiasSweep(std::size_t count)
{
  return linearSweep(PaperBiasFirst, PaperBiasLast, count);
}

std::vector<double> paperThetaTrueSweep(std::size_t count)
{
  return linearSweep(PaperThetaTrueFirst, PaperThetaTrueLast, count);
}

namespace
{
/// -d + 1e-9 at `count` distinct ranks of values sorted from the nearest to
/// the sweep's window to the farthest (both ends included), spaced
/// geometrically: rank k of count is about n^(k / (count - 1)) - 1, and at
/// least one more than the previous. The values next to the window decide
/// the curve at low FPR (on a clean mesh, its shallow creases just below
/// the flat edges), so they get the resolution; evenly spaced ranks put
/// hundreds of flat edges into each step there.
void biasesAtRanks(
  const std::vector<double>& nearestFirst, std::size_t count, std::vector<double>& out)
{
  const std::size_t n = nearestFirst.size();
  if (n == 0 || count == 0)
  {
    return;
  }
  count = std::min(count, n);
  std::size_t previous = 0;
  for (std::size_t k = 0; k < count; ++k)
  {
    std::size_t rank = 0;
    if (k > 0)
    {
      const double geometric =
        std::pow(static_cast<double>(n), static_cast<double>(k) / static_cast<double>(count - 1));
      rank = static_cast<std::size_t>(std::llround(geometric)) - 1;
      rank = std::max(rank, previous + 1);    // distinct
      rank = std::min(rank, n - (count - k)); // room for the rest
    }
    out.push_back(-nearestFirst[rank] + 1e-9);
    previous = rank;
  }
}
} // namespace

std::vector<double> biasesBeyond(
  const std::vector<double>& decision, double first, double last, std::size_t count)
{
  std::vector<double> below, above;
  for (double d : decision)
  {
    if (d <= -last)
    {
      below.push_back(d);
    }
    else if (d > -first)
    {
      above.push_back(d);
    }
  }
  std::sort(below.begin(), below.end(), std::greater<double>()); // nearest -last first
  std::sort(above.begin(), above.end());                         // nearest -first first
  const std::size_t total = below.size() + above.size();
  std::vector<double> out;
  if (total == 0 || count == 0)
  {
    return out;
  }
  std::size_t forAbove = above.empty() ? 0 : std::max<std::size_t>(1, count * above.size() / total);
  forAbove = std::min(forAbove, below.empty() ? count : count - 1);
  biasesAtRanks(below, std::min(below.size(), count - forAbove), out);
  biasesAtRanks(above, std::min(above.size(), forAbove), out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

GraphCutSweepRoc sweepGraphCutRoc(const GraphCutInput& input, const GraphCutParameters& p,
  const std::vector<std::uint8_t>& truth, const GraphCutSweepOptions& options,
  const std::function<void(double)>& progress)
{
  GraphCutSweepRoc out;
  if (truth.size() != input.size())
  {
    out.error = "ground truth: " + std::to_string(truth.size()) + " values for " +
                std::to_string(input.size()) + " edges";
    return out;
  }
  if (options.values < 2)
  {
    out.error = "a sweep needs at least 2 values (got " + std::to_string(options.values) + ")";
    return out;
  }
  if (!(options.maxFpr > 0.0 && options.maxFpr <= 1.0))
  {
    out.error = "the partial AUC's maximum FPR must lie in (0, 1] (got " +
                std::to_string(options.maxFpr) + ")";
    return out;
  }
  const bool svm = p.dataTerm == GraphCutDataTerm::SVM;
  const std::size_t count = options.values;
  const std::vector<double> paperValues = svm ? paperBiasSweep(count) : paperThetaTrueSweep(count);
  out.parameter = svm ? "Bias" : "ThetaTrue";
  out.values = paperValues;
  out.extended = svm && options.extendBias;
  if (out.extended)
  {
    const std::vector<double> more =
      biasesBeyond(input.svmDecision, PaperBiasFirst, PaperBiasLast, count / 2);
    out.values.insert(out.values.end(), more.begin(), more.end());
    std::sort(out.values.begin(), out.values.end());
  }
  const std::vector<double>& values = out.values;
  out.first = svm ? values.front() : 0.0;
  out.last = svm ? values.back() : 180.0;

  std::vector<double> fpr(values.size()), tpr(values.size()), parameter(values.size());
  out.best.threshold = values.front();
  const auto start = std::chrono::steady_clock::now();
  GraphCutSolver solver(input);
  const GraphCutSolver::SweepVisitor visit =
    [&](std::size_t i, double value, const GraphCutResult& result)
  {
    const BinaryScores s = scoreLabels(result.labels, truth);
    fpr[i] = s.falsePositiveRate();
    tpr[i] = s.recall;
    parameter[i] = svm ? value : toDegrees(value);
    if (s.f1 > out.best.f1)
    {
      out.best.f1 = s.f1;
      out.best.threshold = parameter[i];
    }
    if (progress)
    {
      progress(static_cast<double>(i + 1) / static_cast<double>(values.size()));
    }
  };
  out.error = svm ? solver.sweepBias(p, values, visit) : solver.sweepThetaTrue(p, values, visit);
  if (!out.error.empty())
  {
    return out;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  out.curve = rocFromOperatingPoints(fpr, tpr, parameter);
  out.curve.positives = static_cast<std::size_t>(
    std::count_if(truth.begin(), truth.end(), [](std::uint8_t t) { return t != 0; }));
  out.curve.negatives = truth.size() - out.curve.positives;
  out.auc = rocArea(out.curve, 1.0);
  out.partialAuc = rocArea(out.curve, options.maxFpr);
  if (out.extended)
  {
    // The paper's points alone: the same cuts at the paper's biases (by
    // value, not by range: an added bias -d + 1e-9 for d just above -first
    // falls inside [first, last]).
    std::vector<double> pf, pt, pp;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      if (std::binary_search(paperValues.begin(), paperValues.end(), values[i]))
      {
        pf.push_back(fpr[i]);
        pt.push_back(tpr[i]);
        pp.push_back(parameter[i]);
      }
    }
    const RocCurve paper = rocFromOperatingPoints(pf, pt, pp);
    out.paperAuc = rocArea(paper, 1.0);
    out.paperPartialAuc = rocArea(paper, options.maxFpr);
  }
  return out;
}

} // namespace fl
