// SPDX-License-Identifier: BSD-3-Clause
// The SVM filters: vtkSVMTrainer and vtkSVMEdgeClassifier.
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

namespace
{
constexpr double CreaseDegrees = 40.0;

/// Edge lines of a creased plane with a fake 4-feature EdgeFeatures array
/// (cos dihedral, dihedral / 180 with noise, a constant, noise) and the
/// crease as truth.
vtkSmartPointer<vtkPolyData> fakeFeatureLines(
  unsigned seed, std::vector<std::uint8_t>& truth, std::vector<std::uint8_t>& border)
{
  vtkNew<vtkDihedralAngleThreshold> lines;
  lines->SetInputData(test::toPolyData(test::creasedPlane(12, CreaseDegrees, 0.3, seed)));
  lines->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(lines->GetOutput());
  std::vector<double> angles, types;
  vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", angles);
  vtkEdgeLinesAlgorithm::GetEdgeArray(out, "EdgeType", types);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  vtkNew<vtkDoubleArray> features;
  features->SetName("EdgeFeatures");
  features->SetNumberOfComponents(static_cast<int>(Features));
  features->SetNumberOfTuples(static_cast<vtkIdType>(angles.size()));
  const std::vector<std::string> names = featureNames();
  for (std::size_t i = 0; i < Features; ++i)
  {
    features->SetComponentName(static_cast<vtkIdType>(i), names[i].c_str());
  }
  truth.assign(angles.size(), 0);
  border.assign(angles.size(), 0);
  for (std::size_t e = 0; e < angles.size(); ++e)
  {
    border[e] = types[e] != 0;
    const double a = border[e] ? 180.0 : angles[e];
    truth[e] = !border[e] && angles[e] > CreaseDegrees / 2;
    const double values[Features] = { std::cos(fl::toRadians(a)), a / 180.0 + 0.01 * u(random), 5.0,
      u(random) };
    features->SetTuple(static_cast<vtkIdType>(e), values);
  }
  out->GetCellData()->AddArray(features);
  vtkNew<vtkIntArray> version;
  version->SetName("EdgeFeaturesVersion");
  version->InsertNextValue(3);
  out->GetFieldData()->AddArray(version);
  return out;
}

void addTruth(vtkPolyData* lines, const std::vector<std::uint8_t>& truth)
{
  vtkEdgeLinesAlgorithm::AddEdgeArray(lines, "GroundTruth", truth);
}

/// A trainer of three fake planes with their truth, 3 folds, writing to
/// the test file modelName; returns its path.
std::string fakeTrainer(vtkSVMTrainer* trainer, const char* modelName)
{
  std::vector<std::uint8_t> truth, border;
  for (unsigned seed : { 1u, 2u, 3u })
  {
    vtkSmartPointer<vtkPolyData> lines = fakeFeatureLines(seed, truth, border);
    addTruth(lines, truth);
    trainer->AddInputDataObject(lines);
  }
  const std::string path = test::tempFile(modelName);
  trainer->SetOutputFileName(path.c_str());
  trainer->SetFolds(3);
  return path;
}
} // namespace

TEST(SvmTrainer, AbortStopsTheGridSearchAndWritesNoModel)
{
  vtkNew<vtkSVMTrainer> trainer;
  const std::string path = fakeTrainer(trainer, "svm-aborted.model");
  std::remove(path.c_str());
  trainer->SetLog2CRange(0.0, 4.0, 1.0);
  trainer->SetLog2GammaRange(-2.0, 0.0, 1.0);
  // 0.05 once the samples are read, then one report per fit of the search.
  const test::AbortedUpdate run = test::updateAborting(trainer, 0.06);
  EXPECT_TRUE(run.aborted);
  EXPECT_EQ(run.error, "");
  EXPECT_LT(run.largest, 0.85);
  EXPECT_EQ(run.reportsAfter, 0);
  EXPECT_EQ(trainer->GetOutput()->GetNumberOfRows(), 0);
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(SvmClassifier, LabelsFakeEdgeFeatures)
{
  // Train through the vtk trainer on three planes, classify a fourth.
  vtkNew<vtkSVMTrainer> trainer;
  const std::string path = fakeTrainer(trainer, "svm-trainer.model");
  std::vector<std::uint8_t> truth, border;
  trainer->SetGroupFolds(true);
  trainer->SetLog2CRange(0.0, 2.0, 2.0);
  trainer->SetLog2GammaRange(-2.0, 0.0, 1.0);
  EXPECT_EQ(test::updateAndCaptureError(trainer), "");
  vtkTable* table = trainer->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 6);
  double chosen = 0.0;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    chosen += table->GetValueByName(r, "Chosen").ToDouble();
  }
  EXPECT_EQ(chosen, 1.0);
  EXPECT_DOUBLE_EQ(trainer->GetCrossValidatedAUC(), 1.0);
  EXPECT_GT(trainer->GetNumberOfSupportVectors(), 0);

  vtkSmartPointer<vtkPolyData> unseen = fakeFeatureLines(9, truth, border);
  vtkNew<vtkSVMEdgeClassifier> classifier;
  classifier->SetInputData(unseen);
  classifier->SetModelFileName(path.c_str());
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");
  vtkPolyData* out = classifier->GetOutput();
  std::vector<double> decision, score, label;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "SVMDecision", decision));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureScore", score));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureEdge", label));
  ASSERT_EQ(decision.size(), truth.size());
  EXPECT_EQ(decision, score);
  std::size_t creases = 0;
  for (std::size_t e = 0; e < truth.size(); ++e)
  {
    creases += truth[e];
    if (border[e])
    {
      EXPECT_EQ(label[e], 1.0) << "border edge " << e;
      continue;
    }
    EXPECT_EQ(label[e], truth[e]) << "edge " << e << " d = " << decision[e];
    EXPECT_EQ(decision[e] > 0.0, truth[e] == 1) << "edge " << e;
  }
  EXPECT_GE(creases, 10u);
  // The filter's decisions are the model's.
  SvmModel model;
  std::string error;
  ASSERT_TRUE(SvmModel::load(path, model, error)) << error;
  std::vector<double> features;
  std::vector<std::string> names;
  int version = 0;
  ASSERT_TRUE(vtkSVMEdgeClassifier::ReadEdgeFeatures(unseen, features, names, version, error));
  EXPECT_EQ(model.decisions(features), decision);
  EXPECT_EQ(out->GetFieldData()->GetAbstractArray("Method")->GetVariantValue(0).ToString(), "svm");

  // A bias above every decision leaves only the borders; off, none at all.
  classifier->SetBias(1e9);
  classifier->BordersAreFeaturesOff();
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(classifier->GetOutput(), "FeatureEdge", label));
  EXPECT_EQ(std::count(label.begin(), label.end(), 1.0), 0);
}

