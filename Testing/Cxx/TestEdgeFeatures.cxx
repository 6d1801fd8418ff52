// SPDX-License-Identifier: BSD-3-Clause
// The 43-dimensional edge feature vector (flEdgeFeatures, vtkEdgeFeatureVector),
// the saliency measure (flSaliency) and the F-score ranking.
#include "flEdgeFeatures.h"
#include "flGroundTruth.h"
#include "flMath.h"
#include "flMeshIO.h"
#include "flParallel.h"
#include "flSimd.h"
#include "flTestMeshes.h"
#include "flTestMeshesFeatures.h"
#include "flTestMeshesTPA.h"
#include "flTestPipelines.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkFeatureLinesIO.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>

using namespace fl;

namespace
{
using fl::Pi;

struct Prepared : test::PreparedMesh
{
  using PreparedMesh::PreparedMesh;

  const Vec3& point(std::size_t e, int k) const { return mesh.points[edges.vertices[e][k]]; }
};

/// Index of a feature by name (fails the test when absent).
std::size_t column(const EdgeFeatures& f, const std::string& name)
{
  const auto it = std::find(f.names.begin(), f.names.end(), name);
  EXPECT_NE(it, f.names.end()) << name;
  return static_cast<std::size_t>(it - f.names.begin());
}

/// Octahedron with vertices (+-a, 0, 0), (0, +-b, 0), (0, 0, +-c), outward.
TriangleMesh octahedron(double a, double b, double c)
{
  TriangleMesh mesh;
  mesh.points = { { a, 0, 0 }, { -a, 0, 0 }, { 0, b, 0 }, { 0, -b, 0 }, { 0, 0, c }, { 0, 0, -c } };
  for (int sx = 0; sx < 2; ++sx)
  {
    for (int sy = 0; sy < 2; ++sy)
    {
      for (int sz = 0; sz < 2; ++sz)
      {
        Triangle t = { sx, 2 + sy, 4 + sz };
        // Outward when the octant has an even number of negative signs.
        if ((sx + sy + sz) % 2 == 1)
        {
          std::swap(t[1], t[2]);
        }
        mesh.triangles.push_back(t);
      }
    }
  }
  return mesh;
}

const char* const DocumentedNames[] = { "cos_dihedral", "cos_opposite_vertex_normals",
  "min_cos_dihedral_at_vertices", "normal_variation", "cos_tpa_04", "cos_tpa_07", "cos_tpa_10",
  "cos_tpa_13", "cos_tpa_16", "cos_tpa_19", "cos_tpa_22", "cos_tpa_25", "cos_tpa_28", "kmin_01",
  "kmax_01", "kgauss_01", "kmean_01", "kmax_minus_kmin_01", "kmin_05", "kmax_05", "kgauss_05",
  "kmean_05", "kmax_minus_kmin_05", "kmin_09", "kmax_09", "kgauss_09", "kmean_09",
  "kmax_minus_kmin_09", "kmin_13", "kmax_13", "kgauss_13", "kmean_13", "kmax_minus_kmin_13",
  "kmin_17", "kmax_17", "kgauss_17", "kmean_17", "kmax_minus_kmin_17", "saliency_01", "saliency_05",
  "saliency_09", "saliency_13", "saliency_17" };
} // namespace

TEST(EdgeFeatures, FortyThreeDocumentedNamesInAStableOrder)
{
  const std::vector<std::string> names = edgeFeatureNames();
  ASSERT_EQ(names.size(), 43u);
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    EXPECT_EQ(names[i], DocumentedNames[i]) << "feature " << i;
  }
  EXPECT_EQ(EdgeFeatureVersion, 1);
  const std::vector<EdgeFeatureGroup> groups = edgeFeatureGroups();
  ASSERT_EQ(groups.size(), 43u);
  EXPECT_EQ(std::count(groups.begin(), groups.end(), EdgeFeatureGroup::FirstFour), 4);
  EXPECT_EQ(std::count(groups.begin(), groups.end(), EdgeFeatureGroup::TangentPlane), 9);
  EXPECT_EQ(std::count(groups.begin(), groups.end(), EdgeFeatureGroup::Curvature), 25);
  EXPECT_EQ(std::count(groups.begin(), groups.end(), EdgeFeatureGroup::Saliency), 5);
  EXPECT_EQ(groups[3], EdgeFeatureGroup::FirstFour);
  EXPECT_EQ(groups[12], EdgeFeatureGroup::TangentPlane);
  EXPECT_EQ(groups[37], EdgeFeatureGroup::Curvature);
  EXPECT_EQ(groups[38], EdgeFeatureGroup::Saliency);

  // Names follow the parameters that change values.
  EdgeFeatureParameters p;
  p.tangentPlane.scales = { 2.5, 30 };
  p.tangentPlane.reference = ScaleReference::Diagonal;
  p.curvatureScales = { 3 };
  p.curvature.sign = CurvatureSign::Absolute;
  p.saliencyCurvature = SaliencyCurvature::Mean;
  const std::vector<std::string> other = edgeFeatureNames(p);
  ASSERT_EQ(other.size(), 4u + 2u + 5u + 1u);
  EXPECT_EQ(other[4], "cos_tpa_2p5_diag");
  EXPECT_EQ(other[5], "cos_tpa_30_diag");
  EXPECT_EQ(other[6], "kmin_03_diag_abs");
  EXPECT_EQ(other[10], "kmax_minus_kmin_03_diag_abs");
  EXPECT_EQ(other[11], "saliency_03_diag_abs_mean");
}

TEST(EdgeFeatures, InvalidParametersAreRefused)
{
  const Prepared p(test::box(2));
  EdgeFeatureParameters bad;
  bad.curvatureScales = { 5, 1 };
  EXPECT_NE(checkEdgeFeatureParameters(bad), "");
  EXPECT_THROW(p.features(bad), std::invalid_argument);
  bad = {};
  bad.curvatureScales.clear();
  EXPECT_NE(checkEdgeFeatureParameters(bad), "");
  bad = {};
  bad.tangentPlane.acceptanceAngle = 200;
  EXPECT_NE(checkEdgeFeatureParameters(bad), "");
  bad = {};
  bad.saliency.scaleFactor = 0;
  EXPECT_NE(checkEdgeFeatureParameters(bad), "");
  EXPECT_EQ(checkEdgeFeatureParameters({}), "");
  // Geometry of another mesh.
  const Prepared q(test::box(3));
  EXPECT_THROW(computeEdgeFeatures(p.mesh, p.edges, q.geometry), std::invalid_argument);
}

