// SPDX-License-Identifier: BSD-3-Clause
#include "flMeshEdges.h"

#include "flMath.h"
#include "flParallel.h"

#include <algorithm>
#include <cmath>

namespace fl
{

namespace
{
/// One side of a triangle, filed under its smaller vertex.
struct HalfEdge
{
  std::int32_t larger;   // larger vertex id of the edge
  std::int32_t triangle; // triangle id
  std::int8_t side;      // 0: (t0,t1), 1: (t1,t2), 2: (t2,t0)
  bool operator<(const HalfEdge& o) const
  {
    return larger != o.larger ? larger < o.larger : triangle < o.triangle;
  }
};

/// Counting sort of the 3T half-edges by smaller vertex, then a sort of each
/// (short) bucket by larger vertex: linear in practice and deterministic.
void bucketHalfEdges(
  const TriangleMesh& mesh, std::vector<std::int32_t>& offsets, std::vector<HalfEdge>& halfEdges)
{
  const std::size_t nPoints = mesh.points.size();
  offsets.assign(nPoints + 1, 0);
  for (const Triangle& t : mesh.triangles)
  {
    for (int s = 0; s < 3; ++s)
    {
      ++offsets[std::min(t[s], t[(s + 1) % 3]) + 1];
    }
  }
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  halfEdges.resize(offsets[nPoints]);
  std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
  {
    const Triangle& t = mesh.triangles[i];
    for (int s = 0; s < 3; ++s)
    {
      const std::int32_t a = t[s], b = t[(s + 1) % 3];
      halfEdges[fill[std::min(a, b)]++] = { std::max(a, b), static_cast<std::int32_t>(i),
        static_cast<std::int8_t>(s) };
    }
  }
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    std::sort(halfEdges.begin() + offsets[v], halfEdges.begin() + offsets[v + 1]);
  }
}

void buildVertexEdges(std::size_t nPoints, MeshEdges& edges)
{
  edges.vertexOffsets.assign(nPoints + 1, 0);
  for (const auto& ev : edges.vertices)
  {
    ++edges.vertexOffsets[ev[0] + 1];
    ++edges.vertexOffsets[ev[1] + 1];
  }
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    edges.vertexOffsets[v + 1] += edges.vertexOffsets[v];
  }
  edges.vertexEdges.resize(edges.vertexOffsets[nPoints]);
  std::vector<std::int32_t> fill(edges.vertexOffsets.begin(), edges.vertexOffsets.end() - 1);
  // Edges are visited in increasing id, so each row ends up sorted.
  for (std::size_t e = 0; e < edges.vertices.size(); ++e)
  {
    edges.vertexEdges[fill[edges.vertices[e][0]]++] = static_cast<std::int32_t>(e);
    edges.vertexEdges[fill[edges.vertices[e][1]]++] = static_cast<std::int32_t>(e);
  }
}
} // namespace

std::int32_t MeshEdges::find(std::int32_t a, std::int32_t b) const
{
  if (a < 0 || b < 0 || a == b ||
      static_cast<std::size_t>(std::max(a, b)) + 1 >= vertexOffsets.size())
  {
    return -1;
  }
  const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
  for (std::int32_t i = vertexOffsets[lo]; i < vertexOffsets[lo + 1]; ++i)
  {
    const std::int32_t e = vertexEdges[i];
    if (vertices[e][0] == lo && vertices[e][1] == hi)
    {
      return e;
    }
  }
  return -1;
}

