// SPDX-License-Identifier: BSD-3-Clause
// fl::sweepGraphCutRoc: the ROC curve of a graph-cut labelling traced over
// the paper's sweeps, on a real mesh (Data/fandisk with its ground truth),
// checked point by point against independent solves scored by
// fl::scoreLabels, and its extended bias sweep against the paper's.
#include "flBatchedFor.h"
#include "flGraphCut.h"
#include "flGraphCutSweep.h"
#include "flGroundTruth.h"
#include "flMath.h"
#include "flMeshEdges.h"
#include "flROC.h"
#include "flTestMeshes.h"
#include "flTestPipelines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace fl;

namespace
{
/// Data/fandisk as the filters see it, its dihedral angles (degrees) and
/// ground truth.
struct Fandisk
{
  test::PreparedMesh prepared{ test::dataMesh("fandisk.off"), true };
  std::vector<double> dihedral = computeDihedralAngles(prepared.edges, prepared.geometry);
  std::vector<std::uint8_t> truth;

  Fandisk()
  {
    std::string error;
    EXPECT_TRUE(readGroundTruth(test::dataFile("fandisk.edges"), prepared.edges, truth, error))
      << error;
  }

  GraphCutInput input(std::vector<double> decision = {}) const
  {
    return makeGraphCutInput(prepared.mesh, prepared.edges, dihedral, std::move(decision));
  }

  /// fl::sweepGraphCutRoc of input with the paper's parameters of term,
  /// against the ground truth.
  GraphCutSweepRoc sweep(const GraphCutInput& input, GraphCutDataTerm term, std::size_t values,
    bool extendBias = false, double maxFpr = 0.01,
    const std::function<void(double)>& progress = {}) const
  {
    GraphCutSweepOptions options;
    options.values = values;
    options.extendBias = extendBias;
    options.maxFpr = maxFpr;
    return sweepGraphCutRoc(
      input, GraphCutParameters::paperDefaults(term), truth, options, progress);
  }

  /// d = (angle - 40 degrees) / 20 degrees: an SVM decision value without a
  /// trained model.
  std::vector<double> decision() const
  {
    std::vector<double> d(dihedral.size());
    for (std::size_t e = 0; e < d.size(); ++e)
    {
      d[e] = (dihedral[e] - 40.0) / 20.0;
    }
    return d;
  }
};

/// The curve and best F1 of one fresh solve per value (no network reuse).
struct Independent
{
  RocCurve curve;
  BestF1 best;
};

Independent independentSolves(const GraphCutInput& input, GraphCutParameters p,
  const std::vector<std::uint8_t>& truth, const std::vector<double>& values)
{
  const bool svm = p.dataTerm == GraphCutDataTerm::SVM;
  std::vector<double> fpr, tpr, parameter;
  Independent out;
  out.best.threshold = values.front();
  for (double v : values)
  {
    (svm ? p.bias : p.thetaTrue) = v;
    const GraphCutResult r = solveGraphCut(input, p);
    EXPECT_EQ(r.error, "");
    const BinaryScores s = scoreLabels(r.labels, truth);
    fpr.push_back(static_cast<double>(s.falsePositives) /
                  static_cast<double>(s.falsePositives + s.trueNegatives));
    tpr.push_back(static_cast<double>(s.truePositives) /
                  static_cast<double>(s.truePositives + s.falseNegatives));
    parameter.push_back(svm ? v : v * 180.0 / Pi);
    if (s.f1 > out.best.f1)
    {
      out.best = { s.f1, parameter.back() };
    }
  }
  out.curve = rocFromOperatingPoints(fpr, tpr, parameter);
  return out;
}

void expectSameCurve(const RocCurve& actual, const RocCurve& expected)
{
  ASSERT_EQ(actual.fpr.size(), expected.fpr.size());
  for (std::size_t i = 0; i < actual.fpr.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(actual.fpr[i], expected.fpr[i]) << i;
    EXPECT_DOUBLE_EQ(actual.tpr[i], expected.tpr[i]) << i;
    EXPECT_EQ(actual.threshold[i], expected.threshold[i]) << i;
  }
}
} // namespace

