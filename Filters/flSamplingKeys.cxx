// SPDX-License-Identifier: BSD-3-Clause
#include "flSamplingKeys.h"

#include "flTangentPlaneAngle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fl
{

namespace
{
/// The finalizer of splitmix64: a bijection of 64-bit words that mixes
/// every input bit into every output bit.
std::uint64_t mixBits(std::uint64_t x)
{
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t quantized(double x, double steps)
{
  return static_cast<std::uint64_t>(std::llround(std::min(std::abs(x) * steps, 9.0e18)));
}

/// Area centroid and radius of gyration (1 when it is 0): the frame the
/// keys measure in.
struct KeyFrame
{
  Vec3 centroid = Vec3::Zero();
  double unit = 1.0;

  KeyFrame(const TriangleMesh& mesh, const TriangleGeometry& geometry)
  {
    double area = 0.0;
    Vec3 weighted = Vec3::Zero();
    for (std::size_t t = 0; t < geometry.areas.size(); ++t)
    {
      area += geometry.areas[t];
      weighted += geometry.areas[t] * geometry.barycentres[t];
    }
    this->centroid = area > 0.0 ? Vec3(weighted / area) : Vec3::Zero();
    const double radius = surfaceGyrationRadius(mesh);
    this->unit = radius > 0.0 ? radius : 1.0;
  }

  std::uint64_t distanceHash(const Vec3& p) const
  {
    return mixBits(quantized((p - this->centroid).norm() / this->unit, 0x1p30));
  }

  /// Chains the sorted squared edge lengths of t onto h.
  std::uint64_t withShape(std::uint64_t h, const TriangleMesh& mesh, const Triangle& t) const
  {
    std::array<double, 3> lengths2;
    for (int k = 0; k < 3; ++k)
    {
      lengths2[k] = (mesh.points[t[(k + 1) % 3]] - mesh.points[t[k]]).squaredNorm();
    }
    std::sort(lengths2.begin(), lengths2.end());
    for (double l2 : lengths2)
    {
      h = mixBits(h ^ quantized(l2 / (this->unit * this->unit), 0x1p40));
    }
    return h;
  }
};
} // namespace

std::vector<std::uint32_t> triangleSamplingKeys(
  const TriangleMesh& mesh, const TriangleGeometry& geometry)
{
  const KeyFrame frame(mesh, geometry);
  std::vector<std::uint32_t> keys(mesh.triangles.size());
  for (std::size_t t = 0; t < keys.size(); ++t)
  {
    const std::uint64_t h =
      frame.withShape(frame.distanceHash(geometry.barycentres[t]), mesh, mesh.triangles[t]);
    keys[t] = static_cast<std::uint32_t>(h >> 32);
  }
  return keys;
}

} // namespace fl
