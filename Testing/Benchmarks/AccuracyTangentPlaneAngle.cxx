// SPDX-License-Identifier: BSD-3-Clause
// Accuracy figures of the tangent-plane-angle estimator for
// docs/tangent-plane-angle.md: (1) noisy half-planes at known angles, error
// at crease edges and level away from it, against the dihedral angle;
// (2) thin plates: what each scale reference does; (3) ROC AUC on the
// noisy meshes of Data/ (when there).
//
// Usage: AccuracyTangentPlaneAngle [--seeds N] [--data DIR]
#include "flBenchmark.h"
#include "flGroundTruth.h"
#include "flMeshEdges.h"
#include "flMeshIO.h"
#include "flNoise.h"
#include "flParallel.h"
#include "flROC.h"
#include "flTangentPlaneAngle.h"
#include "flTestMeshesTPA.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
struct Prepared : fl::bench::PreparedMesh
{
  std::vector<double> dihedral;
};

Prepared prepare(fl::TriangleMesh mesh)
{
  Prepared p{ fl::bench::prepareOrExit(std::move(mesh)), {} };
  p.dihedral = fl::computeDihedralAngles(p.edges, p.geometry);
  return p;
}

struct Stats
{
  std::vector<double> values;
  void add(double v) { values.push_back(v); }
  double mean() const
  {
    double s = 0.0;
    for (double v : values)
      s += v;
    return values.empty() ? 0.0 : s / values.size();
  }
  double max() const
  {
    return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
  }
  double quantile(double q) const
  {
    if (values.empty())
      return 0.0;
    std::vector<double> v = values;
    const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
  }
};

/// Box [0,a]x[0,b]x[0,c] with nx, ny, nz subdivisions along x, y, z (about
/// square cells on every face), consistently outward oriented, shared
/// vertices along the box edges.
fl::TriangleMesh gridBox(int nx, int ny, int nz, double a, double b, double c)
{
  fl::TriangleMesh mesh;
  std::vector<fl::Vec3>& points = mesh.points;
  // Points on the surface of the (nx+1)(ny+1)(nz+1) lattice, indexed by a map.
  std::vector<std::int32_t> index((nx + 1) * (ny + 1) * (nz + 1), -1);
  auto id = [&](int i, int j, int k)
  {
    std::int32_t& slot = index[(k * (ny + 1) + j) * (nx + 1) + i];
    if (slot < 0)
    {
      slot = static_cast<std::int32_t>(points.size());
      points.emplace_back(a * i / nx, b * j / ny, c * k / nz);
    }
    return slot;
  };
  auto quad = [&](std::int32_t p0, std::int32_t p1, std::int32_t p2, std::int32_t p3)
  {
    mesh.triangles.push_back({ p0, p1, p2 });
    mesh.triangles.push_back({ p0, p2, p3 });
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      quad(id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0));     // z = 0, -z
      quad(id(i, j, nz), id(i + 1, j, nz), id(i + 1, j + 1, nz), id(i, j + 1, nz)); // +z
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
    {
      quad(id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1));     // -y
      quad(id(i, ny, k), id(i, ny, k + 1), id(i + 1, ny, k + 1), id(i + 1, ny, k)); // +y
    }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
    {
      quad(id(0, j, k), id(0, j, k + 1), id(0, j + 1, k + 1), id(0, j + 1, k));     // -x
      quad(id(nx, j, k), id(nx, j + 1, k), id(nx, j + 1, k + 1), id(nx, j, k + 1)); // +x
    }
  return mesh;
}

double auc(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels)
{
  return fl::rocArea(fl::computeRoc(scores, labels));
}

std::vector<double> column(const fl::TangentPlaneAngles& tpa, std::size_t s)
{
  std::vector<double> c(tpa.degrees.size() / tpa.numberOfScales);
  for (std::size_t e = 0; e < c.size(); ++e)
    c[e] = tpa.at(e, s);
  return c;
}

