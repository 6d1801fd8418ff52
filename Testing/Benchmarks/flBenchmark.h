// SPDX-License-Identifier: BSD-3-Clause
// What every benchmark measures with: wall and CPU time, peak memory, and a
// mesh prepared for the fl algorithms (exit with a message when it is bad).
// Header only: each benchmark is one source file plus the test meshes.
#ifndef flBenchmark_h
#define flBenchmark_h

#include "flMeshEdges.h"
#include "flMeshIO.h"
#include "flTriangleMesh.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/resource.h>
#include <utility>

namespace fl::bench
{

inline double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// CPU seconds of the process so far (all threads, user + system): the
/// machine is shared, so wall times alone overstate the cost when loaded.
inline double cpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/// Peak resident set size of the process so far.
inline long peakKilobytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

inline double megabytes(long kilobytes)
{
  return kilobytes / 1024.0;
}

inline double peakMegabytes()
{
  return megabytes(peakKilobytes());
}

/// The polygons of a soup fanned into triangles.
inline TriangleMesh trianglesOf(const PolygonSoup& soup)
{
  TriangleMesh mesh;
  mesh.points = soup.points;
  for (std::size_t k = 0; k + 1 < soup.offsets.size(); ++k)
  {
    for (std::int64_t i = soup.offsets[k] + 1; i + 1 < soup.offsets[k + 1]; ++i)
    {
      mesh.triangles.push_back({ static_cast<std::int32_t>(soup.indices[soup.offsets[k]]),
        static_cast<std::int32_t>(soup.indices[i]),
        static_cast<std::int32_t>(soup.indices[i + 1]) });
    }
  }
  return mesh;
}

/// The polygons of an OFF file, fanned into triangles; a file that cannot
/// be read ends the benchmark (exit 1).
inline TriangleMesh readOffOrExit(const std::string& path)
{
  PolygonSoup soup;
  std::string error;
  if (!readOFF(path, soup, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(1);
  }
  return trianglesOf(soup);
}

/// A mesh cleaned by prepareMesh, with its edges and triangle geometry.
struct PreparedMesh
{
  TriangleMesh mesh;
  MeshEdges edges;
  TriangleGeometry geometry;
};

/// Prepares mesh; a mesh prepareMesh refuses ends the benchmark (exit 1).
inline PreparedMesh prepareOrExit(TriangleMesh mesh)
{
  PreparedMesh p;
  p.mesh = std::move(mesh);
  const MeshDiagnostics d = prepareMesh(p.mesh);
  if (!d.error.empty())
  {
    std::fprintf(stderr, "mesh error: %s\n", d.error.c_str());
    std::exit(1);
  }
  p.edges = buildMeshEdges(p.mesh);
  orientOutward(p.mesh, p.edges); // as the filters do
  p.geometry = computeTriangleGeometry(p.mesh);
  return p;
}

} // namespace fl::bench

#endif
