// SPDX-License-Identifier: BSD-3-Clause
#include "flMath.h"
#include "flMeshEdges.h"
#include "flTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace fl;

namespace
{
bool onCubeEdge(const Vec3& p, const Vec3& q)
{
  // Both endpoints on at least two of the box's faces, on the same two.
  int shared = 0;
  for (int c = 0; c < 3; ++c)
  {
    const bool pLow = p[c] == 0.0, qLow = q[c] == 0.0, pHigh = p[c] == 1.0, qHigh = q[c] == 1.0;
    shared += (pLow && qLow) || (pHigh && qHigh);
  }
  return shared >= 2;
}
} // namespace

TEST(MeshEdges, ClosedBoxTopology)
{
  TriangleMesh mesh = test::box(4);
  ASSERT_TRUE(prepareMesh(mesh).error.empty());
  const MeshEdges edges = buildMeshEdges(mesh);
  // Closed surface of genus 0: E = 3F/2 and V - E + F = 2.
  EXPECT_EQ(edges.size(), 3 * mesh.triangles.size() / 2);
  EXPECT_EQ(static_cast<long>(mesh.points.size()) - static_cast<long>(edges.size()) +
              static_cast<long>(mesh.triangles.size()),
    2);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    ASSERT_EQ(edges.types[e], InteriorEdge);
    ASSERT_LT(edges.vertices[e][0], edges.vertices[e][1]);
    if (e > 0)
    {
      ASSERT_LT(edges.vertices[e - 1], edges.vertices[e]) << "edges must be sorted";
    }
    for (int k = 0; k < 2; ++k)
    {
      // The opposite vertex belongs to the triangle and is not on the edge.
      const Triangle& t = mesh.triangles[edges.triangle(e, k)];
      const std::int32_t o = edges.opposite(e, k);
      EXPECT_NE(std::find(t.begin(), t.end(), o), t.end());
      EXPECT_NE(o, edges.vertices[e][0]);
      EXPECT_NE(o, edges.vertices[e][1]);
    }
    // A consistently oriented closed mesh runs each edge once each way.
    EXPECT_NE(edges.forward[edges.triangleOffsets[e]], edges.forward[edges.triangleOffsets[e] + 1]);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    for (int s = 0; s < 3; ++s)
    {
      EXPECT_EQ(edges.triangleEdges[t][s],
        edges.find(mesh.triangles[t][s], mesh.triangles[t][(s + 1) % 3]));
    }
  }
}

TEST(MeshEdges, OrderIndependentOfTriangleOrderAndOrientation)
{
  TriangleMesh mesh = test::irregularPlane(10);
  prepareMesh(mesh);
  const MeshEdges reference = buildMeshEdges(mesh);
  TriangleMesh shuffled = mesh;
  std::mt19937 rng(3);
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), rng);
  for (Triangle& t : shuffled.triangles)
  {
    std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
  }
  const MeshEdges edges = buildMeshEdges(shuffled);
  EXPECT_EQ(edges.vertices, reference.vertices);
  EXPECT_EQ(edges.types, reference.types);
}

TEST(MeshEdges, BorderAndVertexIncidence)
{
  TriangleMesh mesh = test::irregularPlane(6);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  std::size_t borders = 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    borders += edges.types[e] == BorderEdge;
    EXPECT_EQ(edges.triangleCount(e), edges.types[e] == BorderEdge ? 1 : 2);
  }
  EXPECT_EQ(borders, 4u * 6u); // the square's perimeter
  std::size_t incidences = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    for (std::int32_t i = edges.vertexOffsets[v]; i < edges.vertexOffsets[v + 1]; ++i)
    {
      const auto& ev = edges.vertices[edges.vertexEdges[i]];
      EXPECT_TRUE(ev[0] == static_cast<std::int32_t>(v) || ev[1] == static_cast<std::int32_t>(v));
      ++incidences;
    }
  }
  EXPECT_EQ(incidences, 2 * edges.size());
}

TEST(MeshEdges, NonManifoldEdge)
{
  // Three triangles sharing edge (0, 1), a fin on a plane.
  TriangleMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0),
    Vec3(0.5, 0, 1) };
  mesh.triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  ASSERT_TRUE(prepareMesh(mesh).error.empty());
  const MeshEdges edges = buildMeshEdges(mesh);
  const std::int32_t e = edges.find(0, 1);
  ASSERT_GE(e, 0);
  EXPECT_EQ(edges.types[e], NonManifoldEdge);
  EXPECT_EQ(edges.triangleCount(e), 3);
  const auto angles = computeDihedralAngles(edges, computeTriangleGeometry(mesh));
  EXPECT_EQ(angles[e], 180.0);
}

