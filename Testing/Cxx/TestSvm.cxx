// SPDX-License-Identifier: BSD-3-Clause
// The SVM edge classifier: model file, training, sign convention, scaling,
// the classifier and trainer filters.
#include "flEdgeFeatures.h"
#include "flParallel.h"
#include "flROC.h"
#include "flSvmModel.h"
#include "flSvmTraining.h"
#include "flTestMeshes.h"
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

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace fl;

namespace
{
constexpr std::size_t Features = 4;

std::vector<std::string> featureNames(std::size_t n = Features)
{
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i)
  {
    names.push_back("feature " + std::to_string(i + 1));
  }
  return names;
}

/// A labelled problem: feature edges have x0 in [0.6, 1] (separable with a
/// margin from the normal ones in [0, 0.4]), x1 correlates, x2 is noise and
/// x3 = offset + scale * x0 (a feature far from [-1, 1]). The first sample
/// is a feature edge when featureFirst, a normal one otherwise.
struct Problem
{
  std::vector<double> features;
  std::vector<std::uint8_t> labels;
};

Problem makeProblem(std::size_t n, unsigned seed, bool featureFirst = true, double offset = 0.0,
  double scale = 1.0, double positiveRate = 0.25)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Problem p;
  for (std::size_t k = 0; k < n; ++k)
  {
    bool feature = u(random) < positiveRate;
    if (k == 0)
    {
      feature = featureFirst;
    }
    const double x0 = feature ? 0.6 + 0.4 * u(random) : 0.4 * u(random);
    p.features.push_back(x0);
    p.features.push_back(0.5 * x0 + 0.3 * u(random));
    p.features.push_back(u(random));
    p.features.push_back(offset + scale * x0);
    p.labels.push_back(feature ? 1 : 0);
  }
  return p;
}

SvmTrainingParameters smallParameters()
{
  SvmTrainingParameters p;
  p.folds = 3;
  p.log2C = { 0.0, 2.0, 2.0 };
  p.log2Gamma = { -2.0, 0.0, 2.0 };
  p.samplesPerMesh = 5000;
  p.searchSamples = 0;
  p.trainingSamples = 0;
  p.threads = 2;
  return p;
}

SvmSampleSet sampleSet(const std::vector<Problem>& meshes, const SvmTrainingParameters& params)
{
  SvmSampleSet set;
  set.featureCount = Features;
  std::string error;
  for (std::size_t m = 0; m < meshes.size(); ++m)
  {
    EXPECT_TRUE(addMeshSamples(
      set, meshes[m].features, meshes[m].labels, static_cast<std::int32_t>(m), params, error))
      << error;
  }
  return set;
}

SvmTrainingResult train(const std::vector<Problem>& meshes,
  const SvmTrainingParameters& params = smallParameters(), int version = 3)
{
  SvmTrainingResult result;
  std::string error;
  EXPECT_TRUE(trainSvm(sampleSet(meshes, params), featureNames(), version, params, result, error))
    << error;
  return result;
}

double aucOf(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels)
{
  return rocArea(computeRoc(scores, labels), 1.0);
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string loadError(const std::string& text)
{
  const std::string path = test::tempFile("svm-corrupt.model");
  writeText(path, text);
  SvmModel model;
  std::string error;
  EXPECT_FALSE(SvmModel::load(path, model, error)) << "loaded:\n" << text.substr(0, 400);
  return error;
}

/// The model file with one line replaced (by the first line starting with prefix).
std::string replaceLine(const std::string& text, const std::string& prefix, const std::string& line)
{
  const std::size_t at = text.find("\n" + prefix);
  EXPECT_NE(at, std::string::npos) << prefix;
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + line + text.substr(end);
}

const SvmTrainingResult& sharedModel()
{
  static const SvmTrainingResult result = train({ makeProblem(150, 1), makeProblem(150, 2) });
  return result;
}
} // namespace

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

