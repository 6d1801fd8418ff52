// SPDX-License-Identifier: BSD-3-Clause
// SVM training (fl::trainSvm): samples, grid search, final model, sign
// convention and scaling.
#include "flEdgeFeatures.h"
#include "flMath.h"
#include "flParallel.h"
#include "flROC.h"
#include "flSvmModel.h"
#include "flSvmTraining.h"
#include "flTestMeshes.h"
#include "flTestPipelines.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkFeatureLinesIO.h"
#include "vtkSVMEdgeClassifier.h"
#include "vtkSVMTrainer.h"

#include <libsvm/svm.h>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include "flTestSvm.h"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace fl;
using namespace fl::test;

TEST(SvmTraining, SeparatesASeparableSet)
{
  const SvmTrainingResult& result = sharedModel();
  const SvmModel& model = result.model;
  ASSERT_TRUE(model.isValid());
  EXPECT_EQ(result.grid.size(), 4u); // log2 C {0, 2} x log2 gamma {-2, 0}
  EXPECT_DOUBLE_EQ(model.summary().crossValidatedAuc, 1.0);
  EXPECT_DOUBLE_EQ(result.grid[result.chosen].auc, 1.0);
  // Unseen samples of the same problem: perfectly ranked and classified.
  const Problem test = makeProblem(400, 99);
  const std::vector<double> d = model.decisions(test.features);
  EXPECT_DOUBLE_EQ(aucOf(d, test.labels), 1.0);
  for (std::size_t k = 0; k < d.size(); ++k)
  {
    EXPECT_EQ(d[k] > 0.0, test.labels[k] == 1) << "sample " << k << " d = " << d[k];
  }
  EXPECT_GT(model.supportVectorCount(), 0u);
  EXPECT_LT(model.supportVectorCount(), 150u);
}

TEST(SvmTraining, PositiveDecisionIsFeatureWhateverLibsvmLabelOrder)
{
  // libsvm 3.24 puts +1 first for -1/+1 problems whatever comes first in the
  // data; a model with -1 first must give the same d(e).
  const SvmModel& trained = sharedModel().model;
  const SvmModel swapped = withSwappedLabels(trained);
  ASSERT_TRUE(swapped.isValid());
  EXPECT_EQ(trained.function().labels[0] == SvmModel::FeatureLabel,
    swapped.function().labels[0] == SvmModel::NormalLabel);
  const double crease[Features] = { 0.9, 0.5, 0.5, 0.9 };
  const double flat[Features] = { 0.1, 0.1, 0.5, 0.1 };
  for (const SvmModel* model : { &trained, &swapped })
  {
    EXPECT_GT(model->decision(crease), 0.5);
    EXPECT_LT(model->decision(flat), -0.5);
    EXPECT_GT(model->decisions(std::vector<double>(crease, crease + Features))[0], 0.5);
  }
  const Problem test = makeProblem(100, 17);
  const std::vector<double> a = trained.decisions(test.features);
  const std::vector<double> b = swapped.decisions(test.features);
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    EXPECT_NEAR(a[k], b[k], 1e-12);
  }
  // Training data that starts with a normal edge gives a model of the same sign.
  const SvmTrainingResult normalFirst = train({ makeProblem(120, 5, false) });
  EXPECT_GT(normalFirst.model.decision(crease), 0.5);
  EXPECT_LT(normalFirst.model.decision(flat), -0.5);
}

TEST(SvmTraining, ScalingIsStoredAndApplied)
{
  // x3 = 1e6 + 1e4 x0: unscaled, the RBF kernel would see only x3.
  std::vector<Problem> meshes = { makeProblem(200, 7, true, 1e6, 1e4) };
  const SvmTrainingResult result = train(meshes);
  const FeatureScaling& s = result.model.scaling();
  const Problem& p = meshes[0];
  for (std::size_t i = 0; i < Features; ++i)
  {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < p.labels.size(); ++k)
    {
      lo = std::min(lo, p.features[k * Features + i]);
      hi = std::max(hi, p.features[k * Features + i]);
    }
    EXPECT_EQ(s.minimum[i], lo) << "feature " << i;
    EXPECT_EQ(s.maximum[i], hi) << "feature " << i;
  }
  EXPECT_GT(s.minimum[3], 1e6);
  EXPECT_DOUBLE_EQ(s.apply(3, s.minimum[3]), -1.0);
  EXPECT_DOUBLE_EQ(s.apply(3, s.maximum[3]), 1.0);
  // The support vectors live in the scaled space.
  for (double v : result.model.function().supportVectors)
  {
    EXPECT_LE(std::abs(v), 1.0 + 1e-12);
  }
  const Problem test = makeProblem(300, 8, true, 1e6, 1e4);
  EXPECT_DOUBLE_EQ(aucOf(result.model.decisions(test.features), test.labels), 1.0);
  // A constant feature scales to 0.
  FeatureScaling constant = FeatureScaling::fromSamples({ 2.0, 2.0, 2.0 }, 1);
  EXPECT_EQ(constant.apply(0, 2.0), 0.0);
  EXPECT_EQ(constant.apply(0, 7.0), 0.0);
}