TEST(EdgeFeatures, OctahedronFirstFourByHand)
{
  // Faces x/a + y/b + z/c = 1 (per octant): normals (sx/a, sy/b, sz/c) / L,
  // equal areas. Two faces across an x-y edge differ in the z sign, etc.
  const double a = 1.0, b = 1.5, c = 2.0;
  const Prepared p(octahedron(a, b, c));
  ASSERT_EQ(p.edges.size(), 12u);
  const double L2 = 1 / (a * a) + 1 / (b * b) + 1 / (c * c);
  const double L = std::sqrt(L2);
  const double cosXY = (1 / (a * a) + 1 / (b * b) - 1 / (c * c)) / L2;
  const double cosXZ = (1 / (a * a) + 1 / (c * c) - 1 / (b * b)) / L2;
  const double cosYZ = (1 / (b * b) + 1 / (c * c) - 1 / (a * a)) / L2;
  // Vertex normals are the axes by symmetry; normal variation n_v . n_f.
  const double nv[3] = { 1 / a / L, 1 / b / L, 1 / c / L };
  // Minimum cos dihedral at the vertices of each axis.
  const double minCos[3] = { std::min(cosXY, cosXZ), std::min(cosXY, cosYZ),
    std::min(cosXZ, cosYZ) };
  const EdgeFeatures f = p.features();
  ASSERT_EQ(f.numberOfFeatures, 43u);
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    const int axis0 = p.edges.vertices[e][0] / 2, axis1 = p.edges.vertices[e][1] / 2;
    ASSERT_NE(axis0, axis1);
    const int other = 3 - axis0 - axis1; // the axis of the opposite vertices
    const double cosDihedral = other == 2 ? cosXY : other == 1 ? cosXZ : cosYZ;
    EXPECT_NEAR(f.at(e, 0), cosDihedral, 1e-12) << "edge " << e;
    // The opposite vertices are +-other: opposite normals.
    EXPECT_NEAR(f.at(e, 1), -1.0, 1e-12);
    EXPECT_NEAR(f.at(e, 2), 0.5 * (minCos[axis0] + minCos[axis1]), 1e-12);
    EXPECT_NEAR(f.at(e, 3), 0.5 * (nv[axis0] + nv[axis1]), 1e-12);
  }
  // Vertex normals and normal variation directly.
  const std::vector<Vec3> vn =
    areaWeightedVertexNormals(p.mesh, p.edges, p.geometry.normals, p.geometry.areas);
  EXPECT_NEAR((vn[4] - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((vn[3] - Vec3(0, -1, 0)).norm(), 0.0, 1e-12);
  const std::vector<double> variation =
    normalVariation(p.mesh, p.edges, p.geometry.normals, p.geometry.areas, vn);
  EXPECT_NEAR(variation[0], nv[0], 1e-12);
  EXPECT_NEAR(variation[5], nv[2], 1e-12);
}

TEST(EdgeFeatures, CreaseByHandAndBordersAreMinusOne)
{
  const double crease = 40.0;
  const Prepared p(test::creasedPlane(24, crease));
  const EdgeFeatures f = p.features();
  const double cosCrease = std::cos(crease * Pi / 180.0);
  // Side of a vertex: -1 flat half, 0 on the crease (x == 0 exactly), +1 tilted half.
  auto side = [&](std::int32_t v)
  {
    const double x = p.mesh.points[v].x();
    return x == 0.0 ? 0 : (x < 0.0 ? -1 : 1);
  };
  std::vector<char> touchesBorder(p.mesh.points.size(), 0);
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    if (p.edges.types[e] != InteriorEdge)
    {
      touchesBorder[p.edges.vertices[e][0]] = touchesBorder[p.edges.vertices[e][1]] = 1;
    }
  }
  int creaseEdges = 0, borders = 0, nearCrease = 0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    const std::int32_t v0 = p.edges.vertices[e][0], v1 = p.edges.vertices[e][1];
    if (p.edges.types[e] == BorderEdge)
    {
      ++borders;
      EXPECT_EQ(f.at(e, 0), -1.0);
      EXPECT_EQ(f.at(e, 1), -1.0);
      EXPECT_EQ(f.at(e, 2), -1.0); // both endpoints are on a border edge
      for (std::size_t s = 4; s < 13; ++s)
      {
        EXPECT_EQ(f.at(e, s), -1.0) << f.names[s];
      }
      continue;
    }
    // cos_tpa_XX is the cos of the TangentPlaneAngle column.
    for (std::size_t s = 0; s < 9; ++s)
    {
      EXPECT_NEAR(f.at(e, 4 + s), std::cos(f.tangentPlaneAngles.at(e, s) * Pi / 180.0), 1e-12);
    }
    if (touchesBorder[v0] || touchesBorder[v1])
    {
      continue;
    }
    const int s0 = side(v0), s1 = side(v1);
    if (s0 == 0 && s1 == 0)
    {
      ++creaseEdges;
      EXPECT_NEAR(f.at(e, 0), cosCrease, 1e-9);
      // Opposite vertices lie one on each half: their normals are the halves'.
      EXPECT_NEAR(f.at(e, 1), cosCrease, 1e-9);
      EXPECT_NEAR(f.at(e, 2), cosCrease, 1e-9);
      // n_v lies between the two half normals: the smaller dot is at most cos(crease / 2).
      EXPECT_LE(f.at(e, 3), std::cos(0.5 * crease * Pi / 180.0) + 1e-12);
      EXPECT_GT(f.at(e, 3), cosCrease);
      // The tangent-plane angle sees the crease at every scale (clean mesh).
      for (std::size_t s = 4; s < 13; ++s)
      {
        EXPECT_NEAR(f.at(e, s), cosCrease, 0.02) << f.names[s];
      }
    }
    else if ((s0 == 0) != (s1 == 0))
    {
      ++nearCrease;
      EXPECT_NEAR(f.at(e, 0), 1.0, 1e-9);
      EXPECT_NEAR(f.at(e, 2), 0.5 * (1.0 + cosCrease), 1e-9);
    }
    else if (s0 == s1)
    {
      // Both endpoints off the crease: flat neighbourhood of each endpoint.
      EXPECT_NEAR(f.at(e, 0), 1.0, 1e-9);
      EXPECT_NEAR(f.at(e, 2), 1.0, 1e-9);
      EXPECT_NEAR(f.at(e, 3), 1.0, 1e-9);
    }
  }
  EXPECT_GT(creaseEdges, 10);
  EXPECT_GT(nearCrease, 20);
  EXPECT_GT(borders, 50);
}

TEST(EdgeFeatures, NormalVariationNextToARightAngle)
{
  // Box: every edge on a box crease has both endpoints on creases, where
  // n_v is between (or, at corners, among) perpendicular face normals.
  const Prepared p(test::box(6));
  const EdgeFeatures f = p.features();
  const std::vector<double> dihedral = computeDihedralAngles(p.edges, p.geometry);
  int creases = 0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    if (dihedral[e] > 89.0)
    {
      ++creases;
      EXPECT_NEAR(f.at(e, 0), 0.0, 1e-12);
      EXPECT_LE(f.at(e, 3), std::cos(Pi / 4) + 1e-12);
    }
  }
  EXPECT_EQ(creases, 12 * 6);
}

TEST(EdgeFeatures, PlaneIsFlatEverywhere)
{
  const Prepared p(test::tiltedPlane(20));
  const EdgeFeatures f = p.features();
  int interior = 0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    for (std::size_t i = 13; i < 43; ++i)
    {
      ASSERT_NEAR(f.at(e, i), 0.0, 1e-9) << f.names[i] << " edge " << e;
    }
    if (p.edges.types[e] != InteriorEdge)
    {
      continue;
    }
    ++interior;
    EXPECT_NEAR(f.at(e, 0), 1.0, 1e-12);
    EXPECT_NEAR(f.at(e, 1), 1.0, 1e-12);
    EXPECT_NEAR(f.at(e, 3), 1.0, 1e-12);
  }
  EXPECT_GT(interior, 500);
}

TEST(EdgeFeatures, SphereCurvaturesAreOneOverRAndSaliencyVanishes)
{
  const double R = 2.0;
  const Prepared p(test::icoSphere(R, 4));
  const EdgeFeatures f = p.features();
  ASSERT_NEAR(f.referenceLength, 2 * R, 1e-9);
  ASSERT_EQ(f.curvatureRadii.size(), 5u);
  EXPECT_NEAR(f.curvatureRadii[4], 0.17 * 2 * R, 1e-12);
  double worst = 0.0, worstSaliency = 0.0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    for (std::size_t s = 0; s < 5; ++s)
    {
      const std::size_t k = 13 + 5 * s;
      worst = std::max({ worst, std::abs(f.at(e, k) * R - 1), std::abs(f.at(e, k + 1) * R - 1),
        std::abs(f.at(e, k + 2) * R * R - 1) / 2, std::abs(f.at(e, k + 3) * R - 1),
        std::abs(f.at(e, k + 4) * R) });
      worstSaliency = std::max(worstSaliency, f.at(e, 38 + s) * R);
      ASSERT_GE(f.at(e, 38 + s), 0.0);
    }
  }
  EXPECT_LT(worst, 0.03);
  // The curvature is constant up to the estimator's few-percent ripple.
  EXPECT_LT(worstSaliency, 0.01);
  // Written inward, the sphere is oriented outward again before any
  // feature (fl::orientOutward, as the filters do): the same signed
  // curvatures; absolute ones do not depend on it anyway.
  TriangleMesh inward = p.mesh;
  for (Triangle& t : inward.triangles)
  {
    std::swap(t[1], t[2]);
  }
  const Prepared q(inward, true);
  const EdgeFeatures g = q.features();
  EXPECT_NEAR(g.at(0, column(g, "kmax_09")), f.at(0, column(f, "kmax_09")), 1e-12);
  EXPECT_NEAR(g.at(0, column(g, "kmin_09")), f.at(0, column(f, "kmin_09")), 1e-12);
  EdgeFeatureParameters absolute;
  absolute.curvature.sign = CurvatureSign::Absolute;
  const EdgeFeatures h = q.features(absolute);
  EXPECT_NEAR(h.at(0, column(h, "kmean_09_abs")), f.at(0, column(f, "kmean_09")), 1e-12);
}

