// SPDX-License-Identifier: BSD-3-Clause
#include "flThreshold.h"

#include <cmath>
#include <sstream>

namespace fl
{

std::vector<std::uint8_t> thresholdEdges(
  const std::vector<double>& dihedralDegrees, const std::vector<std::uint8_t>& types, double angle)
{
  std::vector<std::uint8_t> labels(dihedralDegrees.size());
  for (std::size_t e = 0; e < labels.size(); ++e)
  {
    labels[e] = types[e] != InteriorEdge || dihedralDegrees[e] >= angle - ThresholdAngleTolerance;
  }
  return labels;
}

std::string checkHysteresis(double high, double low)
{
  std::ostringstream msg;
  if (!std::isfinite(high) || !std::isfinite(low) || high < 0.0 || low < 0.0 || high > 180.0 ||
      low > 180.0)
  {
    msg << "hysteresis thresholds must lie in [0, 180] degrees (high " << high << ", low " << low
        << ")";
  }
  else if (low > high)
  {
    msg << "the low hysteresis threshold (" << low << ") is above the high one (" << high << ")";
  }
  return msg.str();
}

std::vector<std::uint8_t> hysteresisEdges(
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees, double high, double low)
{
  std::vector<std::uint8_t> labels = thresholdEdges(dihedralDegrees, edges.types, high);
  std::vector<std::int32_t> stack;
  for (std::size_t e = 0; e < labels.size(); ++e)
  {
    if (labels[e])
    {
      stack.push_back(static_cast<std::int32_t>(e));
    }
  }
  // Depth-first growth from every seed through edges that pass the low
  // threshold; each edge is labelled (and pushed) once.
  while (!stack.empty())
  {
    const std::int32_t e = stack.back();
    stack.pop_back();
    for (std::int32_t v : edges.vertices[e])
    {
      for (std::int32_t i = edges.vertexOffsets[v]; i < edges.vertexOffsets[v + 1]; ++i)
      {
        const std::int32_t n = edges.vertexEdges[i];
        if (!labels[n] && dihedralDegrees[n] >= low - ThresholdAngleTolerance)
        {
          labels[n] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  return labels;
}

} // namespace fl
