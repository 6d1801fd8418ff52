// SPDX-License-Identifier: BSD-3-Clause
// Timings of the SVM classifier (figures and commands in docs/benchmarks.md):
// prediction time against the number of support vectors, training on a
// synthetic set of the default model's size, and prediction with a real
// model file.
//
//   BenchmarkSvm predict [EDGES]          random models of 500..6000 SVs on
//                                         EDGES synthetic edges (20000)
//   BenchmarkSvm train [MESHES [EDGES]]   train on MESHES synthetic meshes of
//                                         EDGES edges (18, 20000), then time
//                                         prediction on 20000 edges
//   BenchmarkSvm model MODEL [LINES.vtp]  prediction with MODEL on the
//                                         EdgeFeatures of LINES.vtp (default:
//                                         20000 rows drawn in the model's
//                                         training range), 1 and 2 threads
#include "flBenchmark.h"
#include "flMath.h"
#include "flParallel.h"
#include "flSvmModel.h"
#include "flSvmTraining.h"
#include "vtkFeatureLinesIO.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <sys/resource.h>

using namespace fl;

namespace
{
using fl::bench::cpuSeconds;

constexpr std::size_t Features = 43;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<std::string> names()
{
  std::vector<std::string> n;
  for (std::size_t i = 0; i < Features; ++i)
  {
    n.push_back("f" + std::to_string(i + 1));
  }
  return n;
}

/// Synthetic edges that behave like the paper's features: a latent crease
/// angle (feature edges 10-100 degrees, normal edges near 0, fillet edges
/// a few degrees that grow with the scale), a curvature, a per-mesh noise
/// level; 43 noisy functions of them. About 2.5 % feature edges, classes
/// overlapping on shallow creases and noisy fillets.
struct SyntheticMesh
{
  std::vector<double> features;
  std::vector<std::uint8_t> labels;
};

SyntheticMesh syntheticMesh(std::size_t edges, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const double noise = (seed % 3) * 0.04; // clean, 0.04, 0.08 rad
  SyntheticMesh m;
  m.features.reserve(edges * Features);
  for (std::size_t e = 0; e < edges; ++e)
  {
    const double kind = u(random);
    const bool feature = kind < 0.025;
    const bool fillet = !feature && kind < 0.10;
    const double theta = feature  ? fl::toRadians(10.0 + 90.0 * u(random) * u(random))
                         : fillet ? fl::toRadians(1.0 + 7.0 * u(random))
                                  : 0.02 * std::abs(g(random));
    const double curvature = fillet ? 2.0 + 3.0 * u(random) : 0.3 * u(random);
    double f[Features];
    const double observed = theta + noise * g(random);
    f[0] = std::cos(observed);
    f[1] = std::cos(observed + noise * g(random));
    f[2] = std::cos(observed * (0.8 + 0.2 * u(random)));
    f[3] = 1.0 - 0.5 * observed * observed + 0.02 * g(random);
    for (int s = 0; s < 9; ++s) // tangent-plane angles: fillets grow with the scale
    {
      const double scale = 0.04 + 0.03 * s;
      const double apparent = fillet ? theta * (1.0 + 6.0 * scale * curvature) : theta;
      f[4 + s] = std::cos(apparent + 0.5 * noise * g(random) / (1.0 + s));
    }
    for (int s = 0; s < 5; ++s) // curvatures at 5 radii
    {
      const double radius = 0.01 + 0.04 * s;
      const double kmax =
        curvature + (feature ? theta / (radius * 10.0) : 0.0) + noise * g(random) / radius * 0.1;
      const double kmin = 0.1 * curvature * g(random);
      f[13 + 5 * s] = kmin;
      f[14 + 5 * s] = kmax;
      f[15 + 5 * s] = kmin * kmax;
      f[16 + 5 * s] = 0.5 * (kmin + kmax);
      f[17 + 5 * s] = kmax - kmin;
    }
    for (int s = 0; s < 5; ++s) // saliency
    {
      f[38 + s] = std::abs(f[14 + 5 * s] - curvature) * (0.5 + 0.1 * u(random));
    }
    m.features.insert(m.features.end(), f, f + Features);
    m.labels.push_back(feature ? 1 : 0);
  }
  return m;
}

/// A decision function with random support vectors in [-1, 1].
SvmModel randomModel(std::size_t supportVectors)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SvmDecisionFunction f;
  f.gamma = 1.0 / 32.0;
  f.rho = 0.1;
  f.labels = { 1, -1 };
  f.classSupportVectors = { supportVectors / 2, supportVectors - supportVectors / 2 };
  for (std::size_t s = 0; s < supportVectors; ++s)
  {
    f.coefficients.push_back(s < supportVectors / 2 ? 1.0 : -1.0);
    for (std::size_t i = 0; i < Features; ++i)
    {
      f.supportVectors.push_back(u(random));
    }
  }
  FeatureScaling scaling;
  scaling.minimum.assign(Features, -1.0);
  scaling.maximum.assign(Features, 1.0);
  return SvmModel(names(), 1, scaling, f, SvmTrainingParameters(), SvmTrainingSummary());
}