/// (1) Half-planes: foldedStrip(n) with one crease, noise 0.5 % of the
/// largest side, several seeds; the paper's 9 scales of the diagonal.
void halfPlanes(int n, int seeds)
{
  fl::TangentPlaneAngleParameters p;
  p.reference = fl::ScaleReference::Diagonal;
  std::printf("\n## Half-planes, %d x %d grid cells per unit, noise 0.5 %%, %d seeds, diagonal "
              "reference\n",
    n, n, seeds);
  std::printf("angle | dihedral at crease: mean / max err | TPA at crease, mean / max err at 4, "
              "16, 28 %% | level away from crease: dihedral mean, TPA mean / 95th pct at 28 %%\n");
  for (double turn : { 20.0, 45.0, 90.0, 135.0 })
  {
    Stats dihedralErr, dihedralFar, tpaFar;
    std::vector<Stats> tpaErr(p.scales.size());
    for (int seed = 0; seed < seeds; ++seed)
    {
      const Prepared clean = prepare(fl::test::foldedStrip(n, { 0.0 }, { turn }, 0.3, 11 + seed));
      const Prepared noisy = prepare(fl::test::withNoise(
        fl::test::foldedStrip(n, { 0.0 }, { turn }, 0.3, 11 + seed), 0.5, 3 + seed));
      const fl::TangentPlaneAngles tpa =
        fl::estimateTangentPlaneAngles(noisy.mesh, noisy.edges, noisy.geometry, p);
      const double r =
        fl::scaleRadii(p, fl::scaleReferenceLength(noisy.mesh, noisy.edges, p.reference)).back();
      for (std::size_t e = 0; e < clean.edges.size(); ++e)
      {
        if (clean.edges.types[e] != fl::InteriorEdge)
          continue;
        const fl::Vec3 a = clean.mesh.points[clean.edges.vertices[e][0]];
        const fl::Vec3 b = clean.mesh.points[clean.edges.vertices[e][1]];
        const fl::Vec3 m = 0.5 * (a + b);
        const bool crease = std::hypot(a.x(), a.z()) < 1e-12 && std::hypot(b.x(), b.z()) < 1e-12;
        if (crease)
        {
          dihedralErr.add(std::abs(noisy.dihedral[e] - turn));
          for (std::size_t s = 0; s < p.scales.size(); ++s)
            tpaErr[s].add(std::abs(tpa.at(e, s) - turn));
        }
        else if (fl::test::distanceToLine(m, fl::Vec3::Zero(), fl::Vec3::UnitY()) > r + 0.1 &&
                 m.y() > r && m.y() < 2.0 - r)
        {
          dihedralFar.add(noisy.dihedral[e]);
          tpaFar.add(tpa.at(e, p.scales.size() - 1));
        }
      }
    }
    std::printf("%5.0f | %5.2f / %5.2f | %5.2f / %5.2f, %5.2f / %5.2f, %5.2f / %5.2f | %5.2f, "
                "%5.2f / %5.2f\n",
      turn, dihedralErr.mean(), dihedralErr.max(), tpaErr[0].mean(), tpaErr[0].max(),
      tpaErr[4].mean(), tpaErr[4].max(), tpaErr[8].mean(), tpaErr[8].max(), dihedralFar.mean(),
      tpaFar.mean(), tpaFar.quantile(0.95));
  }
}

