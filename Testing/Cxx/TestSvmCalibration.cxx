// SPDX-License-Identifier: BSD-3-Clause
// Bias calibration of the trained SVM (fl::bestF1Bias, SvmTrainingParameters::
// calibrateBias, docs/svm.md step 6).
#include "flROC.h"
#include "flSvmModel.h"
#include "flSvmTraining.h"
#include "flTestMeshes.h"

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <random>
#include <sstream>

using namespace fl;

namespace
{
constexpr std::size_t Features = 3;

/// Overlapping classes: feature edges have x0 in [0.35, 1], normal ones in
/// [0, 0.65]; one feature edge in five. With the paper's 9-to-1 class weight
/// the SVM's boundary moves into the normal class (too many features).
struct Problem
{
  std::vector<double> features;
  std::vector<std::uint8_t> labels;
};

Problem overlapping(std::size_t n, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Problem p;
  for (std::size_t k = 0; k < n; ++k)
  {
    const bool feature = u(random) < 0.2;
    const double x0 = feature ? 0.35 + 0.65 * u(random) : 0.65 * u(random);
    p.features.push_back(x0);
    p.features.push_back(0.5 * x0 + 0.5 * u(random));
    p.features.push_back(u(random));
    p.labels.push_back(feature ? 1 : 0);
  }
  return p;
}

/// A one-point grid on every sample, 3 folds: a fraction of a second.
SvmTrainingParameters smallTraining()
{
  SvmTrainingParameters params;
  params.folds = 3;
  params.log2C = { 0.0, 0.0, 1.0 };
  params.log2Gamma = { 0.0, 0.0, 1.0 };
  params.searchSamples = 0;
  params.trainingSamples = 0;
  params.threads = 2;
  return params;
}

SvmTrainingResult train(bool calibrate)
{
  SvmTrainingParameters params = smallTraining();
  params.calibrateBias = calibrate;
  SvmSampleSet set;
  set.featureCount = Features;
  std::string error;
  for (unsigned m = 0; m < 3; ++m)
  {
    const Problem p = overlapping(400, 10 + m);
    EXPECT_TRUE(
      addMeshSamples(set, p.features, p.labels, static_cast<std::int32_t>(m), params, error))
      << error;
  }
  SvmTrainingResult result;
  EXPECT_TRUE(trainSvm(set, { "x0", "x1", "noise" }, 1, params, result, error)) << error;
  return result;
}

double f1AtZero(const std::vector<double>& d, const std::vector<std::uint8_t>& labels)
{
  std::vector<std::uint8_t> predicted(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
  {
    predicted[i] = d[i] > 0.0 ? 1 : 0;
  }
  return scoreLabels(predicted, labels).f1;
}
} // namespace

TEST(SvmCalibration, BestF1BiasByHand)
{
  // Top k labelled: F1 0.5, 0.8, 0.667, 0.857 (k = 4), 0.75: the threshold
  // falls between 0 and -1, b = 0.5.
  EXPECT_DOUBLE_EQ(bestF1Bias({ 3, 2, 1, 0, -1 }, { 1, 1, 0, 1, 0 }), 0.5);
  // Order of the input does not matter.
  EXPECT_DOUBLE_EQ(bestF1Bias({ 0, -1, 3, 1, 2 }, { 1, 0, 1, 0, 1 }), 0.5);
  // Tied values are one threshold: {1, 1} together (F1 2/3) beats all three.
  EXPECT_DOUBLE_EQ(bestF1Bias({ 1, 1, 0 }, { 1, 0, 0 }), -0.5);
  // Far from 0: clamped to [-3, 3].
  EXPECT_DOUBLE_EQ(bestF1Bias({ 20, 19, 10, 9 }, { 1, 1, 0, 0 }), -3.0);
  EXPECT_DOUBLE_EQ(bestF1Bias({ -9, -10, -19, -20 }, { 1, 1, 0, 0 }), 3.0);
  // One class only, or none: 0.
  EXPECT_DOUBLE_EQ(bestF1Bias({ 0.5, 0.25 }, { 1, 1 }), 0.0);
  EXPECT_DOUBLE_EQ(bestF1Bias({}, {}), 0.0);
  EXPECT_DOUBLE_EQ(bestF1Bias({ 0.2, -0.4 }, { 0, 0 }), 0.0);
}

TEST(SvmCalibration, WeightedBestF1BiasCountsEachValueItsWeight)
{
  // Weight 3 on the normal value 1 is the same as three copies of it.
  const std::vector<double> d = { 3, 2, 1, 0, -1 };
  const std::vector<std::uint8_t> l = { 1, 1, 0, 1, 0 };
  EXPECT_DOUBLE_EQ(bestF1Bias(d, l, { 1, 1, 3, 1, 1 }),
    bestF1Bias({ 3, 2, 1, 1, 1, 0, -1 }, { 1, 1, 0, 0, 0, 1, 0 }));
  // There the cut moves above the heavy normal value: b = -1.5.
  EXPECT_DOUBLE_EQ(bestF1Bias(d, l, { 1, 1, 3, 1, 1 }), -1.5);
  // Equal weights: the unweighted answer.
  EXPECT_DOUBLE_EQ(bestF1Bias(d, l, { 2, 2, 2, 2, 2 }), bestF1Bias(d, l));
}

TEST(SvmCalibration, SampleWeightsKeepEachMeshsClassRatio)
{
  // A clean mesh: 900 identical flat normal edges, 100 distinct ones, 50
  // feature edges. Duplicate removal leaves 101 normal samples of 151, a
  // feature share of 1/3 instead of 1/21; the weights give back 1/21, and
  // the samples of each mesh weigh 1 together.
  SvmTrainingParameters params;
  params.samplesPerMesh = 0;
  SvmSampleSet set;
  set.featureCount = 1;
  std::vector<double> f;
  std::vector<std::uint8_t> l;
  for (int k = 0; k < 1050; ++k)
  {
    f.push_back(k < 900 ? 0.0 : k < 1000 ? 0.001 * k : 10.0 + k);
    l.push_back(k < 1000 ? 0 : 1);
  }
  std::string error;
  ASSERT_TRUE(addMeshSamples(set, f, l, 0, params, error)) << error;
  // A second mesh, subsampled: 600 of its 2000 edges, a tenth feature edges.
  params.samplesPerMesh = 600;
  std::vector<double> g;
  std::vector<std::uint8_t> m;
  for (int k = 0; k < 2000; ++k)
  {
    g.push_back(0.5 * k);
    m.push_back(k % 10 == 0 ? 1 : 0);
  }
  ASSERT_TRUE(addMeshSamples(set, g, m, 1, params, error)) << error;
  ASSERT_EQ(set.weights.size(), set.size());
  EXPECT_EQ(set.size(), 151u + 600u);
  std::array<double, 2> total{ 0, 0 }, feature{ 0, 0 };
  for (std::size_t i = 0; i < set.size(); ++i)
  {
    total[set.groups[i]] += set.weights[i];
    feature[set.groups[i]] += set.labels[i] ? set.weights[i] : 0.0;
  }
  EXPECT_NEAR(total[0], 1.0, 1e-12);
  EXPECT_NEAR(total[1], 1.0, 1e-12);
  EXPECT_NEAR(feature[0], 50.0 / 1050.0, 1e-12);
  EXPECT_NEAR(feature[1], 0.1, 1e-12);
}

TEST(SvmCalibration, ShiftsTheDecisionFunctionByTheCalibratedBias)
{
  const SvmTrainingResult plain = train(false);
  const SvmTrainingResult calibrated = train(true);
  EXPECT_EQ(plain.model.summary().calibratedBias, 0.0);
  const double b = calibrated.model.summary().calibratedBias;
  // The class weight 9 labels too many normal edges: the best F1 is higher up.
  EXPECT_LT(b, -0.05);
  EXPECT_GE(b, -3.0);
  // Same seed, same fit: the two models differ by b exactly, with d + b.
  const Problem test = overlapping(2000, 99);
  const std::vector<double> d0 = plain.model.decisions(test.features);
  const std::vector<double> d1 = calibrated.model.decisions(test.features);
  ASSERT_EQ(d0.size(), d1.size());
  for (std::size_t i = 0; i < d0.size(); ++i)
  {
    ASSERT_NEAR(d1[i], d0[i] + b, 1e-9) << i;
  }
  // On unseen samples the calibrated default operating point is better.
  const double f1Plain = f1AtZero(d0, test.labels);
  const double f1Calibrated = f1AtZero(d1, test.labels);
  EXPECT_GT(f1Calibrated, f1Plain + 0.01) << f1Plain << " -> " << f1Calibrated;
}

TEST(SvmCalibration, ModelFileKeepsTheBiasAndOldFilesReadAsZero)
{
  const SvmTrainingResult calibrated = train(true);
  std::ostringstream text;
  calibrated.model.write(text);
  const std::string written = text.str();
  ASSERT_NE(written.find("\ncalibrated_bias = "), std::string::npos);
  const std::string path = test::tempFile("svm-calibrated.model");
  {
    std::ofstream out(path, std::ios::binary);
    out << written;
  }
  SvmModel loaded;
  std::string error;
  ASSERT_TRUE(SvmModel::load(path, loaded, error)) << error;
  EXPECT_DOUBLE_EQ(loaded.summary().calibratedBias, calibrated.model.summary().calibratedBias);
  const Problem test = overlapping(50, 5);
  EXPECT_EQ(loaded.decisions(test.features), calibrated.model.decisions(test.features));

  // A file written before calibration existed has no key: it reads as 0.
  const std::size_t at = written.find("\ncalibrated_bias = ");
  const std::string old =
    written.substr(0, at + 1) + written.substr(written.find('\n', at + 1) + 1);
  {
    std::ofstream out(path, std::ios::binary);
    out << old;
  }
  SvmModel legacy;
  ASSERT_TRUE(SvmModel::load(path, legacy, error)) << error;
  EXPECT_EQ(legacy.summary().calibratedBias, 0.0);
  // And a bad value is refused with the key's name.
  {
    std::ofstream out(path, std::ios::binary);
    out << written.substr(0, at + 1) + "calibrated_bias = nope" +
             written.substr(written.find('\n', at + 1));
  }
  SvmModel bad;
  EXPECT_FALSE(SvmModel::load(path, bad, error));
  EXPECT_NE(error.find("calibrated_bias"), std::string::npos) << error;
}

TEST(SvmCalibration, ContextBinsByHand)
{
  // Two meshes of context 0 and 5: in the first the feature edges sit above
  // 0.5, in the second above -0.5; each bin gets its own best-F1 bias.
  std::vector<double> d, contexts;
  std::vector<std::uint8_t> labels;
  for (int k = 0; k < 40; ++k)
  {
    const bool feature = k % 4 == 0;
    d.push_back(feature ? 0.6 + 0.01 * k : 0.4 - 0.01 * k);
    labels.push_back(feature);
    contexts.push_back(0.0);
    d.push_back(feature ? -0.4 + 0.01 * k : -0.6 - 0.01 * k);
    labels.push_back(feature);
    contexts.push_back(5.0);
  }
  const double global = bestF1Bias(d, labels);
  const ContextCalibration c = calibrateByContext(d, labels, contexts, global, 5);
  ASSERT_EQ(c.knots.size(), 2u);
  EXPECT_DOUBLE_EQ(c.knots[0], 0.0);
  EXPECT_DOUBLE_EQ(c.knots[1], 5.0);
  std::vector<double> d0, d5;
  std::vector<std::uint8_t> l0, l5;
  for (std::size_t i = 0; i < d.size(); ++i)
  {
    (contexts[i] == 0.0 ? d0 : d5).push_back(d[i]);
    (contexts[i] == 0.0 ? l0 : l5).push_back(labels[i]);
  }
  EXPECT_DOUBLE_EQ(c.biases[0], bestF1Bias(d0, l0) - global);
  EXPECT_DOUBLE_EQ(c.biases[1], bestF1Bias(d5, l5) - global);
  // The threshold of the first mesh lies between 0.4 and 0.6, of the second
  // between -0.6 and -0.4: d + global + bias separates both.
  EXPECT_NEAR(global + c.biases[0], -0.5, 0.1);
  EXPECT_NEAR(global + c.biases[1], 0.5, 0.1);
  // Not enough positives for two bins, or one context value: no context term.
  EXPECT_TRUE(calibrateByContext(d, labels, contexts, global, 15).knots.empty());
  EXPECT_TRUE(
    calibrateByContext(d, labels, std::vector<double>(d.size(), 1.0), global, 5).knots.empty());
}

TEST(SvmCalibration, ContextTermInTheModelAndItsFile)
{
  // The third feature as the context: a model with the context term gives
  // the plain calibrated decisions plus the interpolated bias, and its file
  // keeps it.
  SvmTrainingParameters params = smallTraining();
  SvmSampleSet set;
  set.featureCount = Features;
  std::string error;
  for (unsigned m = 0; m < 6; ++m)
  {
    Problem p = overlapping(400, 20 + m);
    for (std::size_t r = 0; r < p.labels.size(); ++r)
    {
      p.features[r * Features + 2] = static_cast<double>(m); // one value per mesh
    }
    ASSERT_TRUE(
      addMeshSamples(set, p.features, p.labels, static_cast<std::int32_t>(m), params, error));
  }
  SvmTrainingResult plain, context;
  params.contextFeature = "";
  ASSERT_TRUE(trainSvm(set, { "x0", "x1", "mesh" }, 1, params, plain, error)) << error;
  params.contextFeature = "mesh";
  ASSERT_TRUE(trainSvm(set, { "x0", "x1", "mesh" }, 1, params, context, error)) << error;
  const SvmTrainingSummary& s = context.model.summary();
  EXPECT_TRUE(plain.model.summary().contextFeature.empty());
  ASSERT_EQ(s.contextFeature, "mesh");
  ASSERT_GE(s.contextKnots.size(), 2u);
  EXPECT_EQ(s.contextKnots.size(), s.contextBiases.size());
  // Linear between knots, constant beyond.
  const double middle = 0.5 * (s.contextKnots[0] + s.contextKnots[1]);
  EXPECT_NEAR(
    context.model.contextBias(middle), 0.5 * (s.contextBiases[0] + s.contextBiases[1]), 1e-12);
  EXPECT_DOUBLE_EQ(context.model.contextBias(-100.0), s.contextBiases.front());
  EXPECT_DOUBLE_EQ(context.model.contextBias(100.0), s.contextBiases.back());
  Problem test = overlapping(300, 7);
  for (std::size_t r = 0; r < test.labels.size(); ++r)
  {
    test.features[r * Features + 2] = static_cast<double>(r % 7) * 0.8;
  }
  const std::vector<double> d0 = plain.model.decisions(test.features);
  const std::vector<double> d1 = context.model.decisions(test.features);
  for (std::size_t r = 0; r < d0.size(); ++r)
  {
    ASSERT_NEAR(d1[r], d0[r] + context.model.contextBias(test.features[r * Features + 2]), 1e-9);
    // One row at a time is the portable kernel, a batch the AVX2 one.
    ASSERT_NEAR(
      d1[r], context.model.decision(&test.features[r * Features]), VectorisedKernelTolerance);
  }
  std::ostringstream text;
  context.model.write(text);
  const std::string written = text.str();
  ASSERT_NE(written.find("\ncontext_feature = mesh\n"), std::string::npos);
  std::istringstream in(written);
  SvmModel loaded;
  ASSERT_TRUE(SvmModel::read(in, "context.model", loaded, error)) << error;
  EXPECT_EQ(loaded.decisions(test.features), d1);
  // Corrupt context keys are refused with a message.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
         { "context_feature = mesh", "context_feature = nothing" },
         { "context_knots = ", "context_knots = x " },
         { "context_biases = ", "context_biases = 1 " } })
  {
    std::string bad = written;
    bad.replace(bad.find(from), from.size(), to);
    std::istringstream badIn(bad);
    SvmModel refused;
    EXPECT_FALSE(SvmModel::read(badIn, "bad.model", refused, error)) << to;
    EXPECT_NE(error.find("context"), std::string::npos) << error;
  }
}
