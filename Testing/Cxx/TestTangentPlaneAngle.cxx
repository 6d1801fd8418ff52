// SPDX-License-Identifier: BSD-3-Clause
#include "flMath.h"
#include "flMeshEdges.h"
#include "flMeshIO.h"
#include "flParallel.h"
#include "flTangentPlaneAngle.h"
#include "flTestMeshes.h"
#include "flTestMeshesTPA.h"
#include "flTestPipelines.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkFeatureLinesIO.h"
#include "vtkTangentPlaneAngle.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <thread>

using namespace fl;

namespace
{
constexpr double ToDegrees = fl::DegreesPerRadian;

/// A prepared mesh with everything the estimator needs.
struct Prepared : test::PreparedMesh
{
  std::vector<double> dihedral;

  explicit Prepared(TriangleMesh m, bool asFilters = false)
    : PreparedMesh(std::move(m), asFilters)
    , dihedral(computeDihedralAngles(edges, geometry))
  {
  }

  TangentPlaneAngles estimate(const TangentPlaneAngleParameters& p) const
  {
    return estimateTangentPlaneAngles(mesh, edges, geometry, p);
  }

  std::vector<double> radii(const TangentPlaneAngleParameters& p) const
  {
    return scaleRadii(p, scaleReferenceLength(mesh, edges, p.reference));
  }

  Vec3 midpoint(std::size_t e) const
  {
    return 0.5 * (mesh.points[edges.vertices[e][0]] + mesh.points[edges.vertices[e][1]]);
  }

  /// True when both endpoints lie on the line {x = x0, z = z0} (parallel to y).
  bool onLineAlongY(std::size_t e, double x0, double z0) const
  {
    for (std::int32_t v : edges.vertices[e])
    {
      const Vec3& p = mesh.points[v];
      if (std::hypot(p.x() - x0, p.z() - z0) > 1e-12)
      {
        return false;
      }
    }
    return true;
  }
};

/// Statistics of |error| over a set of edges.
struct ErrorStats
{
  std::vector<double> errors;
  void add(double error) { errors.push_back(std::abs(error)); }
  std::size_t count() const { return errors.size(); }
  double mean() const
  {
    double sum = 0.0;
    for (double e : errors)
    {
      sum += e;
    }
    return errors.empty() ? 0.0 : sum / static_cast<double>(errors.size());
  }
  double max() const
  {
    return errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end());
  }
  /// Fraction of the errors at most limit.
  double within(double limit) const
  {
    const auto n =
      std::count_if(errors.begin(), errors.end(), [&](double e) { return e <= limit; });
    return errors.empty() ? 1.0 : static_cast<double>(n) / static_cast<double>(errors.size());
  }
};

TangentPlaneAngleParameters diagonalReference()
{
  // The strips are thin in z: their smallest side would give tiny radii.
  TangentPlaneAngleParameters p;
  p.reference = ScaleReference::Diagonal;
  return p;
}

/// The scales checked as "the larger scales": 25 and 28 % of the diagonal.
const std::vector<std::size_t> LargerScales = { 7, 8 };

/// Errors of the estimate at scale s on the crease edges of a noisy strip
/// (found on its clean twin: noise moves points off the crease), split into
/// all of them and those whose sphere stays inside the strip.
struct CreaseErrors
{
  ErrorStats all, inner;
};

CreaseErrors creaseErrors(const Prepared& clean, const TangentPlaneAngles& tpa, std::size_t s,
  double radius, double x0, double z0, double truth)
{
  CreaseErrors result;
  for (std::size_t e = 0; e < clean.edges.size(); ++e)
  {
    if (clean.edges.types[e] != InteriorEdge || !clean.onLineAlongY(e, x0, z0))
    {
      continue;
    }
    const double y = clean.midpoint(e).y();
    result.all.add(tpa.at(e, s) - truth);
    if (y > radius && y < 2.0 - radius)
    {
      result.inner.add(tpa.at(e, s) - truth);
    }
  }
  return result;
}

/// Two triangles sharing the edge (0,0,0)-(0,1,0), consistently oriented,
/// the second one's far vertex at angle phi (radians) from the first's in
/// the plane y = 0.5; their dihedral angle is pi - phi.
TriangleMesh hinge(double phi, double r0 = 1.0, double r1 = 1.0)
{
  TriangleMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(r0, 0.5, 0),
    Vec3(r1 * std::cos(phi), 0.5, r1 * std::sin(phi)) };
  mesh.triangles = { { 0, 1, 2 }, { 1, 0, 3 } };
  return mesh;
}

/// The method of section 3 (with NOTES.md) written as plainly as possible:
/// for each scale its own brute-force sphere query (all three vertices
/// inside), a std::priority_queue on |barycentre distance to the separating
/// plane|, the region normal normalised after each addition, the re-test
/// against the final normal. The estimator must give the same numbers with
/// its grid, its single query per edge and its squared acceptance test.
double literalEstimate(const Prepared& p, const std::vector<Vec3>& normals, std::size_t e,
  double radius, const TangentPlaneAngleParameters& parameters)
{
  const std::int32_t t0 = p.edges.triangle(e, 0), t1 = p.edges.triangle(e, 1);
  const Vec3& a = p.mesh.points[p.edges.vertices[e][0]];
  const Vec3& b = p.mesh.points[p.edges.vertices[e][1]];
  const Vec3 m = 0.5 * (a + b);
  double shortest = (b - a).norm();
  for (int k = 0; k < 2; ++k)
  {
    const Vec3& o = p.mesh.points[p.edges.opposite(e, k)];
    shortest = std::min({ shortest, (o - a).norm(), (o - b).norm() });
  }
  radius = std::max(radius, parameters.minimumRadiusFactor * shortest);
  const Vec3 n0 = normals[t0], n1 = normals[t1];
  Vec3 plane = (b - a).cross(n0 + n1).normalized();
  if (plane.dot(p.geometry.barycentres[t0] - m) < 0.0)
  {
    plane = -plane; // seed 0 on the >= 0 side
  }
  using Entry = std::pair<double, std::int32_t>; // (priority, triangle)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t)
  {
    bool inside = static_cast<std::int32_t>(t) != t0 && static_cast<std::int32_t>(t) != t1;
    for (std::int32_t v : p.mesh.triangles[t])
    {
      inside = inside && (p.mesh.points[v] - m).norm() <= radius;
    }
    if (inside)
    {
      queue.push(
        { std::abs(plane.dot(p.geometry.barycentres[t] - m)), static_cast<std::int32_t>(t) });
    }
  }
  const double cosLimit = std::cos(parameters.acceptanceAngle / ToDegrees);
  Vec3 sum[2] = { p.geometry.areas[t0] * n0, p.geometry.areas[t1] * n1 };
  Vec3 normal[2] = { n0, n1 };
  std::vector<std::int32_t> rejected[2];
  for (; !queue.empty(); queue.pop())
  {
    const std::int32_t t = queue.top().second;
    const int side = plane.dot(p.geometry.barycentres[t] - m) >= 0.0 ? 0 : 1;
    if (normals[t].dot(normal[side]) > cosLimit)
    {
      sum[side] += p.geometry.areas[t] * normals[t];
      normal[side] = sum[side].normalized();
    }
    else
    {
      rejected[side].push_back(t);
    }
  }
  for (int side = 0; side < 2 && parameters.retestRejected; ++side)
  {
    for (std::int32_t t : rejected[side])
    {
      if (normals[t].dot(normal[side]) > cosLimit)
      {
        sum[side] += p.geometry.areas[t] * normals[t];
      }
    }
    normal[side] = sum[side].normalized();
  }
  return angleBetween(normal[0], normal[1]) * ToDegrees;
}