/// (2) Thin plates 1 x 1 x t, edge length about 1/40, noise 0.5 %.
void thinPlates()
{
  std::printf("\n## Thin plates 1 x 1 x t, edge ~1/40, noise 0.5 %% of the largest side\n");
  std::printf("t | reference | ref length | radius at 4 / 28 %% | edges at the floor (28 %%) | "
              "TPA on the 12 box edges: median at 28 %% | TPA on flat edges: median / 95th pct "
              "at 28 %% | AUC at 4 / 28 %% | dihedral AUC\n");
  for (double t : { 0.025, 0.05, 0.1, 0.25 })
  {
    const int nz = std::max(1, static_cast<int>(std::lround(t * 40)));
    fl::TriangleMesh mesh = gridBox(40, 40, nz, 1.0, 1.0, t);
    fl::NoiseParameters noise;
    noise.seed = 5;
    mesh.points = fl::addGaussianNoise(mesh.points, noise);
    const Prepared p = prepare(mesh);
    // Truth from the clean geometry: the edges on the box's 12 edges.
    const Prepared clean = prepare(gridBox(40, 40, nz, 1.0, 1.0, t));
    std::vector<std::uint8_t> truth(clean.edges.size());
    for (std::size_t e = 0; e < clean.edges.size(); ++e)
      truth[e] = clean.dihedral[e] > 45.0;
    for (fl::ScaleReference reference : { fl::ScaleReference::SmallestSide,
           fl::ScaleReference::Diagonal, fl::ScaleReference::MeanEdgeLength })
    {
      fl::TangentPlaneAngleParameters parameters;
      parameters.reference = reference;
      const double length = fl::scaleReferenceLength(p.mesh, p.edges, reference);
      const std::vector<double> radii = fl::scaleRadii(parameters, length);
      const fl::TangentPlaneAngles tpa =
        fl::estimateTangentPlaneAngles(p.mesh, p.edges, p.geometry, parameters);
      Stats onCrease, onFlat;
      std::size_t floored = 0;
      for (std::size_t e = 0; e < p.edges.size(); ++e)
      {
        (truth[e] ? onCrease : onFlat).add(tpa.at(e, 8));
        double shortest =
          (p.mesh.points[p.edges.vertices[e][0]] - p.mesh.points[p.edges.vertices[e][1]]).norm();
        for (int k = 0; k < 2; ++k)
        {
          const fl::Vec3& o = p.mesh.points[p.edges.opposite(e, k)];
          shortest = std::min({ shortest, (o - p.mesh.points[p.edges.vertices[e][0]]).norm(),
            (o - p.mesh.points[p.edges.vertices[e][1]]).norm() });
        }
        floored += 2.0 * shortest >= radii[8];
      }
      std::printf("%5.3f | %-9s | %6.4f | %6.4f / %6.4f | %5.1f %% | %6.2f | %5.2f / %5.2f | "
                  "%6.4f / %6.4f | %6.4f\n",
        t, fl::scaleReferenceName(reference), length, radii[0], radii[8],
        100.0 * floored / p.edges.size(), onCrease.quantile(0.5), onFlat.quantile(0.5),
        onFlat.quantile(0.95), auc(column(tpa, 0), truth), auc(column(tpa, 8), truth),
        auc(p.dihedral, truth));
    }
  }
}

/// (3) The noisy meshes of Data/ with their ground truth.
void dataMeshes(const std::string& dir)
{
  if (!std::filesystem::is_directory(dir))
    return;
  std::printf("\n## Data/ meshes, normalised, noise 0.5 %% (seed 3): ROC AUC\n");
  std::printf("mesh | edges | dihedral | smallest 4 / 16 / 28 %% | diagonal 4 / 16 / 28 %%\n");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".off")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files)
  {
    std::filesystem::path truthFile = file;
    truthFile.replace_extension(".edges");
    fl::PolygonSoup soup;
    std::string error;
    if (!std::filesystem::exists(truthFile) || !fl::readOFF(file.string(), soup, error))
      continue;
    fl::TriangleMesh mesh = fl::bench::trianglesOf(soup);
    fl::NoiseParameters noise;
    noise.seed = 3;
    noise.normalize = true;
    mesh.points = fl::addGaussianNoise(mesh.points, noise);
    const Prepared p = prepare(mesh);
    std::vector<std::uint8_t> truth;
    if (!fl::readGroundTruth(truthFile.string(), p.edges, truth, error))
      continue;
    if (std::count(truth.begin(), truth.end(), 1) == 0)
      continue; // the sphere: no feature edge, no AUC
    std::printf(
      "%s | %zu | %6.4f", file.stem().string().c_str(), p.edges.size(), auc(p.dihedral, truth));
    for (fl::ScaleReference reference :
      { fl::ScaleReference::SmallestSide, fl::ScaleReference::Diagonal })
    {
      fl::TangentPlaneAngleParameters parameters;
      parameters.reference = reference;
      const fl::TangentPlaneAngles tpa =
        fl::estimateTangentPlaneAngles(p.mesh, p.edges, p.geometry, parameters);
      std::printf(" | %6.4f / %6.4f / %6.4f", auc(column(tpa, 0), truth),
        auc(column(tpa, 4), truth), auc(column(tpa, 8), truth));
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  int seeds = 5;
  std::string data = FEATURELINES_DATA_DIR;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--seeds"))
      seeds = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--data"))
      data = argv[i + 1];
  }
  fl::initializeParallel(2);
  halfPlanes(10, seeds);
  halfPlanes(20, seeds);
  thinPlates();
  dataMeshes(data);
  return 0;
}
