// SPDX-License-Identifier: BSD-3-Clause
// Aborting the long filters (vtkAlgorithm::SetAbortExecute, what ParaView's
// abort does, from a progress observer as a user would mid-run): each stops
// at that report, inside its parallel loops or between its stages, returns
// with an empty output and no error, and runs normally afterwards. Data/fandisk.
#include "flTestMeshes.h"
#include "flTestPipelines.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkFeatureLines.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkGraphCutSweepROC.h"
#include "vtkSVMEdgeClassifier.h"
#include "vtkTangentPlaneAngle.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <string>

using namespace fl;

namespace
{
vtkSmartPointer<vtkPolyData> fandisk()
{
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh =
    vtkFeatureLinesIO::ReadMesh(test::dataFile("fandisk.off"), error);
  EXPECT_TRUE(mesh) << error;
  return mesh;
}

/// Updates filter aborting it at its first progress report >= at, and
/// checks that it stopped there (no progress reported after it, none above
/// atMost), without an error.
void expectStopped(vtkAlgorithm* filter, double at, double atMost)
{
  const test::AbortedUpdate run = test::updateAborting(filter, at);
  EXPECT_TRUE(run.aborted);
  EXPECT_EQ(run.error, "");
  EXPECT_LE(run.largest, atMost);
  EXPECT_EQ(run.reportsAfter, 0);
}

/// The same for a filter of edge lines, whose output must then be empty.
void expectStoppedEmpty(vtkPolyDataAlgorithm* filter, double at, double atMost)
{
  expectStopped(filter, at, atMost);
  vtkPolyData* output = filter->GetOutput();
  ASSERT_NE(output, nullptr);
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
  EXPECT_EQ(output->GetNumberOfCells(), 0);
  EXPECT_EQ(output->GetCellData()->GetNumberOfArrays(), 0);
}
} // namespace

TEST(Abort, TangentPlaneAngleStopsInsideItsLoopAndRunsAgain)
{
  vtkSmartPointer<vtkPolyData> mesh = fandisk();
  vtkNew<vtkTangentPlaneAngle> filter;
  filter->SetInputData(mesh);
  // Progress goes 0.1 .. 1 over the parallel loop, one report per batch:
  // it stops at the report that aborted it.
  expectStoppedEmpty(filter, 0.2, 0.3);

  // Not aborted again: the full output.
  filter->Modified();
  const test::AbortedUpdate again = test::updateAborting(filter, 2.0);
  EXPECT_FALSE(again.aborted);
  EXPECT_EQ(again.error, "");
  EXPECT_TRUE(again.finished);
  EXPECT_GT(again.largest, 0.9);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 4224);
  EXPECT_NE(filter->GetOutput()->GetCellData()->GetArray("TangentPlaneAngle"), nullptr);
}

TEST(Abort, EdgeFeatureVectorStopsInsideItsLoop)
{
  vtkSmartPointer<vtkPolyData> mesh = fandisk();
  vtkNew<vtkEdgeFeatureVector> filter;
  filter->SetInputData(mesh);
  expectStoppedEmpty(filter, 0.1, 0.5);
}

TEST(Abort, SVMClassifierStopsBetweenBatchesOfEdges)
{
  vtkNew<vtkEdgeFeatureVector> features;
  ASSERT_TRUE(features->MatchModel(nullptr));
  features->SetInputData(fandisk());
  ASSERT_EQ(test::updateAndCaptureError(features), "");
  vtkNew<vtkSVMEdgeClassifier> filter;
  filter->SetInputConnection(features->GetOutputPort());
  // 0.1 before the decision values, then one report per batch of edges.
  expectStoppedEmpty(filter, 0.11, 0.85);
}

TEST(Abort, GraphCutStopsBeforeTheCut)
{
  vtkNew<vtkGraphCutEdgeLabeler> filter;
  filter->SetDataTermToDihedral();
  filter->SetInputData(fandisk());
  // 0.3 once the flow network's input is ready, before the max-flow.
  expectStoppedEmpty(filter, 0.3, 0.3);
}

TEST(Abort, FeatureLinesStopsInItsFirstStage)
{
  vtkNew<vtkFeatureLines> filter; // svm-graphcut: edge features 0 .. 0.7, SVM, graph cut
  filter->SetInputData(fandisk());
  expectStoppedEmpty(filter, 0.1, 0.69); // neither the SVM nor the graph cut ran
}

TEST(Abort, GraphCutROCStopsBetweenSweepValues)
{
  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  labeler->SetDataTermToDihedral();
  labeler->SetInputData(fandisk());
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputConnection(labeler->GetOutputPort());
  truth->SetFileName(test::dataFile("fandisk.edges").c_str());
  ASSERT_EQ(test::updateAndCaptureError(truth), "");
  vtkNew<vtkGraphCutSweepROC> filter;
  filter->SetInputConnection(truth->GetOutputPort());
  filter->SetNumberOfValues(20);
  // 0.05 .. 0.95 over the 20 cuts.
  expectStopped(filter, 0.3, 0.4);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfRows(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfColumns(), 0);
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetNumberOfArrays(), 0);
}
