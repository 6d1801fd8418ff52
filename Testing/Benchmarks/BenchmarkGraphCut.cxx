// SPDX-License-Identifier: BSD-3-Clause
// Time of the graph-cut labelling (paper section 5) on a noisy box of
// ~20k and ~1.5M edges, both data terms, and of the whole
// `featurelines detect` on the ~20k-edge mesh.
// Usage: BenchmarkGraphCut [threads=2] [large subdivisions=289] [model file]
#include "flBenchmark.h"
#include "flGraphCut.h"
#include "flMeshEdges.h"
#include "flNoise.h"
#include "flParallel.h"
#include "flTestMeshes.h"
#include "vtkFeatureLinesIO.h"

#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <sys/resource.h>

namespace
{
using fl::bench::cpuSeconds;
using fl::bench::peakMegabytes;
using fl::bench::secondsSince;

/// A box of n subdivisions per side with vertex noise: the paper's 0.5 % of
/// the largest side at n = 33 (~20k edges, about a sixth of the edge
/// length), the same fraction of the edge length for other n.
fl::TriangleMesh noisyBox(int n)
{
  fl::TriangleMesh mesh = fl::test::box(n, 1.0, 0.8, 0.6);
  fl::NoiseParameters noise;
  noise.sigmaPercent = 0.5 * 33.0 / n;
  noise.seed = 1;
  mesh.points = fl::addGaussianNoise(mesh.points, noise);
  return mesh;
}

void run(int n, const char* label)
{
  const fl::TriangleMesh mesh = noisyBox(n);
  auto clock = std::chrono::steady_clock::now();
  const fl::MeshEdges edges = fl::buildMeshEdges(mesh);
  const std::vector<double> dihedral =
    fl::computeDihedralAngles(edges, fl::computeTriangleGeometry(mesh));
  const double tEdges = secondsSince(clock);
  // Synthetic SVM decision values that follow the dihedral angle, with noise.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<double> decision(edges.size());
  for (std::size_t e = 0; e < decision.size(); ++e)
  {
    decision[e] = (dihedral[e] - 30.0) / 15.0 + noise(rng);
  }
  clock = std::chrono::steady_clock::now();
  const double cpuBefore = cpuSeconds();
  const fl::GraphCutInput input = fl::makeGraphCutInput(mesh, edges, dihedral, decision);
  const double tInput = secondsSince(clock);
  const double cpuInput = cpuSeconds() - cpuBefore;
  std::printf("%s: box %d, %zu edges, %zu adjacent pairs; edges + dihedral %.3f s, graph-cut "
              "input (adjacency, turning angles) %.3f s wall, %.3f s CPU\n",
    label, n, edges.size(), input.adjacency.pairs.size(), tEdges, tInput, cpuInput);
  for (auto term : { fl::GraphCutDataTerm::Dihedral, fl::GraphCutDataTerm::SVM })
  {
    const fl::GraphCutParameters p = fl::GraphCutParameters::paperDefaults(term);
    fl::GraphCutSolver solver(input);
    clock = std::chrono::steady_clock::now();
    const double cpu = cpuSeconds();
    const fl::GraphCutResult r = solver.solve(p);
    const double tSolve = secondsSince(clock);
    const double cpuSolve = cpuSeconds() - cpu;
    if (!r.error.empty())
    {
      std::printf("  error: %s\n", r.error.c_str());
      continue;
    }
    std::size_t features = 0;
    for (auto l : r.labels)
    {
      features += l;
    }
    // A second solve with another bias / theta_true reuses the network.
    fl::GraphCutParameters q = p;
    q.bias = -0.5;
    q.thetaTrue = 0.9 * p.thetaTrue;
    clock = std::chrono::steady_clock::now();
    const fl::GraphCutResult again = solver.solve(q);
    const double tAgain = secondsSince(clock);
    std::printf("  %-8s solve %.4f s wall, %.4f s CPU (alpha %.4f, network %.4f, terminals %.4f, "
                "max-flow %.4f, "
                "energy %.4f); %zu arcs, %zu feature edges, E = %.6g (flow %.6g); re-solve "
                "(sweep step) %.4f s\n",
      fl::dataTermName(term), tSolve, cpuSolve, r.timings.weights, r.timings.construction,
      r.timings.terminals, r.timings.maxFlow, r.timings.energy, r.graphArcs, features, r.energy,
      r.flowEnergy, again.error.empty() ? tAgain : -1.0);
  }
}

/// Wall and CPU time of one CLI run (CPU of the child, from its rusage).
double timeCli(const std::string& arguments, double& cpu)
{
  const std::string command =
    std::string("\"") + FEATURELINES_CLI + "\" " + arguments + " > /dev/null 2>&1";
  rusage before{}, after{};
  getrusage(RUSAGE_CHILDREN, &before);
  const auto clock = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  const double seconds = secondsSince(clock);
  getrusage(RUSAGE_CHILDREN, &after);
  auto total = [](const rusage& u)
  {
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  cpu = total(after) - total(before);
  return status == 0 ? seconds : -1.0;
}
} // namespace

int main(int argc, char* argv[])
{
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const int large = argc > 2 ? std::atoi(argv[2]) : 289;
  const std::string model = argc > 3 ? argv[3] : "";
  fl::initializeParallel(threads);
  std::printf("threads: %d\n", fl::parallelThreads());
  run(33, "small");
  if (large > 0)
  {
    run(large, "large");
    std::printf("peak RSS: %.0f MB\n", peakMegabytes());
  }

  // The whole detect (read, edges, method, write) on the small mesh.
  std::string error;
  const std::string mesh = std::string(FEATURELINES_TEST_TEMP) + "/benchmark-box33.off";
  const std::string out = std::string(FEATURELINES_TEST_TEMP) + "/benchmark-box33.vtp";
  if (!vtkFeatureLinesIO::WritePolyData(fl::test::toPolyData(noisyBox(33)), mesh, error))
  {
    std::printf("cannot write %s: %s\n", mesh.c_str(), error.c_str());
    return 1;
  }
  const std::string common =
    "detect " + mesh + " -o " + out + " --threads " + std::to_string(threads);
  std::printf("featurelines detect, box 33 (19602 edges), %d threads:\n", threads);
  for (const char* method : { "hysteresis", "dihedral-graphcut", "svm", "svm-graphcut" })
  {
    std::string arguments = common + " --method " + method;
    const bool svm = std::string(method).rfind("svm", 0) == 0;
    if (svm && !model.empty())
    {
      arguments += " --model " + model;
    }
    double cpu = 0.0;
    const double seconds = timeCli(arguments, cpu);
    if (seconds < 0.0)
    {
      std::printf("  %-18s failed (%s)\n", method,
        svm ? "no default model? pass one as the third argument" : "see the CLI");
    }
    else
    {
      std::printf("  %-18s %.2f s wall, %.2f s CPU\n", method, seconds, cpu);
    }
  }
  return 0;
}