/// CPU seconds of the fastest run of the last predictSeconds call: on a
/// loaded machine wall time overstates the cost, CPU time much less.
double lastCpuSeconds = 0.0;

double predictSeconds(const SvmModel& model, const std::vector<double>& features, int threads)
{
  fl::initializeParallel(threads);
  double best = 1e9;
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    const double cpuStart = cpuSeconds();
    const Clock::time_point start = Clock::now();
    const std::vector<double> d = model.decisions(features);
    const double wall = seconds(start);
    if (wall < best)
    {
      best = wall;
      lastCpuSeconds = cpuSeconds() - cpuStart;
    }
    if (d.empty())
    {
      std::abort();
    }
  }
  return best;
}

int predict(std::size_t edges)
{
  const SyntheticMesh mesh = syntheticMesh(edges, 77);
  std::printf("prediction on %zu edges x %zu features (best of 3)\n", edges, Features);
  std::printf("wall seconds, CPU seconds of all threads in brackets\n");
  std::printf("%8s %18s %18s\n", "SVs", "1 thread", "2 threads");
  for (std::size_t sv : { 250, 500, 1000, 1500, 2000, 3000, 4000 })
  {
    const SvmModel model = randomModel(sv);
    const double one = predictSeconds(model, mesh.features, 1);
    const double oneCpu = lastCpuSeconds;
    const double two = predictSeconds(model, mesh.features, 2);
    std::printf("%8zu %8.3f (%6.3f) %8.3f (%6.3f)\n", sv, one, oneCpu, two, lastCpuSeconds);
  }
  return 0;
}

