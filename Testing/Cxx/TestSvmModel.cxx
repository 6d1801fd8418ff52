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
  EXPECT_LT(largest, 1e-12);
  EXPECT_GT(largest, 0.0) << "the two paths are expected to round differently";
  // Each row's value depends on that row alone.
  function.portable = false;
  for (std::size_t r : { std::size_t(0), std::size_t(5), std::size_t(999), std::size_t(1000) })
  {
    function.evaluate(scaled.data() + r * n, 1, alone.data());
    EXPECT_EQ(alone[0], vectorised[r]) << "row " << r;
  }
}