TEST(EdgeFeatures, CylinderCurvaturesAreOneOverRAndZero)
{
  const double R = 1.5, height = 6.0;
  const Prepared p(test::cylinder(R, height, 96, 80)); // edges ~ 0.1
  EdgeFeatureParameters parameters;
  parameters.tangentPlane.scales = { 4 }; // not under test here
  const EdgeFeatures f = p.features(parameters);
  ASSERT_EQ(f.numberOfFeatures, 4u + 1u + 25u + 5u);
  ASSERT_NEAR(f.referenceLength, 2 * R, 1e-3);
  const std::size_t curvature = 5, saliency = 30;
  int checked = 0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    const double z0 = std::min(p.point(e, 0).z(), p.point(e, 1).z());
    const double z1 = std::max(p.point(e, 0).z(), p.point(e, 1).z());
    for (std::size_t s = 0; s < 5; ++s)
    {
      // Only edges whose curvature balls (at least 3 x the longest edge),
      // and the saliency's surround of twice that, stay off the open ends.
      const double ball = std::max(f.curvatureRadii[s], 0.35);
      if (z0 < 3 * ball || z1 > height - 3 * ball)
      {
        continue;
      }
      ++checked;
      const std::size_t k = curvature + 5 * s;
      EXPECT_NEAR(f.at(e, k) * R, 0.0, 0.03) << f.names[k];
      EXPECT_NEAR(f.at(e, k + 1) * R, 1.0, 0.03) << f.names[k + 1];
      EXPECT_NEAR(f.at(e, k + 2) * R * R, 0.0, 0.03) << f.names[k + 2];
      EXPECT_NEAR(f.at(e, k + 3) * R, 0.5, 0.03) << f.names[k + 3];
      EXPECT_NEAR(f.at(e, k + 4) * R, 1.0, 0.06) << f.names[k + 4];
      EXPECT_LT(f.at(e, saliency + s) * R, 0.01) << f.names[saliency + s];
    }
  }
  EXPECT_GT(checked, 1000);
}

/// Open prism: a regular n-gon extruded along z in `layers` bands, each
/// quad split by a diagonal: facet edges along z of dihedral 360 / n.
TriangleMesh prism(int n, int layers)
{
  TriangleMesh mesh;
  for (int j = 0; j <= layers; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * Pi * i / n;
      mesh.points.push_back({ std::cos(a), std::sin(a), 4.0 * j / layers });
    }
  }
  for (int j = 0; j < layers; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const std::int32_t p00 = j * n + i, p10 = j * n + (i + 1) % n;
      const std::int32_t p01 = p00 + n, p11 = p10 + n;
      mesh.triangles.push_back({ p00, p10, p11 });
      mesh.triangles.push_back({ p00, p11, p01 });
    }
  }
  return mesh;
}

TEST(EdgeFeatures, ParallelCreaseOfEdgeLinesIsTheMeshOnes)
{
  // Edge lines keep no triangles: their opposite vertices are the common
  // neighbours of the two endpoints. On these meshes those are exactly the
  // triangles' ones, so the parallel creases are the same to the bit.
  for (const bool tube : { true, false })
  {
    const Prepared mesh(tube ? prism(24, 6) : test::creasedPlane(16, 15.0, 0.0));
    const std::vector<double> dihedral = computeDihedralAngles(mesh.edges, mesh.geometry);
    const MeshEdges lines = buildEdgesFromSegments(
      mesh.mesh.points.size(), mesh.edges.vertices, std::vector<std::uint8_t>(mesh.edges.types));
    const std::vector<double> fromMesh =
      parallelCreaseAngles(mesh.mesh.points, mesh.edges, dihedral);
    EXPECT_EQ(parallelCreaseAngles(mesh.mesh.points, lines, dihedral), fromMesh);
    std::vector<std::int32_t> a, b;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    {
      a.clear();
      b.clear();
      appendOppositeVertices(mesh.edges, e, a);
      appendOppositeVertices(lines, e, b);
      std::sort(a.begin(), a.end());
      ASSERT_EQ(a, b) << "edge " << e;
    }
    // The 15-degree facets of the 24-gon read 15 beside each other; the
    // 15-degree crease between planes reads 0 away from the border.
    const double largest = *std::max_element(fromMesh.begin(), fromMesh.end());
    EXPECT_NEAR(largest, 180.0, 1e-9); // border edges
    int readsItsOwnAngle = 0;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    {
      if (mesh.edges.types[e] == InteriorEdge && std::abs(dihedral[e] - 15.0) < 1e-6)
      {
        readsItsOwnAngle += std::abs(fromMesh[e] - 15.0) < 1e-6 ? 1 : 0;
      }
    }
    EXPECT_EQ(readsItsOwnAngle, tube ? 24 * 6 : 0);
  }
}

TEST(EdgeFeatures, ParallelCreaseTellsACreaseFromACoarseCylinder)
{
  EdgeFeatureParameters parameters = edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
  parameters.tangentPlane.scales = { 4 }; // not under test here
  parameters.parallelCrease = true;
  // A 30-degree crease between two planes: nothing parallel at the
  // opposite vertices away from the border.
  const Prepared crease(test::creasedPlane(16, 30.0, 0.0));
  const EdgeFeatures c = crease.features(parameters);
  ASSERT_EQ(c.names[c.numberOfFeatures - 2], "parallel_crease_deg");
  const std::size_t k = column(c, "parallel_crease_deg");
  int creases = 0;
  for (std::size_t e = 0; e < crease.edges.size(); ++e)
  {
    const double y0 = std::min(crease.point(e, 0).y(), crease.point(e, 1).y());
    const double y1 = std::max(crease.point(e, 0).y(), crease.point(e, 1).y());
    if (crease.edges.types[e] != InteriorEdge)
    {
      EXPECT_EQ(c.at(e, k), 180.0);
    }
    else if (std::abs(c.dihedralAngles[e] - 30.0) < 1e-6 && y0 > 0.2 && y1 < 1.8)
    {
      ++creases;
      EXPECT_EQ(c.at(e, k), 0.0) << "crease edge " << e;
    }
  }
  EXPECT_GT(creases, 20);
  // The facet edges of a 12-gon prism are 30-degree creases too, each with
  // the next one at its opposite vertices: the feature reads 30 there.
  const Prepared tube(prism(12, 10));
  const EdgeFeatures t = tube.features(parameters);
  int facets = 0;
  for (std::size_t e = 0; e < tube.edges.size(); ++e)
  {
    if (tube.edges.types[e] == InteriorEdge && std::abs(t.dihedralAngles[e] - 30.0) < 1e-6)
    {
      ++facets;
      EXPECT_NEAR(t.at(e, k), 30.0, 1e-6) << "facet edge " << e;
    }
  }
  EXPECT_EQ(facets, 12 * 10);
  // In its own group before the mesh context; in no feature set, and the
  // other features do not change with it.
  const std::vector<EdgeFeatureGroup> groups = edgeFeatureGroups(parameters);
  ASSERT_EQ(groups.size(), t.numberOfFeatures);
  EXPECT_EQ(groups[groups.size() - 2], EdgeFeatureGroup::ParallelCrease);
  EXPECT_STREQ(edgeFeatureGroupName(groups[groups.size() - 2]), "parallel crease");
  parameters.parallelCrease = false;
  const EdgeFeatures without = tube.features(parameters);
  ASSERT_EQ(without.numberOfFeatures, t.numberOfFeatures - 1);
  for (std::size_t e = 0; e < tube.edges.size(); ++e)
  {
    for (std::size_t i = 0; i < without.numberOfFeatures; ++i)
    {
      ASSERT_EQ(without.at(e, i), t.at(e, i < k ? i : i + 1)) << e << " " << i;
    }
  }
  for (EdgeFeatureSet set :
    { EdgeFeatureSet::Paper, EdgeFeatureSet::Degrees, EdgeFeatureSet::Invariant })
  {
    const std::vector<std::string> names = edgeFeatureNames(edgeFeatureSetParameters(set));
    EXPECT_EQ(std::count(names.begin(), names.end(), "parallel_crease_deg"), 0);
  }
}