/// The same decision function with libsvm's other label order (as older
/// libsvm versions and other tools write it): labels swapped, signs flipped.
SvmModel withSwappedLabels(const SvmModel& model)
{
  SvmDecisionFunction f = model.function();
  std::swap(f.labels[0], f.labels[1]);
  std::swap(f.classSupportVectors[0], f.classSupportVectors[1]);
  for (double& c : f.coefficients)
  {
    c = -c;
  }
  f.rho = -f.rho;
  return SvmModel(model.featureNames(), model.featureVersion(), model.scaling(), f,
    model.parameters(), model.summary());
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

TEST(SvmModel, SaveLoadRoundTripGivesSameDecisions)
{
  const SvmModel& model = sharedModel().model;
  const std::string path = test::tempFile("svm-roundtrip.model");
  std::string error;
  ASSERT_TRUE(model.save(path, error)) << error;
  SvmModel loaded;
  ASSERT_TRUE(SvmModel::load(path, loaded, error)) << error;
  EXPECT_EQ(loaded.featureNames(), model.featureNames());
  EXPECT_EQ(loaded.featureVersion(), 3);
  EXPECT_EQ(loaded.scaling().minimum, model.scaling().minimum);
  EXPECT_EQ(loaded.scaling().maximum, model.scaling().maximum);
  EXPECT_EQ(loaded.function().coefficients, model.function().coefficients);
  EXPECT_EQ(loaded.function().supportVectors, model.function().supportVectors);
  EXPECT_EQ(loaded.summary().C, model.summary().C);
  EXPECT_EQ(loaded.summary().crossValidatedAuc, model.summary().crossValidatedAuc);
  EXPECT_EQ(loaded.parameters().folds, 3);
  EXPECT_EQ(loaded.parameters().log2Gamma, model.parameters().log2Gamma);
  const Problem test = makeProblem(300, 42);
  EXPECT_EQ(loaded.decisions(test.features), model.decisions(test.features));
  // Writing the loaded model gives the same file.
  std::ostringstream a, b;
  model.write(a);
  loaded.write(b);
  EXPECT_EQ(a.str(), b.str());
}

TEST(SvmModel, LibsvmSectionIsLibsvmsFormatAndDecisionsAgree)
{
  // The [libsvm] section loads in libsvm itself, and svm_predict_values,
  // signed by the model's first label, is d(e): for both label orders.
  const SvmModel swapped = withSwappedLabels(sharedModel().model);
  for (const SvmModel* model : { &sharedModel().model, &swapped })
  {
    std::ostringstream text;
    model->write(text);
    const std::string all = text.str();
    const std::size_t begin = all.find("[libsvm]\n") + 9;
    const std::size_t end = all.find("[end]\n");
    const std::string path = test::tempFile("svm-libsvm-part.model");
    writeText(path, all.substr(begin, end - begin));
    svm_model* libsvm = svm_load_model(path.c_str());
    ASSERT_NE(libsvm, nullptr);
    int labels[2];
    svm_get_labels(libsvm, labels);
    EXPECT_EQ(labels[0], model->function().labels[0]);
    const double sign = labels[0] == SvmModel::FeatureLabel ? 1.0 : -1.0;
    const Problem test = makeProblem(200, 43);
    const std::vector<double> batch = model->decisions(test.features);
    for (std::size_t k = 0; k < test.labels.size(); ++k)
    {
      std::vector<svm_node> x;
      for (std::size_t i = 0; i < Features; ++i)
      {
        x.push_back(
          { static_cast<int>(i + 1), model->scaling().apply(i, test.features[k * Features + i]) });
      }
      x.push_back({ -1, 0.0 });
      double value = 0.0;
      svm_predict_values(libsvm, x.data(), &value);
      EXPECT_NEAR(sign * value, model->decision(&test.features[k * Features]), 1e-12);
      EXPECT_NEAR(sign * value, batch[k], 1e-9);
    }
    svm_free_and_destroy_model(&libsvm);
  }
}

TEST(SvmModel, BatchDecisionsIdenticalForOneAndTwoThreads)
{
  const SvmModel& model = sharedModel().model;
  const Problem test = makeProblem(1000, 44); // not a multiple of the 64-row blocks
  fl::initializeParallel(1);
  const std::vector<double> one = model.decisions(test.features);
  fl::initializeParallel(fl::test::parallelThreads());
  const std::vector<double> two = model.decisions(test.features);
  fl::initializeParallel(0);
  EXPECT_EQ(one, two);
  std::vector<double> sequential(test.labels.size());
  model.decisionsSequential(test.features.data(), test.labels.size(), sequential.data());
  EXPECT_EQ(one, sequential);
}

TEST(SvmModel, BadFilesGiveClearErrors)
{
  const SvmModel& model = sharedModel().model;
  std::ostringstream out;
  model.write(out);
  const std::string good = out.str();
  SvmModel loaded;
  std::string error;

  EXPECT_FALSE(SvmModel::load(test::tempFile("no-such.model"), loaded, error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;

  EXPECT_NE(loadError("").find("empty file"), std::string::npos);
  EXPECT_NE(loadError("hello\n").find("expected 'key = value'"), std::string::npos);
  EXPECT_NE(loadError("svm_type c_svc\n").find("expected 'key = value'"), std::string::npos);

  // Truncated anywhere: in the header, the scaling, libsvm's header, the SVs.
  for (const char* cut : { "\nC = ", "\n2 ", "\ntotal_sv", "\nSV\n" })
  {
    const std::string text = good.substr(0, good.find(cut) + 1);
    error = loadError(text);
    EXPECT_TRUE(error.find("truncated") != std::string::npos ||
                error.find("lacks the key") != std::string::npos)
      << cut << ": " << error;
  }
  const std::string noEnd = good.substr(0, good.find("[end]"));
  EXPECT_NE(loadError(noEnd).find("is truncated"), std::string::npos);
  const std::string halfSv = good.substr(0, good.find("[end]") - 20);
  error = loadError(halfSv);
  EXPECT_TRUE(error.find("bad support vector") != std::string::npos ||
              error.find("is truncated") != std::string::npos)
    << error;

  error = loadError(replaceLine(good, "gamma = ", "gamma = 0.5x"));
  EXPECT_NE(error.find("'gamma = 0.5x': expected a finite number"), std::string::npos) << error;
  error = loadError(replaceLine(good, "cv_auc = ", "cv_auc = nan"));
  EXPECT_NE(error.find("cv_auc"), std::string::npos) << error;
  error = loadError(replaceLine(good, "1 ", "1 abc 1 feature 1"));
  EXPECT_NE(error.find("bad minimum/maximum"), std::string::npos) << error;
  error = loadError(replaceLine(good, "feature_count = ", "feature_count = 5"));
  EXPECT_NE(error.find("the scaling table has 4 lines but feature_count is 5"), std::string::npos)
    << error;
  error = loadError(replaceLine(good, "feature_count = ", "feature_count = 3"));
  EXPECT_NE(error.find("expected '[libsvm]' after 3 scaling lines"), std::string::npos) << error;
  error = loadError(replaceLine(good, "folds = ", "folds = 3\nfolds = 3"));
  EXPECT_NE(error.find("appears twice"), std::string::npos) << error;
  error = loadError(replaceLine(good, "seed = ", "colour = blue"));
  EXPECT_NE(error.find("unknown key 'colour'"), std::string::npos) << error;
  error = loadError(replaceLine(good, "format = ", "format = featurelines-svm-model 2"));
  EXPECT_NE(error.find("format version 2"), std::string::npos) << error;
  error = loadError(replaceLine(good, "kernel_type", "kernel_type linear"));
  EXPECT_NE(error.find("kernel_type must be rbf"), std::string::npos) << error;
  error = loadError(replaceLine(good, "total_sv", "total_sv 3"));
  EXPECT_NE(
    error.find("nr_sv must be two positive counts adding up to total_sv"), std::string::npos)
    << error;
  const std::size_t libsvm = good.find("[libsvm]");
  error =
    loadError(good.substr(0, libsvm) + replaceLine(good.substr(libsvm), "gamma ", "gamma 123"));
  EXPECT_NE(error.find("in the libsvm section"), std::string::npos) << error;
  // A support vector naming feature 9 of 4.
  const std::size_t sv = good.find("\nSV\n") + 4;
  error = loadError(good.substr(0, sv) + "1 9:0.5\n" + good.substr(good.find('\n', sv) + 1));
  EXPECT_NE(error.find("indices 1..4"), std::string::npos) << error;
  // Data after the last support vector.
  error = loadError(replaceLine(good, "[end]", "1 1:0.5\n[end]"));
  EXPECT_NE(error.find("got more data"), std::string::npos) << error;

  // Features that do not fit the model.
  EXPECT_TRUE(model.checkFeatures(featureNames(), 3, error)) << error;
  EXPECT_FALSE(model.checkFeatures(featureNames(5), 3, error));
  EXPECT_NE(error.find("expects 4 features, got 5"), std::string::npos) << error;
  std::vector<std::string> renamed = featureNames();
  renamed[2] = "curvature";
  EXPECT_FALSE(model.checkFeatures(renamed, 3, error));
  EXPECT_NE(
    error.find("feature 3 is 'curvature' but the model expects 'feature 3'"), std::string::npos)
    << error;
  EXPECT_FALSE(model.checkFeatures(featureNames(), 4, error));
  EXPECT_NE(error.find("version 4 but the model was trained on version 3"), std::string::npos)
    << error;
}

TEST(SvmModel, SupportVectorCountsAreNotTrusted)
{
  const SvmModel& model = sharedModel().model;
  std::ostringstream out;
  model.write(out);
  const std::string good = out.str();
  const std::size_t total = model.supportVectorCount();
  // 2e9 support vectors claimed, a few given: it used to allocate
  // 2e9 x 4 doubles (64 GB) before reading the first one.
  std::string huge = replaceLine(good, "total_sv", "total_sv 2000000000");
  huge = replaceLine(huge, "nr_sv", "nr_sv 1 1999999999");
  huge = replaceLine(huge, "support_vectors = ", "support_vectors = 2000000000");
  std::string error = loadError(huge);
  EXPECT_NE(error.find("only " + std::to_string(total) +
                       " support vectors before [end], total_sv is 2000000000"),
    std::string::npos)
    << error;
  // Class counts whose sum overflows (signed overflow, found by UBSan).
  error = loadError(replaceLine(good, "nr_sv", "nr_sv 9223372036854775807 9223372036854775807"));
  EXPECT_NE(
    error.find("nr_sv must be two positive counts adding up to total_sv"), std::string::npos)
    << error;
}

TEST(SvmModel, DefaultModelLookup)
{
  const char* saved = std::getenv("FEATURELINES_MODEL");
  const std::string savedValue = saved ? saved : "";
  const std::string path = test::tempFile("svm-env.model");
  std::string error;
  ASSERT_TRUE(sharedModel().model.save(path, error)) << error;
  setenv("FEATURELINES_MODEL", path.c_str(), 1);
  std::string found;
  EXPECT_TRUE(findDefaultSvmModel(found, error)) << error;
  EXPECT_EQ(found, path);
  setenv("FEATURELINES_MODEL", "/nonexistent/x.model", 1);
  EXPECT_FALSE(findDefaultSvmModel(found, error));
  EXPECT_NE(
    error.find("FEATURELINES_MODEL, '/nonexistent/x.model', does not exist"), std::string::npos)
    << error;
  unsetenv("FEATURELINES_MODEL");
  const std::vector<std::string> candidates = defaultSvmModelCandidates();
  ASSERT_GE(candidates.size(), 2u);
  EXPECT_EQ(candidates.back(), test::dataFile(defaultSvmModelFileName()));
  if (!findDefaultSvmModel(found, error))
  {
    EXPECT_NE(error.find("was not found (looked in:"), std::string::npos) << error;
    EXPECT_NE(error.find(candidates.back()), std::string::npos) << error;
  }
  if (saved)
  {
    setenv("FEATURELINES_MODEL", savedValue.c_str(), 1);
  }
}

namespace
{
constexpr double CreaseDegrees = 40.0;

/// Edge lines of a creased plane with a fake 4-feature EdgeFeatures array
/// (cos dihedral, dihedral / 180 with noise, a constant, noise) and the
/// crease as truth.
vtkSmartPointer<vtkPolyData> fakeFeatureLines(
  unsigned seed, std::vector<std::uint8_t>& truth, std::vector<std::uint8_t>& border)
{
  vtkNew<vtkDihedralAngleThreshold> lines;
  lines->SetInputData(test::toPolyData(test::creasedPlane(12, CreaseDegrees, 0.3, seed)));
  lines->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(lines->GetOutput());
  std::vector<double> angles, types;
  vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", angles);
  vtkEdgeLinesAlgorithm::GetEdgeArray(out, "EdgeType", types);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  vtkNew<vtkDoubleArray> features;
  features->SetName("EdgeFeatures");
  features->SetNumberOfComponents(static_cast<int>(Features));
  features->SetNumberOfTuples(static_cast<vtkIdType>(angles.size()));
  const std::vector<std::string> names = featureNames();
  for (std::size_t i = 0; i < Features; ++i)
  {
    features->SetComponentName(static_cast<vtkIdType>(i), names[i].c_str());
  }
  truth.assign(angles.size(), 0);
  border.assign(angles.size(), 0);
  for (std::size_t e = 0; e < angles.size(); ++e)
  {
    border[e] = types[e] != 0;
    const double a = border[e] ? 180.0 : angles[e];
    truth[e] = !border[e] && angles[e] > CreaseDegrees / 2;
    const double values[Features] = { std::cos(a * M_PI / 180.0), a / 180.0 + 0.01 * u(random), 5.0,
      u(random) };
    features->SetTuple(static_cast<vtkIdType>(e), values);
  }
  out->GetCellData()->AddArray(features);
  vtkNew<vtkIntArray> version;
  version->SetName("EdgeFeaturesVersion");
  version->InsertNextValue(3);
  out->GetFieldData()->AddArray(version);
  return out;
}

void addTruth(vtkPolyData* lines, const std::vector<std::uint8_t>& truth)
{
  vtkEdgeLinesAlgorithm::AddEdgeArray(lines, "GroundTruth", truth);
}
} // namespace

TEST(SvmClassifier, LabelsFakeEdgeFeatures)
{
  // Train through the vtk trainer on three planes, classify a fourth.
  vtkNew<vtkSVMTrainer> trainer;
  std::vector<std::uint8_t> truth, border;
  for (unsigned seed : { 1u, 2u, 3u })
  {
    vtkSmartPointer<vtkPolyData> lines = fakeFeatureLines(seed, truth, border);
    addTruth(lines, truth);
    trainer->AddInputDataObject(lines);
  }
  const std::string path = test::tempFile("svm-trainer.model");
  trainer->SetOutputFileName(path.c_str());
  trainer->SetFolds(3);
  trainer->SetGroupFolds(true);
  trainer->SetLog2CRange(0.0, 2.0, 2.0);
  trainer->SetLog2GammaRange(-2.0, 0.0, 1.0);
  EXPECT_EQ(test::updateAndCaptureError(trainer), "");
  vtkTable* table = trainer->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 6);
  double chosen = 0.0;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    chosen += table->GetValueByName(r, "Chosen").ToDouble();
  }
  EXPECT_EQ(chosen, 1.0);
  EXPECT_DOUBLE_EQ(trainer->GetCrossValidatedAUC(), 1.0);
  EXPECT_GT(trainer->GetNumberOfSupportVectors(), 0);

  vtkSmartPointer<vtkPolyData> unseen = fakeFeatureLines(9, truth, border);
  vtkNew<vtkSVMEdgeClassifier> classifier;
  classifier->SetInputData(unseen);
  classifier->SetModelFileName(path.c_str());
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");
  vtkPolyData* out = classifier->GetOutput();
  std::vector<double> decision, score, label;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "SVMDecision", decision));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureScore", score));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureEdge", label));
  ASSERT_EQ(decision.size(), truth.size());
  EXPECT_EQ(decision, score);
  std::size_t creases = 0;
  for (std::size_t e = 0; e < truth.size(); ++e)
  {
    creases += truth[e];
    if (border[e])
    {
      EXPECT_EQ(label[e], 1.0) << "border edge " << e;
      continue;
    }
    EXPECT_EQ(label[e], truth[e]) << "edge " << e << " d = " << decision[e];
    EXPECT_EQ(decision[e] > 0.0, truth[e] == 1) << "edge " << e;
  }
  EXPECT_GE(creases, 10u);
  // The filter's decisions are the model's.
  SvmModel model;
  std::string error;
  ASSERT_TRUE(SvmModel::load(path, model, error)) << error;
  std::vector<double> features;
  std::vector<std::string> names;
  int version = 0;
  ASSERT_TRUE(vtkSVMEdgeClassifier::ReadEdgeFeatures(unseen, features, names, version, error));
  EXPECT_EQ(model.decisions(features), decision);
  EXPECT_EQ(out->GetFieldData()->GetAbstractArray("Method")->GetVariantValue(0).ToString(), "svm");

  // A bias above every decision leaves only the borders; off, none at all.
  classifier->SetBias(1e9);
  classifier->BordersAreFeaturesOff();
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(classifier->GetOutput(), "FeatureEdge", label));
  EXPECT_EQ(std::count(label.begin(), label.end(), 1.0), 0);
}

