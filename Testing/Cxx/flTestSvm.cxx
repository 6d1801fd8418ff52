// SPDX-License-Identifier: BSD-3-Clause
#include "flTestSvm.h"

#include "flROC.h"
#include "flTestMeshes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include <unistd.h>

using namespace fl;

namespace fl::test
{

std::vector<std::string> featureNames(std::size_t n)
{
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i)
  {
    names.push_back("feature " + std::to_string(i + 1));
  }
  return names;
}

Problem makeProblem(
  std::size_t n, unsigned seed, bool featureFirst, double offset, double scale, double positiveRate)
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

SvmTrainingResult train(
  const std::vector<Problem>& meshes, const SvmTrainingParameters& params, int version)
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
  // One file per process: CTest runs the tests that call this in parallel.
  const std::string path =
    test::tempFile("svm-corrupt-" + std::to_string(static_cast<long>(getpid())) + ".model");
  writeText(path, text);
  SvmModel model;
  std::string error;
  EXPECT_FALSE(SvmModel::load(path, model, error)) << "loaded:\n" << text.substr(0, 400);
  std::remove(path.c_str());
  return error;
}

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

} // namespace fl::test