TEST(SvmTraining, MeshSamplesDuplicatesCapAndClassRatio)
{
  SvmTrainingParameters params = smallParameters();
  params.samplesPerMesh = 100;
  Problem p = makeProblem(400, 11, true, 0.0, 1.0, 0.2);
  const std::size_t positives = std::count(p.labels.begin(), p.labels.end(), 1);
  // 50 exact copies of sample 0, and a NaN feature.
  for (int k = 0; k < 50; ++k)
  {
    p.features.insert(p.features.end(), p.features.begin(), p.features.begin() + Features);
    p.labels.push_back(p.labels[0]);
  }
  p.features[5 * Features + 2] = std::nan("");
  SvmSampleSet set;
  set.featureCount = Features;
  std::string error;
  ASSERT_TRUE(addMeshSamples(set, p.features, p.labels, 0, params, error)) << error;
  EXPECT_EQ(set.edgesSeen, 450u);
  EXPECT_EQ(set.nonFiniteRemoved, 1u);
  EXPECT_EQ(set.duplicatesRemoved, 50u);
  EXPECT_EQ(set.size(), 100u);
  EXPECT_EQ(set.subsampledAway, 299u);
  // The class ratio of the 399 unique samples is kept.
  const bool fifthPositive = p.labels[5] == 1;
  const double uniquePositives = positives - (fifthPositive ? 1 : 0);
  EXPECT_NEAR(static_cast<double>(set.positives()), 100.0 * uniquePositives / 399.0, 0.51);
  // Deterministic: the same draw again, another draw with another seed.
  SvmSampleSet again;
  again.featureCount = Features;
  ASSERT_TRUE(addMeshSamples(again, p.features, p.labels, 0, params, error));
  EXPECT_EQ(again.features, set.features);
  params.seed = 2;
  SvmSampleSet other;
  other.featureCount = Features;
  ASSERT_TRUE(addMeshSamples(other, p.features, p.labels, 0, params, error));
  EXPECT_NE(other.features, set.features);
  // Sizes that do not fit are an error.
  p.features.pop_back();
  EXPECT_FALSE(addMeshSamples(set, p.features, p.labels, 1, params, error));
  EXPECT_NE(error.find("feature values for"), std::string::npos) << error;
}

TEST(SvmTraining, MeshSamplesByCrease)
{
  // 900 flat edges (dihedral < 10 degrees, 1 % features) and 100 creased
  // ones (60 % features), all distinct.
  SvmTrainingParameters params = smallParameters();
  params.samplesPerMesh = 100;
  Problem p = makeProblem(1000, 12, true, 0.0, 1.0, 0.0);
  std::vector<double> dihedral(1000);
  for (std::size_t e = 0; e < 1000; ++e)
  {
    const bool creased = e % 10 == 0;
    dihedral[e] = creased ? 20.0 + static_cast<double>(e % 70) : static_cast<double>(e % 9);
    p.labels[e] = creased ? (e % 50 < 30 ? 1 : 0) : (e % 100 == 1 ? 1 : 0);
  }
  auto creasedAmong = [&](const SvmSampleSet& set, double& weight)
  {
    std::size_t count = 0;
    weight = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i)
    {
      // Feature 0 of makeProblem's rows is distinct: find the edge by it.
      for (std::size_t e = 0; e < 1000; ++e)
      {
        if (p.features[e * Features] == set.features[i * Features] && dihedral[e] >= 10.0)
        {
          ++count;
          weight += set.weights[i];
          break;
        }
      }
    }
    return count;
  };
  std::string error;
  auto draw = [&](SvmSampleSet& set)
  {
    set.featureCount = Features;
    return addMeshSamples(set, p.features, p.labels, 0, params, error, dihedral);
  };
  SvmSampleSet uniform;
  ASSERT_TRUE(draw(uniform)) << error;
  double weight = 0.0;
  EXPECT_NEAR(static_cast<double>(creasedAmong(uniform, weight)), 10.0, 6.0);

  params.creasedShare = 0.5;
  SvmSampleSet byCrease;
  ASSERT_TRUE(draw(byCrease)) << error;
  ASSERT_EQ(byCrease.size(), 100u);
  EXPECT_EQ(creasedAmong(byCrease, weight), 50u);
  // The weights undo the oversampling: the creased samples stand for the
  // tenth of the edges that they are, the samples for the whole mesh.
  EXPECT_NEAR(weight, 0.1, 1e-12);
  double total = 0.0;
  for (double w : byCrease.weights)
  {
    total += w;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // Creased: 30 of the 50 are features (the stratum's 60 %); flat: 1 %.
  EXPECT_EQ(byCrease.positives(), 30u + 1u);

  // A share larger than the creased edges can fill leaves the rest to the
  // flat ones; the dihedral angles are required.
  params.samplesPerMesh = 400;
  params.creasedShare = 1.0;
  SvmSampleSet all;
  ASSERT_TRUE(draw(all)) << error;
  EXPECT_EQ(all.size(), 400u);
  EXPECT_EQ(creasedAmong(all, weight), 100u);
  EXPECT_FALSE(addMeshSamples(all, p.features, p.labels, 1, params, error));
  EXPECT_NE(error.find("dihedral angle per edge"), std::string::npos) << error;
}

