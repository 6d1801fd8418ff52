// SPDX-License-Identifier: BSD-3-Clause
#include "flNoise.h"

#include "flMath.h"

#include <cmath>
#include <limits>

namespace fl
{

GaussianSource::GaussianSource(std::uint64_t seed)
  : Engine(seed)
{
}

double GaussianSource::next()
{
  if (this->HasSpare)
  {
    this->HasSpare = false;
    return this->Spare;
  }
  constexpr double scale = 1.0 / 9007199254740992.0; // 2^-53
  double u1 = 0.0;
  while (u1 <= 0.0)
  {
    u1 = static_cast<double>(this->Engine() >> 11) * scale;
  }
  const double u2 = static_cast<double>(this->Engine() >> 11) * scale;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * Pi * u2;
  this->Spare = radius * std::sin(angle);
  this->HasSpare = true;
  return radius * std::cos(angle);
}

std::vector<Vec3> addGaussianNoise(const std::vector<Vec3>& points, const NoiseParameters& p)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo = Vec3::Constant(inf), hi = Vec3::Constant(-inf);
  for (const Vec3& x : points)
  {
    if (x.allFinite())
    {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  std::vector<Vec3> out = points;
  if (!(lo.array() <= hi.array()).all())
  {
    return out; // no finite point
  }
  const double largest = (hi - lo).maxCoeff();
  const Vec3 centre = 0.5 * (lo + hi);
  double scale = 1.0;
  if (p.normalize && largest > 0.0)
  {
    scale = 1.0 / largest;
    for (Vec3& x : out)
    {
      x = (x - centre) * scale;
    }
  }
  const double sigma = p.sigmaPercent / 100.0 * largest * scale;
  GaussianSource gauss(p.seed);
  for (Vec3& x : out)
  {
    const Vec3 delta(gauss.next(), gauss.next(), gauss.next());
    x += sigma * delta;
  }
  return out;
}

} // namespace fl
