// SPDX-License-Identifier: BSD-3-Clause
// The SVM model's decisions (fl::SvmModel, fl::SvmDecisionFunction).
#include "flEdgeFeatures.h"
#include "flMath.h"
#include "flParallel.h"
#include "flROC.h"
#include "flSvmModel.h"
#include "flSvmTraining.h"
#include "flTestMeshes.h"
#include "flTestPipelines.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkFeatureLinesIO.h"
#include "vtkSVMEdgeClassifier.h"
#include "vtkSVMTrainer.h"

#include <libsvm/svm.h>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include "flSimd.h"
#include "flTestSvm.h"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace fl;
using namespace fl::test;

TEST(SvmModel, BatchDecisionsIdenticalForOneAndTwoThreads)
{
  const SvmModel& model = sharedModel().model;
  const Problem test = makeProblem(1000, 44); // not a multiple of the 64-row blocks
  fl::initializeParallel(1);
  const std::vector<double> one = model.decisions(test.features);
  fl::initializeParallel(fl::test::parallelThreads());
  const std::vector<double> two = model.decisions(test.features);
  fl::initializeParallel(0);
  EXPECT_EQ(one, two);
  std::vector<double> sequential(test.labels.size());
  model.decisionsSequential(test.features.data(), test.labels.size(), sequential.data());
  EXPECT_EQ(one, sequential);
}

#if defined(FL_SIMD_AVX2)
namespace
{
__attribute__((target("avx2,fma"))) void exponentials(
  const float* x8, const double* x4, float* e8, double* e4)
{
  _mm256_storeu_ps(e8, simd::expNonPositive8(_mm256_loadu_ps(x8)));
  _mm256_storeu_pd(e4, simd::expNonPositive4(_mm256_loadu_pd(x4)));
}
} // namespace

TEST(Simd, ExponentialsFollowStdExp)
{
  // The kernel's exponentials over x <= 0: relative error below 2e-7
  // (float, eight lanes) and 4e-16 (double, four), 0 far below the range.
  if (!simd::avx2())
  {
    GTEST_SKIP() << "no AVX2 and FMA on this processor";
  }
  double worstFloat = 0.0, worstDouble = 0.0;
  for (int i = 0; i <= 80000; i += 8)
  {
    float x8[8], e8[8];
    double x4[4], e4[4];
    for (int k = 0; k < 8; ++k)
    {
      x8[k] = -0.001f * static_cast<float>(i + k);
    }
    for (int k = 0; k < 4; ++k)
    {
      x4[k] = -0.009 * (i + 2 * k);
    }
    exponentials(x8, x4, e8, e4);
    for (int k = 0; k < 8; ++k)
    {
      const double exact = std::exp(static_cast<double>(x8[k]));
      worstFloat = std::max(worstFloat, std::abs(e8[k] - exact) / exact);
    }
    for (int k = 0; k < 4; ++k)
    {
      const double exact = std::exp(x4[k]);
      if (exact > 1e-300)
      {
        worstDouble = std::max(worstDouble, std::abs(e4[k] - exact) / exact);
      }
    }
  }
  std::printf("largest relative error: float %.3g, double %.3g\n", worstFloat, worstDouble);
  EXPECT_LT(worstFloat, 2e-7);
  EXPECT_LT(worstDouble, 4e-16);
  float x8[8] = { -90, -200, -1e30f, 0, -87, -1, -2, -3 }, e8[8];
  double x4[4] = { -710, -1e300, 0, -1 }, e4[4];
  exponentials(x8, x4, e8, e4);
  EXPECT_EQ(e8[0], 0.0f);
  EXPECT_EQ(e8[1], 0.0f);
  EXPECT_EQ(e8[2], 0.0f);
  EXPECT_FLOAT_EQ(e8[3], 1.0f);
  EXPECT_EQ(e4[0], 0.0);
  EXPECT_EQ(e4[1], 0.0);
  EXPECT_DOUBLE_EQ(e4[2], 1.0);
}
#endif

TEST(SvmModel, VectorisedKernelAgreesWithThePortableOne)
{
  SvmDecisionFunction function = sharedModel().model.function();
  if (!function.vectorised())
  {
    GTEST_SKIP() << "no AVX2 and FMA on this processor: only the portable kernel runs";
  }
  const std::size_t n = function.supportVectors.size() / function.size();
  const std::size_t rows = 1001; // not a multiple of the 4-row groups
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> scaled(rows * n);
  for (double& v : scaled)
  {
    v = unit(random);
  }
  // Some rows on support vectors, where the kernel is 1 and the distance 0.
  for (std::size_t r = 0; r < 10; ++r)
  {
    std::copy_n(function.supportVectors.data() + r * n, n, scaled.data() + r * n);
  }
  std::vector<double> vectorised(rows), portable(rows), alone(1);
  function.evaluate(scaled.data(), rows, vectorised.data());
  function.portable = true;
  ASSERT_FALSE(function.vectorised());
  function.evaluate(scaled.data(), rows, portable.data());
  double largest = 0.0;
  for (std::size_t r = 0; r < rows; ++r)
  {
    largest = std::max(largest, std::abs(vectorised[r] - portable[r]));
  }
  std::printf("largest difference, vectorised - portable: %.3g\n", largest);
  EXPECT_LT(largest, VectorisedKernelTolerance);
  EXPECT_GT(largest, 0.0) << "the two paths are expected to round differently";
  // Each row's value depends on that row alone.
  function.portable = false;
  for (std::size_t r : { std::size_t(0), std::size_t(5), std::size_t(999), std::size_t(1000) })
  {
    function.evaluate(scaled.data() + r * n, 1, alone.data());
    EXPECT_EQ(alone[0], vectorised[r]) << "row " << r;
  }
}
