// SPDX-License-Identifier: BSD-3-Clause
// Centre-surround "similarity" measure of Mesh Saliency (Lee, Varshney and
// Jacobs 2005), per vertex (docs/features.md, "Choices").
#ifndef flSaliency_h
#define flSaliency_h

#include "flBoxTree.h"

#include <functional>
#include <string>
#include <vector>

namespace fl
{

struct FEATURELINESFILTERS_EXPORT SaliencyParameters
{
  /// Gaussian scale s at a vertex, as a fraction of the curvature ball
  /// radius used there. 0.5 makes the centre Gaussian, cut at 2s, cover the
  /// curvature ball, and the surround one, cut at 4s, twice its radius.
  double scaleFactor = 0.5;
};

/// Empty when valid, otherwise what is wrong.
FEATURELINESFILTERS_EXPORT std::string checkSaliencyParameters(const SaliencyParameters& p);

/// Gaussian-weighted mean of a per-point value around a centre:
///   G(c, s) = sum over points x with |x - c| <= 2s of value(x) w(x) / sum w(x),
///   w(x) = exp(-|x - c|^2 / (2 s^2)),
/// over the points given to the constructor (a kd-tree answers the ball
/// query; the sums run in a fixed order, so results are reproducible).
class FEATURELINESFILTERS_EXPORT GaussianMean
{
public:
  /// points and values must have the same size; only the points with
  /// include[i] != 0 take part (all when include is empty).
  GaussianMean(const std::vector<Vec3>& points, const std::vector<double>& values,
    const std::vector<char>& include = {});

  /// G(centre, s) for s > 0; 0 when no point lies within 2s.
  double mean(const Vec3& centre, double s) const;

  /// G(centre, s) and G(centre, 2s) in one pass over the points within 4s.
  void centreAndSurround(const Vec3& centre, double s, double& centreMean, double& surroundMean) const;

private:
  struct Item
  {
    Vec3 point;
    double value;
  };
  BoxTree Tree;
  std::vector<Item> Items; // in the tree's leaf order
};

/// S(v) = |G(C, v, s_v) - G(C, v, 2 s_v)| at every point v with ballRadius[v] > 0
/// (0 elsewhere), with s_v = scaleFactor * ballRadius[v] and C = curvature,
/// in parallel; progress (calling thread) goes from first to last.
FEATURELINESFILTERS_EXPORT std::vector<double> computeSaliency(const TriangleMesh& mesh,
  const std::vector<double>& curvature, const std::vector<double>& ballRadius,
  const SaliencyParameters& parameters, const std::function<void(double)>& progress = {},
  double first = 0.0, double last = 1.0);

} // namespace fl

#endif