TEST(EdgeFeatures, MeanNormalAnglesAreTheEstimatorsAtTheSmallestScales)
{
  EdgeFeatureParameters parameters = edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
  const Prepared crease(test::creasedPlane(24, 40.0, 0.3));
  const EdgeFeatures without = crease.features(parameters);
  parameters.meanNormalAngle = true;
  const EdgeFeatures with = crease.features(parameters);
  ASSERT_EQ(with.numberOfFeatures, without.numberOfFeatures + MeanNormalFeatureScales);
  // After the other groups, before the mesh context, which stays last.
  const std::vector<EdgeFeatureGroup> groups = edgeFeatureGroups(parameters);
  const std::size_t first = without.numberOfFeatures - 1;
  for (std::size_t k = 0; k < MeanNormalFeatureScales; ++k)
  {
    const std::string scale = k == 0 ? "02" : k == 1 ? "04" : "06";
    EXPECT_EQ(with.names[first + k], "mna_" + scale + "_rg_deg");
    EXPECT_EQ(groups[first + k], EdgeFeatureGroup::MeanNormal);
  }
  EXPECT_STREQ(edgeFeatureGroupName(EdgeFeatureGroup::MeanNormal), "mean normal");
  EXPECT_EQ(with.names.back(), "local_median_dihedral_deg");
  const std::size_t nScales = parameters.tangentPlane.scales.size();
  ASSERT_EQ(with.tangentPlaneAngles.meanNormalDegrees.size(), crease.edges.size() * nScales);
  for (std::size_t e = 0; e < crease.edges.size(); ++e)
  {
    for (std::size_t i = 0; i < without.numberOfFeatures; ++i)
    {
      const std::size_t j = i < first ? i : i + MeanNormalFeatureScales;
      ASSERT_EQ(without.at(e, i), with.at(e, j)) << e << " " << i;
    }
    for (std::size_t k = 0; k < MeanNormalFeatureScales; ++k)
    {
      ASSERT_EQ(with.at(e, first + k), with.tangentPlaneAngles.meanNormalDegrees[e * nScales + k]);
    }
  }
  for (EdgeFeatureSet set :
    { EdgeFeatureSet::Paper, EdgeFeatureSet::Degrees, EdgeFeatureSet::Invariant })
  {
    EXPECT_FALSE(edgeFeatureSetParameters(set).meanNormalAngle) << edgeFeatureSetName(set);
  }
}

TEST(EdgeFeatures, SaliencyIsPositiveNextToACreaseAndZeroFarFromIt)
{
  const Prepared p(test::creasedPlane(80, 60.0, 0.3));
  EdgeFeatureParameters parameters;
  parameters.tangentPlane.scales = { 4 }; // not under test here
  const EdgeFeatures f = p.features(parameters);
  const std::size_t s01 = column(f, "saliency_01");
  double longest = 0.0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    longest = std::max(longest, (p.point(e, 1) - p.point(e, 0)).norm());
  }
  // Curvature is zero beyond one ball from the crease (the y axis), and the
  // saliency's surround reaches two balls: zero beyond three.
  const double ball = std::max(f.curvatureRadii[0], 3.0 * longest);
  const Vec3 axis(0, 1, 0);
  double nearMin = std::numeric_limits<double>::infinity(), farMax = 0.0;
  int near = 0, far = 0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    const double y = std::min(p.point(e, 0).y(), p.point(e, 1).y());
    if (y < 0.5 || y > 1.5)
    {
      continue; // away from the borders across the crease
    }
    const double d = std::min(test::distanceToLine(p.point(e, 0), Vec3::Zero(), axis),
      test::distanceToLine(p.point(e, 1), Vec3::Zero(), axis));
    if (p.point(e, 0).x() == 0.0 && p.point(e, 1).x() == 0.0)
    {
      ++near;
      nearMin = std::min(nearMin, f.at(e, s01));
    }
    else if (d > 3.0 * ball + 1e-9)
    {
      ++far;
      farMax = std::max(farMax, f.at(e, s01));
    }
  }
  ASSERT_GT(near, 10);
  ASSERT_GT(far, 100);
  EXPECT_GT(nearMin, 0.1);
  EXPECT_LT(farMax, 1e-12);
}

TEST(EdgeFeatures, OneAndTwoThreadsGiveTheSameNumbers)
{
  const Prepared p(test::withNoise(test::creasedPlane(60, 45.0), 0.5, 5));
  initializeParallel(1);
  const EdgeFeatures one = p.features();
  initializeParallel(test::parallelThreads());
  const EdgeFeatures two = p.features();
  ASSERT_EQ(one.values.size(), two.values.size());
  std::size_t differences = 0;
  for (std::size_t i = 0; i < one.values.size(); ++i)
  {
    differences += one.values[i] != two.values[i];
  }
  EXPECT_EQ(differences, 0u);
  // Noise makes every group vary (no constant column on a noisy mesh).
  for (std::size_t i = 0; i < one.numberOfFeatures; ++i)
  {
    double lo = one.at(0, i), hi = lo;
    for (std::size_t e = 0; e < p.edges.size(); ++e)
    {
      lo = std::min(lo, one.at(e, i));
      hi = std::max(hi, one.at(e, i));
    }
    EXPECT_GT(hi - lo, 1e-6) << one.names[i];
  }
}

TEST(Saliency, GaussianMeanByHand)
{
  // Points at distances 0, 1, 3 from the centre with values 2, 5, 100; s = 1:
  // the cut at 2s drops the third, weights 1 and exp(-1/2).
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 3, 0 } };
  const std::vector<double> values = { 2, 5, 100 };
  // The portable sums, to the last bits; the vector ones (float
  // exponentials) within their tolerance of the values' range.
  GaussianMean g(points, values);
  g.setPortable(true);
  const GaussianMean vector(points, values);
  for (const double s : { 1.0, 2.0 })
  {
    EXPECT_NEAR(
      vector.mean(Vec3::Zero(), s), g.mean(Vec3::Zero(), s), 98.0 * VectorisedSaliencyTolerance);
  }
  const double w = std::exp(-0.5);
  EXPECT_NEAR(g.mean(Vec3::Zero(), 1.0), (2 + 5 * w) / (1 + w), 1e-14);
  // s = 2: all three within 4, weights 1, exp(-1/8), exp(-9/8).
  const double w1 = std::exp(-1.0 / 8), w3 = std::exp(-9.0 / 8);
  EXPECT_NEAR(g.mean(Vec3::Zero(), 2.0), (2 + 5 * w1 + 100 * w3) / (1 + w1 + w3), 1e-12);
  double centre = 0, surround = 0;
  g.centreAndSurround(Vec3::Zero(), 1.0, centre, surround);
  EXPECT_NEAR(centre, g.mean(Vec3::Zero(), 1.0), 1e-14);
  EXPECT_NEAR(surround, g.mean(Vec3::Zero(), 2.0), 1e-12);
  // Excluded points take no part.
  GaussianMean h(points, values, { 1, 0, 1 });
  h.setPortable(true);
  EXPECT_NEAR(h.mean(Vec3::Zero(), 2.0), (2 + 100 * w3) / (1 + w3), 1e-12);
  EXPECT_EQ(h.mean(Vec3(50, 0, 0), 1.0), 0.0);
}

