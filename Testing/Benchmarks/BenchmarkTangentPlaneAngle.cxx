// SPDX-License-Identifier: BSD-3-Clause
// Time, candidate visits and peak memory of the 9-scale tangent-plane-angle
// estimator (docs/benchmarks.md, docs/tangent-plane-angle.md).
//
// Usage: BenchmarkTangentPlaneAngle [--small N] [--large N] [--sample K]
//                                   [--growth N,N,...] [--mesh FILE.off]
//   --small N   box with N subdivisions per side, 18 N^2 edges (default 33:
//               19602 edges), run whole with 1 and 2 threads
//   --large N   box with N subdivisions (default 289: 1.0M triangles); the
//               paper's reference and the mean-edge one (4..28 edge lengths)
//               are run on every K-th edge (default 100) and extrapolated;
//               then every edge with scales 1..3 mean edge lengths
//   --growth    subdivisions of the resolution series at fixed relative
//               scales (default 16,32,64,128), at most 20000 sampled edges each
//   --mesh      also time an OFF file (whole, 1 and 2 threads)
// The small mesh and the file get the paper's noise (0.5 % of the largest
// side); the growth series and the large mesh are clean: there that noise is
// several edge lengths and would crumple the surface.
#include "flBenchmark.h"
#include "flMeshEdges.h"
#include "flMeshIO.h"
#include "flNoise.h"
#include "flParallel.h"
#include "flTangentPlaneAngle.h"
#include "flTestMeshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace
{
using fl::bench::cpuSeconds;
using fl::bench::peakMegabytes;
using fl::bench::secondsSince;
using Prepared = fl::bench::PreparedMesh;

/// With noise, the paper's 0.5 % of the largest side (only meaningful when
/// that is well below the edge length times a few, as on ~20k-edge meshes).
Prepared prepare(fl::TriangleMesh mesh, bool noisy)
{
  if (noisy)
  {
    fl::NoiseParameters noise;
    noise.sigmaPercent = 0.5;
    noise.seed = 1;
    mesh.points = fl::addGaussianNoise(mesh.points, noise);
  }
  return fl::bench::prepareOrExit(std::move(mesh));
}

/// One run: seconds, visits, and the extrapolation factor when sampled.
void report(const char* label, const Prepared& p, const fl::TangentPlaneAngleParameters& parameters,
  int threads, std::size_t stride)
{
  fl::initializeParallel(threads);
  std::vector<std::int32_t> sample;
  for (std::size_t e = 0; e < p.edges.size(); e += stride)
  {
    sample.push_back(static_cast<std::int32_t>(e));
  }
  const double cpuStart = cpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  const fl::TangentPlaneAngles tpa =
    stride == 1 ? fl::estimateTangentPlaneAngles(p.mesh, p.edges, p.geometry, parameters)
                : fl::estimateTangentPlaneAnglesAt(p.mesh, p.edges, p.geometry, parameters, sample);
  const double seconds = secondsSince(start);
  const double cpu = cpuSeconds() - cpuStart;
  const double edgesRun = static_cast<double>(tpa.degrees.size() / tpa.numberOfScales);
  const double factor = static_cast<double>(p.edges.size()) / edgesRun;
  const double visitsPerEdge = static_cast<double>(tpa.candidatesVisited) / edgesRun;
  std::printf("%-36s %8zu %8zu %2d %8.3f %8.3f %10.2f %10.2f %11.0f %8.2f %8.1f\n", label,
    p.mesh.triangles.size(), p.edges.size(), threads, seconds, cpu, seconds * factor, cpu * factor,
    visitsPerEdge, 1e9 * cpu / std::max<double>(1.0, static_cast<double>(tpa.candidatesVisited)),
    peakMegabytes());
  std::fflush(stdout);
}

void header()
{
  std::printf("%-36s %8s %8s %2s %8s %8s %10s %10s %11s %8s %8s\n", "run", "tris", "edges", "th",
    "wall s", "cpu s", "all wall s", "all cpu s", "visits/edge", "cpu ns/v", "peak MB");
}

std::vector<int> parseList(const char* text)
{
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}
} // namespace

int main(int argc, char* argv[])
{
  int small = 33, large = 289, sampleStride = 100;
  std::vector<int> growth = { 16, 32, 64, 128 };
  std::string meshFile;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--small"))
      small = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--large"))
      large = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--sample"))
      sampleStride = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--growth"))
      growth = parseList(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--mesh"))
      meshFile = argv[i + 1];
    else
    {
      std::fprintf(stderr, "unknown option %s (see the source for usage)\n", argv[i]);
      return 2;
    }
  }
  const fl::TangentPlaneAngleParameters paper; // 9 scales, smallest side, 23 degrees
  fl::TangentPlaneAngleParameters meanEdge;
  meanEdge.reference = fl::ScaleReference::MeanEdgeLength;

  std::printf("9 scales (4..28), acceptance 23 deg, re-test on; "
              "'all' extrapolates sampled runs to every edge; ns per visit in CPU time\n");
  header();
  if (small > 0)
  {
    const Prepared p = prepare(fl::test::box(small), true);
    const std::string label = "box " + std::to_string(small) + ", smallest side";
    report(label.c_str(), p, paper, 1, 1);
    report(label.c_str(), p, paper, 2, 1);
  }
  if (!meshFile.empty())
  {
    const fl::TriangleMesh mesh = fl::bench::readOffOrExit(meshFile);
    const Prepared p = prepare(mesh, true);
    report("file, smallest side", p, paper, 1, 1);
    report("file, smallest side", p, paper, 2, 1);
  }
  for (int n : growth)
  {
    const Prepared p = prepare(fl::test::box(n), false);
    const std::size_t stride = std::max<std::size_t>(1, p.edges.size() / 20000);
    const std::string label = "growth: box " + std::to_string(n) + ", smallest side";
    report(label.c_str(), p, paper, 2, stride);
  }
  if (large > 0)
  {
    const Prepared p = prepare(fl::test::box(large, 3.0, 2.0, 1.0), false);
    const std::string label = "box " + std::to_string(large) + " 3x2x1, smallest side";
    report((label + ", sample").c_str(), p, paper, 1, sampleStride);
    report((label + ", sample").c_str(), p, paper, 2, sampleStride);
    const std::string meanLabel = "box " + std::to_string(large) + " 3x2x1, mean edge";
    report((meanLabel + ", sample").c_str(), p, meanEdge, 2, sampleStride);
    // Every edge, with small spheres (1..3 mean edge lengths): the memory of
    // a whole run (9 doubles per edge of output) and the fixed costs.
    fl::TangentPlaneAngleParameters local = meanEdge;
    local.scales = { 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0 };
    report((meanLabel + " 1..3x, all").c_str(), p, local, 2, 1);
  }
  return 0;
}
