// SPDX-License-Identifier: BSD-3-Clause
#include "flGroundTruth.h"

#include "flAtomicFile.h"

#include <fstream>
#include <sstream>

namespace fl
{

bool readEdgePairs(
  const std::string& path, std::vector<std::array<std::int64_t, 2>>& pairs, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open ground-truth file '" + path + "'";
    return false;
  }
  pairs.clear();
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo)
  {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream fields(line);
    std::int64_t i = 0, j = 0;
    std::string extra;
    if (!(fields >> i))
    {
      if (line.find_first_not_of(" \t\r") == std::string::npos)
      {
        continue; // blank or comment-only line
      }
    }
    else if ((fields >> j) && !(fields >> extra) && i >= 0 && j >= 0)
    {
      pairs.push_back({ i, j });
      continue;
    }
    std::ostringstream msg;
    msg << path << ":" << lineNo << ": expected two non-negative vertex ids, got '" << line << "'";
    error = msg.str();
    return false;
  }
  return true;
}

bool labelEdges(const MeshEdges& edges, const std::vector<std::array<std::int64_t, 2>>& pairs,
  std::vector<std::uint8_t>& labels, std::string& error)
{
  labels.assign(edges.size(), 0);
  const std::int64_t nPoints = static_cast<std::int64_t>(edges.vertexOffsets.size()) - 1;
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const auto& p = pairs[k];
    const std::int32_t e =
      (p[0] < nPoints && p[1] < nPoints)
        ? edges.find(static_cast<std::int32_t>(p[0]), static_cast<std::int32_t>(p[1]))
        : -1;
    if (e < 0)
    {
      std::ostringstream msg;
      msg << "ground-truth edge " << k + 1 << " (" << p[0] << " " << p[1]
          << ") is not an edge of the mesh: the file belongs to another mesh or vertex order";
      error = msg.str();
      return false;
    }
    labels[e] = 1;
  }
  return true;
}

bool readGroundTruth(const std::string& path, const MeshEdges& edges,
  std::vector<std::uint8_t>& labels, std::string& error)
{
  std::vector<std::array<std::int64_t, 2>> pairs;
  if (!readEdgePairs(path, pairs, error))
  {
    return false;
  }
  if (!labelEdges(edges, pairs, labels, error))
  {
    error = path + ": " + error;
    return false;
  }
  return true;
}

bool writeGroundTruth(const std::string& path, const MeshEdges& edges,
  const std::vector<std::uint8_t>& labels, const std::vector<std::string>& header,
  std::string& error)
{
  return writeStreamAtomically(
    path,
    [&](std::ostream& out)
    {
      for (const std::string& line : header)
      {
        out << "# " << line << '\n';
      }
      for (std::size_t e = 0; e < edges.size(); ++e)
      {
        if (labels[e])
        {
          out << edges.vertices[e][0] << ' ' << edges.vertices[e][1] << '\n';
        }
      }
    },
    error);
}

} // namespace fl