MeshEdges buildMeshEdges(const TriangleMesh& mesh)
{
  std::vector<std::int32_t> offsets;
  std::vector<HalfEdge> halfEdges;
  bucketHalfEdges(mesh, offsets, halfEdges);

  MeshEdges edges;
  const std::size_t nHalf = halfEdges.size();
  edges.vertices.reserve(nHalf / 2 + 1);
  edges.triangleOffsets.reserve(nHalf / 2 + 2);
  edges.incidentTriangles.resize(nHalf);
  edges.oppositeVertices.resize(nHalf);
  edges.forward.resize(nHalf);
  edges.triangleEdges.resize(mesh.triangles.size());
  edges.triangleOffsets.push_back(0);

  const std::size_t nPoints = mesh.points.size();
  std::size_t h = 0;
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    const std::size_t end = static_cast<std::size_t>(offsets[v + 1]);
    while (h < end)
    {
      const std::int32_t larger = halfEdges[h].larger;
      const auto e = static_cast<std::int32_t>(edges.vertices.size());
      edges.vertices.push_back({ static_cast<std::int32_t>(v), larger });
      for (; h < end && halfEdges[h].larger == larger; ++h)
      {
        const HalfEdge& he = halfEdges[h];
        const Triangle& t = mesh.triangles[he.triangle];
        edges.incidentTriangles[h] = he.triangle;
        edges.oppositeVertices[h] = t[(he.side + 2) % 3];
        edges.forward[h] = t[he.side] == static_cast<std::int32_t>(v);
        edges.triangleEdges[he.triangle][he.side] = e;
      }
      edges.triangleOffsets.push_back(static_cast<std::int32_t>(h));
    }
  }

  edges.types.resize(edges.vertices.size());
  for (std::size_t e = 0; e < edges.vertices.size(); ++e)
  {
    const int n = edges.triangleCount(e);
    edges.types[e] = n == 2 ? InteriorEdge : (n == 1 ? BorderEdge : NonManifoldEdge);
  }
  buildVertexEdges(nPoints, edges);
  return edges;
}

MeshEdges buildEdgesFromSegments(std::size_t numberOfPoints,
  std::vector<std::array<std::int32_t, 2>> segments, std::vector<std::uint8_t> types)
{
  MeshEdges edges;
  for (auto& s : segments)
  {
    if (s[0] > s[1])
    {
      std::swap(s[0], s[1]);
    }
  }
  edges.vertices = std::move(segments);
  edges.types = std::move(types);
  edges.triangleOffsets.assign(edges.vertices.size() + 1, 0);
  buildVertexEdges(numberOfPoints, edges);
  return edges;
}

double angleBetween(const Vec3& a, const Vec3& b)
{
  // atan2 keeps full precision near 0 and pi, where acos of a dot loses half the digits.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double turningAngle(const Vec3& a, const Vec3& v, const Vec3& b)
{
  const Vec3 in = v - a;
  const Vec3 out = b - v;
  if (in.squaredNorm() == 0.0 || out.squaredNorm() == 0.0)
  {
    return 0.0;
  }
  return angleBetween(in, out);
}

EdgeAdjacency computeEdgeAdjacency(const TriangleMesh& mesh, const MeshEdges& edges)
{
  // Pairs of vertex v occupy [first[v], first[v + 1]) in the same order as a
  // sequential walk (vertices in order, then (i, j) with i < j), so the
  // parallel fill gives the same arrays for any number of threads.
  const std::size_t nVertices = edges.vertexOffsets.empty() ? 0 : edges.vertexOffsets.size() - 1;
  std::vector<std::size_t> first(nVertices + 1, 0);
  for (std::size_t v = 0; v < nVertices; ++v)
  {
    const std::size_t d = edges.vertexOffsets[v + 1] - edges.vertexOffsets[v];
    first[v + 1] = first[v] + (d > 1 ? d * (d - 1) / 2 : 0);
  }
  EdgeAdjacency adj;
  adj.pairs.resize(first[nVertices]);
  adj.sharedVertex.resize(first[nVertices]);
  adj.turningAngle.resize(first[nVertices]);
  parallelFor(0, nVertices,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        const auto sv = static_cast<std::int32_t>(v);
        std::size_t k = first[v];
        for (std::int32_t i = edges.vertexOffsets[v]; i < edges.vertexOffsets[v + 1]; ++i)
        {
          const std::int32_t e1 = edges.vertexEdges[i];
          const Vec3& a = mesh.points[edges.otherVertex(e1, sv)];
          for (std::int32_t j = i + 1; j < edges.vertexOffsets[v + 1]; ++j, ++k)
          {
            const std::int32_t e2 = edges.vertexEdges[j];
            const Vec3& b = mesh.points[edges.otherVertex(e2, sv)];
            adj.pairs[k] = { e1, e2 };
            adj.sharedVertex[k] = sv;
            adj.turningAngle[k] = turningAngle(a, mesh.points[v], b);
          }
        }
      }
    });
  return adj;
}

