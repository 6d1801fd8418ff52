// SPDX-License-Identifier: BSD-3-Clause
#include "flCurvature.h"

#include "flBatchedFor.h"
#include "flMath.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fl
{

namespace
{
using Sums = std::array<double, 7>;

/// Adds scale * d d^T to the tensor part of sum.
void addScaledOuter(Sums& sum, const Vec3& d, double scale)
{
  sum[0] += scale * d.x() * d.x();
  sum[1] += scale * d.x() * d.y();
  sum[2] += scale * d.x() * d.z();
  sum[3] += scale * d.y() * d.y();
  sum[4] += scale * d.y() * d.z();
  sum[5] += scale * d.z() * d.z();
}

void addSums(Sums& sum, const Sums& s)
{
  for (int i = 0; i < 7; ++i)
  {
    sum[i] += s[i];
  }
}

/// Length of the part of segment [a, b] inside the ball B(c, r).
double clippedLength(const Vec3& a, const Vec3& b, const Vec3& c, double r2)
{
  const Vec3 d = b - a;
  const Vec3 f = a - c;
  const double dd = d.squaredNorm();
  if (dd == 0.0)
  {
    return 0.0;
  }
  // |f + t d|^2 = r^2, t in [0, 1]
  const double fd = f.dot(d);
  const double disc = fd * fd - dd * (f.squaredNorm() - r2);
  if (disc <= 0.0)
  {
    return 0.0;
  }
  const double root = std::sqrt(disc);
  const double t0 = std::max(0.0, (-fd - root) / dd);
  const double t1 = std::min(1.0, (-fd + root) / dd);
  return t1 > t0 ? (t1 - t0) * std::sqrt(dd) : 0.0;
}
} // namespace

std::string checkCurvatureParameters(const CurvatureParameters& p)
{
  if (!(p.minimumRadiusFactor >= 0.0) || !std::isfinite(p.minimumRadiusFactor))
  {
    std::ostringstream msg;
    msg << "the minimum curvature radius factor must be a finite number >= 0, got "
        << p.minimumRadiusFactor;
    return msg.str();
  }
  if (!(p.skipTolerance >= 0.0) || !std::isfinite(p.skipTolerance))
  {
    std::ostringstream msg;
    msg << "the curvature skip tolerance must be a finite number >= 0, got " << p.skipTolerance;
    return msg.str();
  }
  return {};
}

PrincipalCurvatures principalCurvatures(
  const Eigen::Matrix3d& tensor, CurvatureSign sign, bool preserveTrace)
{
  PrincipalCurvatures pc;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
  if (solver.info() != Eigen::Success)
  {
    return pc;
  }
  Eigen::Vector3d values = solver.eigenvalues();
  int normal = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(values[i]) < std::abs(values[normal]))
    {
      normal = i;
    }
  }
  int a = (normal + 1) % 3, b = (normal + 2) % 3;
  if (preserveTrace)
  {
    values[a] += 0.5 * values[normal];
    values[b] += 0.5 * values[normal];
  }
  const bool absolute = sign == CurvatureSign::Absolute;
  auto key = [&](int i) { return absolute ? std::abs(values[i]) : values[i]; };
  if (key(a) > key(b))
  {
    std::swap(a, b);
  }
  pc.kmin = key(a);
  pc.kmax = key(b);
  pc.normal = solver.eigenvectors().col(normal);
  // The tensor sums beta along edge directions: the surface bends *across*
  // the edges, so each eigenvector is the direction of the other curvature.
  pc.maxDirection = solver.eigenvectors().col(a);
  pc.minDirection = solver.eigenvectors().col(b);
  return pc;
}