TEST(GraphCutSweep, DihedralSweepEqualsIndependentSolves)
{
  const Fandisk fandisk;
  const GraphCutInput input = fandisk.input();
  const GraphCutParameters p = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  const GraphCutSweepRoc sweep = fandisk.sweep(input, GraphCutDataTerm::Dihedral, 12);
  ASSERT_EQ(sweep.error, "");
  EXPECT_EQ(sweep.parameter, "ThetaTrue");
  EXPECT_EQ(sweep.values, paperThetaTrueSweep(12));
  EXPECT_EQ(sweep.first, 0.0);
  EXPECT_EQ(sweep.last, 180.0);
  EXPECT_FALSE(sweep.extended);
  // Data/fandisk: 4224 edges, 293 of them features.
  EXPECT_EQ(sweep.curve.positives, 293u);
  EXPECT_EQ(sweep.curve.negatives, 4224u - 293u);

  const Independent expected = independentSolves(input, p, fandisk.truth, sweep.values);
  ASSERT_EQ(sweep.curve.fpr.size(), 14u); // 12 values, (0, 0) and (1, 1)
  expectSameCurve(sweep.curve, expected.curve);
  EXPECT_DOUBLE_EQ(sweep.auc, rocArea(expected.curve, 1.0));
  EXPECT_DOUBLE_EQ(sweep.partialAuc, rocArea(expected.curve, 0.01));
  EXPECT_DOUBLE_EQ(sweep.best.f1, expected.best.f1);
  EXPECT_DOUBLE_EQ(sweep.best.threshold, expected.best.threshold);
  // The clean CAD mesh is easy for dih+G: a curve close to perfect, and a
  // labelling at one of the swept theta_true that is nearly right.
  EXPECT_GT(sweep.auc, 0.95);
  EXPECT_LE(sweep.auc, 1.0);
  EXPECT_GT(sweep.best.f1, 0.9);
  EXPECT_GT(sweep.best.threshold, 0.0);
  EXPECT_LT(sweep.best.threshold, 180.0);
  // A partial AUC over a wider interval differs and is also the curve's.
  const GraphCutSweepRoc wider = fandisk.sweep(input, GraphCutDataTerm::Dihedral, 12, false, 0.2);
  EXPECT_DOUBLE_EQ(wider.partialAuc, rocArea(expected.curve, 0.2));
  EXPECT_DOUBLE_EQ(wider.auc, sweep.auc);
}

TEST(GraphCutSweep, BiasSweepEqualsIndependentSolves)
{
  const Fandisk fandisk;
  const GraphCutInput input = fandisk.input(fandisk.decision());
  const GraphCutParameters p = GraphCutParameters::paperDefaults(GraphCutDataTerm::SVM);
  const GraphCutSweepRoc sweep = fandisk.sweep(input, GraphCutDataTerm::SVM, 7);
  ASSERT_EQ(sweep.error, "");
  EXPECT_EQ(sweep.parameter, "Bias");
  EXPECT_EQ(sweep.values, paperBiasSweep(7));
  EXPECT_EQ(sweep.first, -2.0);
  EXPECT_EQ(sweep.last, 1.0);
  const Independent expected = independentSolves(input, p, fandisk.truth, sweep.values);
  expectSameCurve(sweep.curve, expected.curve);
  EXPECT_DOUBLE_EQ(sweep.auc, rocArea(expected.curve, 1.0));
  EXPECT_DOUBLE_EQ(sweep.best.f1, expected.best.f1);
  EXPECT_EQ(sweep.best.threshold, expected.best.threshold);
}

