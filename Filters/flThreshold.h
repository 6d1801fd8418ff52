// SPDX-License-Identifier: BSD-3-Clause
// The classic baselines: dihedral-angle threshold and hysteresis thresholding
// (the paper's "thres." and "Hys." columns).
#ifndef flThreshold_h
#define flThreshold_h

#include "flMeshEdges.h"

#include <cstdint>
#include <vector>

namespace fl
{

/// Angles within this many degrees below a threshold count as reaching it:
/// a crease modelled at exactly the threshold (a 20-degree bevel against the
/// 20-degree hysteresis threshold) must not be decided by the rounding of its
/// coordinates, which moves with a translation or a change of unit (about
/// 1e-9 degrees for a part moved 1000 times its size away).
constexpr double ThresholdAngleTolerance = 1e-6;

/// Default feature angle of the threshold method, degrees (vtkFeatureEdges').
constexpr double DefaultFeatureAngleDegrees = 30.0;
/// Default seed (high) and growth (low) angles of the hysteresis, degrees.
constexpr double DefaultHysteresisHighDegrees = 40.0;
constexpr double DefaultHysteresisLowDegrees = 20.0;

/// 1 where the dihedral angle (degrees) is at least angle (less
/// ThresholdAngleTolerance), or the edge is a
/// border or non-manifold edge; 0 elsewhere. Same rule as vtkFeatureEdges
/// with feature, boundary and non-manifold edges on.
FEATURELINESFILTERS_EXPORT std::vector<std::uint8_t> thresholdEdges(
  const std::vector<double>& dihedralDegrees, const std::vector<std::uint8_t>& types, double angle);

/// Hysteresis thresholding: edges at or above high (and border and
/// non-manifold edges) seed feature lines, which grow through edges at or
/// above low that share a vertex with a feature edge. low > high is an error
/// the caller must refuse (see checkHysteresis).
FEATURELINESFILTERS_EXPORT std::vector<std::uint8_t> hysteresisEdges(
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees, double high, double low);

/// Empty when (high, low) is valid, otherwise why not.
FEATURELINESFILTERS_EXPORT std::string checkHysteresis(double high, double low);

} // namespace fl

#endif
