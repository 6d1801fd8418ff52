// SPDX-License-Identifier: BSD-3-Clause
#include "flROC.h"
#include "flTestMeshes.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeLinesAlgorithm.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace fl;

TEST(ROC, PerfectAndRandomClassifiers)
{
  const std::vector<std::uint8_t> labels = { 1, 1, 0, 0, 0 };
  const RocCurve perfect = computeRoc({ 0.9, 0.8, 0.3, 0.2, 0.1 }, labels);
  EXPECT_DOUBLE_EQ(rocArea(perfect), 1.0);
  EXPECT_DOUBLE_EQ(rocArea(perfect, 0.01), 1.0);
  const RocCurve inverted = computeRoc({ 0.1, 0.2, 0.3, 0.8, 0.9 }, labels);
  EXPECT_DOUBLE_EQ(rocArea(inverted), 0.0);
  // All scores tied: one step from (0,0) to (1,1), the diagonal.
  const RocCurve tied = computeRoc({ 1, 1, 1, 1, 1 }, labels);
  EXPECT_DOUBLE_EQ(rocArea(tied), 0.5);
  EXPECT_NEAR(rocArea(tied, 0.2), 0.1, 1e-12); // mean TPR over [0, 0.2] of the line y = x
}

TEST(ROC, HandComputedAreaAndPartialArea)
{
  // Ranking: + - + - - : points (0,0) (0,.5) (1/3,.5) (1/3,1) (2/3,1) (1,1).
  const RocCurve c = computeRoc({ 5, 4, 3, 2, 1 }, { 1, 0, 1, 0, 0 });
  ASSERT_EQ(c.fpr.size(), 6u);
  EXPECT_NEAR(rocArea(c), 0.5 * 1.0 / 3.0 + 1.0 * 2.0 / 3.0, 1e-12);
  // Over [0, 1/6] the TPR is 0.5 after the first point: area 0.5 * 1/6.
  EXPECT_NEAR(rocArea(c, 1.0 / 6.0, false), 0.5 / 6.0, 1e-12);
  EXPECT_NEAR(rocArea(c, 1.0 / 6.0, true), 0.5, 1e-12);
  EXPECT_EQ(c.positives, 2u);
  EXPECT_EQ(c.negatives, 3u);
  EXPECT_EQ(c.threshold[1], 5.0);
}

TEST(ROC, NaNScoresRankLast)
{
  const RocCurve c = computeRoc({ NAN, 0.9, 0.1 }, { 0, 1, 0 });
  EXPECT_DOUBLE_EQ(rocArea(c), 1.0);
}

TEST(ROC, BinaryScoresAndBestF1)
{
  const BinaryScores s = scoreLabels({ 1, 1, 0, 0, 1 }, { 1, 0, 1, 0, 1 });
  EXPECT_EQ(s.truePositives, 2u);
  EXPECT_EQ(s.falsePositives, 1u);
  EXPECT_EQ(s.falseNegatives, 1u);
  EXPECT_EQ(s.trueNegatives, 1u);
  EXPECT_DOUBLE_EQ(s.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.f1, 2.0 / 3.0);
  const BestF1 best = bestF1({ 5, 4, 3, 2, 1 }, { 1, 0, 1, 0, 0 });
  EXPECT_DOUBLE_EQ(best.f1, 0.8); // threshold 3: tp 2, fp 1
  EXPECT_DOUBLE_EQ(best.threshold, 3.0);
}

TEST(ROC, OperatingPointsAreMadeMonotone)
{
  const RocCurve c = rocFromOperatingPoints({ 0.5, 0.1, 0.2 }, { 0.9, 0.8, 0.6 }, { 1, 2, 3 });
  // Sorted by FPR: (0.1,0.8) (0.2,0.6->0.8) (0.5,0.9), with (0,0) and (1,1).
  ASSERT_EQ(c.fpr.size(), 5u);
  EXPECT_DOUBLE_EQ(c.tpr[2], 0.8);
  const double area = 0.5 * 0.1 * 0.8 + 0.1 * 0.8 + 0.3 * 0.85 + 0.5 * 0.95;
  EXPECT_NEAR(rocArea(c), area, 1e-12);
}

TEST(ROC, FilterOnEdgeLines)
{
  vtkNew<vtkDihedralAngleThreshold> threshold;
  threshold->SetInputData(test::toPolyData(test::box(3)));
  threshold->SetFeatureAngle(100.0); // finds nothing but the truth is the cube's edges
  threshold->Update();
  vtkNew<vtkPolyData> edges;
  edges->ShallowCopy(threshold->GetOutput());
  std::vector<double> angles;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(edges, "DihedralAngle", angles));
  std::vector<std::uint8_t> truth;
  for (double a : angles)
  {
    truth.push_back(a > 45.0);
  }
  vtkEdgeLinesAlgorithm::AddEdgeArray(edges, "GroundTruth", truth);

  vtkNew<vtkEdgeClassificationROC> roc;
  roc->SetInputData(edges);
  roc->Update();
  vtkTable* table = roc->GetOutput();
  auto value = [&](const char* name)
  { return table->GetFieldData()->GetArray(name)->GetComponent(0, 0); };
  EXPECT_DOUBLE_EQ(value("AUC"), 1.0);
  EXPECT_DOUBLE_EQ(value("PartialAUC"), 1.0);
  EXPECT_DOUBLE_EQ(value("BestF1"), 1.0);
  EXPECT_EQ(value("Positives"), 36.0);
  EXPECT_DOUBLE_EQ(value("Recall"), 0.0); // FeatureEdge at 100 degrees found none
  EXPECT_EQ(table->GetNumberOfRows(), 3); // (0,0), the 90-degree edges, the flat ones
  EXPECT_EQ(table->GetValueByName(1, "TPR").ToDouble(), 1.0);

  // Scoring by the inverted score ranks every feature last.
  std::vector<double> inverted;
  for (double a : angles)
  {
    inverted.push_back(-a);
  }
  vtkEdgeLinesAlgorithm::AddEdgeArray(edges, "Inverted", inverted);
  roc->SetScoreArrayName("Inverted");
  roc->Update();
  EXPECT_DOUBLE_EQ(value("AUC"), 0.0);

  roc->SetScoreArrayName("NoSuchArray");
  EXPECT_NE(test::updateAndCaptureError(roc).find("NoSuchArray"), std::string::npos);
}
