// SPDX-License-Identifier: BSD-3-Clause
#include "flTriangleMesh.h"

#include "flParallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fl
{

namespace
{
/// The box of the points added; the zero box when none was.
class BoxOfPoints
{
public:
  void add(const Vec3& p)
  {
    Box.min = Box.min.cwiseMin(p);
    Box.max = Box.max.cwiseMax(p);
    Empty = false;
  }

  BoundingBox box() const { return Empty ? BoundingBox() : Box; }

private:
  BoundingBox Box{ Vec3::Constant(std::numeric_limits<double>::infinity()),
    Vec3::Constant(-std::numeric_limits<double>::infinity()) };
  bool Empty = true;
};
} // namespace

BoundingBox TriangleMesh::boundingBox() const
{
  BoxOfPoints box;
  for (const Triangle& t : triangles)
  {
    for (std::int32_t v : t)
    {
      box.add(points[v]);
    }
  }
  return box.box();
}

CoordinateFrame frameOf(const BoundingBox& box)
{
  CoordinateFrame frame;
  // Halves first: max - min overflows for a box wider than DBL_MAX.
  const Vec3 halfMin = 0.5 * box.min;
  const Vec3 halfMax = 0.5 * box.max;
  const double halfExtent = (halfMax - halfMin).maxCoeff();
  if (!(halfExtent > 0.0) || !std::isfinite(halfExtent))
  {
    return frame;
  }
  frame.centre = halfMin + halfMax;
  int exponent = 0;
  std::frexp(halfExtent, &exponent); // halfExtent = m * 2^exponent, m in [0.5, 1)
  // 2^1023 is the largest power of two: a box of subnormal size is scaled
  // as far as doubles allow.
  frame.scale = std::ldexp(1.0, std::min(-exponent, 1023));
  return frame;
}

BoundingBox finiteBoundingBox(const std::vector<Vec3>& points)
{
  BoxOfPoints box;
  for (const Vec3& p : points)
  {
    if (p.allFinite())
    {
      box.add(p);
    }
  }
  return box.box();
}

void moveToFrame(std::vector<Vec3>& points, const CoordinateFrame& frame)
{
  const Vec3 centre = frame.centre;
  const double s = frame.scale;
  // Shrinking: scale first (exact), so that p - centre cannot overflow.
  // Growing: translate first, so that p * s cannot overflow for a small part
  // far from the origin.
  const bool shrink = s < 1.0;
  const Vec3 scaledCentre = centre * s;
  parallelFor(0, points.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        Vec3& p = points[i];
        if (p.allFinite())
        {
          p = shrink ? Vec3(p * s - scaledCentre) : Vec3((p - centre) * s);
        }
      }
    });
}

TriangleGeometry computeTriangleGeometry(const TriangleMesh& mesh)
{
  const std::size_t n = mesh.triangles.size();
  TriangleGeometry g;
  g.normals.resize(n);
  g.areas.resize(n);
  g.barycentres.resize(n);
  parallelFor(0, n,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        const Triangle& t = mesh.triangles[i];
        const Vec3& a = mesh.points[t[0]];
        const Vec3& b = mesh.points[t[1]];
        const Vec3& c = mesh.points[t[2]];
        const Vec3 cross = (b - a).cross(c - a);
        const double norm = cross.norm();
        g.areas[i] = 0.5 * norm;
        g.normals[i] = norm > 0.0 ? Vec3(cross / norm) : Vec3::Zero();
        g.barycentres[i] = (a + b + c) / 3.0;
      }
    });
  return g;
}