/// A triangle of area k * w centred at c, in the plane z = 0 turned by tilt
/// degrees about the y axis (through c), wound like the hand-built hinge's
/// first triangle (normal -z before the turn).
void addPatch(TriangleMesh& mesh, const Vec3& c, double k, double w, double tilt)
{
  const Eigen::Matrix3d turn =
    Eigen::AngleAxisd(tilt / ToDegrees, Vec3::UnitY()).toRotationMatrix();
  const auto first = static_cast<std::int32_t>(mesh.points.size());
  for (const Vec3& offset : { Vec3(-w / 3, -k, 0), Vec3(-w / 3, k, 0), Vec3(2 * w / 3, 0, 0) })
  {
    mesh.points.push_back(c + turn * offset);
  }
  mesh.triangles.push_back({ first, first + 1, first + 2 });
}
} // namespace

TEST(TangentPlaneAngle, PlaneIsZeroEverywhere)
{
  // Tilted so that SmallestSide is not 0, with every 3rd triangle reversed:
  // a wrong treatment of orientation would show up as angles near 180.
  for (int flipEvery : { 0, 3 })
  {
    const Prepared plane(test::tiltedPlane(12, flipEvery));
    TangentPlaneAngleParameters p;
    ASSERT_GT(scaleReferenceLength(plane.mesh, plane.edges, p.reference), 0.1);
    const TangentPlaneAngles tpa = plane.estimate(p);
    ASSERT_EQ(tpa.numberOfScales, p.scales.size());
    ASSERT_EQ(tpa.degrees.size(), plane.edges.size() * p.scales.size());
    EXPECT_EQ(tpa.degenerateEdges, 0u);
    EXPECT_GT(tpa.candidatesVisited, 0u);
    std::size_t borders = 0;
    for (std::size_t e = 0; e < plane.edges.size(); ++e)
    {
      borders += plane.edges.types[e] == BorderEdge;
      for (std::size_t s = 0; s < tpa.numberOfScales; ++s)
      {
        if (plane.edges.types[e] == InteriorEdge)
        {
          ASSERT_NEAR(tpa.at(e, s), 0.0, 1e-6) << "edge " << e << " scale " << s;
        }
        else
        {
          ASSERT_EQ(tpa.at(e, s), 180.0) << "border edge " << e;
        }
      }
    }
    EXPECT_EQ(borders, 4u * 12u);
  }
}

TEST(TangentPlaneAngle, NoisyCreaseAtKnownAngles)
{
  const TangentPlaneAngleParameters p = diagonalReference();
  for (double turn : { 20.0, 45.0, 90.0, 135.0 })
  {
    SCOPED_TRACE("crease of " + std::to_string(turn) + " degrees");
    const Prepared clean(test::foldedStrip(10, { 0.0 }, { turn }));
    const Prepared noisy(test::withNoise(test::foldedStrip(10, { 0.0 }, { turn })));
    ASSERT_EQ(clean.edges.vertices, noisy.edges.vertices);
    const TangentPlaneAngles exact = clean.estimate(p);
    const TangentPlaneAngles tpa = noisy.estimate(p);
    EXPECT_EQ(tpa.degenerateEdges, 0u);
    const std::vector<double> radii = noisy.radii(p);

    ErrorStats dihedral, dihedralFar, far;
    for (std::size_t e = 0; e < clean.edges.size(); ++e)
    {
      if (clean.edges.types[e] != InteriorEdge)
      {
        continue;
      }
      if (clean.onLineAlongY(e, 0.0, 0.0))
      {
        ASSERT_NEAR(clean.dihedral[e], turn, 1e-9);
        dihedral.add(noisy.dihedral[e] - turn);
        for (std::size_t s = 0; s < p.scales.size(); ++s)
        {
          ASSERT_NEAR(exact.at(e, s), turn, 1e-6) << "noise-free, scale " << s;
        }
      }
      // Edges whose largest sphere does not reach the crease nor the ends.
      const Vec3 m = clean.midpoint(e);
      const double r = radii.back();
      if (test::distanceToLine(m, Vec3::Zero(), Vec3::UnitY()) > r + 0.1 && m.y() > r &&
          m.y() < 2.0 - r)
      {
        far.add(tpa.at(e, p.scales.size() - 1));
        dihedralFar.add(noisy.dihedral[e]);
      }
    }
    ASSERT_EQ(dihedral.count(), 20u);
    // The plain dihedral angle is far off ...
    EXPECT_GT(dihedral.mean(), 5.0);
    EXPECT_GT(dihedral.max(), 15.0);
    for (std::size_t s : LargerScales)
    {
      SCOPED_TRACE("scale " + std::to_string(p.scales[s]) + " %");
      const CreaseErrors errors = creaseErrors(clean, tpa, s, radii[s], 0.0, 0.0, turn);
      // ... the estimate at crease edges is within 3 degrees ...
      EXPECT_LE(errors.all.max(), 3.0);
      EXPECT_LT(errors.all.mean(), 1.5);
      EXPECT_LT(errors.all.mean(), dihedral.mean() / 4.0);
      EXPECT_GE(errors.inner.count(), 4u);
      EXPECT_LE(errors.inner.max(), 3.0);
    }
    // ... and it stays small away from the crease.
    ASSERT_GE(far.count(), 10u);
    EXPECT_LT(far.mean(), 2.5);
    EXPECT_LT(far.max(), 7.0);
    EXPECT_LT(far.mean(), dihedralFar.mean() / 3.0);
  }
}

TEST(TangentPlaneAngle, SecondCreaseInsideTheSphereStopsTheGrowth)
{
  // A step: crease of 45 degrees at u = 0, a second one of -45 degrees at
  // u = 0.3, so that the far side is parallel to the near one again. The
  // band between them is 3 triangles wide, well inside the larger spheres;
  // growing into the far side would pull the band's normal back towards the
  // near side's and shrink the angle.
  const std::vector<double> creases = { 0.0, 0.3 }, turns = { 45.0, -45.0 };
  const Prepared clean(test::foldedStrip(10, creases, turns));
  const Prepared noisy(test::withNoise(test::foldedStrip(10, creases, turns)));
  TangentPlaneAngleParameters p = diagonalReference();
  const std::vector<double> radii = noisy.radii(p);
  ASSERT_GT(radii[LargerScales.front()], 2.0 * creases[1]);

  const TangentPlaneAngles exact = clean.estimate(p);
  const CreaseErrors exactErrors = creaseErrors(clean, exact, 8, radii[8], 0.0, 0.0, turns[0]);
  ASSERT_EQ(exactErrors.all.count(), 20u);
  EXPECT_LT(exactErrors.all.max(), 1e-6);

  const TangentPlaneAngles tpa = noisy.estimate(p);
  for (std::size_t s : LargerScales)
  {
    const CreaseErrors errors = creaseErrors(clean, tpa, s, radii[s], 0.0, 0.0, turns[0]);
    EXPECT_LE(errors.all.max(), 3.0) << "scale " << p.scales[s];
    EXPECT_LT(errors.all.mean(), 1.5) << "scale " << p.scales[s];
  }

  // Control: an acceptance angle wider than the second crease lets the
  // growth cross it, and the first crease looks much flatter than it is.
  p.acceptanceAngle = 60.0;
  const TangentPlaneAngles crossing = clean.estimate(p);
  const CreaseErrors crossed = creaseErrors(clean, crossing, 8, radii[8], 0.0, 0.0, turns[0]);
  EXPECT_GT(crossed.all.mean(), 10.0);
}

