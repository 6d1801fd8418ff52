// SPDX-License-Identifier: BSD-3-Clause
#include "flTestMeshesTPA.h"

#include "flMath.h"
#include "flNoise.h"
#include "flTestMeshes.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace fl::test
{

namespace
{
using fl::Pi;

/// Point at arc length u of the folded profile in the (x, z) plane: the x
/// axis up to creases[0], then straight pieces turned by turnDegrees.
Vec3 profilePoint(
  double u, double y, const std::vector<double>& creases, const std::vector<double>& turnDegrees)
{
  double x = u, z = 0.0;
  if (creases.empty() || u <= creases[0])
  {
    return Vec3(x, y, z);
  }
  x = creases[0];
  double direction = 0.0;
  for (std::size_t k = 0; k < creases.size(); ++k)
  {
    direction += turnDegrees[k] * Pi / 180.0;
    const double end = k + 1 < creases.size() ? std::min(u, creases[k + 1]) : u;
    const double length = end - creases[k];
    x += length * std::cos(direction);
    z += length * std::sin(direction);
    if (end >= u)
    {
      break;
    }
  }
  return Vec3(x, y, z);
}
} // namespace

TriangleMesh foldedStrip(int n, const std::vector<double>& creases,
  const std::vector<double>& turnDegrees, double jitter, unsigned seed)
{
  if (creases.size() != turnDegrees.size() || !(jitter >= 0.0 && jitter < 0.5))
  {
    throw std::invalid_argument("foldedStrip: bad arguments");
  }
  const int columns = 2 * n;
  std::vector<bool> creaseColumn(columns + 1, false);
  for (double c : creases)
  {
    const long column = std::lround((c + 1.0) * n);
    if (column <= 0 || column >= columns || std::abs((c + 1.0) * n - column) > 1e-9)
    {
      throw std::invalid_argument("foldedStrip: a crease is not on an inner grid column");
    }
    creaseColumn[column] = true;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double h = 1.0 / n;
  TriangleMesh mesh;
  for (int j = 0; j <= columns; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      double u = -1.0 + i * h, y = j * h;
      const double ju = uniform(rng), jy = uniform(rng);
      if (i > 0 && i < columns && !creaseColumn[i])
      {
        u += jitter * h * ju;
      }
      if (j > 0 && j < columns)
      {
        y += jitter * h * jy;
      }
      mesh.points.push_back(profilePoint(u, y, creases, turnDegrees));
    }
  }
  addGridTriangles(mesh, columns, columns, rng);
  return mesh;
}

TriangleMesh withNoise(TriangleMesh mesh, double sigmaPercent, unsigned seed)
{
  NoiseParameters parameters;
  parameters.sigmaPercent = sigmaPercent;
  parameters.seed = seed;
  mesh.points = addGaussianNoise(mesh.points, parameters);
  return mesh;
}

TriangleMesh tiltedPlane(int n, int flipEvery)
{
  TriangleMesh mesh = irregularPlane(n);
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.4, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  for (Vec3& p : mesh.points)
  {
    p = rotation * p;
  }
  if (flipEvery > 0)
  {
    for (std::size_t t = 0; t < mesh.triangles.size(); t += flipEvery)
    {
      std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    }
  }
  return mesh;
}

double distanceToLine(const Vec3& p, const Vec3& a, const Vec3& u)
{
  const Vec3 d = p - a;
  return (d - d.dot(u) * u).norm();
}

} // namespace fl::test