namespace
{
/// A jittered n x n grid of the unit square with the field
/// |x - 0.5| + 0.3 sin(6 y), a crease of it along x = 0.5; with jump, the
/// values also step up by 1 within 0.6 / n of that line.
void jitteredSquare(int n, bool jump, std::vector<Vec3>& points, std::vector<double>& values)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const Vec3 p((i + 0.5 + jitter(random)) / n, (j + 0.5 + jitter(random)) / n, 0.0);
      points.push_back(p);
      const double crease = std::abs(p.x() - 0.5);
      values.push_back(
        crease + 0.3 * std::sin(6.0 * p.y()) + (jump && crease < 0.6 / n ? 1.0 : 0.0));
    }
  }
}

/// Both GaussianMeans give the same bits at this centre and s.
void expectSameSums(const GaussianMean& a, const GaussianMean& b, const Vec3& centre, double s)
{
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
  a.centreAndSurround(centre, s, a0, a1);
  b.centreAndSurround(centre, s, b0, b1);
  EXPECT_EQ(a0, b0);
  EXPECT_EQ(a1, b1);
}
} // namespace

TEST(Saliency, NodeSumsFollowTheExactSums)
{
  // A jittered 300 x 300 grid of the unit square with a smooth field and a
  // crease of it (|x - 0.5|); at s = 0.05 the cut of the surround holds
  // about 5,600 points, and nodes of up to 0.3 s (inner) and 0.6 s (outer)
  // enter through their moments.
  std::vector<Vec3> points;
  std::vector<double> values;
  jitteredSquare(300, false, points, values);
  const GaussianMean exact(points, values);
  const GaussianMean approximate(points, values, {}, 0.3);
  double largest = 0.0;
  for (int k = 0; k < 50; ++k)
  {
    const Vec3 centre = points[(k * 7919) % points.size()];
    double exactCentre = 0, exactSurround = 0, centre1 = 0, surround1 = 0;
    exact.centreAndSurround(centre, 0.05, exactCentre, exactSurround);
    approximate.centreAndSurround(centre, 0.05, centre1, surround1);
    largest =
      std::max({ largest, std::abs(centre1 - exactCentre), std::abs(surround1 - exactSurround) });
  }
  // The values span about 1.1; the moments' error is far below the
  // saliency's own scale, but not zero (the nodes were used).
  EXPECT_LT(largest, 2e-4);
  EXPECT_GT(largest, 0.0);
  // A tolerance of 0 is the exact sum, to the bit.
  expectSameSums(GaussianMean(points, values, {}, 0.0), exact, points[123], 0.05);
}

TEST(Saliency, CutNodesFollowTheExactSums)
{
  // The grid of NodeSumsFollowTheExactSums, 600 x 600: at s = 0.05 the cut
  // of the surround holds about 22,600 points and its band (nodes across
  // the cuts of up to 0.1 s and 0.2 s) is taken from the nodes' radial
  // spread instead of point by point.
  std::vector<Vec3> points;
  std::vector<double> values;
  jitteredSquare(600, true, points, values);
  const GaussianMean exact(points, values);
  const GaussianMean nodes(points, values, {}, 0.3);
  const GaussianMean cut(points, values, {}, 0.3, 0.1);
  double largestNodes = 0.0, largestCut = 0.0, largestSaliency = 0.0;
  for (int k = 0; k < 60; ++k)
  {
    // Centres over the field, a third of them next to the crease.
    Vec3 centre = points[(k * 7919) % points.size()];
    if (k % 3 == 0)
    {
      centre.x() = 0.5 + 0.002 * (k % 7);
    }
    double e0 = 0, e1 = 0, n0 = 0, n1 = 0, c0 = 0, c1 = 0;
    exact.centreAndSurround(centre, 0.05, e0, e1);
    nodes.centreAndSurround(centre, 0.05, n0, n1);
    cut.centreAndSurround(centre, 0.05, c0, c1);
    largestNodes = std::max({ largestNodes, std::abs(n0 - e0), std::abs(n1 - e1) });
    largestCut = std::max({ largestCut, std::abs(c0 - e0), std::abs(c1 - e1) });
    largestSaliency = std::max(largestSaliency, std::abs(std::abs(c0 - c1) - std::abs(e0 - e1)));
  }
  std::printf("largest error: node sums %.3g, with the cut nodes %.3g (saliency %.3g)\n",
    largestNodes, largestCut, largestSaliency);
  // The values span about 2: the band's estimate keeps the means within
  // 2.5e-4 of them (1.7e-4 measured), well above the node sums' own error
  // (6e-6), so the cut nodes were used.
  EXPECT_LT(largestCut, 2.5e-4);
  EXPECT_LT(largestSaliency, 2.5e-4);
  EXPECT_GT(largestCut, 5.0 * largestNodes);
  // A cut tolerance without a node tolerance is the exact sum, to the bit.
  expectSameSums(GaussianMean(points, values, {}, 0.0, 0.1), exact, points[123], 0.05);
}

TEST(Saliency, VectorLanesFollowThePortableSums)
{
  // The single points summed four at a time (AVX2) against one at a time,
  // with and without the node sums: the same means to rounding.
  if (!simd::avx2())
  {
    GTEST_SKIP() << "no AVX2 on this processor: only the portable sums run";
  }
  std::vector<Vec3> points;
  std::vector<double> values;
  jitteredSquare(300, true, points, values);
  for (const double tolerance : { 0.0, 0.3 })
  {
    GaussianMean lanes(points, values, {}, tolerance, 0.1);
    GaussianMean portable(points, values, {}, tolerance, 0.1);
    portable.setPortable(true);
    double largest = 0.0, differing = 0.0;
    for (int k = 0; k < 50; ++k)
    {
      const Vec3 centre = points[(k * 7919) % points.size()];
      for (const double s : { 0.004, 0.05 })
      {
        double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
        lanes.centreAndSurround(centre, s, a0, a1);
        portable.centreAndSurround(centre, s, b0, b1);
        largest = std::max({ largest, std::abs(a0 - b0), std::abs(a1 - b1) });
        differing += (a0 != b0) + (a1 != b1);
      }
    }
    // The values span about 2; the two paths add in different orders and
    // the vector one takes its exponentials in float.
    EXPECT_LT(largest, 2.0 * VectorisedSaliencyTolerance) << "node tolerance " << tolerance;
    EXPECT_GT(differing, 0.0) << "node tolerance " << tolerance;
  }
}

