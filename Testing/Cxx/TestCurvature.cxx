// SPDX-License-Identifier: BSD-3-Clause
// Normal-cycle curvatures (flCurvature) and the saliency measure (flSaliency).
#include "flCurvature.h"
#include "flMath.h"
#include "flTestMeshes.h"
#include "flTestMeshesFeatures.h"
#include "flTestPipelines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace fl;

namespace
{
struct Prepared
{
  TriangleMesh mesh;
  MeshEdges edges;
  TriangleGeometry geometry;
};

Prepared prepare(TriangleMesh mesh)
{
  Prepared p;
  p.mesh = std::move(mesh);
  EXPECT_TRUE(prepareMesh(p.mesh).error.empty());
  p.edges = buildMeshEdges(p.mesh);
  p.geometry = computeTriangleGeometry(p.mesh);
  return p;
}

/// The paper's curvature radii, as fractions of the smallest bounding-box side.
const double PaperRadii[] = { 0.01, 0.05, 0.09, 0.13, 0.17 };

TriangleMesh flipped(TriangleMesh mesh)
{
  for (Triangle& t : mesh.triangles)
  {
    std::swap(t[1], t[2]);
  }
  return mesh;
}
} // namespace

TEST(Curvature, SphereGivesOneOverRAtEveryRadius)
{
  const double R = 2.5;
  const Prepared p = prepare(test::icoSphere(R, 5)); // 20480 triangles, edges ~ 0.038 R
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  const double side = p.mesh.boundingBox().smallestDimension();
  ASSERT_NEAR(side, 2.0 * R, 1e-9);
  for (double fraction : PaperRadii)
  {
    const VertexCurvatures k = computeVertexCurvatures(p.mesh, cycle, fraction * side, {});
    double worst = 0.0;
    for (std::size_t v = 0; v < p.mesh.points.size(); ++v)
    {
      worst = std::max({ worst, std::abs(k.kmin[v] * R - 1.0), std::abs(k.kmax[v] * R - 1.0) });
      ASSERT_GE(k.radius[v], fraction * side);
    }
    EXPECT_LT(worst, 0.03) << "radius " << fraction * 100 << " %";
  }
}

TEST(Curvature, MinimumRadiusFollowsTheLongestEdge)
{
  const Prepared p = prepare(test::icoSphere(1.0, 3));
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  CurvatureParameters parameters;
  parameters.minimumRadiusFactor = 3.0;
  const VertexCurvatures k = computeVertexCurvatures(p.mesh, cycle, 1e-3, parameters);
  for (std::size_t v = 0; v < p.mesh.points.size(); ++v)
  {
    ASSERT_DOUBLE_EQ(k.radius[v], 3.0 * cycle.longestEdge()[v]);
  }
  // Without the bound, a ball inside the 1-ring sees only the edges at v
  // clipped to r: over pi r^2 the estimate grows as 1 / r, over the area of
  // the same clipped edges it stays finite but is a 1-ring estimate.
  parameters.minimumRadiusFactor = 0.0;
  parameters.area = BallArea::Disc;
  const VertexCurvatures disc = computeVertexCurvatures(p.mesh, cycle, 1e-3, parameters);
  EXPECT_GT(disc.kmax[0], 50.0);
  EXPECT_EQ(disc.radius[0], 1e-3);
  parameters.area = BallArea::Mesh;
  const VertexCurvatures mesh = computeVertexCurvatures(p.mesh, cycle, 1e-3, parameters);
  EXPECT_GT(mesh.kmax[0], 0.5);
  EXPECT_LT(mesh.kmax[0], 2.0);
}

TEST(Curvature, RawTensorShowsTheTiltBiasThatTracePreservationRemoves)
{
  // Over a ball of radius r the tangent planes tilt, so the raw tangent
  // eigenvalues of a sphere read (1 - r^2 / 4R^2) / R, and the normal one
  // r^2 / 2R^3; the trace, 2 / R, is unbiased.
  const double R = 1.0, r = 0.34;
  const Prepared p = prepare(test::icoSphere(R, 5));
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  for (std::size_t v = 0; v < p.mesh.points.size(); v += 97)
  {
    const Eigen::Matrix3d t = cycle.tensor(p.mesh.points[v], r);
    const PrincipalCurvatures raw = principalCurvatures(t, CurvatureSign::Signed, false);
    EXPECT_NEAR(raw.kmin, 1.0 - r * r / 4.0, 0.006);
    EXPECT_NEAR(raw.kmax, 1.0 - r * r / 4.0, 0.006);
    EXPECT_NEAR(t.trace(), 2.0, 0.01);
    // The normal eigenvector is the radial direction.
    EXPECT_GT(std::abs(raw.normal.dot(p.mesh.points[v].normalized())), 0.999);
    const PrincipalCurvatures fixed = principalCurvatures(t, CurvatureSign::Signed, true);
    EXPECT_NEAR(fixed.kmin, 1.0, 0.01);
    EXPECT_NEAR(fixed.kmax, 1.0, 0.01);
  }
}