TEST(GraphCutSweep, ExtendedBiasSweepKeepsThePaperPoints)
{
  const Fandisk fandisk;
  const std::vector<double> decision = fandisk.decision();
  const GraphCutInput input = fandisk.input(decision);
  const GraphCutSweepRoc paper = fandisk.sweep(input, GraphCutDataTerm::SVM, 20);
  const GraphCutSweepRoc extended = fandisk.sweep(input, GraphCutDataTerm::SVM, 20, true);
  ASSERT_EQ(paper.error, "");
  ASSERT_EQ(extended.error, "");
  EXPECT_TRUE(extended.extended);

  // The paper's 20 biases plus fl::biasesBeyond's, sorted.
  std::vector<double> values = paperBiasSweep(20);
  const std::vector<double> more = biasesBeyond(decision, -2.0, 1.0, 10);
  ASSERT_FALSE(more.empty());
  values.insert(values.end(), more.begin(), more.end());
  std::sort(values.begin(), values.end());
  EXPECT_EQ(extended.values, values);
  EXPECT_EQ(extended.first, values.front());
  EXPECT_EQ(extended.last, values.back());
  // Flat edges have d = -2: the sweep reaches them only beyond bias 1.
  EXPECT_GT(extended.last, 1.0);

  // The paper-range areas are those of the paper's sweep alone.
  EXPECT_DOUBLE_EQ(extended.paperAuc, paper.auc);
  EXPECT_DOUBLE_EQ(extended.paperPartialAuc, paper.partialAuc);
  EXPECT_EQ(extended.curve.fpr.size(), values.size() + 2);
  EXPECT_GE(extended.best.f1, paper.best.f1);
  // The extension has no effect on the dihedral term.
  const GraphCutSweepRoc theta = fandisk.sweep(input, GraphCutDataTerm::Dihedral, 20, true);
  EXPECT_FALSE(theta.extended);
  EXPECT_EQ(theta.values.size(), 20u);
}

TEST(GraphCutSweep, ProgressAndCancel)
{
  const Fandisk fandisk;
  const GraphCutInput input = fandisk.input();
  std::vector<double> fractions;
  const GraphCutSweepRoc sweep = fandisk.sweep(
    input, GraphCutDataTerm::Dihedral, 8, false, 0.01, [&](double f) { fractions.push_back(f); });
  ASSERT_EQ(sweep.error, "");
  ASSERT_EQ(fractions.size(), 8u);
  EXPECT_EQ(fractions.front(), 1.0 / 8.0);
  EXPECT_EQ(fractions.back(), 1.0);

  // A callback that cancels stops the sweep after that value.
  std::size_t calls = 0;
  EXPECT_THROW(fandisk.sweep(input, GraphCutDataTerm::Dihedral, 8, false, 0.01,
                 [&](double)
                 {
                   if (++calls == 3)
                   {
                     throw Cancelled();
                   }
                 }),
    Cancelled);
  EXPECT_EQ(calls, 3u);
}

TEST(GraphCutSweep, BadInput)
{
  const Fandisk fandisk;
  const GraphCutInput input = fandisk.input();
  const GraphCutParameters dihedral = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  std::vector<std::uint8_t> shortTruth(fandisk.truth.begin(), fandisk.truth.end() - 1);
  EXPECT_NE(
    sweepGraphCutRoc(input, dihedral, shortTruth).error.find("ground truth"), std::string::npos);
  EXPECT_NE(fandisk.sweep(input, GraphCutDataTerm::Dihedral, 1).error.find("at least 2"),
    std::string::npos);
  EXPECT_NE(fandisk.sweep(input, GraphCutDataTerm::Dihedral, 4, false, 0.0).error.find("FPR"),
    std::string::npos);
  // The SVM term without decision values: the solver's own check.
  const GraphCutSweepRoc svm = fandisk.sweep(input, GraphCutDataTerm::SVM, 4);
  EXPECT_NE(svm.error.find("decision value"), std::string::npos);
  EXPECT_TRUE(svm.curve.fpr.empty());
}