/// The mean-normal angles of an estimate, in the layout of its angles, so
/// that creaseErrors reads them.
TangentPlaneAngles meanNormalsOf(const TangentPlaneAngles& tpa)
{
  TangentPlaneAngles mean = tpa;
  mean.degrees = tpa.meanNormalDegrees;
  return mean;
}

TEST(TangentPlaneAngle, MeanNormalAnglesHoldWhereNoiseStopsTheGrowing)
{
  // Noise of about half the edge length (sigma 0.6 % of the largest side,
  // 2, against edges of 0.025): single triangles tilt by tens of degrees,
  // beyond the acceptance angle, and the growing stops at its seeds.
  const double turn = 45.0;
  const Prepared clean(test::foldedStrip(40, { 0.0 }, { turn }));
  const Prepared noisy(test::withNoise(test::foldedStrip(40, { 0.0 }, { turn }), 0.6));
  TangentPlaneAngleParameters p = diagonalReference();
  p.scales = { 4, 8, 12 };
  const std::vector<double> radii = noisy.radii(p);

  const TangentPlaneAngles without = clean.estimate(p);
  EXPECT_TRUE(without.meanNormalDegrees.empty());
  p.meanNormalAngles = true;
  const TangentPlaneAngles exact = clean.estimate(p);
  ASSERT_EQ(exact.meanNormalDegrees.size(), exact.degrees.size());
  EXPECT_EQ(exact.degrees, without.degrees); // the option changes nothing else
  const TangentPlaneAngles tpa = noisy.estimate(p);
  for (std::size_t s = 0; s < p.scales.size(); ++s)
  {
    SCOPED_TRACE("scale " + std::to_string(p.scales[s]) + " %");
    // Between two planes both angles are the crease's.
    const CreaseErrors cleanErrors =
      creaseErrors(clean, meanNormalsOf(exact), s, radii[s], 0.0, 0.0, turn);
    ASSERT_EQ(cleanErrors.all.count(), 80u);
    EXPECT_LT(cleanErrors.all.max(), 1e-6);
    const CreaseErrors grown = creaseErrors(clean, tpa, s, radii[s], 0.0, 0.0, turn);
    const CreaseErrors mean = creaseErrors(clean, meanNormalsOf(tpa), s, radii[s], 0.0, 0.0, turn);
    std::printf("scale %g %%: crease edges, mean |error| of the tangent-plane angle %.2f, "
                "of the mean-normal angle %.2f (%.2f away from the ends, at most %.2f) degrees\n",
      p.scales[s], grown.all.mean(), mean.all.mean(), mean.inner.mean(), mean.inner.max());
    // The growing gives about the seeds' angle, the mean normals the crease's.
    EXPECT_GT(grown.all.mean(), 30.0);
    EXPECT_LT(mean.all.mean(), grown.all.mean() / 4.0);
    EXPECT_LT(mean.inner.mean(), s == 0 ? 8.0 : 5.0);
  }
  // Away from the crease, the mean normals of both sides agree.
  ErrorStats far;
  for (std::size_t e = 0; e < noisy.edges.size(); ++e)
  {
    const Vec3 m = clean.midpoint(e);
    const double r = radii.back();
    if (noisy.edges.types[e] == InteriorEdge &&
        test::distanceToLine(m, Vec3::Zero(), Vec3::UnitY()) > r + 0.1 && m.y() > r &&
        m.y() < 2.0 - r && std::abs(m.x()) < 1.0 - r)
    {
      far.add(tpa.meanNormalDegrees[e * p.scales.size() + p.scales.size() - 1]);
    }
  }
  ASSERT_GE(far.count(), 100u);
  EXPECT_LT(far.mean(), 3.0);
}

TEST(TangentPlaneAngle, MatchesTheLiteralMethod)
{
  // Noisy meshes with creases, every edge, every scale, with the per-edge
  // minimum radius active at the smallest scales, with and without re-test,
  // and with the default and a wide acceptance angle.
  const Prepared step(test::withNoise(test::foldedStrip(8, { -0.25, 0.25 }, { 60.0, -30.0 })));
  TriangleMesh boxMesh = test::withNoise(test::box(6, 1.0, 0.8, 0.6));
  const Prepared box(boxMesh);
  for (const Prepared* p : { &step, &box })
  {
    const std::vector<Vec3> normals = consistentlyOrientedNormals(p->edges, p->geometry);
    for (int variant = 0; variant < 3; ++variant)
    {
      TangentPlaneAngleParameters parameters;
      parameters.scales = { 2, 6, 12, 20, 30 };
      parameters.retestRejected = variant != 1;
      parameters.acceptanceAngle = variant == 2 ? 40.0 : 23.0;
      const TangentPlaneAngles tpa = p->estimate(parameters);
      const std::vector<double> radii = p->radii(parameters);
      std::size_t floored = 0, differentFromDihedral = 0;
      for (std::size_t e = 0; e < p->edges.size(); ++e)
      {
        if (p->edges.types[e] != InteriorEdge)
        {
          continue;
        }
        for (std::size_t s = 0; s < radii.size(); ++s)
        {
          const double expected = literalEstimate(*p, normals, e, radii[s], parameters);
          ASSERT_NEAR(tpa.at(e, s), expected, 1e-9) << "edge " << e << " scale " << s;
          differentFromDihedral += std::abs(expected - p->dihedral[e]) > 1.0;
        }
        const Vec3 d =
          p->mesh.points[p->edges.vertices[e][1]] - p->mesh.points[p->edges.vertices[e][0]];
        floored += 2.0 * d.norm() > radii[0];
      }
      // The comparison covered both regimes and non-trivial neighbourhoods.
      EXPECT_GT(floored, 10u);
      EXPECT_GT(differentFromDihedral, p->edges.size());
    }
  }
}

