// SPDX-License-Identifier: BSD-3-Clause
#include "flTestMeshesFeatures.h"

#include "flMath.h"

#include <cmath>
#include <map>
#include <utility>

namespace fl::test
{

namespace
{
using fl::Pi;
}

TriangleMesh uvSphere(double radius, int rings, int segments)
{
  TriangleMesh mesh;
  mesh.points.emplace_back(0.0, 0.0, radius); // north pole
  for (int i = 1; i < rings; ++i)
  {
    const double theta = Pi * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double phi = 2.0 * Pi * j / segments;
      mesh.points.emplace_back(radius * std::sin(theta) * std::cos(phi),
        radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta));
    }
  }
  const int south = static_cast<int>(mesh.points.size());
  mesh.points.emplace_back(0.0, 0.0, -radius);
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    // Counter-clockwise seen from outside: the normal points away from the centre.
    mesh.triangles.push_back({ 0, ring(1, j), ring(1, j + 1) });
    mesh.triangles.push_back({ south, ring(rings - 1, j + 1), ring(rings - 1, j) });
  }
  for (int i = 1; i + 1 < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const int a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      if ((i + j) % 2 == 0)
      {
        mesh.triangles.push_back({ a, b, c });
        mesh.triangles.push_back({ a, c, d });
      }
      else
      {
        mesh.triangles.push_back({ a, b, d });
        mesh.triangles.push_back({ b, c, d });
      }
    }
  }
  return mesh;
}

TriangleMesh icoSphere(double radius, int levels)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh mesh;
  mesh.points = { Vec3(-1, g, 0), Vec3(1, g, 0), Vec3(-1, -g, 0), Vec3(1, -g, 0), Vec3(0, -1, g),
    Vec3(0, 1, g), Vec3(0, -1, -g), Vec3(0, 1, -g), Vec3(g, 0, -1), Vec3(g, 0, 1), Vec3(-g, 0, -1),
    Vec3(-g, 0, 1) };
  mesh.triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
    { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 },
    { 9, 8, 1 } };
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> middles;
    auto middle = [&](int a, int b)
    {
      const auto key = std::minmax(a, b);
      auto found = middles.find(key);
      if (found != middles.end())
      {
        return found->second;
      }
      const int id = static_cast<int>(mesh.points.size());
      mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
      middles.emplace(key, id);
      return id;
    };
    std::vector<Triangle> split;
    for (const Triangle& t : mesh.triangles)
    {
      const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      split.push_back({ t[0], ab, ca });
      split.push_back({ t[1], bc, ab });
      split.push_back({ t[2], ca, bc });
      split.push_back({ ab, bc, ca });
    }
    mesh.triangles = std::move(split);
  }
  for (Vec3& p : mesh.points)
  {
    p = radius * p.normalized();
  }
  return mesh;
}

TriangleMesh cylinder(double radius, double height, int segments, int layers)
{
  TriangleMesh mesh;
  for (int i = 0; i <= layers; ++i)
  {
    const double z = height * i / layers;
    const double shift = (i % 2) * 0.5;
    for (int j = 0; j < segments; ++j)
    {
      const double phi = 2.0 * Pi * (j + shift) / segments;
      mesh.points.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
    }
  }
  auto id = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < layers; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      // Rings alternate by half a step; counter-clockwise seen from outside.
      if (i % 2 == 0)
      {
        mesh.triangles.push_back({ id(i, j), id(i, j + 1), id(i + 1, j) });
        mesh.triangles.push_back({ id(i, j + 1), id(i + 1, j + 1), id(i + 1, j) });
      }
      else
      {
        mesh.triangles.push_back({ id(i, j), id(i, j + 1), id(i + 1, j + 1) });
        mesh.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i + 1, j) });
      }
    }
  }
  return mesh;
}

} // namespace fl::test
