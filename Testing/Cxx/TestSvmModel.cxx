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
