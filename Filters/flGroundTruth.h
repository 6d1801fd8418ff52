// SPDX-License-Identifier: BSD-3-Clause
// Ground-truth files: NAME.edges, one feature edge a line as two 0-based
// vertex ids "i j", '#' starts a comment (see docs/file-formats.md).
#ifndef flGroundTruth_h
#define flGroundTruth_h

#include "flMeshEdges.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fl
{

/// Reads a .edges file into vertex pairs. Returns false with a message that
/// names the file and line when it cannot be opened or does not parse.
FEATURELINESFILTERS_EXPORT bool readEdgePairs(
  const std::string& path, std::vector<std::array<std::int64_t, 2>>& pairs, std::string& error);

/// Turns vertex pairs into one 0/1 label per mesh edge. A pair that is not
/// an edge of the mesh is an error (the file belongs to another mesh).
FEATURELINESFILTERS_EXPORT bool labelEdges(const MeshEdges& edges,
  const std::vector<std::array<std::int64_t, 2>>& pairs, std::vector<std::uint8_t>& labels,
  std::string& error);

/// Reads path and labels the edges of the mesh in one step.
FEATURELINESFILTERS_EXPORT bool readGroundTruth(const std::string& path, const MeshEdges& edges,
  std::vector<std::uint8_t>& labels, std::string& error);

/// Writes the edges whose label is non-zero, smaller id first, in edge order,
/// after the comment lines in header (each prefixed with "# ").
FEATURELINESFILTERS_EXPORT bool writeGroundTruth(const std::string& path, const MeshEdges& edges,
  const std::vector<std::uint8_t>& labels, const std::vector<std::string>& header,
  std::string& error);

} // namespace fl

#endif
