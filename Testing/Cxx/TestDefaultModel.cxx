// SPDX-License-Identifier: BSD-3-Clause
// The lookup of the shipped SVM model (flDefaultModel) and the model itself.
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

TEST(SvmModel, DefaultModelLookup)
{
  const char* saved = std::getenv("FEATURELINES_MODEL");
  const std::string savedValue = saved ? saved : "";
  const std::string path = test::tempFile("svm-env.model");
  std::string error;
  ASSERT_TRUE(sharedModel().model.save(path, error)) << error;
  setenv("FEATURELINES_MODEL", path.c_str(), 1);
  std::string found;
  EXPECT_TRUE(findDefaultSvmModel(found, error)) << error;
  EXPECT_EQ(found, path);
  setenv("FEATURELINES_MODEL", "/nonexistent/x.model", 1);
  EXPECT_FALSE(findDefaultSvmModel(found, error));
  EXPECT_NE(
    error.find("FEATURELINES_MODEL, '/nonexistent/x.model', does not exist"), std::string::npos)
    << error;
  unsetenv("FEATURELINES_MODEL");
  const std::vector<std::string> candidates = defaultSvmModelCandidates();
  ASSERT_GE(candidates.size(), 2u);
  EXPECT_EQ(candidates.back(), test::dataFile(defaultSvmModelFileName()));
  if (!findDefaultSvmModel(found, error))
  {
    EXPECT_NE(error.find("was not found (looked in:"), std::string::npos) << error;
    EXPECT_NE(error.find(candidates.back()), std::string::npos) << error;
  }
  if (saved)
  {
    setenv("FEATURELINES_MODEL", savedValue.c_str(), 1);
  }
}

TEST(SvmDefaultModel, FoundAndCreasesArePositive)
{
  // The shipped model, found with no configuration, on a mesh it has not
  // seen (a structured box, not a gmsh mesh): its 12 crease lines have
  // d(e) > 0, the flat faces d(e) < 0.
  const char* saved = std::getenv("FEATURELINES_MODEL");
  ASSERT_EQ(saved, nullptr) << "unset FEATURELINES_MODEL for this test";
  std::string path, error;
  ASSERT_TRUE(findDefaultSvmModel(path, error)) << error;
  SvmModel model;
  ASSERT_TRUE(SvmModel::load(path, model, error)) << error;
  // Trained on the Edge Feature Vector's defaults (the invariant set), so
  // that the plain filter's features fit it, and MatchModel keeps them.
  const fl::EdgeFeatureParameters defaults =
    fl::edgeFeatureSetParameters(fl::EdgeFeatureSet::Invariant);
  EXPECT_EQ(model.featureNames(), fl::edgeFeatureNames(defaults));
  EXPECT_EQ(model.featureVersion(), fl::EdgeFeatureVersion);
  EXPECT_GT(model.summary().crossValidatedAuc, 0.95);
  EXPECT_LE(model.supportVectorCount(), model.parameters().maxSupportVectors);

  vtkNew<vtkEdgeFeatureVector> features;
  vtkNew<vtkEdgeFeatureVector> matched;
  EXPECT_TRUE(matched->MatchModel(nullptr));
  EXPECT_EQ(matched->GetAngleEncoding(), features->GetAngleEncoding());
  EXPECT_EQ(matched->GetMeshContext(), features->GetMeshContext());
  features->SetInputData(test::toPolyData(test::box(12, 3.0, 2.0, 1.0)));
  vtkNew<vtkSVMEdgeClassifier> classifier;
  classifier->SetInputConnection(features->GetOutputPort());
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");
  EXPECT_EQ(classifier->GetUsedModelFile(), path);
  vtkPolyData* out = classifier->GetOutput();
  std::vector<double> d, angle;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "SVMDecision", d));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", angle));
  std::size_t creases = 0, flat = 0, flatNegative = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    if (angle[e] > 80.0)
    {
      ++creases;
      double a[3], b[3];
      out->GetPoint(out->GetCell(static_cast<vtkIdType>(e))->GetPointId(0), a);
      out->GetPoint(out->GetCell(static_cast<vtkIdType>(e))->GetPointId(1), b);
      EXPECT_GT(d[e], 0.0) << "crease edge " << e << " (" << a[0] << ", " << a[1] << ", " << a[2]
                           << ") - (" << b[0] << ", " << b[1] << ", " << b[2] << ")";
    }
    else if (angle[e] < 1.0)
    {
      ++flat;
      flatNegative += d[e] < 0.0;
    }
  }
  EXPECT_EQ(creases, 12u * 12u);
  EXPECT_GT(flat, 1000u);
  // Edges right next to a crease see it at the larger scales; the rest are normal.
  EXPECT_GT(static_cast<double>(flatNegative), 0.95 * flat) << flatNegative << " of " << flat;
}