TEST(MeshEdges, DihedralAnglesOfBoxAndCrease)
{
  TriangleMesh mesh = test::box(3);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const auto angles = computeDihedralAngles(edges, computeTriangleGeometry(mesh));
  std::size_t creases = 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    const bool crease =
      onCubeEdge(mesh.points[edges.vertices[e][0]], mesh.points[edges.vertices[e][1]]);
    creases += crease;
    EXPECT_NEAR(angles[e], crease ? 90.0 : 0.0, 1e-9) << "edge " << e;
  }
  EXPECT_EQ(creases, 12u * 3u);

  for (double crease : { 20.0, 45.0, 135.0 })
  {
    TriangleMesh folded = test::creasedPlane(6, crease);
    prepareMesh(folded);
    const MeshEdges fe = buildMeshEdges(folded);
    const TriangleGeometry g = computeTriangleGeometry(folded);
    const auto a = computeDihedralAngles(fe, g);
    for (std::size_t e = 0; e < fe.size(); ++e)
    {
      if (fe.types[e] != InteriorEdge)
      {
        EXPECT_EQ(a[e], 180.0);
        continue;
      }
      const bool onCrease =
        folded.points[fe.vertices[e][0]].x() == 0.0 && folded.points[fe.vertices[e][1]].x() == 0.0;
      EXPECT_NEAR(a[e], onCrease ? crease : 0.0, 1e-9);
      if (onCrease)
      {
        // Rising towards +z with outward normal +z: a concave fold.
        EXPECT_NEAR(std::abs(signedDihedralAngle(folded, fe, g, e)), fl::toRadians(crease), 1e-9);
      }
    }
  }
}

TEST(MeshEdges, SignedDihedralIsPositiveOnConvexBox)
{
  TriangleMesh mesh = test::box(2);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const TriangleGeometry g = computeTriangleGeometry(mesh);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    const double beta = signedDihedralAngle(mesh, edges, g, e);
    EXPECT_TRUE(std::abs(beta) < 1e-12 || std::abs(beta - fl::Pi / 2) < 1e-9) << beta;
  }
}

TEST(MeshEdges, FlippedTriangleDoesNotFakeACrease)
{
  TriangleMesh mesh = test::irregularPlane(5);
  prepareMesh(mesh);
  std::swap(mesh.triangles[7][0], mesh.triangles[7][1]); // inconsistent orientation
  const MeshEdges edges = buildMeshEdges(mesh);
  const auto angles = computeDihedralAngles(edges, computeTriangleGeometry(mesh));
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (edges.types[e] == InteriorEdge)
    {
      EXPECT_NEAR(angles[e], 0.0, 1e-9);
    }
  }
}

TEST(MeshEdges, AdjacencyAndTurningAngles)
{
  // A straight chain along x through vertex 1 and a right angle through 3.
  EXPECT_NEAR(turningAngle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(turningAngle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)), fl::Pi / 2, 1e-12);
  EXPECT_NEAR(turningAngle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0, 0)), fl::Pi, 1e-12);

  TriangleMesh mesh = test::box(2);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const EdgeAdjacency adj = computeEdgeAdjacency(mesh, edges);
  std::size_t expected = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    const std::size_t d = edges.vertexOffsets[v + 1] - edges.vertexOffsets[v];
    expected += d * (d - 1) / 2;
  }
  ASSERT_EQ(adj.pairs.size(), expected);
  for (std::size_t k = 0; k < adj.pairs.size(); ++k)
  {
    const auto [a, b] = adj.pairs[k];
    const std::int32_t v = adj.sharedVertex[k];
    EXPECT_LT(a, b);
    EXPECT_TRUE(edges.vertices[a][0] == v || edges.vertices[a][1] == v);
    EXPECT_TRUE(edges.vertices[b][0] == v || edges.vertices[b][1] == v);
    const double t = turningAngle(
      mesh.points[edges.otherVertex(a, v)], mesh.points[v], mesh.points[edges.otherVertex(b, v)]);
    EXPECT_DOUBLE_EQ(adj.turningAngle[k], t);
  }
}