TEST(Saliency, CentresWalkingTogetherGetTheirOwnSums)
{
  // Up to MaximumLanes centres in one walk of the tree, each with its own
  // scale (one of them 0, one far outside the points): the same bits as
  // one centre at a time, exact and approximate.
  std::vector<Vec3> points;
  std::vector<double> values;
  jitteredSquare(200, true, points, values);
  for (const double tolerance : { 0.0, 0.3 })
  {
    const GaussianMean gaussian(points, values, {}, tolerance, 0.1);
    constexpr int lanes = GaussianMean::MaximumLanes;
    std::array<Vec3, lanes> centres;
    std::array<double, lanes> scales, inner, outer;
    for (int l = 0; l < lanes; ++l)
    {
      centres[l] = points[(l * 7919 + 100) % points.size()];
      scales[l] = 0.01 + 0.01 * l;
    }
    scales[2] = 0.0;
    centres[5] = Vec3(40, 0, 0);
    for (int count = 1; count <= lanes; ++count)
    {
      gaussian.centresAndSurrounds(
        count, centres.data(), scales.data(), inner.data(), outer.data());
      for (int l = 0; l < count; ++l)
      {
        double one = -1, two = -1;
        gaussian.centreAndSurround(centres[l], scales[l], one, two);
        EXPECT_EQ(inner[l], one) << "lane " << l << " of " << count;
        EXPECT_EQ(outer[l], two) << "lane " << l << " of " << count;
        if (l == 2 || l == 5)
        {
          EXPECT_EQ(one, 0.0);
          EXPECT_EQ(two, 0.0);
        }
        else
        {
          EXPECT_GT(std::abs(one - two), 0.0);
        }
      }
    }
    EXPECT_THROW(
      gaussian.centresAndSurrounds(0, centres.data(), scales.data(), inner.data(), outer.data()),
      std::invalid_argument);
    EXPECT_THROW(gaussian.centresAndSurrounds(
                   lanes + 1, centres.data(), scales.data(), inner.data(), outer.data()),
      std::invalid_argument);
  }
}

TEST(Saliency, NewValuesOnTheSameTreeGiveTheSameSums)
{
  // setValues keeps the tree and redoes the sums: the same bits as a
  // GaussianMean built anew with the new values (some points left out).
  std::vector<Vec3> points;
  std::vector<double> first, second;
  jitteredSquare(150, false, points, first);
  jitteredSquare(150, true, points, second);
  points.resize(first.size());
  std::vector<char> include(points.size(), 1);
  for (std::size_t i = 0; i < include.size(); i += 7)
  {
    include[i] = 0;
  }
  for (const double tolerance : { 0.0, 0.3 })
  {
    GaussianMean reused(points, first, include, tolerance, 0.1);
    reused.setValues(second);
    const GaussianMean fresh(points, second, include, tolerance, 0.1);
    for (int k = 0; k < 20; ++k)
    {
      expectSameSums(reused, fresh, points[(k * 7919) % points.size()], 0.05);
    }
    EXPECT_THROW(reused.setValues(std::vector<double>(10, 0.0)), std::invalid_argument);
  }
  // The per-mesh entry point refuses Gaussians built over other points.
  const TriangleMesh cube = fl::test::box(4);
  std::vector<double> radius(cube.points.size(), 0.5), values(cube.points.size());
  for (std::size_t v = 0; v < values.size(); ++v)
  {
    values[v] = cube.points[v].x() * cube.points[v].y();
  }
  std::vector<char> some(cube.points.size(), 1);
  some[0] = 0;
  const GaussianMean other(cube.points, values, some);
  EXPECT_THROW(computeSaliency(cube, other, radius, SaliencyParameters{}), std::invalid_argument);
  const GaussianMean all(cube.points, values, saliencyPoints(radius));
  const std::vector<double> once = computeSaliency(cube, all, radius, SaliencyParameters{});
  EXPECT_EQ(once, computeSaliency(cube, values, radius, SaliencyParameters{}));
  EXPECT_GT(*std::max_element(once.begin(), once.end()), 0.0);
}

TEST(SpatialOrder, IsAPermutationThatKeepsNeighboursTogether)
{
  std::vector<Vec3> points;
  std::vector<double> values;
  jitteredSquare(200, false, points, values);
  // Shuffled, so that the input order carries no locality.
  std::mt19937 random(5);
  std::shuffle(points.begin(), points.end(), random);
  const std::vector<std::int32_t> order = spatialOrder(points);
  ASSERT_EQ(order.size(), points.size());
  std::vector<char> seen(points.size(), 0);
  for (std::int32_t i : order)
  {
    ASSERT_GE(i, 0);
    ASSERT_LT(static_cast<std::size_t>(i), points.size());
    EXPECT_FALSE(seen[i]);
    seen[i] = 1;
  }
  // Mean step between consecutive points: about one grid spacing (1/200)
  // along the curve, against about 0.52 in the shuffled order.
  const auto meanStep = [&](const auto& at)
  {
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
    {
      total += (points[at(i)] - points[at(i - 1)]).norm();
    }
    return total / static_cast<double>(points.size() - 1);
  };
  const double ordered = meanStep([&](std::size_t i) { return order[i]; });
  const double shuffled = meanStep([](std::size_t i) { return i; });
  EXPECT_LT(ordered, 2.5 / 200);
  EXPECT_GT(shuffled, 0.4);
  // Depends on the points only; no points, no order.
  EXPECT_EQ(spatialOrder(points), order);
  EXPECT_TRUE(spatialOrder({}).empty());
  EXPECT_EQ(spatialOrder({ Vec3(1, 2, 3) }), std::vector<std::int32_t>{ 0 });
  // Points that are not finite (unused ones may be) rank with the lowest
  // corner of the finite ones' box, ties by position.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(spatialOrder({ Vec3(1, 1, 1), Vec3(nan, 0, 0), Vec3(0, 0, 0), Vec3(0, inf, 0) }),
    (std::vector<std::int32_t>{ 1, 2, 3, 0 }));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(spatialOrder({ Vec3(1000 * tiny, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0) }),
    (std::vector<std::int32_t>{ 1, 2, 0 }));
  const double huge = std::numeric_limits<double>::max();
  EXPECT_EQ(spatialOrder({ Vec3(huge, huge, huge), Vec3(-huge, -huge, -huge) }),
    (std::vector<std::int32_t>{ 1, 0 }));
}

TEST(FScore, HandComputedSample)
{
  // Column 0: positives 1 2 3, negatives 0 0 1 3. Means 2, 1, 10/7;
  // numerator (4/7)^2 + (3/7)^2 = 25/49; variances 2/2 = 1 and 6/3 = 2.
  // Column 1 constant; column 2 separates the classes with constant values.
  const std::vector<std::uint8_t> labels = { 1, 1, 1, 0, 0, 0, 0 };
  const std::vector<double> samples = { 1, 7, 5, 2, 7, 5, 3, 7, 5, 0, 7, 1, 0, 7, 1, 1, 7, 1, 3, 7,
    1 };
  const std::vector<double> f = fScores(samples, 3, labels);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_NEAR(f[0], 25.0 / 147.0, 1e-15);
  EXPECT_EQ(f[1], 0.0);
  EXPECT_TRUE(std::isinf(f[2]));
  // One positive only: undefined.
  const std::vector<double> g = fScores({ 1, 2, 3, 4 }, 1, std::vector<std::uint8_t>{ 1, 0, 0, 0 });
  EXPECT_TRUE(std::isnan(g[0]));
  // Table 1 statistics: sample standard deviation, non-finite values ignored.
  const SummaryStatistics s = summarize({ 1, 2, std::numeric_limits<double>::quiet_NaN(), 3, 4 });
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.minimum, 1.0);
  EXPECT_EQ(s.maximum, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sdev, std::sqrt(5.0 / 3.0), 1e-15);
}

TEST(FScore, DihedralRanksAboveCurvatureOnACleanCrease)
{
  const Prepared p(test::creasedPlane(30, 50.0));
  const EdgeFeatures f = p.features();
  std::vector<std::uint8_t> labels(p.edges.size());
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    labels[e] = p.point(e, 0).x() == 0.0 && p.point(e, 1).x() == 0.0;
  }
  const std::vector<double> scores = fScores(f.values, f.numberOfFeatures, labels);
  EXPECT_GT(scores[0], 1.0);
  EXPECT_GT(scores[0], scores[column(f, "kmax_17")]);
}

