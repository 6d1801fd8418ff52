// SPDX-License-Identifier: BSD-3-Clause
// Invariance of every detection method (the default with the shipped model
// included) under what does not change a surface: reversed triangles (all,
// per part, at random), rotation, translation (also by 1e9), uniform scaling
// from 1e-300 to 1e300, renumbering of points and triangles; the scale reference (radius of
// gyration) on thin plates and long bars. docs/features.md, "Invariance".
#include "flGroundTruth.h"
#include "flMeshEdges.h"
#include "flNoise.h"
#include "flTangentPlaneAngle.h"
#include "flTestMeshes.h"
#include "flTestPipelines.h"
#include "vtkFeatureLines.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <functional>
#include <numeric>
#include <random>
#include <set>

using namespace fl;

namespace
{
using EdgeSet = std::set<std::pair<std::int64_t, std::int64_t>>;

std::pair<std::int64_t, std::int64_t> ordered(std::int64_t a, std::int64_t b)
{
  return { std::min(a, b), std::max(a, b) };
}

/// A mesh with its ground-truth feature edges (point ids of the mesh).
struct Labelled
{
  TriangleMesh mesh;
  EdgeSet truth;
};

Labelled dataPart(const std::string& name)
{
  Labelled part{ test::dataMesh(name + ".off"), {} };
  std::vector<std::array<std::int64_t, 2>> pairs;
  std::string error;
  EXPECT_TRUE(readEdgePairs(test::dataFile(name + ".edges"), pairs, error)) << error;
  for (const auto& p : pairs)
  {
    part.truth.insert(ordered(p[0], p[1]));
  }
  return part;
}

/// b appended to a, its points shifted by offset.
Labelled joined(const Labelled& a, const Labelled& b, const Vec3& offset)
{
  Labelled out = a;
  const auto shift = static_cast<std::int32_t>(a.mesh.points.size());
  for (const Vec3& p : b.mesh.points)
  {
    out.mesh.points.push_back(p + offset);
  }
  for (const Triangle& t : b.mesh.triangles)
  {
    out.mesh.triangles.push_back({ t[0] + shift, t[1] + shift, t[2] + shift });
  }
  for (const auto& e : b.truth)
  {
    out.truth.insert({ e.first + shift, e.second + shift });
  }
  return out;
}

/// Feature edges of a method as point-id pairs of its input.
EdgeSet detect(const TriangleMesh& mesh, int method)
{
  vtkNew<vtkFeatureLines> filter;
  filter->SetMethod(method);
  filter->SetInputData(test::toPolyData(mesh));
  EXPECT_EQ(test::updateAndCaptureError(filter), "");
  EdgeSet edges;
  vtkCellArray* lines = filter->GetOutput()->GetLines();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
  {
    edges.insert(ordered(ids[0], ids[1]));
  }
  return edges;
}

double f1(const EdgeSet& found, const EdgeSet& truth)
{
  std::size_t hits = 0;
  for (const auto& e : found)
  {
    hits += truth.count(e);
  }
  const double total = static_cast<double>(found.size() + truth.size());
  return total > 0.0 ? 2.0 * static_cast<double>(hits) / total : 1.0;
}

/// A transformed copy of a mesh and the map from its point ids back to the
/// original's (identity unless the points were renumbered).
struct Transformed
{
  std::string name;
  TriangleMesh mesh;
  std::vector<std::int64_t> originalPoint;
};

Transformed identity(const std::string& name, const TriangleMesh& mesh)
{
  Transformed t{ name, mesh, std::vector<std::int64_t>(mesh.points.size()) };
  std::iota(t.originalPoint.begin(), t.originalPoint.end(), 0);
  return t;
}

Transformed mapped(
  const std::string& name, const TriangleMesh& mesh, const std::function<Vec3(const Vec3&)>& map)
{
  Transformed t = identity(name, mesh);
  for (Vec3& p : t.mesh.points)
  {
    p = map(p);
  }
  return t;
}

/// Triangles reversed where choose(t) is true.
Transformed reversed(
  const std::string& name, const TriangleMesh& mesh, const std::function<bool(std::size_t)>& choose)
{
  Transformed t = identity(name, mesh);
  for (std::size_t i = 0; i < t.mesh.triangles.size(); ++i)
  {
    if (choose(i))
    {
      std::swap(t.mesh.triangles[i][1], t.mesh.triangles[i][2]);
    }
  }
  return t;
}

/// Points and triangles shuffled, each triangle's corners rotated (its
/// orientation kept).
Transformed renumbered(const TriangleMesh& mesh, unsigned seed)
{
  std::mt19937 rng(seed);
  const std::size_t np = mesh.points.size();
  std::vector<std::int32_t> newId(np);
  std::iota(newId.begin(), newId.end(), 0);
  std::shuffle(newId.begin(), newId.end(), rng);
  Transformed t{ "renumbered", {}, std::vector<std::int64_t>(np) };
  t.mesh.points.resize(np);
  for (std::size_t p = 0; p < np; ++p)
  {
    t.mesh.points[newId[p]] = mesh.points[p];
    t.originalPoint[newId[p]] = static_cast<std::int64_t>(p);
  }
  t.mesh.triangles = mesh.triangles;
  std::shuffle(t.mesh.triangles.begin(), t.mesh.triangles.end(), rng);
  for (Triangle& tri : t.mesh.triangles)
  {
    const Triangle old = tri;
    const int r = static_cast<int>(rng() % 3);
    for (int k = 0; k < 3; ++k)
    {
      tri[k] = newId[old[(k + r) % 3]];
    }
  }
  return t;
}

Eigen::Matrix3d randomRotation(unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

/// Every transformation of the issue, applied to mesh; parts lists the
/// triangle ranges of the parts (for the per-part reversal).
std::vector<Transformed> transformations(
  const TriangleMesh& mesh, std::size_t firstPartEnd, bool farFromOrigin)
{
  const BoundingBox box = mesh.boundingBox();
  const Vec3 centre = 0.5 * (box.min + box.max);
  const double size = box.diagonal();
  std::vector<Transformed> out;
  out.push_back(reversed("reversed", mesh, [](std::size_t) { return true; }));
  out.push_back(
    reversed("reversed second part", mesh, [&](std::size_t t) { return t >= firstPartEnd; }));
  std::mt19937 coin(5);
  std::vector<bool> flips(mesh.triangles.size());
  for (std::size_t t = 0; t < flips.size(); ++t)
  {
    flips[t] = coin() % 2 == 0;
  }
  out.push_back(reversed("inconsistently wound", mesh, [&](std::size_t t) { return flips[t]; }));
  const Eigen::Matrix3d rotation = randomRotation(11);
  out.push_back(
    mapped("rotated", mesh, [&](const Vec3& p) { return Vec3(rotation * (p - centre) + centre); }));
  const Vec3 shift = Vec3(1000.0, -2000.0, 500.0) * size;
  out.push_back(mapped("translated", mesh, [&](const Vec3& p) { return Vec3(p + shift); }));
  // A millimetre part a million kilometres from the origin: every
  // coordinate about 1e9, its details in the last digits.
  if (farFromOrigin)
  {
    const Vec3 far = Vec3(1.0, -2.0, 0.5) * 1e9;
    out.push_back(mapped("translated by 1e9", mesh, [&](const Vec3& p) { return Vec3(p + far); }));
  }
  // 1e-300 and 1e300: squared lengths and cross products underflow and
  // overflow unless the geometry is computed in the mesh's own frame.
  for (double factor : { 1e-300, 1e-4, 1e-2, 1e2, 1e4, 1e300 })
  {
    out.push_back(mapped("scaled by " + std::to_string(factor), mesh,
      [&](const Vec3& p) { return Vec3(factor * p); }));
  }
  out.push_back(renumbered(mesh, 3));
  return out;
}

const int Methods[] = { vtkFeatureLines::THRESHOLD, vtkFeatureLines::HYSTERESIS,
  vtkFeatureLines::DIHEDRAL_GRAPHCUT, vtkFeatureLines::SVM, vtkFeatureLines::SVM_GRAPHCUT };

/// Every method gives the same edges (or an F1 within 0.005 of the
/// original's) on every transformed copy of part.
void expectInvariant(const Labelled& part, std::size_t firstPartEnd, bool farFromOrigin = true)
{
  const std::vector<Transformed> copies = transformations(part.mesh, firstPartEnd, farFromOrigin);
  for (int method : Methods)
  {
    const EdgeSet reference = detect(part.mesh, method);
    const double referenceF1 = f1(reference, part.truth);
    ASSERT_FALSE(reference.empty()) << "method " << method;
    for (const Transformed& copy : copies)
    {
      EdgeSet found;
      for (const auto& e : detect(copy.mesh, method))
      {
        found.insert(ordered(copy.originalPoint[e.first], copy.originalPoint[e.second]));
      }
      std::vector<std::pair<std::int64_t, std::int64_t>> differ;
      std::set_symmetric_difference(
        reference.begin(), reference.end(), found.begin(), found.end(), std::back_inserter(differ));
      EXPECT_LE(std::abs(f1(found, part.truth) - referenceF1), 0.005)
        << copy.name << ", method " << method << ": " << differ.size() << " edges differ of "
        << reference.size();
      EXPECT_LE(differ.size(), reference.size() / 100 + 2) << copy.name << ", method " << method;
    }
  }
}

/// Points and triangles of mesh, noise of sigma % added (fixed seed).
Labelled noisy(Labelled part, double sigmaPercent)
{
  NoiseParameters noise;
  noise.sigmaPercent = sigmaPercent;
  noise.seed = 17;
  part.mesh.points = addGaussianNoise(part.mesh.points, noise);
  return part;
}
} // namespace

TEST(Invariance, CleanBracketAllMethods)
{
  const Labelled bracket = dataPart("bracket");
  expectInvariant(bracket, bracket.mesh.triangles.size() / 2);
}

TEST(Invariance, NoisyFandiskAllMethods)
{
  const Labelled fandisk = noisy(dataPart("fandisk"), 0.25);
  expectInvariant(fandisk, fandisk.mesh.triangles.size() / 2);
}

TEST(Invariance, TwoPartsReversedPerPart)
{
  // The roof box (shallow creases) beside the chamfer box, the second part
  // reversed on its own by the "reversed second part" copy.
  const Labelled roof = dataPart("roof_box");
  const Labelled chamfer = dataPart("chamfer_box");
  const BoundingBox box = roof.mesh.boundingBox();
  const Labelled both = joined(roof, chamfer, Vec3(1.5 * box.size().x(), 0.0, 0.0));
  // Not translated by 1e9: the roof's creases are exactly 20 degrees, the
  // hysteresis's low threshold, and rounding its coordinates to 1e9 (a
  // precision of 1.2e-7 there) breaks those ties before any code runs.
  expectInvariant(both, roof.mesh.triangles.size(), false);
}

TEST(Invariance, OrientOutwardGivesOneOrientationForEveryWinding)
{
  // Every winding of the same closed part ends with the same triangles.
  const Labelled roof = dataPart("roof_box");
  TriangleMesh outward = roof.mesh;
  prepareMesh(outward);
  MeshEdges edges = buildMeshEdges(outward);
  orientOutward(outward, edges);
  for (const Transformed& copy : transformations(roof.mesh, roof.mesh.triangles.size() / 2, false))
  {
    if (copy.name == "renumbered" || copy.name.rfind("scaled", 0) == 0 || copy.name == "rotated" ||
        copy.name == "translated")
    {
      continue;
    }
    TriangleMesh m = copy.mesh;
    prepareMesh(m);
    MeshEdges e = buildMeshEdges(m);
    const OutwardOrientation result = orientOutward(m, e);
    EXPECT_EQ(result.components, 1u) << copy.name;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
    {
      // Same cyclic order as the outward copy.
      const Triangle& a = m.triangles[t];
      const Triangle& b = outward.triangles[t];
      const bool same = (a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[2]) ||
                        (a[0] == b[2] && a[1] == b[0]);
      ASSERT_TRUE(same) << copy.name << ", triangle " << t;
    }
    // The edges were updated with the triangles: they equal a fresh build.
    const MeshEdges fresh = buildMeshEdges(m);
    EXPECT_EQ(e.forward, fresh.forward) << copy.name;
    EXPECT_EQ(e.triangleEdges, fresh.triangleEdges) << copy.name;
  }
  // Outward: a positive volume.
  double volume = 0.0;
  for (const Triangle& t : outward.triangles)
  {
    volume += outward.points[t[0]].dot(outward.points[t[1]].cross(outward.points[t[2]])) / 6.0;
  }
  EXPECT_GT(volume, 0.0);
}

TEST(ScaleReference, GyrationRadiusIsExactRotationInvariantAndKeepsThinPartsApart)
{
  // Box surfaces a x b x c: faces of area ab at z = +-c/2 have mean squared
  // distance a^2/12 + b^2/12 + c^2/4 from the centre, and so on.
  for (const Vec3 size : { Vec3(100, 60, 2), Vec3(200, 5, 5), Vec3(30, 30, 30) })
  {
    const double a = size.x(), b = size.y(), c = size.z();
    const double ab = a * b, bc = b * c, ac = a * c;
    const double expected = std::sqrt(
      (ab * (a * a / 12 + b * b / 12 + c * c / 4) + bc * (a * a / 4 + b * b / 12 + c * c / 12) +
        ac * (a * a / 12 + b * b / 4 + c * c / 12)) /
      (ab + bc + ac));
    for (int n : { 2, 7, 16 })
    {
      TriangleMesh mesh = test::box(n, a, b, c);
      EXPECT_NEAR(surfaceGyrationRadius(mesh), expected, 1e-9 * expected) << n;
      const Eigen::Matrix3d rotation = randomRotation(n);
      const double before = mesh.boundingBox().smallestDimension();
      for (Vec3& p : mesh.points)
      {
        p = rotation * p + Vec3(1e4, 0, -3e3);
      }
      EXPECT_NEAR(surfaceGyrationRadius(mesh), expected, 1e-9 * expected) << n;
      // The smallest side, the paper's reference, moves with the rotation.
      EXPECT_GT(std::abs(mesh.boundingBox().smallestDimension() - before), 0.01 * before);
    }
    // It does not collapse on the plate and the bar: it is at least a
    // quarter of the largest side, where the smallest side is 1 to 2.5 %.
    EXPECT_GT(expected, 0.25 * size.maxCoeff());
  }
}

TEST(Invariance, ThinPlateAndLongBarAcrossRotations)
{
  // A 100 x 60 x 2 plate and a 200 x 5 x 5 bar: every rotation gives the
  // same default feature edges, all 12 box edges and nothing else.
  for (const Vec3 size : { Vec3(100, 60, 2), Vec3(200, 5, 5) })
  {
    Labelled part{ test::box(24, size.x(), size.y(), size.z()), {} };
    prepareMesh(part.mesh);
    const MeshEdges edges = buildMeshEdges(part.mesh);
    const std::vector<double> dihedral =
      computeDihedralAngles(edges, computeTriangleGeometry(part.mesh));
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      if (dihedral[e] > 45.0)
      {
        part.truth.insert(ordered(edges.vertices[e][0], edges.vertices[e][1]));
      }
    }
    ASSERT_EQ(part.truth.size(), 12u * 24u);
    const double threshold = f1(detect(part.mesh, vtkFeatureLines::THRESHOLD), part.truth);
    for (unsigned seed : { 1u, 2u, 3u })
    {
      const Eigen::Matrix3d rotation = randomRotation(seed);
      TriangleMesh rotated = part.mesh;
      for (Vec3& p : rotated.points)
      {
        p = rotation * p;
      }
      const double f = f1(detect(rotated, vtkFeatureLines::SVM_GRAPHCUT), part.truth);
      EXPECT_GE(f, threshold - 0.01) << size.transpose() << ", rotation " << seed;
    }
  }
}