TEST(SvmClassifier, ClearErrorsOnBadInput)
{
  std::vector<std::uint8_t> truth, border;
  const std::string path = test::tempFile("svm-classifier-errors.model");
  std::string error;
  ASSERT_TRUE(sharedModel().model.save(path, error)) << error;
  vtkNew<vtkSVMEdgeClassifier> classifier;
  classifier->SetModelFileName(path.c_str());

  // A mesh, not edge lines with features.
  classifier->SetInputData(test::toPolyData(test::box(2)));
  EXPECT_NE(test::updateAndCaptureError(classifier).find("no 'EdgeFeatures' cell array"),
    std::string::npos);

  vtkSmartPointer<vtkPolyData> lines = fakeFeatureLines(1, truth, border);
  classifier->SetInputData(lines);
  EXPECT_EQ(test::updateAndCaptureError(classifier), "");

  // Wrong names, version, component count.
  vtkDataArray* features = lines->GetCellData()->GetArray("EdgeFeatures");
  features->SetComponentName(1, "dihedral");
  lines->Modified();
  EXPECT_NE(test::updateAndCaptureError(classifier)
              .find("feature 2 is 'dihedral' but the model expects 'feature 2'"),
    std::string::npos);
  features->SetComponentName(1, "feature 2");
  lines->GetFieldData()->GetArray("EdgeFeaturesVersion")->SetComponent(0, 0, 2);
  lines->Modified();
  EXPECT_NE(
    test::updateAndCaptureError(classifier).find("the features are version 2"), std::string::npos);
  lines->GetFieldData()->RemoveArray("EdgeFeaturesVersion");
  lines->Modified();
  EXPECT_NE(
    test::updateAndCaptureError(classifier).find("no 'EdgeFeaturesVersion'"), std::string::npos);
  vtkSmartPointer<vtkPolyData> wide = fakeFeatureLines(1, truth, border);
  vtkNew<vtkDoubleArray> five;
  five->SetName("EdgeFeatures");
  five->SetNumberOfComponents(5);
  five->SetNumberOfTuples(wide->GetNumberOfCells());
  five->Fill(0.0);
  for (int c = 0; c < 5; ++c)
  {
    five->SetComponentName(c, ("feature " + std::to_string(c + 1)).c_str());
  }
  wide->GetCellData()->AddArray(five);
  classifier->SetInputData(wide);
  EXPECT_NE(
    test::updateAndCaptureError(classifier).find("expects 4 features, got 5"), std::string::npos);

  // A missing model file, and a missing default model.
  classifier->SetInputData(fakeFeatureLines(1, truth, border));
  classifier->SetModelFileName(test::tempFile("missing.model").c_str());
  EXPECT_NE(test::updateAndCaptureError(classifier).find("does not exist"), std::string::npos);
  const char* saved = std::getenv("FEATURELINES_MODEL");
  const std::string savedValue = saved ? saved : "";
  setenv("FEATURELINES_MODEL", "/nonexistent/default.model", 1);
  classifier->SetModelFileName(nullptr);
  EXPECT_NE(test::updateAndCaptureError(classifier).find("FEATURELINES_MODEL"), std::string::npos);
  if (saved)
  {
    setenv("FEATURELINES_MODEL", savedValue.c_str(), 1);
  }
  else
  {
    unsetenv("FEATURELINES_MODEL");
  }
}

TEST(SvmTrainer, ClearErrorsOnBadInput)
{
  std::vector<std::uint8_t> truth, border;
  vtkNew<vtkSVMTrainer> trainer;
  trainer->AddInputDataObject(fakeFeatureLines(1, truth, border));
  EXPECT_NE(test::updateAndCaptureError(trainer).find("no OutputFileName"), std::string::npos);
  trainer->SetOutputFileName(test::tempFile("svm-never.model").c_str());
  EXPECT_NE(test::updateAndCaptureError(trainer).find("'GroundTruth'"), std::string::npos);
}