TEST(EdgeFeatureVector, FilterWritesNamedFeaturesReadByTheSvm)
{
  const TriangleMesh mesh = test::withNoise(test::creasedPlane(16, 30.0), 0.5, 2);
  vtkNew<vtkEdgeFeatureVector> filter;
  // The paper's 43 features (the filter's defaults, the invariant set:
  // TestInvariance.cxx).
  filter->SetFeatureSet(vtkEdgeFeatureVector::FEATURES_PAPER);
  filter->SetInputData(test::toPolyData(mesh));
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* features = out->GetCellData()->GetArray("EdgeFeatures");
  ASSERT_NE(features, nullptr);
  ASSERT_EQ(features->GetNumberOfComponents(), 43);
  for (int i = 0; i < 43; ++i)
  {
    EXPECT_STREQ(features->GetComponentName(i), DocumentedNames[i]);
  }
  vtkDataArray* tpa = out->GetCellData()->GetArray("TangentPlaneAngle");
  ASSERT_NE(tpa, nullptr);
  ASSERT_EQ(tpa->GetNumberOfComponents(), 9);
  EXPECT_STREQ(tpa->GetComponentName(0), "4%");
  vtkDataArray* dihedral = out->GetCellData()->GetArray("DihedralAngle");
  ASSERT_NE(dihedral, nullptr);
  EXPECT_EQ(
    out->GetFieldData()->GetArray("EdgeFeaturesVersion")->GetComponent(0, 0), EdgeFeatureVersion);
  // vtkTangentPlaneAngle's field data too, with the radii of the scales.
  vtkDataArray* radii = out->GetFieldData()->GetArray("TangentPlaneAngleRadii");
  vtkDataArray* side = out->GetFieldData()->GetArray("TangentPlaneAngleReferenceLength");
  ASSERT_NE(radii, nullptr);
  ASSERT_NE(side, nullptr);
  ASSERT_EQ(radii->GetNumberOfTuples(), 9);
  EXPECT_DOUBLE_EQ(radii->GetComponent(8, 0), 0.28 * side->GetComponent(0, 0));
  EXPECT_DOUBLE_EQ(out->GetFieldData()->GetArray("EdgeFeaturesCurvatureRadii")->GetComponent(4, 0),
    0.17 * side->GetComponent(0, 0));

  // Same numbers as the algorithm on the same mesh, oriented as the
  // filter orients it, edge for edge.
  const Prepared p(mesh, true);
  const EdgeFeatures f = p.features();
  ASSERT_EQ(features->GetNumberOfTuples(), static_cast<vtkIdType>(p.edges.size()));
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    for (int i = 0; i < 43; ++i)
    {
      ASSERT_EQ(features->GetComponent(static_cast<vtkIdType>(e), i), f.at(e, i));
    }
    ASSERT_EQ(tpa->GetComponent(static_cast<vtkIdType>(e), 3), f.tangentPlaneAngles.at(e, 3));
    ASSERT_NEAR(
      std::cos(dihedral->GetTuple1(static_cast<vtkIdType>(e)) * Pi / 180), f.at(e, 0), 1e-12);
  }

  // What the SVM stages read back.
  std::vector<double> values;
  std::vector<std::string> names;
  int version = 0;
  std::string error;
  ASSERT_TRUE(vtkSVMEdgeClassifier::ReadEdgeFeatures(out, values, names, version, error)) << error;
  EXPECT_EQ(names, edgeFeatureNames());
  EXPECT_EQ(version, EdgeFeatureVersion);
  EXPECT_EQ(values, f.values);
}

TEST(EdgeFeatureVector, BadInputAndParameters)
{
  vtkNew<vtkEdgeFeatureVector> filter;
  filter->SetFeatureSet(vtkEdgeFeatureVector::FEATURES_PAPER);
  filter->SetAngleEncoding(vtkEdgeFeatureVector::ANGLES_DEGREES);
  filter->SetMeshContext(1);
  filter->SetInputData(test::toPolyData(test::box(3)));
  filter->SetScaleReference(7);
  EXPECT_NE(test::updateAndCaptureError(filter).find("ScaleReference"), std::string::npos);
  filter->SetScaleReference(vtkEdgeFeatureVector::SMALLEST_SIDE);
  filter->SetSaliencyCurvature(3);
  EXPECT_NE(test::updateAndCaptureError(filter).find("SaliencyCurvature"), std::string::npos);
  filter->SetSaliencyCurvature(vtkEdgeFeatureVector::SALIENCY_MEAN);
  filter->SetAngleEncoding(2);
  EXPECT_NE(test::updateAndCaptureError(filter).find("AngleEncoding 2"), std::string::npos);
  filter->SetAngleEncoding(vtkEdgeFeatureVector::ANGLES_DEGREES);
  filter->RemoveAllCurvatureScales();
  EXPECT_NE(test::updateAndCaptureError(filter).find("curvature scale"), std::string::npos);
  filter->AddCurvatureScale(2);
  filter->AddCurvatureScale(8);
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  vtkDataArray* features = filter->GetOutput()->GetCellData()->GetArray("EdgeFeatures");
  ASSERT_NE(features, nullptr);
  // The mesh-context feature (on by default) comes last.
  EXPECT_EQ(features->GetNumberOfComponents(), 4 + 9 + 10 + 2 + 1);
  EXPECT_STREQ(features->GetComponentName(4 + 9 + 10 + 1), "saliency_08_mean");
  EXPECT_STREQ(features->GetComponentName(4 + 9 + 10 + 2), "mesh_median_dihedral_deg");

  // Edge lines (no triangles) are refused.
  vtkNew<vtkEdgeFeatureVector> again;
  again->SetInputData(filter->GetOutput());
  EXPECT_NE(test::updateAndCaptureError(again), "");
  // An empty mesh too.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkEdgeFeatureVector> none;
  none->SetInputData(empty);
  EXPECT_NE(test::updateAndCaptureError(none), "");
}

TEST(EdgeFeatures, NonManifoldAndDegenerateTrianglesGiveFiniteValues)
{
  // Three triangles on edge (0, 1) (a fin), plus a zero-area triangle.
  TriangleMesh mesh = test::box(3);
  const auto base = static_cast<std::int32_t>(mesh.points.size());
  const std::int32_t v0 = mesh.triangles[0][0];
  mesh.points.push_back({ 0.5, 0.5, 2.0 });
  mesh.points.push_back(0.5 * (mesh.points[v0] + mesh.points[base])); // collinear
  const Triangle fin = { v0, mesh.triangles[0][1], base };
  mesh.triangles.push_back(fin);
  mesh.triangles.push_back({ v0, base + 1, base });
  const Prepared p(mesh);
  const std::int32_t e = p.edges.find(fin[0], fin[1]);
  ASSERT_GE(e, 0);
  ASSERT_EQ(p.edges.types[e], NonManifoldEdge);
  const EdgeFeatures f = p.features();
  EXPECT_EQ(f.at(e, 0), -1.0);
  EXPECT_EQ(f.at(e, 1), -1.0);
  EXPECT_EQ(f.at(e, 4), -1.0);
  for (double v : f.values)
  {
    ASSERT_TRUE(std::isfinite(v));
  }
}

