// SPDX-License-Identifier: BSD-3-Clause
#include "flMath.h"
#include "flNoise.h"
#include "flTestMeshes.h"
#include "vtkMeshNoise.h"

#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace fl;

TEST(Noise, StandardDeviationIsAPercentOfTheLargestSide)
{
  TriangleMesh mesh = test::box(30, 50.0, 20.0, 10.0);
  NoiseParameters p;
  p.sigmaPercent = 0.5;
  p.seed = 42;
  const std::vector<Vec3> noisy = addGaussianNoise(mesh.points, p);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < noisy.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = noisy[i][c] - mesh.points[i][c];
      sum += d;
      sum2 += d * d;
    }
  }
  const double n = 3.0 * noisy.size();
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, 0.005 * 50.0, 0.005 * 50.0 * 0.03); // 3 % on ~16k draws
  EXPECT_NEAR(sum / n, 0.0, 0.01);
}

TEST(Noise, NormalizeScalesLargestSideToOne)
{
  TriangleMesh mesh = test::box(4, 50.0, 20.0, 10.0);
  NoiseParameters p;
  p.sigmaPercent = 0.0;
  p.normalize = true;
  TriangleMesh out = mesh;
  out.points = addGaussianNoise(mesh.points, p);
  const BoundingBox box = out.boundingBox();
  EXPECT_NEAR(box.largestDimension(), 1.0, 1e-12);
  EXPECT_NEAR(box.min.x(), -0.5, 1e-12);
  EXPECT_NEAR(box.max.y(), 0.2, 1e-12);
}

TEST(Noise, SeededAndReproducible)
{
  const std::vector<Vec3> points = test::box(3).points;
  NoiseParameters p;
  p.seed = 7;
  const auto a = addGaussianNoise(points, p);
  const auto b = addGaussianNoise(points, p);
  p.seed = 8;
  const auto c = addGaussianNoise(points, p);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // mt19937_64 and Box-Muller are fully specified: these values are the
  // same on every platform, so noisy data sets regenerate identically.
  GaussianSource g(1);
  const double first = g.next(), second = g.next();
  EXPECT_DOUBLE_EQ(first, 1.3128515289855622);
  EXPECT_DOUBLE_EQ(second, 1.5159465040060629);
}

TEST(Noise, FilterKeepsCellsAndMovesPoints)
{
  auto mesh = test::toPolyData(test::box(3));
  vtkNew<vtkMeshNoise> noise;
  noise->SetInputData(mesh);
  noise->SetSigma(1.0);
  noise->SetSeed(3);
  noise->Update();
  vtkPolyData* out = noise->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(out->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  double moved = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    mesh->GetPoint(i, p);
    out->GetPoint(i, q);
    moved += std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
  }
  // Mean length of a 3D Gaussian vector: sigma * sqrt(8 / pi).
  EXPECT_NEAR(moved / out->GetNumberOfPoints(), 0.01 * std::sqrt(8.0 / fl::Pi), 0.003);
}