TEST(Curvature, CylinderGivesOneOverRAndZero)
{
  const double R = 1.5, height = 6.0;
  const Prepared p = prepare(test::cylinder(R, height, 96, 80)); // edges ~ 0.1
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  const double side = p.mesh.boundingBox().smallestDimension();
  ASSERT_NEAR(side, 2.0 * R, 1e-3);
  for (double fraction : PaperRadii)
  {
    const VertexCurvatures k = computeVertexCurvatures(p.mesh, cycle, fraction * side, {});
    double worstMax = 0.0, worstMin = 0.0;
    std::size_t interior = 0;
    for (std::size_t v = 0; v < p.mesh.points.size(); ++v)
    {
      const double z = p.mesh.points[v].z();
      if (z < k.radius[v] || z > height - k.radius[v])
      {
        continue; // the ball reaches a border
      }
      ++interior;
      worstMax = std::max(worstMax, std::abs(k.kmax[v] * R - 1.0));
      worstMin = std::max(worstMin, std::abs(k.kmin[v] * R));
    }
    EXPECT_GT(interior, p.mesh.points.size() / 2);
    EXPECT_LT(worstMax, 0.03) << "radius " << fraction * 100 << " %";
    EXPECT_LT(worstMin, 0.03) << "radius " << fraction * 100 << " %";
  }
}

TEST(Curvature, PrincipalDirectionsOfACylinder)
{
  const Prepared p = prepare(test::cylinder(1.0, 4.0, 96, 80));
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  for (std::size_t v = 0; v < p.mesh.points.size(); v += 41)
  {
    const Vec3& x = p.mesh.points[v];
    if (x.z() < 0.5 || x.z() > 3.5)
    {
      continue;
    }
    const PrincipalCurvatures pc = principalCurvatures(cycle.tensor(x, 0.3), CurvatureSign::Signed);
    const Vec3 radial = Vec3(x.x(), x.y(), 0.0).normalized();
    const Vec3 around = Vec3::UnitZ().cross(radial);
    EXPECT_GT(std::abs(pc.normal.dot(radial)), 0.999);
    EXPECT_GT(std::abs(pc.maxDirection.dot(around)), 0.999); // bends around the axis
    EXPECT_GT(std::abs(pc.minDirection.dot(Vec3::UnitZ())), 0.999);
  }
}

TEST(Curvature, SignFollowsOrientationUnlessAbsolute)
{
  const double R = 1.5;
  const Prepared outward = prepare(test::cylinder(R, 6.0, 96, 80));
  const Prepared inward = prepare(flipped(test::cylinder(R, 6.0, 96, 80)));
  const NormalCycle out(outward.mesh, outward.edges, outward.geometry);
  const NormalCycle in(inward.mesh, inward.edges, inward.geometry);
  const Vec3 x = outward.mesh.points[40 * 96 + 3]; // mid-height
  const PrincipalCurvatures convex = principalCurvatures(out.tensor(x, 0.5), CurvatureSign::Signed);
  const PrincipalCurvatures concave = principalCurvatures(in.tensor(x, 0.5), CurvatureSign::Signed);
  const PrincipalCurvatures unsignedConcave =
    principalCurvatures(in.tensor(x, 0.5), CurvatureSign::Absolute);
  EXPECT_NEAR(convex.kmax * R, 1.0, 0.03);
  EXPECT_NEAR(concave.kmin * R, -1.0, 0.03); // the inside of a tube is concave
  EXPECT_NEAR(concave.kmax * R, 0.0, 0.03);
  EXPECT_NEAR(unsignedConcave.kmax, convex.kmax, 1e-9);
  EXPECT_NEAR(unsignedConcave.kmin, std::abs(convex.kmin), 1e-9);
}

