// SPDX-License-Identifier: BSD-3-Clause
// Time and peak memory of the 43-dimensional edge feature vector, by group.
// Usage: BenchmarkEdgeFeatures MESH [threads=2] [all|no-tpa] [paper|degrees|invariant]
//                             [exact]
//   MESH: an .off file, or box:N (closed box, N subdivisions per side:
//   box:33 has 19,602 edges, box:289 about 1M triangles), or
//   noisybox:N (the same with the paper's 0.5 % Gaussian vertex noise).
//   no-tpa: the tangent-plane angle at one scale of 0.01 %, i.e. at its
//   minimum radius (2 x the shortest edge of the two triangles), to measure
//   the other groups on meshes where the 9 paper scales take too long.
//   The feature set (default paper) and, with exact, the tangent-plane
//   sample budget at 0 (the exact estimator; docs/tangent-plane-angle.md).
#include "flBenchmark.h"
#include "flEdgeFeatures.h"
#include "flMeshIO.h"
#include "flNoise.h"
#include "flParallel.h"
#include "flTestMeshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/resource.h>

namespace
{
using fl::bench::megabytes;
using fl::bench::peakKilobytes;
using fl::bench::secondsSince;

bool loadMesh(const std::string& spec, fl::TriangleMesh& mesh)
{
  const bool noisy = spec.rfind("noisybox:", 0) == 0;
  if (spec.rfind("box:", 0) == 0 || noisy)
  {
    mesh = fl::test::box(std::atoi(spec.c_str() + spec.find(':') + 1), 3.0, 2.0, 1.0);
    if (noisy)
    {
      fl::NoiseParameters noise;
      noise.sigmaPercent = 0.5;
      noise.seed = 1;
      mesh.points = fl::addGaussianNoise(mesh.points, noise);
    }
    return true;
  }
  mesh = fl::bench::readOffOrExit(spec);
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr,
      "usage: BenchmarkEdgeFeatures MESH.off|box:N|noisybox:N [threads=2] [all|no-tpa] "
      "[paper|degrees|invariant] [exact|no-flat]\n");
    return 2;
  }
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  fl::initializeParallel(threads);
  fl::TriangleMesh mesh;
  if (!loadMesh(argv[1], mesh))
  {
    return 1;
  }
  const fl::MeshDiagnostics diagnostics = fl::prepareMesh(mesh);
  if (!diagnostics.error.empty())
  {
    std::fprintf(stderr, "%s\n", diagnostics.error.c_str());
    return 1;
  }
  const fl::MeshEdges edges = fl::buildMeshEdges(mesh);
  const fl::TriangleGeometry geometry = fl::computeTriangleGeometry(mesh);
  const long before = peakKilobytes();

  const auto start = std::chrono::steady_clock::now();
  const bool noTpa = argc > 3 && std::string(argv[3]) == "no-tpa";
  fl::EdgeFeatureSet set = fl::EdgeFeatureSet::Paper;
  if (argc > 4 && !fl::parseEdgeFeatureSet(argv[4], set))
  {
    std::fprintf(stderr, "unknown feature set %s\n", argv[4]);
    return 2;
  }
  fl::EdgeFeatureParameters parameters = fl::edgeFeatureSetParameters(set);
  if (argc > 5 && std::string(argv[5]) == "exact")
  {
    parameters.tangentPlane.sampleBudget = 0;
  }
  if (argc > 5 && std::string(argv[5]) == "no-flat")
  {
    parameters.tangentPlane.flatTolerance = 0.0;
  }
  if (noTpa)
  {
    parameters.tangentPlane.scales = { 0.01 };
  }
  const fl::EdgeFeatures features = fl::computeEdgeFeatures(mesh, edges, geometry, parameters);
  const double total = secondsSince(start);
  const long peak = peakKilobytes();

  const fl::EdgeFeatureTimings& t = features.timings;
  const fl::EdgeFeatureTimings& c = features.cpuTimings;
  std::printf("mesh: %s, %zu points, %zu triangles, %zu edges\n", argv[1], mesh.points.size(),
    mesh.triangles.size(), edges.size());
  std::printf("threads: %d\n", fl::parallelThreads());
  std::printf("%-48s %9s %9s\n", "group", "wall (s)", "CPU (s)");
  std::printf("%-48s %9.3f %9.3f\n", "first four (dihedral, opposite, min cos, NV)", t.firstFour,
    c.firstFour);
  std::printf("%-48s %9.3f %9.3f  (%llu candidates, flat: %llu edges, %llu values)\n",
    noTpa ? "tangent-plane angle, minimum radius only" : "tangent-plane angle, 9 scales",
    t.tangentPlane, c.tangentPlane,
    static_cast<unsigned long long>(features.tangentPlaneAngles.candidatesVisited),
    static_cast<unsigned long long>(features.tangentPlaneAngles.flatEdges),
    static_cast<unsigned long long>(features.tangentPlaneAngles.flatValues));
  std::printf("%-48s %9.3f %9.3f\n", "curvature tensors, 5 radii", t.curvature, c.curvature);
  std::printf("%-48s %9.3f %9.3f\n", "saliency, 5 radii", t.saliency, c.saliency);
  std::printf("%-48s %9.3f %9.3f\n", "per-edge means", t.assembly, c.assembly);
  std::printf("%-48s %9.3f %9.3f\n", "total", total,
    c.firstFour + c.tangentPlane + c.curvature + c.saliency + c.assembly);
  std::printf("peak RSS: %.1f MB (before the features %.1f MB; the feature matrix alone %.1f MB)\n",
    megabytes(peak), megabytes(before),
    static_cast<double>(features.values.size() * sizeof(double)) / (1024.0 * 1024.0));
  return 0;
}
