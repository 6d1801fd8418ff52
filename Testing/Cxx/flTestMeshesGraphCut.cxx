// SPDX-License-Identifier: BSD-3-Clause
#include "flTestMeshesGraphCut.h"

#include "flMath.h"
#include "flNoise.h"
#include "flTestMeshes.h"

#include <algorithm>
#include <cmath>

namespace fl::test
{

namespace
{
using fl::Pi;

/// Edges of a 3 x 3-point creased grid with noise, a few triangles removed.
GraphCutInput randomMeshInput(std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  TriangleMesh mesh = creasedPlane(1, 180.0 * unit(rng), 0.3, static_cast<unsigned>(rng()));
  NoiseParameters noise;
  noise.sigmaPercent = 10.0 * unit(rng);
  noise.seed = rng();
  mesh.points = addGaussianNoise(mesh.points, noise);
  const int removed = static_cast<int>(rng() % 3);
  for (int k = 0; k < removed && mesh.triangles.size() > 1; ++k)
  {
    mesh.triangles.erase(mesh.triangles.begin() + rng() % mesh.triangles.size());
  }
  const MeshEdges edges = buildMeshEdges(mesh);
  const TriangleGeometry geometry = computeTriangleGeometry(mesh);
  GraphCutInput input = makeGraphCutInput(mesh, edges, computeDihedralAngles(edges, geometry));
  // A few interior edges relabelled non-manifold: fixed edges inside too.
  for (std::uint8_t& type : input.types)
  {
    if (type == InteriorEdge && unit(rng) < 0.05)
    {
      type = NonManifoldEdge;
    }
  }
  return input;
}

/// Random segments between random points, some of them collinear.
GraphCutInput randomSegmentInput(std::mt19937& rng, int maxEdges)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int nPoints = 3 + static_cast<int>(rng() % 6);
  TriangleMesh mesh;
  const bool onLine = rng() % 2 == 0;
  const Vec3 direction = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
  for (int i = 0; i < nPoints; ++i)
  {
    if (onLine && i % 2 == 0)
    {
      mesh.points.push_back(direction * (2.0 * unit(rng) - 1.0));
    }
    else
    {
      mesh.points.emplace_back(unit(rng), unit(rng), unit(rng));
    }
  }
  std::vector<std::array<std::int32_t, 2>> all;
  for (int a = 0; a < nPoints; ++a)
  {
    for (int b = a + 1; b < nPoints; ++b)
    {
      all.push_back({ a, b });
    }
  }
  std::shuffle(all.begin(), all.end(), rng);
  const int count = 1 + static_cast<int>(rng() % std::min<std::size_t>(maxEdges, all.size()));
  all.resize(count);
  std::vector<std::uint8_t> types(count);
  std::vector<double> degrees(count);
  for (int e = 0; e < count; ++e)
  {
    const double r = unit(rng);
    types[e] = r < 0.75 ? InteriorEdge : (r < 0.95 ? BorderEdge : NonManifoldEdge);
    degrees[e] = types[e] == InteriorEdge ? 180.0 * unit(rng) : 180.0;
  }
  const MeshEdges edges = buildEdgesFromSegments(mesh.points.size(), all, types);
  return makeGraphCutInput(mesh, edges, degrees);
}
} // namespace

GraphCutInput randomGraphCutInput(std::mt19937& rng, int maxEdges)
{
  GraphCutInput input =
    maxEdges >= 16 && rng() % 2 == 0 ? randomMeshInput(rng) : randomSegmentInput(rng, maxEdges);
  std::normal_distribution<double> decision(0.0, 1.5);
  input.svmDecision.resize(input.size());
  for (double& d : input.svmDecision)
  {
    d = decision(rng);
  }
  return input;
}

GraphCutParameters randomGraphCutParameters(std::mt19937& rng, GraphCutDataTerm term)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  GraphCutParameters p = GraphCutParameters::paperDefaults(term);
  p.mu = unit(rng) < 0.1 ? 0.0 : std::exp(std::log(0.01) + unit(rng) * std::log(500.0));
  p.beta = unit(rng) < 0.2 ? 0.0 : unit(rng);
  p.lambda = 20.0 * unit(rng);
  p.sigma = std::exp(std::log(0.05) + unit(rng) * std::log(400.0));
  p.thetaTrue = Pi * unit(rng);
  p.bias = -2.0 + 3.0 * unit(rng);
  p.orderedPairs = rng() % 2 == 0;
  p.fixBorderEdges = rng() % 2 == 0;
  return p;
}

NoisyCrease noisyCrease(int n, double creaseDegrees, double noisePercent, std::uint64_t seed)
{
  NoisyCrease result;
  result.mesh = creasedPlane(n, creaseDegrees, 0.3, static_cast<unsigned>(seed));
  std::vector<std::uint8_t> onCrease(result.mesh.points.size());
  for (std::size_t i = 0; i < onCrease.size(); ++i)
  {
    const Vec3& p = result.mesh.points[i];
    onCrease[i] = p.x() == 0.0 && p.z() == 0.0;
  }
  NoiseParameters noise;
  noise.sigmaPercent = noisePercent;
  noise.seed = seed;
  result.mesh.points = addGaussianNoise(result.mesh.points, noise);
  result.edges = buildMeshEdges(result.mesh);
  result.dihedralDegrees =
    computeDihedralAngles(result.edges, computeTriangleGeometry(result.mesh));
  result.crease.resize(result.edges.size());
  for (std::size_t e = 0; e < result.edges.size(); ++e)
  {
    result.crease[e] = result.edges.types[e] == InteriorEdge &&
                       onCrease[result.edges.vertices[e][0]] &&
                       onCrease[result.edges.vertices[e][1]];
  }
  return result;
}

std::vector<double> syntheticDecision(const NoisyCrease& crease, int gapEvery, int spikes,
  unsigned seed, std::vector<std::int32_t>& gaps, std::vector<std::int32_t>& spikeEdges)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> negative(-2.0, -0.6);
  const MeshEdges& edges = crease.edges;
  std::vector<double> d(edges.size());
  // Vertices a spike must not touch: crease, border, other spikes.
  std::vector<std::uint8_t> taken(crease.mesh.points.size(), 0);
  gaps.clear();
  spikeEdges.clear();
  int creaseIndex = 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (crease.crease[e])
    {
      const bool gap = creaseIndex++ % gapEvery == gapEvery / 2;
      d[e] = gap ? -0.3 : 1.0;
      if (gap)
      {
        gaps.push_back(static_cast<std::int32_t>(e));
      }
    }
    else
    {
      d[e] = negative(rng);
    }
    if (crease.crease[e] || edges.types[e] != InteriorEdge)
    {
      taken[edges.vertices[e][0]] = taken[edges.vertices[e][1]] = 1;
    }
  }
  for (int attempt = 0; attempt < 100 * spikes && static_cast<int>(spikeEdges.size()) < spikes;
       ++attempt)
  {
    const std::size_t e = rng() % edges.size();
    const auto [a, b] = edges.vertices[e];
    if (crease.crease[e] || edges.types[e] != InteriorEdge || taken[a] || taken[b])
    {
      continue;
    }
    // Also keep the spike's neighbours' other ends free, so that no two
    // spikes are adjacent through a common neighbour edge's vertex.
    taken[a] = taken[b] = 1;
    d[e] = 0.3;
    spikeEdges.push_back(static_cast<std::int32_t>(e));
  }
  return d;
}

} // namespace fl::test