TEST(BiasesBeyond, HandMadeDecisionVectors)
{
  // The paper's range [-2, 1] labels (through the data term's sign of
  // d + bias) the edges with d in (-1, 2]; beyond: d <= -1 and d > 2.
  const std::vector<double> d = { 0.5, -5, 3, -1.5, 2, -4, 1, -1, 2.5, -3, 0, -2 };
  // 6 below (-1, -1.5, -2, -3, -4, -5 from the nearest to the range), 2 above
  // (2.5, 3): of 4 values, 4 * 2 / 8 = 1 above (the nearest, 2.5) and 3 below
  // at the geometric ranks 0, round(6^0.5) - 1 = 1 and 5.
  EXPECT_EQ(biasesBeyond(d, -2.0, 1.0, 4),
    (std::vector<double>{ -2.5 + 1e-9, 1.0 + 1e-9, 1.5 + 1e-9, 5.0 + 1e-9 }));
  // Of 8: 8 * 2 / 8 = 2 above, 6 below: every value beyond the range.
  EXPECT_EQ(
    biasesBeyond(d, -2.0, 1.0, 8), (std::vector<double>{ -3.0 + 1e-9, -2.5 + 1e-9, 1.0 + 1e-9,
                                     1.5 + 1e-9, 2.0 + 1e-9, 3.0 + 1e-9, 4.0 + 1e-9, 5.0 + 1e-9 }));
  // More than there are values: each value once.
  EXPECT_EQ(biasesBeyond(d, -2.0, 1.0, 50), biasesBeyond(d, -2.0, 1.0, 8));

  // Empty cases.
  EXPECT_TRUE(biasesBeyond({}, -2.0, 1.0, 10).empty());
  EXPECT_TRUE(biasesBeyond(d, -2.0, 1.0, 0).empty());
  EXPECT_TRUE(biasesBeyond({ -0.99, 0.0, 1.5, 2.0 }, -2.0, 1.0, 10).empty());
  // One side only: every value goes to it; repeated decisions give one bias.
  EXPECT_EQ(biasesBeyond({ -3, 0, -1.5, -2 }, -2.0, 1.0, 5),
    (std::vector<double>{ 1.5 + 1e-9, 2.0 + 1e-9, 3.0 + 1e-9 }));
  EXPECT_EQ(
    biasesBeyond({ 4, 0, 2.5 }, -2.0, 1.0, 3), (std::vector<double>{ -4.0 + 1e-9, -2.5 + 1e-9 }));
  EXPECT_EQ(biasesBeyond({ -3, -3, -3, 0 }, -2.0, 1.0, 3), (std::vector<double>{ 3.0 + 1e-9 }));
  // One value and both sides: below comes first, its value nearest the range.
  EXPECT_EQ(biasesBeyond(d, -2.0, 1.0, 1), (std::vector<double>{ 1.0 + 1e-9 }));

  // Counts on a large vector, whatever its order: 300 below, 100 above,
  // 100 values shared 75 / 25, sorted, both ends of each side included.
  std::vector<double> many;
  for (int k = 0; k < 300; ++k)
  {
    many.push_back(-1.0 - 0.01 * k);
  }
  for (int k = 0; k < 100; ++k)
  {
    many.push_back(2.01 + 0.01 * k);
  }
  for (int k = 0; k < 500; ++k)
  {
    many.push_back(-0.9 + 0.0058 * k); // inside (-1, 2]
  }
  std::mt19937 random(3);
  std::shuffle(many.begin(), many.end(), random);
  const std::vector<double> b = biasesBeyond(many, -2.0, 1.0, 100);
  ASSERT_EQ(b.size(), 100u);
  EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
  EXPECT_EQ(std::adjacent_find(b.begin(), b.end()), b.end());
  EXPECT_EQ(std::count_if(b.begin(), b.end(), [](double v) { return v < -2.0; }), 25);
  EXPECT_EQ(std::count_if(b.begin(), b.end(), [](double v) { return v > 1.0; }), 75);
  EXPECT_EQ(b.front(), -(2.01 + 0.01 * 99) + 1e-9);
  EXPECT_EQ(b.back(), -(-1.0 - 0.01 * 299) + 1e-9);
  // Geometric ranks: the 10 decision values nearest -1 each get a bias (the
  // low-FPR end of the curve), the far end is sparse.
  for (int k = 0; k < 10; ++k)
  {
    EXPECT_NE(std::find_if(b.begin(), b.end(),
                [k](double v) { return std::abs(v - (1.0 + 0.01 * k + 1e-9)) < 1e-12; }),
      b.end())
      << k;
  }
  EXPECT_LT(std::count_if(b.begin(), b.end(), [](double v) { return v > 3.0; }), 20);
  for (double v : b)
  {
    // Each one is -d + 1e-9 for a decision value of the input.
    EXPECT_NE(std::find_if(many.begin(), many.end(),
                [v](double x) { return std::abs(-x + 1e-9 - v) < 1e-12; }),
      many.end())
      << v;
  }
}
