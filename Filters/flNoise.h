// SPDX-License-Identifier: BSD-3-Clause
// The paper's noise protocol: optional normalisation, then Gaussian noise on
// vertex positions with sigma given in % of the largest bounding-box side.
#ifndef flNoise_h
#define flNoise_h

#include "flTriangleMesh.h"

#include <cstdint>
#include <random>
#include <vector>

namespace fl
{

struct FEATURELINESFILTERS_EXPORT NoiseParameters
{
  double sigmaPercent = 0.5; ///< standard deviation per coordinate, % of the largest side
  std::uint64_t seed = 1;    ///< same seed, same points, on every platform
  bool normalize = false;    ///< first scale so that the largest side is 1, centred at 0
};

/// Returns the perturbed points. The bounding box is that of all finite
/// points, so that a mesh and its copy with extra isolated points differ
/// only there. Every point gets its own three draws in point order, so the
/// noise of point i depends only on the seed and i.
FEATURELINESFILTERS_EXPORT std::vector<Vec3> addGaussianNoise(
  const std::vector<Vec3>& points, const NoiseParameters& parameters);

/// Deterministic standard normal numbers from a 64-bit seed (mt19937_64 and
/// Box-Muller, both fully specified, unlike std::normal_distribution).
class FEATURELINESFILTERS_EXPORT GaussianSource
{
public:
  explicit GaussianSource(std::uint64_t seed);
  double next();

private:
  std::mt19937_64 Engine;
  bool HasSpare = false;
  double Spare = 0.0;
};

} // namespace fl

#endif
