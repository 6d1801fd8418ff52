// SPDX-License-Identifier: BSD-3-Clause
// Sampling keys that do not depend on the pose, the unit, the numbering or
// the orientation of a mesh: the nested samples of the approximate
// neighbourhood features (docs/features.md, "Approximate neighbourhoods").
#ifndef flSamplingKeys_h
#define flSamplingKeys_h

#include "flTriangleMesh.h"

#include <cstdint>
#include <vector>

namespace fl
{

/// Keys are 32 bits; the sparsest sample keeps 2^-24 of them.
constexpr int MaximumSamplingLevel = 24;

/// The key of every triangle: a hash of its barycentre's distance to the
/// area centroid and its sorted squared edge lengths, in units of the
/// radius of gyration, rounded to 2^-30 and 2^-40 of them (a rounding error
/// of the coordinates moves a triangle across a step with a probability of
/// about 1e-4 at most). The sample of rate 2^-l is the triangles whose key
/// is below 2^(32 - l): the samples are nested.
FEATURELINESFILTERS_EXPORT std::vector<std::uint32_t> triangleSamplingKeys(
  const TriangleMesh& mesh, const TriangleGeometry& geometry);

} // namespace fl

#endif