TEST(TangentPlaneAngle, HandBuiltNeighbourhood)
{
  // A hinge of 50 degrees about the y axis and three loose triangles on the
  // flat side (z = 0 before their tilt), none connected to anything:
  //   Q1 centred at x = 0.3, tilted -15 degrees, area 0.02 (twice the seed's)
  //   Q2 centred at x = 0.6, tilted +20 degrees, area 0.005
  //   P  barycentre at x = 0.63 inside the unit sphere but one vertex at
  //      distance 1.14, untilted, area 0.035.
  // At radius 1: Q1 is nearest to the separating plane and joins (15 < 23);
  // the area-weighted normal turns to -10 degrees, so Q2 (now 30 degrees
  // away) is rejected, also at the re-test; P is not a candidate. Visiting
  // Q2 first, or an unweighted mean (-7.5), or counting P by its barycentre,
  // or only connected triangles would all give other numbers.
  // At radius 1.3: P is in, visited after Q2, and joins.
  TriangleMesh mesh;
  const double dihedral = 50.0, phi = (180.0 - dihedral) / ToDegrees;
  mesh.points = { Vec3(0, -0.1, 0), Vec3(0, 0.1, 0), Vec3(0.1, 0, 0),
    0.1 * Vec3(std::cos(phi), 0, std::sin(phi)) };
  mesh.triangles = { { 0, 1, 2 }, { 1, 0, 3 } };
  addPatch(mesh, Vec3(0.3, 0, 0), 0.1, 0.2, -15.0);
  addPatch(mesh, Vec3(0.6, 0.3, 0), 0.05, 0.1, 20.0);
  const auto first = static_cast<std::int32_t>(mesh.points.size());
  mesh.points.insert(
    mesh.points.end(), { Vec3(0.4, -0.35, 0), Vec3(0.4, -0.25, 0), Vec3(1.1, -0.3, 0) });
  mesh.triangles.push_back({ first, first + 1, first + 2 });
  const Prepared p(mesh);
  ASSERT_NEAR(p.geometry.areas[0], 0.01, 1e-15);
  ASSERT_NEAR(p.geometry.areas[2], 0.02, 1e-15);
  ASSERT_NEAR(p.geometry.areas[3], 0.005, 1e-15);
  ASSERT_NEAR(p.geometry.areas[4], 0.035, 1e-15);
  ASSERT_NEAR((mesh.points[first + 2] - Vec3::Zero()).norm(), 1.14, 0.01);

  TangentPlaneAngleParameters parameters;
  parameters.reference = ScaleReference::Diagonal;
  parameters.minimumRadiusFactor = 0.0;
  const double diagonal = scaleReferenceLength(p.mesh, p.edges, parameters.reference);
  parameters.scales = { 100.0 / diagonal, 130.0 / diagonal };
  const std::int32_t e = p.edges.find(0, 1);
  ASSERT_GE(e, 0);

  // The expected normals, from the construction.
  const Vec3 n0 = p.geometry.normals[0];
  const Vec3 n1 = orientedNormal(p.edges, p.geometry, e, 1);
  ASSERT_NEAR(n0.z(), -1.0, 1e-15);
  const Vec3 q1 = p.geometry.normals[2], q2 = p.geometry.normals[3];
  ASSERT_NEAR(angleBetween(n0, q1) * ToDegrees, 15.0, 1e-9);
  ASSERT_NEAR(angleBetween(n0, q2) * ToDegrees, 20.0, 1e-9);
  const Vec3 right1 = (0.01 * n0 + 0.02 * q1).normalized();
  const Vec3 right2 = (0.01 * n0 + 0.02 * q1 + 0.035 * n0).normalized();
  // The decisions the construction relies on, with their margins.
  ASSERT_NEAR(angleBetween(n0, right1) * ToDegrees, 10.0, 0.05);
  ASSERT_GT(angleBetween(q2, right1) * ToDegrees, 29.0);
  ASSERT_LT(angleBetween(n0, right1) * ToDegrees, 23.0);
  ASSERT_GT(angleBetween(q2, right2) * ToDegrees, 24.0);

  for (bool retest : { true, false })
  {
    parameters.retestRejected = retest;
    const TangentPlaneAngles tpa = p.estimate(parameters);
    EXPECT_NEAR(tpa.at(e, 0), angleBetween(right1, n1) * ToDegrees, 1e-9);
    EXPECT_NEAR(tpa.at(e, 1), angleBetween(right2, n1) * ToDegrees, 1e-9);
    // Q1, Q2 at radius 1; Q1, Q2, P at 1.3; plus Q2 re-tested at both. The
    // loose triangles' own edges are borders.
    std::uint64_t visits = 0;
    for (std::size_t other = 0; other < p.edges.size(); ++other)
    {
      if (p.edges.types[other] == InteriorEdge && other != static_cast<std::size_t>(e))
      {
        ++visits;
      }
    }
    ASSERT_EQ(visits, 0u);
    EXPECT_EQ(tpa.candidatesVisited, retest ? 7u : 5u);
  }
  // 50 degrees exactly without the loose triangles' influence: the dihedral.
  EXPECT_NEAR(p.dihedral[e], dihedral, 1e-9);
  EXPECT_GT(std::abs(angleBetween(right1, n1) * ToDegrees - dihedral), 5.0);
}

TEST(TangentPlaneAngle, BoxIs90OnItsEdgesAtEveryScale)
{
  // The paper's reference (smallest side = 1) and defaults, with a
  // consistently oriented box and with some triangles reversed.
  for (int flipEvery : { 0, 5 })
  {
    TriangleMesh box = test::box(8);
    for (std::size_t t = 0; flipEvery > 0 && t < box.triangles.size(); t += flipEvery)
    {
      std::swap(box.triangles[t][1], box.triangles[t][2]);
    }
    const Prepared mesh(box);
    const TangentPlaneAngleParameters p;
    EXPECT_DOUBLE_EQ(scaleReferenceLength(mesh.mesh, mesh.edges, p.reference), 1.0);
    const TangentPlaneAngles tpa = mesh.estimate(p);
    std::size_t boxEdges = 0;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    {
      const bool onBoxEdge = mesh.dihedral[e] > 45.0;
      boxEdges += onBoxEdge;
      for (std::size_t s = 0; s < tpa.numberOfScales; ++s)
      {
        ASSERT_NEAR(tpa.at(e, s), onBoxEdge ? 90.0 : 0.0, 1e-9)
          << "edge " << e << " scale " << s << " flip " << flipEvery;
      }
    }
    EXPECT_EQ(boxEdges, 12u * 8u);
  }
}

TEST(TangentPlaneAngle, ReversedTrianglesGiveTheSameAngles)
{
  // Candidates are compared with their orientation made consistent over the
  // mesh: reversing triangles must not change a single number (without it,
  // reversed candidates would be rejected as 180-degree outliers).
  TriangleMesh mesh = test::withNoise(test::foldedStrip(10, { 0.0 }, { 45.0 }));
  const Prepared straight(mesh);
  for (std::size_t t = 1; t < mesh.triangles.size(); t += 3)
  {
    std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  }
  const Prepared reversed(mesh);
  const TangentPlaneAngleParameters p = diagonalReference();
  const TangentPlaneAngles a = straight.estimate(p);
  const TangentPlaneAngles b = reversed.estimate(p);
  EXPECT_EQ(a.degrees, b.degrees);
  EXPECT_EQ(a.candidatesVisited, b.candidatesVisited);
}