TEST(SvmClassifier, ClearErrorsOnBadInput)
{
  std::vector<std::uint8_t> truth, border;
  const std::string path = test::tempFile("svm-classifier-errors.model");
  std::string error;
  ASSERT_TRUE(sharedModel().model.save(path, error)) << error;
  vtkNew<vtkSVMEdgeClassifier> classifier;
  classifier->SetModelFileName(path.c_str());

  // A mesh, not edge lines with features.
  classifier->SetInputData(test::toPolyData(test::box(2)));
  EXPECT_NE(test::updateAndCaptureError(classifier).find("no 'EdgeFeatures' cell array"),
    std::string::npos);

  vtkSmartPointer<vtkPolyData> lines = fakeFeatureLines(1, truth, border);
  classifier->SetInputData(lines);
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");

  // Wrong names, version, component count.
  vtkDataArray* features = lines->GetCellData()->GetArray("EdgeFeatures");
  features->SetComponentName(1, "dihedral");
  lines->Modified();
  EXPECT_NE(test::updateAndCaptureError(classifier)
              .find("feature 2 is 'dihedral' but the model expects 'feature 2'"),
    std::string::npos);
  features->SetComponentName(1, "feature 2");
  lines->GetFieldData()->GetArray("EdgeFeaturesVersion")->SetComponent(0, 0, 2);
  lines->Modified();
  EXPECT_NE(
    test::updateAndCaptureError(classifier).find("the features are version 2"), std::string::npos);
  lines->GetFieldData()->RemoveArray("EdgeFeaturesVersion");
  lines->Modified();
  EXPECT_NE(
    test::updateAndCaptureError(classifier).find("no 'EdgeFeaturesVersion'"), std::string::npos);
  vtkSmartPointer<vtkPolyData> wide = fakeFeatureLines(1, truth, border);
  vtkNew<vtkDoubleArray> five;
  five->SetName("EdgeFeatures");
  five->SetNumberOfComponents(5);
  five->SetNumberOfTuples(wide->GetNumberOfCells());
  five->Fill(0.0);
  for (int c = 0; c < 5; ++c)
  {
    five->SetComponentName(c, ("feature " + std::to_string(c + 1)).c_str());
  }
  wide->GetCellData()->AddArray(five);
  classifier->SetInputData(wide);
  EXPECT_NE(
    test::updateAndCaptureError(classifier).find("expects 4 features, got 5"), std::string::npos);

  // A missing model file, and a missing default model.
  classifier->SetInputData(fakeFeatureLines(1, truth, border));
  classifier->SetModelFileName(test::tempFile("missing.model").c_str());
  EXPECT_NE(test::updateAndCaptureError(classifier).find("does not exist"), std::string::npos);
  const char* saved = std::getenv("FEATURELINES_MODEL");
  const std::string savedValue = saved ? saved : "";
  setenv("FEATURELINES_MODEL", "/nonexistent/default.model", 1);
  classifier->SetModelFileName(nullptr);
  EXPECT_NE(test::updateAndCaptureError(classifier).find("FEATURELINES_MODEL"), std::string::npos);
  if (saved)
  {
    setenv("FEATURELINES_MODEL", savedValue.c_str(), 1);
  }
  else
  {
    unsetenv("FEATURELINES_MODEL");
  }
}