NormalCycle::NormalCycle(
  const TriangleMesh& mesh, const MeshEdges& edges, const TriangleGeometry& geometry)
{
  LongestEdge.assign(mesh.points.size(), 0.0);
  VertexOrder = spatialOrder(mesh.points);
  Segments.reserve(edges.size());
  std::vector<Vec3> midpoints;
  std::vector<Box3> boxes;
  midpoints.reserve(edges.size());
  boxes.reserve(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    const Vec3& a = mesh.points[edges.vertices[e][0]];
    const Vec3& b = mesh.points[edges.vertices[e][1]];
    const double length = (b - a).norm();
    for (std::int32_t v : edges.vertices[e])
    {
      LongestEdge[v] = std::max(LongestEdge[v], length);
    }
    if (length == 0.0)
    {
      continue;
    }
    double area = 0.0;
    for (int k = 0; k < edges.triangleCount(e); ++k)
    {
      area += geometry.areas[edges.triangle(e, k)] / 3.0;
    }
    // Flat edges stay in: they carry area.
    Segments.push_back({ a, b, signedDihedralAngle(mesh, edges, geometry, e), area });
    midpoints.push_back(0.5 * (a + b));
    Box3 box;
    box.extend(a);
    box.extend(b);
    boxes.push_back(box);
  }
  Tree.build(midpoints, boxes);

  // Node sums bottom-up: leaves add their edges in leaf order, inner nodes
  // their two children, so the sums depend on the input only.
  const auto& nodes = Tree.nodes();
  NodeSums.assign(nodes.size(), Sums{});
  NodeTurning.assign(nodes.size(), 0.0);
  for (std::int32_t k : Tree.bottomUpOrder())
  {
    const BoxTree::Node& node = nodes[k];
    Sums& sum = NodeSums[k];
    if (node.isLeaf())
    {
      for (std::int32_t i = node.begin; i < node.end; ++i)
      {
        const Segment& s = Segments[Tree.order()[i]];
        const Vec3 d = s.b - s.a;
        // beta |g| u u^T = beta d d^T / |d|
        addScaledOuter(sum, d, s.beta / d.norm());
        sum[6] += s.area;
        NodeTurning[k] += std::abs(s.beta) * d.norm();
      }
    }
    else
    {
      addSums(sum, NodeSums[node.left]);
      addSums(sum, NodeSums[node.right]);
      NodeTurning[k] = NodeTurning[node.left] + NodeTurning[node.right];
    }
  }
}

NormalCycle::Sums NormalCycle::sums(const Vec3& centre, double radius, double skip) const
{
  Sums sum{};
  if (Tree.empty() || !(radius > 0.0))
  {
    return sum;
  }
  const double r2 = radius * radius;
  // Nodes inside the ball added whole; a node crossing the sphere is left
  // out when its turning fits in what is left of the skip (the order of the
  // query depends on the tree and the ball only, so the result is
  // reproducible).
  Tree.forEachInBall(
    centre, r2, [&](std::int32_t k) { addSums(sum, NodeSums[k]); },
    [&](std::int32_t k)
    {
      if (NodeTurning[k] > skip)
      {
        return false;
      }
      skip -= NodeTurning[k];
      return true;
    },
    [&](std::int32_t i)
    {
      const Segment& s = Segments[Tree.order()[i]];
      const double inside = clippedLength(s.a, s.b, centre, r2);
      if (inside > 0.0)
      {
        const Vec3 d = s.b - s.a;
        const double fraction = inside / d.norm();
        addScaledOuter(sum, d, s.beta * fraction / d.norm());
        sum[6] += s.area * fraction;
      }
    });
  return sum;
}

Eigen::Matrix3d NormalCycle::tensor(
  const Vec3& centre, double radius, BallArea area, double skipTolerance) const
{
  // Leaving out edges leaves out their area too: only the disc divisor
  // allows it.
  const double skip =
    area == BallArea::Disc && skipTolerance > 0.0 ? skipTolerance * Pi * radius : -1.0;
  const Sums sum = sums(centre, radius, skip);
  const double divisor = area == BallArea::Mesh ? sum[6] : Pi * radius * radius;
  if (!(divisor > 0.0))
  {
    return Eigen::Matrix3d::Zero();
  }
  Eigen::Matrix3d t;
  t << sum[0], sum[1], sum[2], sum[1], sum[3], sum[4], sum[2], sum[4], sum[5];
  return t / divisor;
}

VertexCurvatures computeVertexCurvatures(const TriangleMesh& mesh, const NormalCycle& cycle,
  double radius, const CurvatureParameters& parameters, const std::function<void(double)>& progress,
  double first, double last)
{
  const std::size_t n = mesh.points.size();
  VertexCurvatures out;
  out.kmin.assign(n, 0.0);
  out.kmax.assign(n, 0.0);
  out.radius.assign(n, 0.0);
  const std::vector<double>& longest = cycle.longestEdge();
  const std::vector<std::int32_t>& order = cycle.vertexOrder();
  batchedParallelFor(
    n,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t q = begin; q < end; ++q)
      {
        const std::int32_t v = order[q];
        if (longest[v] == 0.0)
        {
          continue; // not on any edge
        }
        const double r = std::max(radius, parameters.minimumRadiusFactor * longest[v]);
        const PrincipalCurvatures pc = principalCurvatures(
          cycle.tensor(mesh.points[v], r, parameters.area, parameters.skipTolerance),
          parameters.sign, parameters.preserveTrace);
        out.kmin[v] = pc.kmin;
        out.kmax[v] = pc.kmax;
        out.radius[v] = r;
      }
    },
    progress, first, last);
  return out;
}

} // namespace fl