TEST(TangentPlaneAngle, BorderAndNonManifoldEdgesAre180)
{
  TriangleMesh mesh = test::irregularPlane(6);
  // A fin on an interior edge makes it non-manifold.
  const Prepared flat(mesh);
  std::size_t interior = 0;
  while (flat.edges.types[interior] != InteriorEdge)
  {
    ++interior;
  }
  const auto ends = flat.edges.vertices[interior];
  mesh.points.push_back(0.5 * (mesh.points[ends[0]] + mesh.points[ends[1]]) + Vec3(0, 0, 0.3));
  mesh.triangles.push_back({ ends[0], ends[1], static_cast<std::int32_t>(mesh.points.size() - 1) });
  const Prepared fin(mesh);
  const TangentPlaneAngles tpa = fin.estimate(TangentPlaneAngleParameters());
  std::size_t nonManifold = 0, borders = 0;
  for (std::size_t e = 0; e < fin.edges.size(); ++e)
  {
    if (fin.edges.types[e] == InteriorEdge)
    {
      continue;
    }
    nonManifold += fin.edges.types[e] == NonManifoldEdge;
    borders += fin.edges.types[e] == BorderEdge;
    for (std::size_t s = 0; s < tpa.numberOfScales; ++s)
    {
      EXPECT_EQ(tpa.at(e, s), 180.0);
    }
  }
  EXPECT_EQ(nonManifold, 1u);
  EXPECT_EQ(borders, 4u * 6u + 2u);
}

TEST(TangentPlaneAngle, SameResultWithOneAndTwoThreads)
{
  const Prepared noisy(test::withNoise(test::foldedStrip(10, { 0.0 }, { 45.0 })));
  const TangentPlaneAngleParameters p = diagonalReference();
  initializeParallel(1);
  const TangentPlaneAngles one = noisy.estimate(p);
  initializeParallel(test::parallelThreads());
  const TangentPlaneAngles two = noisy.estimate(p);
  // With a progress callback the edges go in blocks: still the same numbers,
  // and every report comes from this thread, in increasing order, up to 1.
  std::vector<double> reports;
  bool otherThread = false;
  const std::thread::id caller = std::this_thread::get_id();
  const TangentPlaneAngles blocks =
    estimateTangentPlaneAngles(noisy.mesh, noisy.edges, noisy.geometry, p,
      [&](double f)
      {
        otherThread = otherThread || std::this_thread::get_id() != caller;
        reports.push_back(f);
      });
  EXPECT_EQ(one.degrees, two.degrees);
  EXPECT_EQ(one.degrees, blocks.degrees);
  EXPECT_EQ(one.candidatesVisited, two.candidatesVisited);
  EXPECT_EQ(one.candidatesVisited, blocks.candidatesVisited);
  EXPECT_FALSE(otherThread);
  ASSERT_GE(reports.size(), 10u);
  EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
  EXPECT_EQ(reports.back(), 1.0);
}

TEST(TangentPlaneAngle, BisectingPlaneSeparatesTheSeeds)
{
  // Hinges from nearly flat to nearly folded shut, with unequal triangles:
  // the plane through the edge with normal e x (n1 + n2) always puts the two
  // triangles on opposite sides, and with no other triangle in the sphere
  // the estimate is the dihedral angle.
  for (double dihedral = 1.0; dihedral < 179.95; dihedral += 7.3)
  {
    for (double r1 : { 0.2, 1.0, 3.0 })
    {
      const Prepared pair(hinge((180.0 - dihedral) / ToDegrees, 1.0, r1));
      const std::int32_t e = pair.edges.find(0, 1);
      ASSERT_NEAR(pair.dihedral[e], dihedral, 1e-9);
      const TangentPlaneAngles tpa = pair.estimate(TangentPlaneAngleParameters());
      EXPECT_EQ(tpa.degenerateEdges, 0u) << dihedral;
      for (std::size_t s = 0; s < tpa.numberOfScales; ++s)
      {
        EXPECT_NEAR(tpa.at(e, s), dihedral, 1e-9);
      }
    }
  }
  // Folded completely shut, the far vertices on one ray: n1 + n2 = 0 and no
  // plane through the edge separates them; the dihedral angle is kept.
  TriangleMesh shut = hinge(0.0, 1.0, 2.0);
  const Prepared folded(shut);
  const TangentPlaneAngles tpa = folded.estimate(TangentPlaneAngleParameters());
  EXPECT_EQ(tpa.degenerateEdges, 1u);
  EXPECT_NEAR(tpa.at(folded.edges.find(0, 1), 0), 180.0, 1e-9);
}

TEST(TangentPlaneAngle, MinimumRadiusAndRetest)
{
  const Prepared noisy(test::withNoise(test::foldedStrip(10, { 0.0 }, { 45.0 })));
  TangentPlaneAngleParameters p = diagonalReference();
  p.scales = { 0.001, 0.002 };
  // No floor and a sphere smaller than any triangle: only the seeds remain.
  p.minimumRadiusFactor = 0.0;
  const TangentPlaneAngles seedsOnly = noisy.estimate(p);
  EXPECT_EQ(seedsOnly.candidatesVisited, 0u);
  for (std::size_t e = 0; e < noisy.edges.size(); ++e)
  {
    ASSERT_NEAR(seedsOnly.at(e, 0), noisy.dihedral[e], 1e-9);
  }
  // With the floor both tiny scales become the same neighbourhood, which
  // is larger than the seeds.
  p.minimumRadiusFactor = 2.0;
  const TangentPlaneAngles floored = noisy.estimate(p);
  EXPECT_GT(floored.candidatesVisited, 0u);
  std::size_t changed = 0;
  for (std::size_t e = 0; e < noisy.edges.size(); ++e)
  {
    ASSERT_EQ(floored.at(e, 0), floored.at(e, 1));
    changed += std::abs(floored.at(e, 0) - noisy.dihedral[e]) > 1e-6;
  }
  EXPECT_GT(changed, noisy.edges.size() / 2);

  // The re-test visits the rejected triangles again and changes some angles.
  p = diagonalReference();
  const TangentPlaneAngles retest = noisy.estimate(p);
  p.retestRejected = false;
  const TangentPlaneAngles once = noisy.estimate(p);
  EXPECT_GT(retest.candidatesVisited, once.candidatesVisited);
  EXPECT_NE(retest.degrees, once.degrees);
}

