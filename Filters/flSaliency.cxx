// SPDX-License-Identifier: BSD-3-Clause
#include "flSaliency.h"

#include "flBatchedFor.h"

#include <cmath>
#include <sstream>

namespace fl
{

std::string checkSaliencyParameters(const SaliencyParameters& p)
{
  if (!(p.scaleFactor > 0.0) || !std::isfinite(p.scaleFactor))
  {
    std::ostringstream msg;
    msg << "the saliency scale factor must be a finite number > 0, got " << p.scaleFactor;
    return msg.str();
  }
  return {};
}

GaussianMean::GaussianMean(const std::vector<Vec3>& points, const std::vector<double>& values,
  const std::vector<char>& include)
{
  std::vector<Vec3> kept;
  std::vector<Box3> boxes;
  std::vector<double> keptValues;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (include.empty() || include[i])
    {
      kept.push_back(points[i]);
      keptValues.push_back(values[i]);
      Box3 box;
      box.extend(points[i]);
      boxes.push_back(box);
    }
  }
  Tree.build(kept, boxes, 16);
  Items.reserve(kept.size());
  for (std::int32_t i : Tree.order())
  {
    Items.push_back({ kept[i], keptValues[i] });
  }
}

namespace
{
/// Weighted sums of one Gaussian.
struct Sums
{
  double weights = 0.0;
  double values = 0.0;
  double mean() const { return weights > 0.0 ? values / weights : 0.0; }
};
} // namespace

void GaussianMean::centreAndSurround(
  const Vec3& centre, double s, double& centreMean, double& surroundMean) const
{
  Sums inner, outer;
  if (!Tree.empty() && s > 0.0)
  {
    const double innerCut2 = 4.0 * s * s;       // (2s)^2
    const double outerCut2 = 16.0 * s * s;      // (4s)^2, the cut of G(., 2s)
    const double outerScale = -0.125 / (s * s); // -1 / (2 (2s)^2)
    Tree.forEachInBall(centre, outerCut2,
      [&](std::int32_t i)
      {
        const double d2 = (Items[i].point - centre).squaredNorm();
        if (d2 > outerCut2)
        {
          return;
        }
        const double wOuter = std::exp(outerScale * d2);
        outer.weights += wOuter;
        outer.values += wOuter * Items[i].value;
        if (d2 <= innerCut2)
        {
          // exp(-d2 / 2s^2) = exp(-d2 / 8s^2)^4
          const double w2 = wOuter * wOuter;
          const double wInner = w2 * w2;
          inner.weights += wInner;
          inner.values += wInner * Items[i].value;
        }
      });
  }
  centreMean = inner.mean();
  surroundMean = outer.mean();
}

double GaussianMean::mean(const Vec3& centre, double s) const
{
  // G(c, s) is the surround of the pair at s / 2, cut at 2s.
  double inner = 0.0, outer = 0.0;
  centreAndSurround(centre, 0.5 * s, inner, outer);
  return outer;
}

std::vector<double> computeSaliency(const TriangleMesh& mesh, const std::vector<double>& curvature,
  const std::vector<double>& ballRadius, const SaliencyParameters& parameters,
  const std::function<void(double)>& progress, double first, double last)
{
  const std::size_t n = mesh.points.size();
  std::vector<char> used(n, 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    used[v] = ballRadius[v] > 0.0;
  }
  const GaussianMean gaussian(mesh.points, curvature, used);
  std::vector<double> saliency(n, 0.0);
  batchedParallelFor(
    n,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        if (!used[v])
        {
          continue;
        }
        double centre = 0.0, surround = 0.0;
        gaussian.centreAndSurround(
          mesh.points[v], parameters.scaleFactor * ballRadius[v], centre, surround);
        saliency[v] = std::abs(centre - surround);
      }
    },
    progress, first, last);
  return saliency;
}

} // namespace fl