namespace
{
std::string checkFatal(const TriangleMesh& mesh)
{
  if (mesh.triangles.empty())
  {
    return "the mesh has no triangles";
  }
  const auto nPoints = static_cast<std::int64_t>(mesh.points.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
  {
    for (std::int32_t v : mesh.triangles[i])
    {
      if (v < 0 || v >= nPoints)
      {
        std::ostringstream msg;
        msg << "triangle " << i << " uses vertex " << v << ", but the mesh has " << nPoints
            << " points";
        return msg.str();
      }
      if (!mesh.points[v].allFinite())
      {
        std::ostringstream msg;
        msg << "point " << v << " (used by triangle " << i << ") has a NaN or infinite coordinate";
        return msg.str();
      }
    }
  }
  return {};
}

/// Renumbers triangle corners to the smallest id among points with exactly
/// the same coordinates. Returns how many points were merged away.
std::size_t mergeCoincidentPoints(TriangleMesh& mesh)
{
  const std::size_t n = mesh.points.size();
  // Unused points may be NaN; they must stay out of the sort.
  std::vector<std::int32_t> order;
  order.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (mesh.points[i].allFinite())
    {
      order.push_back(static_cast<std::int32_t>(i));
    }
  }
  auto less = [&](std::int32_t a, std::int32_t b)
  {
    const Vec3& p = mesh.points[a];
    const Vec3& q = mesh.points[b];
    if (p.x() != q.x())
      return p.x() < q.x();
    if (p.y() != q.y())
      return p.y() < q.y();
    if (p.z() != q.z())
      return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::int32_t> representative(n, -1);
  std::size_t merged = 0;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const std::int32_t i = order[k];
    if (k > 0 && mesh.points[i] == mesh.points[order[k - 1]])
    {
      representative[i] = representative[order[k - 1]];
      ++merged;
    }
    else
    {
      representative[i] = i;
    }
  }
  if (merged > 0)
  {
    for (Triangle& t : mesh.triangles)
    {
      for (std::int32_t& v : t)
      {
        v = representative[v];
      }
    }
  }
  return merged;
}

bool hasRepeatedVertex(const Triangle& t)
{
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}
} // namespace

MeshDiagnostics prepareMesh(TriangleMesh& mesh, bool moveToOwnFrame)
{
  MeshDiagnostics d;
  d.error = checkFatal(mesh);
  if (!d.error.empty())
  {
    return d;
  }
  if (moveToOwnFrame)
  {
    d.frame = frameOf(mesh.boundingBox());
    moveToFrame(mesh.points, d.frame);
  }
  d.mergedPoints = mergeCoincidentPoints(mesh);

  // Sort triangles by their sorted vertex triple to find repeats in
  // O(n log n); the first occurrence (in file order) is kept.
  const std::size_t n = mesh.triangles.size();
  std::vector<std::pair<Triangle, std::int32_t>> keys(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    Triangle s = mesh.triangles[i];
    std::sort(s.begin(), s.end());
    keys[i] = { s, static_cast<std::int32_t>(i) };
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> keep(n, 1);
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::int32_t i = keys[k].second;
    if (hasRepeatedVertex(mesh.triangles[i]))
    {
      keep[i] = 0;
      ++d.collapsedTriangles;
    }
    else if (k > 0 && keys[k].first == keys[k - 1].first)
    {
      keep[i] = 0;
      ++d.duplicateTriangles;
    }
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (keep[i])
    {
      mesh.triangles[out++] = mesh.triangles[i];
    }
  }
  mesh.triangles.resize(out);
  if (mesh.triangles.empty())
  {
    d.error = "the mesh has no valid triangle (every triangle repeats a vertex)";
    return d;
  }

  std::vector<char> used(mesh.points.size(), 0);
  for (const Triangle& t : mesh.triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
    const Vec3& a = mesh.points[t[0]];
    if ((mesh.points[t[1]] - a).cross(mesh.points[t[2]] - a).squaredNorm() == 0.0)
    {
      ++d.zeroAreaTriangles;
    }
  }
  // Points merged away are unused now; they are reported as merged only.
  d.isolatedPoints =
    static_cast<std::size_t>(std::count(used.begin(), used.end(), 0)) - d.mergedPoints;
  return d;
}

std::string describeCleaning(const MeshDiagnostics& d)
{
  std::ostringstream msg;
  const char* sep = "";
  auto add = [&](std::size_t count, const char* what)
  {
    if (count > 0)
    {
      msg << sep << count << ' ' << what;
      sep = ", ";
    }
  };
  add(d.collapsedTriangles, "triangles with a repeated vertex removed");
  add(d.duplicateTriangles, "repeated triangles removed");
  add(d.zeroAreaTriangles, "zero-area triangles kept with a zero normal");
  add(d.mergedPoints, "coincident points merged");
  add(d.isolatedPoints, "isolated points ignored");
  return msg.str();
}

} // namespace fl