TEST(TangentPlaneAngle, ReferencesLabelsAndOrientation)
{
  const Prepared box(test::box(4, 1.0, 2.0, 3.0));
  EXPECT_DOUBLE_EQ(scaleReferenceLength(box.mesh, box.edges, ScaleReference::SmallestSide), 1.0);
  EXPECT_DOUBLE_EQ(
    scaleReferenceLength(box.mesh, box.edges, ScaleReference::Diagonal), std::sqrt(14.0));
  double sum = 0.0;
  for (const auto& v : box.edges.vertices)
  {
    sum += (box.mesh.points[v[1]] - box.mesh.points[v[0]]).norm();
  }
  EXPECT_NEAR(scaleReferenceLength(box.mesh, box.edges, ScaleReference::MeanEdgeLength),
    sum / box.edges.size(), 1e-12);

  TangentPlaneAngleParameters p;
  p.scales = { 4, 10 };
  EXPECT_EQ(scaleRadii(p, 2.0), (std::vector<double>{ 0.08, 0.2 }));
  p.reference = ScaleReference::MeanEdgeLength;
  EXPECT_EQ(scaleRadii(p, 2.0), (std::vector<double>{ 8.0, 20.0 }));
  EXPECT_EQ(scaleLabel(ScaleReference::SmallestSide, 4), "4%");
  EXPECT_EQ(scaleLabel(ScaleReference::Diagonal, 2.5), "2.5%");
  EXPECT_EQ(scaleLabel(ScaleReference::MeanEdgeLength, 3), "3x");
  for (ScaleReference r :
    { ScaleReference::SmallestSide, ScaleReference::Diagonal, ScaleReference::MeanEdgeLength })
  {
    ScaleReference parsed = ScaleReference::SmallestSide;
    EXPECT_TRUE(parseScaleReference(scaleReferenceName(r), parsed));
    EXPECT_EQ(parsed, r);
  }
  ScaleReference unused;
  EXPECT_FALSE(parseScaleReference("largest", unused));

  // Reversed triangles are flipped back; the first triangle keeps its own.
  const Prepared plane(test::tiltedPlane(5, 4));
  const Prepared straight(test::tiltedPlane(5, 0));
  const std::vector<Vec3> normals = consistentlyOrientedNormals(plane.edges, plane.geometry);
  for (std::size_t t = 0; t < normals.size(); ++t)
  {
    // tiltedPlane reversed triangle 0, so every normal comes out reversed.
    EXPECT_NEAR((normals[t] + straight.geometry.normals[t]).norm(), 0.0, 1e-12) << t;
  }
}

TEST(TangentPlaneAngle, ParameterChecks)
{
  EXPECT_EQ(checkTangentPlaneAngleParameters(TangentPlaneAngleParameters()), "");
  auto problem = [](auto change)
  {
    TangentPlaneAngleParameters p;
    change(p);
    return checkTangentPlaneAngleParameters(p);
  };
  EXPECT_NE(problem([](auto& p) { p.scales.clear(); }).find("no scales"), std::string::npos);
  EXPECT_NE(problem([](auto& p) { p.scales = { 4, -1 }; }).find("scale 2"), std::string::npos);
  EXPECT_NE(problem([](auto& p) { p.scales = { 0 }; }).find("positive"), std::string::npos);
  EXPECT_NE(problem([](auto& p) { p.scales = { 7, 4 }; }).find("increasing"), std::string::npos);
  EXPECT_NE(problem([](auto& p) { p.scales = { 4, 4 }; }).find("increasing"), std::string::npos);
  EXPECT_NE(problem([](auto& p) { p.scales = { NAN }; }).find("positive"), std::string::npos);
  EXPECT_NE(problem([](auto& p) { p.acceptanceAngle = 0; }).find("acceptance"), std::string::npos);
  EXPECT_NE(
    problem([](auto& p) { p.acceptanceAngle = 180; }).find("acceptance"), std::string::npos);
  EXPECT_NE(
    problem([](auto& p) { p.minimumRadiusFactor = -1; }).find("minimum radius"), std::string::npos);
  EXPECT_NE(
    problem([](auto& p) { p.reference = static_cast<ScaleReference>(7); }).find("reference"),
    std::string::npos);

  const Prepared box(test::box(2));
  TangentPlaneAngleParameters bad;
  bad.scales.clear();
  EXPECT_THROW(box.estimate(bad), std::invalid_argument);
  // Edges that are not the mesh's (edge lines have no triangle incidences).
  const MeshEdges lines = buildEdgesFromSegments(box.mesh.points.size(), { { 0, 1 } }, { 0 });
  EXPECT_THROW(
    estimateTangentPlaneAngles(box.mesh, lines, box.geometry, {}), std::invalid_argument);
}

TEST(TangentPlaneAngle, FilterWritesOneComponentPerScale)
{
  const TriangleMesh box = test::box(6);
  vtkNew<vtkTangentPlaneAngle> filter;
  filter->SetInputData(test::toPolyData(box));
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  vtkPolyData* out = filter->GetOutput();
  const Prepared mesh(box);
  ASSERT_EQ(out->GetNumberOfLines(), static_cast<vtkIdType>(mesh.edges.size()));
  vtkDataArray* angles = out->GetCellData()->GetArray("TangentPlaneAngle");
  ASSERT_NE(angles, nullptr);
  ASSERT_EQ(angles->GetNumberOfComponents(), 9);
  EXPECT_STREQ(angles->GetComponentName(0), "4%");
  EXPECT_STREQ(angles->GetComponentName(8), "28%");
  const TangentPlaneAngles direct = mesh.estimate(TangentPlaneAngleParameters());
  for (vtkIdType e = 0; e < angles->GetNumberOfTuples(); ++e)
  {
    for (int s = 0; s < 9; ++s)
    {
      ASSERT_EQ(angles->GetComponent(e, s), direct.at(e, s));
    }
  }
  EXPECT_EQ(filter->GetCandidatesVisited(), direct.candidatesVisited);
  EXPECT_NE(out->GetCellData()->GetArray("DihedralAngle"), nullptr);
  vtkFieldData* fd = out->GetFieldData();
  ASSERT_NE(fd->GetArray("TangentPlaneAngleScales"), nullptr);
  EXPECT_EQ(fd->GetArray("TangentPlaneAngleScales")->GetNumberOfTuples(), 9);
  EXPECT_EQ(fd->GetArray("TangentPlaneAngleRadii")->GetComponent(8, 0), 0.28);
  EXPECT_EQ(fd->GetArray("TangentPlaneAngleReferenceLength")->GetComponent(0, 0), 1.0);
  EXPECT_EQ(fd->GetArray("TangentPlaneAngleAcceptanceAngle")->GetComponent(0, 0), 23.0);
  EXPECT_EQ(fd->GetArray("TangentPlaneAngleMinimumRadiusFactor")->GetComponent(0, 0), 2.0);
  EXPECT_EQ(fd->GetArray("TangentPlaneAngleRetestRejected")->GetComponent(0, 0), 1.0);
  auto* reference =
    vtkStringArray::SafeDownCast(fd->GetAbstractArray("TangentPlaneAngleScaleReference"));
  ASSERT_NE(reference, nullptr);
  EXPECT_EQ(reference->GetValue(0), "smallest");

  // The ParaView way of setting the scales, and another reference.
  filter->RemoveAllScales();
  filter->AddScale(2.0);
  filter->AddScale(3.5);
  filter->SetScaleReferenceToMeanEdgeLength();
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  angles = filter->GetOutput()->GetCellData()->GetArray("TangentPlaneAngle");
  ASSERT_EQ(angles->GetNumberOfComponents(), 2);
  EXPECT_STREQ(angles->GetComponentName(1), "3.5x");
}

