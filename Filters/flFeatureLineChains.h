// SPDX-License-Identifier: BSD-3-Clause
// Feature lines as polylines: chains of feature edges (docs/graph-cut.md).
//
// A chain continues through a vertex where exactly two feature edges meet,
// unless the turning angle between them there exceeds the corner angle (a
// corner). Vertices with one feature edge (ends), three or more
// (junctions) and corners end chains. A cycle of feature edges without any
// such vertex is one closed chain.
#ifndef flFeatureLineChains_h
#define flFeatureLineChains_h

#include "flTriangleMesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fl
{

struct FEATURELINESFILTERS_EXPORT FeatureLineChain
{
  /// Vertices along the chain, edges.size() + 1 of them; first == last for
  /// a closed chain (and for an open one that starts and ends at the same
  /// corner or junction).
  std::vector<std::int32_t> vertices;
  /// Edge ids along the chain (indices into the edge list given).
  std::vector<std::int32_t> edges;
  /// True for a cycle with no end, corner or junction on it.
  bool closed = false;
  /// Sum of the edge lengths.
  double length = 0.0;
};

/// Default corner angle, degrees: a chain is split where it turns by more.
constexpr double DefaultCornerAngleDegrees = 60.0;

/// Chains the edges with isFeature[e] != 0. edgeVertices[e] are the two
/// endpoints of edge e (ids into points; no edge may appear twice).
/// cornerAngleRadians in [0, pi]: pi never splits at a corner, 0 splits at
/// every vertex where the line is not exactly straight.
///
/// Every feature edge ends up in exactly one chain. Deterministic: edges are
/// scanned in increasing id, and each edge not yet chained starts the next
/// chain. An open chain runs from the end reached by walking from the
/// edge's first vertex away from it, towards the other end; a closed chain
/// starts at the edge's first vertex and runs through the edge first.
/// O(number of edges). Returns an empty string, or what is wrong with the
/// input (sizes, vertex ids, angle); chains is then empty.
FEATURELINESFILTERS_EXPORT std::string chainFeatureLines(const std::vector<Vec3>& points,
  const std::vector<std::array<std::int32_t, 2>>& edgeVertices,
  const std::vector<std::uint8_t>& isFeature, double cornerAngleRadians,
  std::vector<FeatureLineChain>& chains);

} // namespace fl

#endif
