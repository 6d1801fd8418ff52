// SPDX-License-Identifier: BSD-3-Clause
// Time and peak memory of edge topology + dihedral angles on a ~1M-triangle
// mesh. Usage: BenchmarkEdges [subdivisions=289] [threads=2]
#include "flBenchmark.h"
#include "flMeshEdges.h"
#include "flParallel.h"
#include "flTestMeshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sys/resource.h>

namespace
{
using fl::bench::megabytes;
using fl::bench::peakKilobytes;
using fl::bench::secondsSince;

} // namespace

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 289;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  fl::initializeParallel(threads);
  fl::TriangleMesh mesh = fl::test::box(n, 3.0, 2.0, 1.0);
  const long meshPeak = peakKilobytes();

  auto start = std::chrono::steady_clock::now();
  const fl::MeshDiagnostics diagnostics = fl::prepareMesh(mesh);
  const double tPrepare = secondsSince(start);
  start = std::chrono::steady_clock::now();
  const fl::MeshEdges edges = fl::buildMeshEdges(mesh);
  const double tEdges = secondsSince(start);
  start = std::chrono::steady_clock::now();
  const fl::TriangleGeometry geometry = fl::computeTriangleGeometry(mesh);
  const std::vector<double> angles = fl::computeDihedralAngles(edges, geometry);
  const double tDihedral = secondsSince(start);
  const long peak = peakKilobytes();

  std::size_t creases = 0;
  for (double a : angles)
  {
    creases += a > 45.0;
  }
  std::printf("mesh: box %d subdivisions, %zu points, %zu triangles, %zu edges (%zu creases)%s\n",
    n, mesh.points.size(), mesh.triangles.size(), edges.size(), creases,
    diagnostics.error.empty() ? "" : " ERROR");
  std::printf("threads: %d\n", fl::parallelThreads());
  std::printf("prepareMesh (validate, merge, dedupe): %.3f s\n", tPrepare);
  std::printf("buildMeshEdges:                       %.3f s\n", tEdges);
  std::printf("geometry + dihedral angles:           %.3f s\n", tDihedral);
  std::printf("total:                                %.3f s\n", tPrepare + tEdges + tDihedral);
  std::printf("peak RSS: %.1f MB (mesh alone %.1f MB, edges + angles + temporaries %.1f MB)\n",
    megabytes(peak), megabytes(meshPeak), megabytes(peak - meshPeak));
  return 0;
}