TEST(TangentPlaneAngle, FilterRejectsBadParametersAndEdgeLines)
{
  auto errorWith = [](auto configure)
  {
    vtkNew<vtkTangentPlaneAngle> filter;
    filter->SetInputData(test::toPolyData(test::box(2)));
    configure(filter.GetPointer());
    const std::string error = test::updateAndCaptureError(filter);
    EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0) << error;
    return error;
  };
  EXPECT_NE(errorWith([](vtkTangentPlaneAngle* f) { f->RemoveAllScales(); }).find("no scales"),
    std::string::npos);
  EXPECT_NE(errorWith([](vtkTangentPlaneAngle* f) { f->SetScale(0, 50.0); }).find("increasing"),
    std::string::npos);
  EXPECT_NE(errorWith([](vtkTangentPlaneAngle* f) { f->SetAcceptanceAngle(200.0); })
              .find("acceptance angle"),
    std::string::npos);
  EXPECT_NE(errorWith([](vtkTangentPlaneAngle* f) { f->SetMinimumRadiusFactor(-2.0); })
              .find("minimum radius"),
    std::string::npos);
  EXPECT_NE(
    errorWith([](vtkTangentPlaneAngle* f) { f->SetScaleReference(4); }).find("ScaleReference"),
    std::string::npos);

  // Edge lines (the output of a Feature Lines filter) are refused.
  vtkNew<vtkTangentPlaneAngle> first;
  first->SetInputData(test::toPolyData(test::box(2)));
  first->Update();
  vtkNew<vtkTangentPlaneAngle> second;
  second->SetInputConnection(first->GetOutputPort());
  EXPECT_NE(test::updateAndCaptureError(second).find("triangle mesh"), std::string::npos);
}

namespace
{
/// The default set's tangent-plane parameters with a given sample budget.
TangentPlaneAngleParameters invariantParameters(std::size_t budget)
{
  TangentPlaneAngleParameters p;
  p.reference = ScaleReference::GyrationRadius;
  p.scales = { 2, 4, 6, 8, 10, 12, 14, 16, 18 };
  p.sampleBudget = budget;
  p.flatTolerance = 0.0; // the sampling alone; flat spheres have their own test
  return p;
}

/// |sampled - exact| over every interior edge and scale.
ErrorStats sampledErrors(const TangentPlaneAngles& sampled, const TangentPlaneAngles& exact,
  const MeshEdges& edges, double& fractionOver5)
{
  ErrorStats errors;
  std::size_t over = 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (edges.types[e] != InteriorEdge)
    {
      continue;
    }
    for (std::size_t s = 0; s < exact.numberOfScales; ++s)
    {
      const double d = std::abs(sampled.at(e, s) - exact.at(e, s));
      errors.add(d);
      over += d > 5.0;
    }
  }
  fractionOver5 = static_cast<double>(over) / static_cast<double>(errors.count());
  return errors;
}
} // namespace

TEST(TangentPlaneAngle, SampledSpheresFollowTheExactEstimator)
{
  // The bracket (planar and cylindrical faces, creases of 12-90 degrees),
  // clean and with 0.25 % noise, with a budget of 16 triangles: its larger
  // spheres (up to ~75 triangles) are read from samples of 1/2 to 1/8
  // beyond the first 16. The budget is far below the default so that the
  // sampling is exercised on a small mesh; its errors are thus larger than
  // the default's on large meshes (docs/tangent-plane-angle.md).
  struct Case
  {
    double noise, meanError, over5, visits;
  };
  for (const Case& c : { Case{ 0.0, 0.6, 0.04, 0.6 }, Case{ 0.25, 3.0, 0.2, 0.6 } })
  {
    SCOPED_TRACE("noise " + std::to_string(c.noise) + " %");
    const TriangleMesh mesh = test::dataMeshWithNoise("bracket.off", c.noise);
    const Prepared bracket(mesh);
    const TangentPlaneAngles exact = bracket.estimate(invariantParameters(0));
    const TangentPlaneAngles sampled = bracket.estimate(invariantParameters(16));
    double over5 = 0.0;
    const ErrorStats errors = sampledErrors(sampled, exact, bracket.edges, over5);
    // Measured: clean mean 0.51 degrees, 3.4 % over 5 degrees; noisy 2.7
    // degrees, 17 %; 0.53 and 0.55 of the exact estimator's candidate visits.
    EXPECT_LT(errors.mean(), c.meanError);
    EXPECT_LT(over5, c.over5);
    EXPECT_LT(static_cast<double>(sampled.candidatesVisited),
      c.visits * static_cast<double>(exact.candidatesVisited));
    // A budget no sphere reaches changes nothing.
    EXPECT_EQ(bracket.estimate(invariantParameters(100000)).degrees, exact.degrees);
  }
  // Planar faces: the samples carry the normals of the whole faces, so a
  // box is exact at every budget (measured: 0.15 of the visits at 4).
  const Prepared box(test::box(24, 3.0, 2.0, 1.0));
  const TangentPlaneAngles exactBox = box.estimate(invariantParameters(0));
  const TangentPlaneAngles sampledBox = box.estimate(invariantParameters(4));
  EXPECT_LT(static_cast<double>(sampledBox.candidatesVisited),
    0.3 * static_cast<double>(exactBox.candidatesVisited));
  double over5 = 0.0;
  EXPECT_LT(sampledErrors(sampledBox, exactBox, box.edges, over5).max(), 1e-9);
}

TEST(TangentPlaneAngle, ThinnedRingsFollowTheExactEstimator)
{
  // The bracket with a budget of 4: its larger spheres (up to ~75
  // triangles) are read in 5 rings, the third of which is thinned by 2 and
  // the next ones by 4 with the default thinning: fewer visits than the
  // same budget without it, errors of the same order.
  struct Case
  {
    double noise, meanError, over5, visits;
  };
  for (const Case& c : { Case{ 0.0, 1.6, 0.11, 0.5 }, Case{ 0.25, 7.5, 0.58, 0.5 } })
  {
    SCOPED_TRACE("noise " + std::to_string(c.noise) + " %");
    const TriangleMesh mesh = test::dataMeshWithNoise("bracket.off", c.noise);
    const Prepared bracket(mesh);
    const TangentPlaneAngles exact = bracket.estimate(invariantParameters(0));
    const TangentPlaneAngles sampled = bracket.estimate(invariantParameters(4));
    TangentPlaneAngleParameters p = invariantParameters(4);
    p.ringThinning = DefaultTangentPlaneRingThinning;
    const TangentPlaneAngles thinned = bracket.estimate(p);
    double over5 = 0.0, over5Sampled = 0.0;
    const ErrorStats errors = sampledErrors(thinned, exact, bracket.edges, over5);
    const ErrorStats errorsSampled = sampledErrors(sampled, exact, bracket.edges, over5Sampled);
    // Measured: clean mean 1.35 degrees (1.26 without the thinning), 9.3 %
    // over 5 (8.6 %); noisy 6.5 (6.2), 51 % (49 %); 0.43 and 0.45 of the
    // visits.
    EXPECT_LT(errors.mean(), c.meanError);
    EXPECT_LT(errors.mean(), 1.2 * errorsSampled.mean());
    EXPECT_LT(over5, 1.2 * over5Sampled);
    EXPECT_LT(over5, c.over5);
    EXPECT_LT(static_cast<double>(thinned.candidatesVisited),
      c.visits * static_cast<double>(sampled.candidatesVisited));
  }
  // Planar faces stay exact.
  const Prepared box(test::box(24, 3.0, 2.0, 1.0));
  const TangentPlaneAngles exactBox = box.estimate(invariantParameters(0));
  TangentPlaneAngleParameters p = invariantParameters(4);
  p.ringThinning = 3;
  double over5 = 0.0;
  EXPECT_LT(sampledErrors(box.estimate(p), exactBox, box.edges, over5).max(), 1e-9);
  // Out of range.
  p.ringThinning = MaximumRingThinning + 1;
  EXPECT_NE(checkTangentPlaneAngleParameters(p), "");
  p.ringThinning = -1;
  EXPECT_NE(checkTangentPlaneAngleParameters(p), "");
}