Vec3 orientedNormal(const MeshEdges& edges, const TriangleGeometry& geometry, std::size_t e, int k)
{
  const std::int32_t first = edges.triangleOffsets[e];
  const Vec3& n = geometry.normals[edges.incidentTriangles[first + k]];
  // Two consistently oriented triangles run along their shared edge in
  // opposite directions; the same direction means one of them is flipped.
  const bool flipped = k > 0 && edges.forward[first + k] == edges.forward[first];
  return flipped ? Vec3(-n) : n;
}

void appendOppositeVertices(const MeshEdges& edges, std::size_t e, std::vector<std::int32_t>& out)
{
  if (!edges.incidentTriangles.empty())
  {
    for (int k = 0; k < edges.triangleCount(e); ++k)
    {
      out.push_back(edges.opposite(e, k));
    }
    return;
  }
  const std::int32_t a = edges.vertices[e][0];
  const std::int32_t b = edges.vertices[e][1];
  for (std::int32_t i = edges.vertexOffsets[a]; i < edges.vertexOffsets[a + 1]; ++i)
  {
    const std::int32_t c = edges.otherVertex(static_cast<std::size_t>(edges.vertexEdges[i]), a);
    if (c != b && edges.find(b, c) >= 0)
    {
      out.push_back(c);
    }
  }
}

std::vector<double> parallelCreaseAngles(
  const std::vector<Vec3>& points, const MeshEdges& edges, const std::vector<double>& dihedral)
{
  const double cos45 = std::sqrt(0.5);
  std::vector<double> out(edges.size(), 180.0);
  parallelFor(0, edges.size(),
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::int32_t> opposite;
      for (std::size_t e = begin; e < end; ++e)
      {
        if (edges.types[e] != InteriorEdge)
        {
          continue;
        }
        const std::int32_t a = edges.vertices[e][0];
        const std::int32_t b = edges.vertices[e][1];
        const Vec3 direction = points[b] - points[a];
        opposite.clear();
        appendOppositeVertices(edges, e, opposite);
        double largest = 0.0;
        for (const std::int32_t c : opposite)
        {
          for (std::int32_t i = edges.vertexOffsets[c]; i < edges.vertexOffsets[c + 1]; ++i)
          {
            const std::int32_t f = edges.vertexEdges[i];
            const std::int32_t x = edges.vertices[f][0];
            const std::int32_t y = edges.vertices[f][1];
            if (x == a || x == b || y == a || y == b || !(dihedral[f] > largest))
            {
              continue;
            }
            const Vec3 other = points[y] - points[x];
            if (std::abs(other.dot(direction)) >= cos45 * other.norm() * direction.norm())
            {
              largest = dihedral[f];
            }
          }
        }
        out[e] = largest;
      }
    });
  return out;
}

std::vector<double> computeDihedralAngles(const MeshEdges& edges, const TriangleGeometry& geometry)
{
  std::vector<double> angles(edges.size());
  parallelFor(0, edges.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t e = begin; e < end; ++e)
      {
        if (edges.types[e] != InteriorEdge)
        {
          angles[e] = 180.0;
          continue;
        }
        const Vec3 n0 = orientedNormal(edges, geometry, e, 0);
        const Vec3 n1 = orientedNormal(edges, geometry, e, 1);
        const bool degenerate = n0.squaredNorm() == 0.0 || n1.squaredNorm() == 0.0;
        angles[e] = degenerate ? 0.0 : angleBetween(n0, n1) * DegreesPerRadian;
      }
    });
  return angles;
}

double signedDihedralAngle(
  const TriangleMesh& mesh, const MeshEdges& edges, const TriangleGeometry& geometry, std::size_t e)
{
  if (edges.types[e] != InteriorEdge)
  {
    return 0.0;
  }
  const Vec3 n0 = orientedNormal(edges, geometry, e, 0);
  const Vec3 n1 = orientedNormal(edges, geometry, e, 1);
  if (n0.squaredNorm() == 0.0 || n1.squaredNorm() == 0.0)
  {
    return 0.0;
  }
  const double angle = angleBetween(n0, n1);
  // Convex when the second triangle's far vertex lies below the first
  // triangle's plane (on the side its normal points away from).
  const Vec3& onEdge = mesh.points[edges.vertices[e][0]];
  const double height = (mesh.points[edges.opposite(e, 1)] - onEdge).dot(n0);
  return height <= 0.0 ? angle : -angle;
}