TEST(SvmTraining, RejectsUntrainableSets)
{
  Problem onlyNormal = makeProblem(50, 3, false, 0.0, 1.0, 0.0);
  SvmTrainingResult result;
  std::string error;
  const SvmTrainingParameters params = smallParameters();
  EXPECT_FALSE(
    trainSvm(sampleSet({ onlyNormal }, params), featureNames(), 1, params, result, error));
  EXPECT_NE(error.find("0 feature"), std::string::npos) << error;
  SvmTrainingParameters groups = params;
  groups.groupFolds = true; // 2 meshes, 3 folds
  EXPECT_FALSE(trainSvm(sampleSet({ makeProblem(50, 1), makeProblem(50, 2) }, groups),
    featureNames(), 1, groups, result, error));
  EXPECT_NE(error.find("group folds need"), std::string::npos) << error;
  EXPECT_FALSE(
    trainSvm(sampleSet({ makeProblem(50, 1) }, params), featureNames(3), 1, params, result, error));
  EXPECT_NE(error.find("feature names"), std::string::npos) << error;
}

TEST(SvmTraining, DeterministicAndThreadIndependent)
{
  const std::vector<Problem> meshes = { makeProblem(120, 21), makeProblem(120, 22),
    makeProblem(120, 23) };
  SvmTrainingParameters one = smallParameters();
  one.threads = 1;
  one.groupFolds = true;
  SvmTrainingParameters two = one;
  two.threads = 2;
  const SvmTrainingResult a = train(meshes, one);
  const SvmTrainingResult b = train(meshes, two);
  std::ostringstream ta, tb;
  a.model.write(ta);
  b.model.write(tb);
  EXPECT_EQ(ta.str(), tb.str());
  ASSERT_EQ(a.grid.size(), b.grid.size());
  for (std::size_t i = 0; i < a.grid.size(); ++i)
  {
    EXPECT_EQ(a.grid[i].auc, b.grid[i].auc);
    EXPECT_EQ(a.grid[i].supportVectors, b.grid[i].supportVectors);
  }
}

TEST(SvmTraining, SupportVectorBudgetShrinksTheFinalModel)
{
  // Overlapping classes: many support vectors.
  std::vector<Problem> meshes = { makeProblem(600, 31) };
  for (std::size_t k = 0; k < meshes[0].labels.size(); k += 3)
  {
    meshes[0].labels[k] = 1 - meshes[0].labels[k];
  }
  SvmTrainingParameters params = smallParameters();
  params.log2C = { 0.0, 0.0, 1.0 };
  params.log2Gamma = { 0.0, 0.0, 1.0 };
  params.maxSupportVectors = 0;
  const SvmTrainingResult free = train(meshes, params);
  params.maxSupportVectors = free.model.supportVectorCount() / 2;
  const SvmTrainingResult capped = train(meshes, params);
  EXPECT_GT(capped.finalAttempts, 1);
  EXPECT_LE(capped.model.supportVectorCount(), params.maxSupportVectors);
  EXPECT_LT(capped.model.summary().finalSamples, free.model.summary().finalSamples);
}

TEST(SvmTraining, GridSearchPrefersSmallerModelsAmongNearBest)
{
  const SvmTrainingResult& result = sharedModel();
  const SvmGridPoint& chosen = result.grid[result.chosen];
  for (const SvmGridPoint& p : result.grid)
  {
    if (p.auc >= chosen.auc - smallParameters().aucTolerance)
    {
      EXPECT_GE(p.supportVectors, chosen.supportVectors);
    }
  }
  EXPECT_EQ(gridValues({ -1.0, 11.0, 2.0 }).size(), 7u);
  EXPECT_EQ(gridValues({ -11.0, 1.0, 2.0 }).back(), 1.0);
  EXPECT_TRUE(gridValues({ 1.0, 0.0, 1.0 }).empty());
}