TEST(TangentPlaneAngle, FlatSpheresStayWithinTheirTolerance)
{
  // With a budget no sphere reaches (no sampling), the flat-sphere test
  // alone: on the clean bracket the edges whose largest sphere lies on one
  // planar face get their own dihedral angle, within the tolerance of what
  // the growing gives; elsewhere nothing changes. Under noise no sphere is
  // flat.
  struct Case
  {
    double noise, minimumFlatShare, maximumFlatShare;
  };
  for (const Case& c : { Case{ 0.0, 0.1, 0.6 }, Case{ 0.25, 0.0, 0.0 } })
  {
    SCOPED_TRACE("noise " + std::to_string(c.noise) + " %");
    const TriangleMesh mesh = test::dataMeshWithNoise("bracket.off", c.noise);
    const Prepared bracket(mesh);
    const TangentPlaneAngles growing = bracket.estimate(invariantParameters(100000));
    TangentPlaneAngleParameters p = invariantParameters(100000);
    p.flatTolerance = DefaultTangentPlaneFlatTolerance;
    const TangentPlaneAngles flat = bracket.estimate(p);
    const double share =
      static_cast<double>(flat.flatEdges) / static_cast<double>(bracket.edges.size());
    // Measured: 0.27 of the clean bracket's edges.
    EXPECT_GE(share, c.minimumFlatShare);
    EXPECT_LE(share, c.maximumFlatShare);
    double worst = 0.0;
    std::size_t changed = 0;
    for (std::size_t k = 0; k < flat.degrees.size(); ++k)
    {
      const double d = std::abs(flat.degrees[k] - growing.degrees[k]);
      worst = std::max(worst, d);
      changed += d > 0.0;
    }
    EXPECT_LE(worst, DefaultTangentPlaneFlatTolerance);
    EXPECT_LE(changed, flat.flatEdges * flat.numberOfScales);
    if (flat.flatEdges > 0)
    {
      EXPECT_LT(flat.candidatesVisited, growing.candidatesVisited);
    }
    else
    {
      EXPECT_EQ(flat.degrees, growing.degrees);
    }
  }
  // The exact estimator (budget 0) never takes the shortcut.
  const Prepared box(test::box(12));
  TangentPlaneAngleParameters exact = invariantParameters(0);
  exact.flatTolerance = 1.0;
  EXPECT_EQ(box.estimate(exact).flatEdges, 0u);
  exact.sampleBudget = 100000;
  EXPECT_GT(box.estimate(exact).flatEdges, 0u);
  // Out-of-range tolerances are refused.
  for (double bad : { -1.0, 180.0, std::numeric_limits<double>::quiet_NaN() })
  {
    exact.flatTolerance = bad;
    EXPECT_NE(
      checkTangentPlaneAngleParameters(exact).find("flat-sphere tolerance"), std::string::npos);
  }
}

TEST(TangentPlaneAngle, SampledSpheresDoNotDependOnPoseUnitOrNumbering)
{
  // The sample is drawn by a hash of each triangle's shape and place in the
  // part, not by its id: rotating, scaling, translating the bracket and
  // renumbering its triangles (corners rotated too) keeps the same angles.
  const TriangleMesh original = test::withNoise(test::dataMesh("bracket.off"), 0.1);
  TriangleMesh moved = original;
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  for (Vec3& p : moved.points)
  {
    p = 1e3 * (rotation * p) + Vec3(5e4, -2e4, 1e4);
  }
  std::mt19937 rng(5);
  std::shuffle(moved.triangles.begin(), moved.triangles.end(), rng);
  for (Triangle& t : moved.triangles)
  {
    std::rotate(t.begin(), t.begin() + 1, t.end());
  }
  const Prepared a(original);
  const Prepared b(moved);
  ASSERT_EQ(a.edges.vertices, b.edges.vertices);
  for (int thinning : { 0, DefaultTangentPlaneRingThinning })
  {
    SCOPED_TRACE("ring thinning " + std::to_string(thinning));
    TangentPlaneAngleParameters p = invariantParameters(16);
    p.ringThinning = thinning;
    const TangentPlaneAngles ta = a.estimate(p);
    const TangentPlaneAngles tb = b.estimate(p);
    std::size_t different = 0;
    for (std::size_t k = 0; k < ta.degrees.size(); ++k)
    {
      different += std::abs(ta.degrees[k] - tb.degrees[k]) > 1e-6;
    }
    EXPECT_LE(different, ta.degrees.size() / 1000) << different << " of " << ta.degrees.size();
  }
}

TEST(TangentPlaneAngle, CoordinatesNear1e308DoNotOverflowTheGrid)
{
  // Found by FuzzPipeline: with coordinates of +-1e308 the bounding box is
  // infinite and the barycentre grid converted an infinite or NaN cell
  // count to int (undefined behaviour, caught by UBSan). The filter must
  // end with a result or a clear error.
  TriangleMesh mesh;
  mesh.points = { { 1, 0, 0 }, { -1, 0, -1 }, { 0, -1, -1e308 }, { -1, 1, -1e308 },
    { 1, 1e308, -1e308 }, { 1e308, 0, -1e308 } };
  mesh.triangles = { { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  vtkNew<vtkTangentPlaneAngle> filter;
  filter->SetInputData(test::toPolyData(mesh));
  const std::string error = test::updateAndCaptureError(filter);
  if (error.empty())
  {
    // In the mesh's own frame the two points near the origin, 2 apart in a
    // box 2e308 wide, coincide and are merged: the edges of what is left.
    vtkNew<vtkDihedralAngleThreshold> edges;
    edges->SetInputData(test::toPolyData(mesh));
    edges->Update();
    EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), edges->GetOutput()->GetNumberOfCells());
    vtkDataArray* angles = filter->GetOutput()->GetCellData()->GetArray("TangentPlaneAngle");
    ASSERT_NE(angles, nullptr);
    for (vtkIdType e = 0; e < angles->GetNumberOfTuples(); ++e)
    {
      for (int c = 0; c < angles->GetNumberOfComponents(); ++c)
      {
        EXPECT_TRUE(std::isfinite(angles->GetComponent(e, c))) << e;
      }
    }
  }
}