TriangleOrientation consistentOrientation(const MeshEdges& edges)
{
  const std::size_t n = edges.triangleEdges.size();
  TriangleOrientation out;
  out.sign.assign(n, 0); // 0: not reached yet
  out.component.assign(n, -1);
  std::vector<std::int32_t> stack;
  for (std::size_t root = 0; root < n; ++root)
  {
    if (out.sign[root] != 0)
    {
      continue;
    }
    const auto id = static_cast<std::int32_t>(out.numberOfComponents++);
    out.sign[root] = 1;
    out.component[root] = id;
    stack.push_back(static_cast<std::int32_t>(root));
    while (!stack.empty())
    {
      const std::int32_t t = stack.back();
      stack.pop_back();
      for (std::int32_t e : edges.triangleEdges[t])
      {
        if (edges.types[e] != InteriorEdge)
        {
          continue; // orientation does not propagate through non-manifold edges
        }
        const std::int32_t first = edges.triangleOffsets[e];
        const int k = edges.incidentTriangles[first] == t ? 0 : 1;
        const std::int32_t other = edges.incidentTriangles[first + 1 - k];
        if (out.sign[other] != 0)
        {
          continue;
        }
        // Consistent neighbours run along their shared edge in opposite directions.
        const bool consistent = edges.forward[first] != edges.forward[first + 1];
        out.sign[other] = static_cast<std::int8_t>(consistent ? out.sign[t] : -out.sign[t]);
        out.component[other] = id;
        stack.push_back(other);
      }
    }
  }
  return out;
}

OutwardOrientation orientOutward(TriangleMesh& mesh, MeshEdges& edges)
{
  TriangleOrientation orientation = consistentOrientation(edges);
  const std::size_t nc = orientation.numberOfComponents;
  const std::size_t nt = mesh.triangles.size();
  // Signed volume of each component about its own area centroid: the same
  // value as about the origin for a closed component, and, for an open one,
  // a sign that rigid motions do not change.
  std::vector<double> area(nc, 0.0);
  std::vector<Vec3> centroid(nc, Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.triangles[t];
    const Vec3& a = mesh.points[tri[0]];
    const Vec3& b = mesh.points[tri[1]];
    const Vec3& c = mesh.points[tri[2]];
    const double at = 0.5 * (b - a).cross(c - a).norm();
    const std::int32_t k = orientation.component[t];
    area[k] += at;
    centroid[k] += at * (a + b + c) / 3.0;
  }
  for (std::size_t k = 0; k < nc; ++k)
  {
    if (area[k] > 0.0)
    {
      centroid[k] /= area[k];
    }
  }
  std::vector<double> volume(nc, 0.0);
  for (std::size_t t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.triangles[t];
    const std::int32_t k = orientation.component[t];
    const Vec3 a = mesh.points[tri[0]] - centroid[k];
    const Vec3 b = mesh.points[tri[1]] - centroid[k];
    const Vec3 c = mesh.points[tri[2]] - centroid[k];
    volume[k] += orientation.sign[t] * a.dot(b.cross(c)) / 6.0;
  }
  OutwardOrientation result;
  result.components = nc;
  for (std::size_t t = 0; t < nt; ++t)
  {
    const bool reverse = (orientation.sign[t] < 0) != (volume[orientation.component[t]] < 0.0);
    if (!reverse)
    {
      continue;
    }
    ++result.reversedTriangles;
    // (t0, t2, t1): the edges opposite to vertices 2, 0, 1 become
    // (t0, t2), (t2, t1), (t1, t0), i.e. the old third, second and first.
    Triangle& tri = mesh.triangles[t];
    std::swap(tri[1], tri[2]);
    std::swap(edges.triangleEdges[t][0], edges.triangleEdges[t][2]);
    for (std::int32_t e : edges.triangleEdges[t])
    {
      for (std::int32_t i = edges.triangleOffsets[e]; i < edges.triangleOffsets[e + 1]; ++i)
      {
        if (edges.incidentTriangles[i] == static_cast<std::int32_t>(t))
        {
          edges.forward[i] = edges.forward[i] ? 0 : 1;
        }
      }
    }
  }
  return result;
}

} // namespace fl