TEST(SvmTrainer, ClearErrorsOnBadInput)
{
  std::vector<std::uint8_t> truth, border;
  vtkNew<vtkSVMTrainer> trainer;
  trainer->AddInputDataObject(fakeFeatureLines(1, truth, border));
  EXPECT_NE(test::updateAndCaptureError(trainer).find("no OutputFileName"), std::string::npos);
  trainer->SetOutputFileName(test::tempFile("svm-never.model").c_str());
  EXPECT_NE(test::updateAndCaptureError(trainer).find("'GroundTruth'"), std::string::npos);
}

namespace
{
std::string readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double printedValue(const std::string& output, const std::string& label)
{
  const std::size_t at = output.find("\n" + label);
  if (at == std::string::npos)
  {
    return NAN;
  }
  return std::strtod(output.c_str() + at + 1 + label.size(), nullptr);
}

/// The number right after the first occurrence of text in output; NaN
/// when there is none.
double numberAfter(const std::string& output, const std::string& text)
{
  const std::size_t at = output.find(text);
  return at == std::string::npos ? NAN : std::strtod(output.c_str() + at + text.size(), nullptr);
}
} // namespace

TEST(SvmCli, TrainDetectAndEvaluate)
{
  // Two Data meshes through a list file (relative paths, a group column),
  // a tiny grid; then the unseen bracket.
  const std::string dir = test::tempFile("svm-cli");
  std::filesystem::create_directories(dir);
  const std::string list = dir + "/training.list";
  {
    std::ofstream out(list);
    out << "# mesh truth group\n"
        << std::filesystem::relative(test::dataFile("chamfer_box.off"), dir).string()
        << " - boxes\n"
        << test::dataFile("roof_box.off") << " " << test::dataFile("roof_box.edges")
        << " boxes # the same group\n";
  }
  const std::string model = dir + "/cli.model";
  const std::string cache = dir + "/cache";
  std::filesystem::remove_all(cache);
  const std::string train = "train --out " + model + " " + list + " --cache " + cache +
                            " --folds 3 --log2c 1:5:4 --log2g -5:-3:2 --threads 2";
  std::string output;
  ASSERT_EQ(test::runCli(train, output), 0) << output;
  EXPECT_NE(output.find("2 meshes (1 groups)"), std::string::npos) << output;
  EXPECT_NE(output.find("0 from the cache"), std::string::npos) << output;
  EXPECT_NE(output.find("<- chosen"), std::string::npos) << output;
  SvmModel loaded;
  std::string error;
  ASSERT_TRUE(SvmModel::load(model, loaded, error)) << error;
  // The Edge Feature Vector's defaults (train --features invariant).
  const fl::EdgeFeatureParameters defaults =
    fl::edgeFeatureSetParameters(fl::EdgeFeatureSet::Invariant);
  EXPECT_EQ(loaded.featureNames(), fl::edgeFeatureNames(defaults));
  EXPECT_EQ(loaded.featureVersion(), fl::EdgeFeatureVersion);
  EXPECT_EQ(loaded.featureCount(), 44u);
  EXPECT_EQ(loaded.summary().meshes, 2u);
  EXPECT_EQ(loaded.parameters().folds, 3);
  EXPECT_NEAR(loaded.summary().crossValidatedAuc, printedValue(output, "CV AUC"), 1e-6);
  EXPECT_GT(loaded.summary().crossValidatedAuc, 0.9);
  // Again from the cache: the same model, byte for byte.
  const std::string first = readText(model);
  ASSERT_EQ(test::runCli(train, output), 0) << output;
  EXPECT_NE(output.find("2 from the cache"), std::string::npos) << output;
  EXPECT_EQ(readText(model), first);
  // Sampling by crease: with 100 samples a mesh, half from the edges of at
  // least 10 degrees (a uniform draw gives about their share of the edges),
  // recorded in the model.
  const std::string creasedModel = dir + "/creased.model";
  const std::string capped = " --samples-per-mesh 100 --folds 3 --log2c 1:1:2 --log2g -3:-3:2";
  ASSERT_EQ(
    test::runCli("train --out " + creasedModel + " " + list + " --cache " + cache + capped, output),
    0)
    << output;
  const double uniformCreased = numberAfter(output, "feature, ");
  ASSERT_EQ(test::runCli("train --out " + creasedModel + " " + list + " --cache " + cache + capped +
                           " --creased-share 0.5",
              output),
    0)
    << output;
  EXPECT_EQ(numberAfter(output, "\nsamples"), 200.0) << output;
  EXPECT_EQ(numberAfter(output, "feature, "), 100.0) << output;
  EXPECT_LT(uniformCreased, 60.0) << output;
  SvmModel creased;
  ASSERT_TRUE(SvmModel::load(creasedModel, creased, error)) << error;
  EXPECT_EQ(creased.parameters().creasedShare, 0.5);
  EXPECT_EQ(creased.parameters().creasedAngle, 10.0);
  EXPECT_EQ(loaded.parameters().creasedShare, 0.0);
  EXPECT_NE(
    test::runCli("train --out " + creasedModel + " " + list + " --creased-share 2", output), 0);
  EXPECT_NE(output.find("--creased-share must lie in [0, 1]"), std::string::npos) << output;

  // The unseen bracket: a model of two boxes ranks its edges far better than
  // chance (0.5) or a flipped sign (1 - AUC); about 0.89 here (the shipped
  // model, trained on the whole data set, does better: docs/svm.md).
  const std::string bracket = test::dataFile("bracket.off");
  const std::string truth = test::dataFile("bracket.edges");
  ASSERT_EQ(test::runCli("evaluate " + bracket + " --truth " + truth + " --method svm --model " +
                           model + " --threads 2",
              output),
    0)
    << output;
  const double auc = printedValue(output, "AUC ");
  EXPECT_GT(auc, 0.85) << output;
  EXPECT_LE(auc, 1.0);
  const std::string lines = dir + "/bracket-svm.vtp";
  ASSERT_EQ(test::runCli("detect " + bracket + " -o " + lines +
                           " --all-edges --method svm --model " + model + " --bias -0.5",
              output),
    0)
    << output;
  std::string ioError;
  vtkSmartPointer<vtkPolyData> written = vtkFeatureLinesIO::ReadMesh(lines, ioError);
  ASSERT_TRUE(written) << ioError;
  std::vector<double> d, label, type;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "SVMDecision", d));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "FeatureEdge", label));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "EdgeType", type));
  std::size_t positives = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    EXPECT_EQ(label[e] != 0.0, d[e] > -0.5 || type[e] != 0.0) << "edge " << e;
    positives += label[e] != 0.0;
  }
  // Between a quarter and twice the bracket's 592 ground-truth edges (236
  // with the calibration weighted by each mesh's class ratio).
  EXPECT_GT(positives, 150u);
  EXPECT_LT(positives, d.size() / 5);
}