int train(std::size_t meshes, std::size_t edges)
{
  SvmTrainingParameters params;
  params.threads = 2;
  SvmSampleSet set;
  set.featureCount = Features;
  std::string error;
  const Clock::time_point start = Clock::now();
  for (std::size_t m = 0; m < meshes; ++m)
  {
    const SyntheticMesh mesh = syntheticMesh(edges, static_cast<unsigned>(m + 1));
    if (!addMeshSamples(
          set, mesh.features, mesh.labels, static_cast<std::int32_t>(m), params, error))
    {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }
  std::printf("samples: %zu from %zu meshes of %zu edges (%zu feature edges), %.2f s\n", set.size(),
    meshes, edges, set.positives(), seconds(start));
  SvmTrainingResult result;
  int lastPercent = -1;
  const bool ok = fl::trainSvm(set, names(), 1, params, result, error,
    [&](double fraction, const std::string& stage)
    {
      const int percent = static_cast<int>(fraction * 100);
      if (percent / 10 != lastPercent / 10)
      {
        std::fprintf(stderr, "%3d%% %s\n", percent, stage.c_str());
        lastPercent = percent;
      }
    });
  if (!ok)
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const SvmTrainingSummary& s = result.model.summary();
  std::printf("grid search: %zu points x %d folds on %zu samples: %.1f s\n", result.grid.size(),
    params.folds, s.searchSamples, result.searchSeconds);
  for (const SvmGridPoint& p : result.grid)
  {
    std::printf("  log2C %5.1f log2gamma %5.1f  AUC %.5f  SVs %7.1f  %6.1f s%s\n", p.log2C,
      p.log2Gamma, p.auc, p.supportVectors, p.seconds,
      &p == &result.grid[result.chosen] ? "  <- chosen" : "");
  }
  std::printf("final model: C %g gamma %g, %zu samples, %zu support vectors, %d attempt(s), "
              "%.1f s\n",
    s.C, s.gamma, s.finalSamples, result.model.supportVectorCount(), result.finalAttempts,
    result.finalSeconds);
  std::printf("cross-validated AUC %.5f\n", s.crossValidatedAuc);
  const SyntheticMesh test = syntheticMesh(20000, 1000);
  std::printf("prediction on 20000 edges: %.3f s (1 thread), %.3f s (2 threads)\n",
    predictSeconds(result.model, test.features, 1), predictSeconds(result.model, test.features, 2));
  const std::vector<double> d = result.model.decisions(test.features);
  std::size_t correct = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    correct += (d[e] > 0.0) == (test.labels[e] == 1);
  }
  std::printf("accuracy on an unseen synthetic mesh: %.4f\n", double(correct) / d.size());
  return 0;
}
int modelTiming(const std::string& path, const std::string& linesFile)
{
  SvmModel model;
  std::string error;
  const Clock::time_point loadStart = Clock::now();
  if (!SvmModel::load(path, model, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const double loadSeconds = seconds(loadStart);
  const std::size_t n = model.featureCount();
  std::vector<double> features;
  std::string source;
  if (!linesFile.empty())
  {
    vtkSmartPointer<vtkPolyData> lines = vtkFeatureLinesIO::ReadMesh(linesFile, error);
    std::vector<std::string> featureNames;
    int version = 0;
    if (!lines ||
        !vtkSVMEdgeClassifier::ReadEdgeFeatures(lines, features, featureNames, version, error) ||
        !model.checkFeatures(featureNames, version, error))
    {
      std::fprintf(stderr, "%s: %s\n", linesFile.c_str(), error.c_str());
      return 1;
    }
    source = linesFile;
  }
  else
  {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const FeatureScaling& s = model.scaling();
    for (std::size_t r = 0; r < 20000; ++r)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        features.push_back(s.minimum[i] + (s.maximum[i] - s.minimum[i]) * u(random));
      }
    }
    source = "20000 rows drawn uniformly in the training range";
  }
  std::printf("model %s: %zu features, %zu support vectors (loaded in %.3f s)\n", path.c_str(), n,
    model.supportVectorCount(), loadSeconds);
  const double one = predictSeconds(model, features, 1);
  const double oneCpu = lastCpuSeconds;
  const double two = predictSeconds(model, features, 2);
  std::printf("prediction on %zu edges (%s), best of 3, wall (CPU of all threads):\n"
              "  1 thread %.3f s (%.3f s), 2 threads %.3f s (%.3f s)\n",
    features.size() / n, source.c_str(), one, oneCpu, two, lastCpuSeconds);
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "predict";
  if (mode == "predict")
  {
    return predict(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 20000);
  }
  if (mode == "train")
  {
    return train(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 18,
      argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 20000);
  }
  if (mode == "model" && argc > 2)
  {
    return modelTiming(argv[2], argc > 3 ? argv[3] : "");
  }
  std::fprintf(stderr,
    "usage: BenchmarkSvm predict [EDGES] | train [MESHES [EDGES]] | model MODEL [LINES.vtp]\n");
  return 2;
}