TEST(Curvature, PlaneIsFlat)
{
  const Prepared p = prepare(test::irregularPlane(30, 2.0));
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  for (double fraction : PaperRadii)
  {
    for (CurvatureSign sign : { CurvatureSign::Signed, CurvatureSign::Absolute })
    {
      CurvatureParameters parameters;
      parameters.sign = sign;
      const VertexCurvatures k = computeVertexCurvatures(p.mesh, cycle, fraction * 2.0, parameters);
      for (std::size_t v = 0; v < p.mesh.points.size(); ++v)
      {
        ASSERT_EQ(k.kmin[v], 0.0);
        ASSERT_EQ(k.kmax[v], 0.0);
      }
    }
  }
}

TEST(Curvature, CreaseTensorByHand)
{
  // A straight 90-degree crease along the y axis: only the crease edges
  // bend, with |beta| = pi / 2, over a length 2r inside a ball centred on it.
  const Prepared p = prepare(test::creasedPlane(20, 90.0, 0.0));
  const NormalCycle cycle(p.mesh, p.edges, p.geometry);
  // Vertex on the crease at mid-height (x = 0, y = 1).
  std::size_t centre = 0;
  for (std::size_t v = 0; v < p.mesh.points.size(); ++v)
  {
    if ((p.mesh.points[v] - Vec3(0.0, 1.0, 0.0)).norm() < 1e-9)
    {
      centre = v;
    }
  }
  ASSERT_LT((p.mesh.points[centre] - Vec3(0.0, 1.0, 0.0)).norm(), 1e-9);
  const double r = 0.3, pi = fl::Pi;
  const Eigen::Matrix3d disc = cycle.tensor(p.mesh.points[centre], r, BallArea::Disc);
  const Eigen::Matrix3d mesh = cycle.tensor(p.mesh.points[centre], r, BallArea::Mesh);
  EXPECT_NEAR(std::abs(disc(1, 1)), (pi / 2.0) * 2.0 * r / (pi * r * r), 1e-9);
  EXPECT_NEAR(disc(0, 0), 0.0, 1e-12);
  // The mesh inside the ball: two half discs (one per side of the crease),
  // measured on the clipped edges, so within the grid's resolution of pi r^2.
  EXPECT_NEAR(disc(1, 1) / mesh(1, 1), 1.0, 0.05);
}

TEST(Curvature, SkippedCrossingsStayWithinTheirTolerance)
{
  // The approximate ball query leaves out groups of crossing edges whose
  // turning fits in skipTolerance x pi r: the disc tensor times r / (pi r^2)
  // then moves by at most skipTolerance (Frobenius norm). On the clean
  // bracket the planar faces turn by nothing, so most crossings are left
  // out; under noise few are. The mesh-area tensor never skips.
  const double tolerance = DefaultCurvatureSkipTolerance;
  for (double noise : { 0.0, 0.25 })
  {
    SCOPED_TRACE("noise " + std::to_string(noise) + " %");
    const TriangleMesh mesh = test::dataMeshWithNoise("bracket.off", noise);
    const Prepared p = prepare(mesh);
    const NormalCycle cycle(p.mesh, p.edges, p.geometry);
    const double side = p.mesh.boundingBox().smallestDimension();
    double worst = 0.0, largest = 0.0;
    std::size_t moved = 0, values = 0;
    for (double fraction : PaperRadii)
    {
      const double r = fraction * side;
      for (std::size_t v = 0; v < p.mesh.points.size(); v += 7)
      {
        const Vec3& x = p.mesh.points[v];
        const Eigen::Matrix3d exact = cycle.tensor(x, r, BallArea::Disc);
        const Eigen::Matrix3d skipped = cycle.tensor(x, r, BallArea::Disc, tolerance);
        const double error = (skipped - exact).norm() * r;
        worst = std::max(worst, error);
        largest = std::max(largest, exact.norm() * r);
        moved += error > 0.0;
        ++values;
        ASSERT_EQ(
          cycle.tensor(x, r, BallArea::Mesh, tolerance), cycle.tensor(x, r, BallArea::Mesh));
      }
    }
    EXPECT_LE(worst, tolerance);
    // The bracket's creases read K r up to about 1: the bound is far below.
    EXPECT_GT(largest, 0.5);
    // Measured: some tensors move (by rounding-level amounts) on the clean
    // mesh, where the skip is taken; it must not be a no-op there.
    if (noise == 0.0)
    {
      EXPECT_GT(moved, 0u);
    }
    EXPECT_GT(values, 0u);
  }
  CurvatureParameters bad;
  bad.skipTolerance = -1.0;
  EXPECT_NE(checkCurvatureParameters(bad).find("skip tolerance"), std::string::npos);
  bad.skipTolerance = std::numeric_limits<double>::infinity();
  EXPECT_NE(checkCurvatureParameters(bad).find("skip tolerance"), std::string::npos);
}