TEST(SvmCli, ClearErrors)
{
  const std::string dir = test::tempFile("svm-cli-errors");
  std::filesystem::create_directories(dir);
  std::string output;
  // A mesh without ground truth beside it.
  const std::string lonely = dir + "/lonely.off";
  std::filesystem::copy_file(
    test::dataFile("roof_box.off"), lonely, std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(test::runCli("train --out " + dir + "/x.model " + lonely, output), 1);
  EXPECT_NE(
    output.find("ground truth of '" + lonely + "': '" + dir + "/lonely.edges' does not exist"),
    std::string::npos)
    << output;
  EXPECT_EQ(test::runCli("train " + test::dataFile("roof_box.off"), output), 1);
  EXPECT_NE(output.find("missing --out MODEL"), std::string::npos) << output;
  EXPECT_EQ(
    test::runCli("train --out x.model --log2c 1:2 " + test::dataFile("roof_box.off"), output), 1);
  EXPECT_NE(output.find("--log2c needs MIN:MAX:STEP"), std::string::npos) << output;
  const std::string badList = dir + "/bad.list";
  writeText(badList, "a.off b.edges group extra\n");
  EXPECT_EQ(test::runCli("train --out x.model " + badList, output), 1);
  EXPECT_NE(output.find("line 1: expected 'MESH [TRUTH [GROUP]]'"), std::string::npos) << output;
  // Only normal edges: training refuses.
  EXPECT_EQ(test::runCli("train --out " + dir + "/s.model " + test::dataFile("sphere.off") +
                           " --log2c 1:1:1 --log2g -3:-3:1",
              output),
    1);
  EXPECT_NE(output.find("feature and"), std::string::npos) << output;

  // Models that do not fit or do not parse.
  const std::string mesh = test::dataFile("roof_box.off");
  const std::string small = dir + "/four-features.model";
  std::string error;
  ASSERT_TRUE(sharedModel().model.save(small, error)) << error;
  EXPECT_EQ(
    test::runCli("detect " + mesh + " -o " + dir + "/o.vtp --method svm --model " + small, output),
    1);
  // (no variant of the features fits it: the default 44 are computed)
  EXPECT_NE(output.find("the model expects 4 features, got 44"), std::string::npos) << output;
  const std::string corrupt = dir + "/corrupt.model";
  const std::string text = readText(small);
  writeText(corrupt, text.substr(0, text.size() / 2));
  EXPECT_EQ(test::runCli(
              "detect " + mesh + " -o " + dir + "/o.vtp --method svm --model " + corrupt, output),
    1);
  EXPECT_NE(output.find("featurelines: error: model file '" + corrupt + "'"), std::string::npos)
    << output;
  EXPECT_EQ(test::runCli("detect " + mesh + " -o " + dir + "/o.vtp --method svm --model " + dir +
                           "/none.model",
              output),
    1);
  EXPECT_NE(output.find("does not exist"), std::string::npos) << output;
}

TEST(SvmDefaultModel, FoundAndCreasesArePositive)
{
  // The shipped model, found with no configuration, on a mesh it has not
  // seen (a structured box, not a gmsh mesh): its 12 crease lines have
  // d(e) > 0, the flat faces d(e) < 0.
  const char* saved = std::getenv("FEATURELINES_MODEL");
  ASSERT_EQ(saved, nullptr) << "unset FEATURELINES_MODEL for this test";
  std::string path, error;
  ASSERT_TRUE(findDefaultSvmModel(path, error)) << error;
  SvmModel model;
  ASSERT_TRUE(SvmModel::load(path, model, error)) << error;
  // Trained on the Edge Feature Vector's defaults (the invariant set), so
  // that the plain filter's features fit it, and MatchModel keeps them.
  const fl::EdgeFeatureParameters defaults =
    fl::edgeFeatureSetParameters(fl::EdgeFeatureSet::Invariant);
  EXPECT_EQ(model.featureNames(), fl::edgeFeatureNames(defaults));
  EXPECT_EQ(model.featureVersion(), fl::EdgeFeatureVersion);
  EXPECT_GT(model.summary().crossValidatedAuc, 0.95);
  EXPECT_LE(model.supportVectorCount(), model.parameters().maxSupportVectors);

  vtkNew<vtkEdgeFeatureVector> features;
  vtkNew<vtkEdgeFeatureVector> matched;
  EXPECT_TRUE(matched->MatchModel(nullptr));
  EXPECT_EQ(matched->GetAngleEncoding(), features->GetAngleEncoding());
  EXPECT_EQ(matched->GetMeshContext(), features->GetMeshContext());
  features->SetInputData(test::toPolyData(test::box(12, 3.0, 2.0, 1.0)));
  vtkNew<vtkSVMEdgeClassifier> classifier;
  classifier->SetInputConnection(features->GetOutputPort());
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");
  EXPECT_EQ(classifier->GetUsedModelFile(), path);
  vtkPolyData* out = classifier->GetOutput();
  std::vector<double> d, angle;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "SVMDecision", d));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", angle));
  std::size_t creases = 0, flat = 0, flatNegative = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    if (angle[e] > 80.0)
    {
      ++creases;
      double a[3], b[3];
      out->GetPoint(out->GetCell(static_cast<vtkIdType>(e))->GetPointId(0), a);
      out->GetPoint(out->GetCell(static_cast<vtkIdType>(e))->GetPointId(1), b);
      EXPECT_GT(d[e], 0.0) << "crease edge " << e << " (" << a[0] << ", " << a[1] << ", " << a[2]
                           << ") - (" << b[0] << ", " << b[1] << ", " << b[2] << ")";
    }
    else if (angle[e] < 1.0)
    {
      ++flat;
      flatNegative += d[e] < 0.0;
    }
  }
  EXPECT_EQ(creases, 12u * 12u);
  EXPECT_GT(flat, 1000u);
  // Edges right next to a crease see it at the larger scales; the rest are normal.
  EXPECT_GT(static_cast<double>(flatNegative), 0.95 * flat) << flatNegative << " of " << flat;
}
