// SPDX-License-Identifier: BSD-3-Clause
#include "flFeatureLineChains.h"

#include "flMath.h"
#include "flMeshEdges.h"

#include <cmath>

namespace fl
{

std::string chainFeatureLines(const std::vector<Vec3>& points,
  const std::vector<std::array<std::int32_t, 2>>& edgeVertices,
  const std::vector<std::uint8_t>& isFeature, double cornerAngleRadians,
  std::vector<FeatureLineChain>& chains)
{
  chains.clear();
  const std::size_t nEdges = edgeVertices.size();
  if (isFeature.size() != nEdges)
  {
    return "feature labels: " + std::to_string(isFeature.size()) + " values for " +
           std::to_string(nEdges) + " edges";
  }
  if (!(cornerAngleRadians >= 0.0 && cornerAngleRadians <= Pi))
  {
    return "the corner angle must lie in [0, 180] degrees";
  }
  const auto nPoints = static_cast<std::int64_t>(points.size());
  // Feature edges of each vertex, compressed rows.
  std::vector<std::int32_t> offsets(points.size() + 1, 0);
  for (std::size_t e = 0; e < nEdges; ++e)
  {
    if (!isFeature[e])
    {
      continue;
    }
    const auto [a, b] = edgeVertices[e];
    if (a < 0 || b < 0 || a >= nPoints || b >= nPoints || a == b)
    {
      return "edge " + std::to_string(e) + " has vertex ids (" + std::to_string(a) + ", " +
             std::to_string(b) + "): out of range or equal";
    }
    ++offsets[a + 1];
    ++offsets[b + 1];
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  std::vector<std::int32_t> incident(offsets.back());
  {
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t e = 0; e < nEdges; ++e)
    {
      if (isFeature[e])
      {
        incident[fill[edgeVertices[e][0]]++] = static_cast<std::int32_t>(e);
        incident[fill[edgeVertices[e][1]]++] = static_cast<std::int32_t>(e);
      }
    }
  }
  auto other = [&](std::int32_t e, std::int32_t v)
  { return edgeVertices[e][0] == v ? edgeVertices[e][1] : edgeVertices[e][0]; };
  // A chain passes through v only where exactly two feature edges meet
  // without a corner.
  std::vector<std::uint8_t> passes(points.size(), 0);
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    if (offsets[v + 1] - offsets[v] != 2)
    {
      continue;
    }
    const auto sv = static_cast<std::int32_t>(v);
    const std::int32_t e0 = incident[offsets[v]], e1 = incident[offsets[v] + 1];
    const double turn = turningAngle(points[other(e0, sv)], points[v], points[other(e1, sv)]);
    passes[v] = !(turn > cornerAngleRadians);
  }
  // The feature edge at a pass-through vertex v that is not e.
  auto next = [&](std::int32_t e, std::int32_t v)
  {
    const std::int32_t first = incident[offsets[v]];
    return first == e ? incident[offsets[v] + 1] : first;
  };

  std::vector<std::uint8_t> chained(nEdges, 0);
  for (std::size_t seed = 0; seed < nEdges; ++seed)
  {
    if (!isFeature[seed] || chained[seed])
    {
      continue;
    }
    const auto e = static_cast<std::int32_t>(seed);
    // Walk back from the first vertex to the chain's start.
    std::int32_t start = edgeVertices[e][0], first = e;
    bool closed = false;
    while (passes[start])
    {
      const std::int32_t previous = next(first, start);
      if (previous == e)
      {
        closed = true;
        break;
      }
      first = previous;
      start = other(first, start);
    }
    if (closed)
    {
      start = edgeVertices[e][0];
      first = e;
    }
    FeatureLineChain chain;
    chain.closed = closed;
    chain.vertices.push_back(start);
    std::int32_t v = start, current = first;
    while (true)
    {
      chained[current] = 1;
      chain.edges.push_back(current);
      const std::int32_t w = other(current, v);
      chain.length += (points[w] - points[v]).norm();
      chain.vertices.push_back(w);
      v = w;
      if (!passes[v] || (closed && v == start))
      {
        break;
      }
      current = next(current, v);
    }
    chains.push_back(std::move(chain));
  }
  return {};
}

} // namespace fl