TEST(EdgeFeatures, LocalMedianDihedralIsTheMedianOverTheNeighboursEdges)
{
  // Distinct made-up angles, so that the median names the neighbourhood.
  const Prepared p(test::irregularPlane(7));
  const std::size_t n = p.edges.size();
  std::vector<double> angles(n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 90.0);
  for (double& a : angles)
  {
    a = uniform(rng);
  }
  const std::vector<double> local = localMedianDihedral(p.edges, angles);
  ASSERT_EQ(local.size(), n);
  const std::vector<double> quarter = localDihedralQuantile(p.edges, angles, 0.25);
  const std::vector<double> tenth = localDihedralQuantile(p.edges, angles, 0.1);
  EXPECT_EQ(localDihedralQuantile(p.edges, angles, 0.5), local);
  // Reference by brute force over the edge list: the endpoints and every
  // vertex joined to one of them, then every interior edge touching those.
  int borderOnly = 0;
  int quarterBelowMedian = 0;
  for (std::size_t e = 0; e < n; ++e)
  {
    std::vector<char> near(p.mesh.points.size(), 0);
    near[p.edges.vertices[e][0]] = near[p.edges.vertices[e][1]] = 1;
    for (const auto& v : p.edges.vertices)
    {
      for (int k = 0; k < 2; ++k)
      {
        if (v[k] == p.edges.vertices[e][0] || v[k] == p.edges.vertices[e][1])
        {
          near[v[1 - k]] = 1;
        }
      }
    }
    std::vector<double> ring;
    for (std::size_t f = 0; f < n; ++f)
    {
      if (p.edges.types[f] == InteriorEdge &&
          (near[p.edges.vertices[f][0]] || near[p.edges.vertices[f][1]]))
      {
        ring.push_back(angles[f]);
      }
    }
    ASSERT_FALSE(ring.empty());
    std::sort(ring.begin(), ring.end());
    EXPECT_EQ(local[e], ring[ring.size() / 2]) << "edge " << e;
    const auto at = [&](double q)
    { return ring[std::min(static_cast<std::size_t>(q * ring.size()), ring.size() - 1)]; };
    EXPECT_EQ(quarter[e], at(0.25)) << "edge " << e;
    EXPECT_EQ(tenth[e], at(0.1)) << "edge " << e;
    quarterBelowMedian += quarter[e] < local[e] ? 1 : 0;
    borderOnly += p.edges.types[e] != InteriorEdge ? 1 : 0;
  }
  EXPECT_GT(borderOnly, 0); // border edges get their interior neighbours' median too
  EXPECT_EQ(quarterBelowMedian, static_cast<int>(n)); // distinct angles

  // A clean 40-degree crease between two planes: the flat edges outnumber
  // it everywhere, so the context is 0 on the crease as elsewhere, while
  // the mesh-wide median of a noisy copy's patch would not be.
  const Prepared creased(test::creasedPlane(24, 40.0));
  const EdgeFeatures f = creased.features(edgeFeatureSetParameters(EdgeFeatureSet::Invariant));
  const std::size_t c = column(f, "local_median_dihedral_deg");
  EXPECT_EQ(c + 1, f.numberOfFeatures);
  double largest = 0.0;
  for (std::size_t e = 0; e < creased.edges.size(); ++e)
  {
    largest = std::max(largest, f.values[e * f.numberOfFeatures + c]);
  }
  EXPECT_LT(largest, 1e-6);
}

TEST(EdgeFeatures, LocalContextFollowsTheNoiseOfItsPlace)
{
  // Half of a plane moved by noise: the context is high there and 0 on the
  // clean half, where a mesh-wide median gives one value to both.
  TriangleMesh mesh = test::irregularPlane(30);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (Vec3& point : mesh.points)
  {
    if (point.x() > 0.6)
    {
      point.z() += noise(rng);
    }
  }
  const Prepared p(mesh);
  EdgeFeatureParameters local = edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
  EdgeFeatureParameters global = local;
  global.localContext = false;
  const EdgeFeatures fl = p.features(local), fg = p.features(global);
  const std::size_t cl = column(fl, "local_median_dihedral_deg");
  const std::size_t cg = column(fg, "mesh_median_dihedral_deg");
  double cleanMax = 0.0, noisyMin = 180.0;
  for (std::size_t e = 0; e < p.edges.size(); ++e)
  {
    const double x0 = p.point(e, 0).x(), x1 = p.point(e, 1).x();
    const double value = fl.values[e * fl.numberOfFeatures + cl];
    if (std::max(x0, x1) < 0.4)
    {
      cleanMax = std::max(cleanMax, value);
    }
    if (std::min(x0, x1) > 0.8)
    {
      noisyMin = std::min(noisyMin, value);
    }
    EXPECT_EQ(fg.values[e * fg.numberOfFeatures + cg], fg.values[cg]);
  }
  EXPECT_LT(cleanMax, 1e-6);
  EXPECT_GT(noisyMin, 5.0); // noise of 0.3 grid spacings
}

TEST(EdgeFeatures, FeatureNamesOfAModelGiveBackTheirSet)
{
  for (EdgeFeatureSet set :
    { EdgeFeatureSet::Paper, EdgeFeatureSet::Degrees, EdgeFeatureSet::Invariant })
  {
    for (int variant = 0; variant < 8; ++variant)
    {
      const bool parallel = (variant & 1) != 0, meanNormal = (variant & 2) != 0;
      EdgeFeatureParameters written = edgeFeatureSetParameters(set);
      written.parallelCrease = parallel;
      written.meanNormalAngle = meanNormal;
      // The invariant set's models before the local context named the
      // mesh-wide one; the other sets have only that.
      if ((variant & 4) != 0)
      {
        if (set != EdgeFeatureSet::Invariant)
        {
          continue;
        }
        written.localContext = false;
      }
      EdgeFeatureSet found = EdgeFeatureSet::Paper;
      EdgeFeatureParameters read;
      ASSERT_TRUE(matchFeatureNames(edgeFeatureNames(written), found, read))
        << edgeFeatureSetName(set);
      // The paper's names are also the degrees set's with cosines and no
      // mesh context, which is tried first: the same features either way.
      EXPECT_TRUE(
        found == set || (set == EdgeFeatureSet::Paper && found == EdgeFeatureSet::Degrees))
        << edgeFeatureSetName(set);
      EXPECT_EQ(edgeFeatureNames(read), edgeFeatureNames(written));
      EXPECT_EQ(read.parallelCrease, parallel);
      EXPECT_EQ(read.meanNormalAngle, meanNormal);
      EXPECT_EQ(read.angles, written.angles);
      EXPECT_EQ(read.meshContext, written.meshContext);
      EXPECT_EQ(read.localContext, written.localContext);
    }
  }
  // A quantile of the local context other than the median is in the name,
  // and the name gives it back.
  for (double q : { 0.25, 0.01, 0.99 })
  {
    EdgeFeatureParameters written = edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
    written.localContext = true;
    written.localContextQuantile = q;
    EXPECT_EQ(checkEdgeFeatureParameters(written), "");
    const std::vector<std::string> names = edgeFeatureNames(written);
    EXPECT_EQ(names.back(), localContextName(q));
    EdgeFeatureSet found = EdgeFeatureSet::Paper;
    EdgeFeatureParameters read;
    ASSERT_TRUE(matchFeatureNames(names, found, read)) << q;
    EXPECT_EQ(found, EdgeFeatureSet::Invariant);
    EXPECT_TRUE(read.localContext);
    EXPECT_DOUBLE_EQ(read.localContextQuantile, q);
  }
  EXPECT_EQ(localContextName(0.25), "local_q25_dihedral_deg");
  EXPECT_EQ(localContextName(0.05), "local_q05_dihedral_deg");
  EXPECT_EQ(localContextName(0.5), "local_median_dihedral_deg");
  for (double bad : { 0.0, 1.0, 0.333, -0.25, std::nan("") })
  {
    EdgeFeatureParameters p = edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
    p.localContextQuantile = bad;
    EXPECT_NE(checkEdgeFeatureParameters(p).find("local context quantile"), std::string::npos)
      << bad;
  }
  EXPECT_EQ(edgeFeatureNames(edgeFeatureSetParameters(EdgeFeatureSet::Invariant)).back(),
    "local_median_dihedral_deg");
  EXPECT_EQ(edgeFeatureNames(edgeFeatureSetParameters(EdgeFeatureSet::Degrees)).back(),
    "mesh_median_dihedral_deg");
  std::vector<std::string> names =
    edgeFeatureNames(edgeFeatureSetParameters(EdgeFeatureSet::Invariant));
  names.erase(names.begin()); // no set lacks the dihedral angle
  EdgeFeatureSet found;
  EdgeFeatureParameters read;
  EXPECT_FALSE(matchFeatureNames(names, found, read));
  EXPECT_FALSE(matchFeatureNames({ "cos_dihedral", "kmax_01" }, found, read));
}
