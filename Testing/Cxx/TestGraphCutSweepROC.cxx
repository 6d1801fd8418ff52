// SPDX-License-Identifier: BSD-3-Clause
// vtkGraphCutSweepROC: the ROC of the graph-cut methods traced by re-solving
// the cut over the paper's sweeps, checked against independent solves on a
// real mesh (Data/fandisk with its ground truth, with the paper's noise).
#include "flGraphCut.h"
#include "flGraphCutSweep.h"
#include "flMath.h"
#include "flROC.h"
#include "flTestMeshes.h"
#include "flTestPipelines.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLines.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkGraphCutSweepROC.h"
#include "vtkMeshNoise.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fl;

namespace
{
using fl::Pi;

vtkSmartPointer<vtkPolyData> fandisk()
{
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh =
    vtkFeatureLinesIO::ReadMesh(test::dataFile("fandisk.off"), error);
  EXPECT_TRUE(mesh) << error;
  return mesh;
}

vtkSmartPointer<vtkPolyData> noisyFandisk()
{
  vtkSmartPointer<vtkPolyData> mesh = fandisk();
  vtkNew<vtkMeshNoise> noise;
  noise->SetInputData(mesh);
  noise->SetSigma(0.5);
  noise->SetSeed(7);
  noise->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(noise->GetOutput());
  return result;
}

vtkSmartPointer<vtkPolyData> withTruth(vtkPolyData* edgeLines)
{
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputData(edgeLines);
  truth->SetFileName(test::dataFile("fandisk.edges").c_str());
  EXPECT_EQ(test::updateAndCaptureError(truth), "");
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(truth->GetOutput());
  return result;
}

std::vector<std::uint8_t> labelsOf(vtkPolyData* edgeLines, const char* name)
{
  std::vector<double> values;
  EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(edgeLines, name, values)) << name;
  return std::vector<std::uint8_t>(values.begin(), values.end());
}

/// (FPR, TPR) of a labelling.
std::pair<double, double> operatingPoint(
  const std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& truth)
{
  const BinaryScores s = scoreLabels(labels, truth);
  return { static_cast<double>(s.falsePositives) / (s.falsePositives + s.trueNegatives),
    static_cast<double>(s.truePositives) / (s.truePositives + s.falseNegatives) };
}

/// Labels of the Graph Cut Edge Labeler run once per value (a fresh solve,
/// no network reuse), then the curve rocFromOperatingPoints makes of them.
template <typename Configure>
RocCurve independentSolves(vtkPolyData* input, const std::vector<std::uint8_t>& truth,
  const std::vector<double>& values, Configure configure)
{
  std::vector<double> fpr, tpr;
  for (double v : values)
  {
    vtkNew<vtkGraphCutEdgeLabeler> labeler;
    labeler->SetInputData(input);
    configure(labeler.Get(), v);
    EXPECT_EQ(test::updateAndCaptureError(labeler), "");
    const auto point = operatingPoint(labelsOf(labeler->GetOutput(), "FeatureEdge"), truth);
    fpr.push_back(point.first);
    tpr.push_back(point.second);
  }
  return rocFromOperatingPoints(fpr, tpr, values);
}

void expectSameCurve(vtkTable* table, const RocCurve& expected)
{
  const std::vector<double> fpr = test::tableColumn(table, "FPR"),
                            tpr = test::tableColumn(table, "TPR"),
                            threshold = test::tableColumn(table, "Threshold");
  ASSERT_EQ(fpr.size(), expected.fpr.size());
  for (std::size_t i = 0; i < fpr.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(fpr[i], expected.fpr[i]) << i;
    EXPECT_DOUBLE_EQ(tpr[i], expected.tpr[i]) << i;
    if (std::isfinite(expected.threshold[i]))
    {
      EXPECT_NEAR(threshold[i], expected.threshold[i], 1e-9) << i;
    }
  }
  EXPECT_NEAR(test::tableField(table, "AUC"), rocArea(expected, 1.0), 1e-12);
  EXPECT_NEAR(test::tableField(table, "PartialAUC"), rocArea(expected, 0.01), 1e-12);
}

void expectMonotoneWithEndpoints(vtkTable* table)
{
  const std::vector<double> fpr = test::tableColumn(table, "FPR"),
                            tpr = test::tableColumn(table, "TPR");
  ASSERT_GE(fpr.size(), 3u);
  EXPECT_EQ(fpr.front(), 0.0);
  EXPECT_EQ(tpr.front(), 0.0);
  EXPECT_EQ(fpr.back(), 1.0);
  EXPECT_EQ(tpr.back(), 1.0);
  for (std::size_t i = 1; i < fpr.size(); ++i)
  {
    EXPECT_GE(fpr[i], fpr[i - 1]) << i;
    EXPECT_GE(tpr[i], tpr[i - 1]) << i;
  }
}
} // namespace

TEST(GraphCutSweepROC, DihedralSweepEqualsIndependentSolves)
{
  vtkSmartPointer<vtkPolyData> mesh = noisyFandisk();
  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  labeler->SetDataTermToDihedral();
  labeler->SetInputData(mesh);
  ASSERT_EQ(test::updateAndCaptureError(labeler), "");
  vtkSmartPointer<vtkPolyData> labelled = withTruth(labeler->GetOutput());
  const std::vector<std::uint8_t> truth = labelsOf(labelled, "GroundTruth");

  // The paper's sweep: 200 values of theta_true over [0, pi].
  vtkSmartPointer<vtkTable> full = test::sweepROC(labelled, 200);
  EXPECT_EQ(full->GetNumberOfRows(), 202);
  expectMonotoneWithEndpoints(full);
  EXPECT_EQ(test::tableField(full, "SweepValues"), 200.0);
  EXPECT_EQ(test::tableField(full, "SweepFirst"), 0.0);
  EXPECT_EQ(test::tableField(full, "SweepLast"), 180.0);
  EXPECT_EQ(vtkStringArray::SafeDownCast(full->GetFieldData()->GetAbstractArray("SweepParameter"))
              ->GetValue(0),
    "ThetaTrue");
  // The sweep reaches both ends: at theta_true = 0 both labels cost the same
  // and the pairwise reward makes (nearly) every edge a feature; at pi almost
  // nothing but the sharpest creases is one.
  const std::vector<double> fpr = test::tableColumn(full, "FPR"),
                            threshold = test::tableColumn(full, "Threshold");
  double fprAtZero = -1.0, smallestFpr = 1.0;
  for (std::size_t i = 0; i < fpr.size(); ++i)
  {
    if (threshold[i] == 0.0)
    {
      fprAtZero = fpr[i];
    }
    if (std::isfinite(threshold[i]))
    {
      smallestFpr = std::min(smallestFpr, fpr[i]);
    }
  }
  EXPECT_GT(fprAtZero, 0.9);
  EXPECT_LT(smallestFpr, 1e-3);

  // Against the ROC of the data term's own score (the dihedral angle): the
  // graph cut traces a curve of the same quality, neither a broken curve
  // (AUC near 0.5) nor an impossible one.
  vtkNew<vtkEdgeClassificationROC> scoreRoc;
  scoreRoc->SetInputData(labelled);
  ASSERT_EQ(test::updateAndCaptureError(scoreRoc), "");
  const double scoreAuc =
    scoreRoc->GetOutput()->GetFieldData()->GetArray("AUC")->GetComponent(0, 0);
  const double sweepAuc = test::tableField(full, "AUC");
  EXPECT_GT(sweepAuc, 0.85);
  EXPECT_LT(sweepAuc, 1.0);
  EXPECT_NEAR(sweepAuc, scoreAuc, 0.1);
  EXPECT_GT(test::tableField(full, "PartialAUC"), 0.0);
  EXPECT_LE(test::tableField(full, "PartialAUC"), 1.0);

  // A coarse sweep point by point equal to independent solves.
  const std::vector<double> degrees = { 0, 180.0 / 11, 360.0 / 11, 540.0 / 11, 720.0 / 11,
    900.0 / 11, 1080.0 / 11, 1260.0 / 11, 1440.0 / 11, 1620.0 / 11, 1800.0 / 11, 180.0 };
  vtkSmartPointer<vtkTable> coarse = test::sweepROC(labelled, 12);
  expectSameCurve(coarse, independentSolves(labelled, truth, degrees,
                            [](vtkGraphCutEdgeLabeler* f, double v)
                            {
                              f->SetDataTermToDihedral();
                              f->SetThetaTrue(v);
                            }));

  // The default operating point is the input's own labels (theta_true 65).
  const auto point = operatingPoint(labelsOf(labelled, "FeatureEdge"), truth);
  EXPECT_DOUBLE_EQ(test::tableField(full, "DefaultFPR"), point.first);
  EXPECT_DOUBLE_EQ(test::tableField(full, "DefaultTPR"), point.second);
  EXPECT_DOUBLE_EQ(
    test::tableField(full, "F1"), scoreLabels(labelsOf(labelled, "FeatureEdge"), truth).f1);
  EXPECT_GE(test::tableField(full, "BestF1"), test::tableField(full, "F1") - 0.05);
}

TEST(GraphCutSweepROC, BiasSweepEqualsIndependentSolves)
{
  // SVM term with a decision value made from the dihedral angle, so that no
  // trained model is needed: d = (angle - 40 degrees) / 20 degrees.
  vtkSmartPointer<vtkPolyData> mesh = noisyFandisk();
  vtkSmartPointer<vtkPolyData> edges = test::dihedralDecisionLines(mesh, 40.0, 20.0);

  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  labeler->SetDataTermToSVM();
  labeler->SetInputData(edges);
  ASSERT_EQ(test::updateAndCaptureError(labeler), "");
  vtkSmartPointer<vtkPolyData> labelled = withTruth(labeler->GetOutput());
  const std::vector<std::uint8_t> truth = labelsOf(labelled, "GroundTruth");

  vtkSmartPointer<vtkTable> full = test::sweepROC(labelled, 200);
  expectMonotoneWithEndpoints(full);
  EXPECT_EQ(test::tableField(full, "SweepFirst"), -2.0);
  EXPECT_EQ(test::tableField(full, "SweepLast"), 1.0);
  const double sweepAuc = test::tableField(full, "AUC");
  EXPECT_GT(sweepAuc, 0.8);
  EXPECT_LT(sweepAuc, 1.0);

  const std::vector<double> biases = linearSweep(-2.0, 1.0, 7);
  vtkSmartPointer<vtkTable> coarse = test::sweepROC(labelled, 7);
  expectSameCurve(coarse, independentSolves(labelled, truth, biases,
                            [](vtkGraphCutEdgeLabeler* f, double v)
                            {
                              f->SetDataTermToSVM();
                              f->SetBias(v);
                            }));
}

TEST(GraphCutSweepROC, BiasSweepKeepsTheCleanPartCreases)
{
  // The clean fandisk through the default method (shipped model): the
  // sweep applies the clean-part crease rule at every bias, as a labeler
  // run at that bias does, and the rule raises the curve.
  vtkSmartPointer<vtkPolyData> mesh = fandisk();
  ASSERT_TRUE(mesh);
  vtkNew<vtkFeatureLines> method;
  method->SetInputData(mesh);
  method->SetOutputMode(vtkFeatureLines::ALL_EDGES);
  ASSERT_EQ(test::updateAndCaptureError(method), "");
  vtkSmartPointer<vtkPolyData> labelled = withTruth(method->GetOutput());
  vtkFieldData* field = labelled->GetFieldData();
  ASSERT_NE(field->GetArray("CleanPartCreases"), nullptr);
  ASSERT_EQ(field->GetArray("CleanPartCreases")->GetComponent(0, 0), 1.0);
  EXPECT_GT(field->GetArray("CleanCreaseEdges")->GetComponent(0, 0), 0.0);
  const std::vector<std::uint8_t> truth = labelsOf(labelled, "GroundTruth");

  const std::vector<double> biases = linearSweep(-2.0, 1.0, 7);
  vtkSmartPointer<vtkTable> coarse = test::sweepROC(labelled, 7);
  const RocCurve withRule = independentSolves(labelled, truth, biases,
    [](vtkGraphCutEdgeLabeler* f, double v)
    {
      f->SetDataTermToSVM();
      f->SetBias(v);
    });
  expectSameCurve(coarse, withRule);
  const RocCurve withoutRule = independentSolves(labelled, truth, biases,
    [](vtkGraphCutEdgeLabeler* f, double v)
    {
      f->SetDataTermToSVM();
      f->SetBias(v);
      f->SetCleanPartCreases(false);
    });
  // Only additions: the rule finds more true positives at some bias.
  ASSERT_EQ(withRule.tpr.size(), withoutRule.tpr.size());
  double gained = 0.0;
  for (std::size_t i = 0; i < withRule.tpr.size(); ++i)
  {
    EXPECT_GE(withRule.tpr[i], withoutRule.tpr[i]) << i;
    gained += withRule.tpr[i] - withoutRule.tpr[i];
  }
  EXPECT_GT(gained, 0.0);
}

TEST(GraphCutSweepROC, BadInput)
{
  vtkSmartPointer<vtkPolyData> mesh = noisyFandisk();
  vtkNew<vtkDihedralAngleThreshold> lines;
  lines->SetInputData(mesh);
  ASSERT_EQ(test::updateAndCaptureError(lines), "");
  {
    // Not a graph-cut labelling: no DataTerm.
    vtkNew<vtkGraphCutSweepROC> roc;
    roc->SetInputData(withTruth(lines->GetOutput()));
    EXPECT_NE(test::updateAndCaptureError(roc).find("DataTerm"), std::string::npos);
  }
  {
    // A mesh, not edge lines.
    vtkNew<vtkGraphCutSweepROC> roc;
    roc->SetInputData(mesh);
    EXPECT_NE(test::updateAndCaptureError(roc).find("not a mesh"), std::string::npos);
  }
  {
    // No ground truth.
    vtkNew<vtkGraphCutEdgeLabeler> labeler;
    labeler->SetDataTermToDihedral();
    labeler->SetInputData(mesh);
    ASSERT_EQ(test::updateAndCaptureError(labeler), "");
    vtkNew<vtkGraphCutSweepROC> roc;
    roc->SetInputData(labeler->GetOutput());
    EXPECT_NE(test::updateAndCaptureError(roc).find("GroundTruth"), std::string::npos);
  }
}

namespace
{
/// Highest TPR of the curve's operating points (not the (1, 1) end).
double highestTpr(vtkTable* table)
{
  const std::vector<double> tpr = test::tableColumn(table, "TPR"),
                            threshold = test::tableColumn(table, "Threshold");
  double best = 0.0;
  for (std::size_t i = 0; i < tpr.size(); ++i)
  {
    if (std::isfinite(threshold[i]))
    {
      best = std::max(best, tpr[i]);
    }
  }
  return best;
}
} // namespace

TEST(GraphCutSweepROC, ExtendedBiasSweepReachesTheEdgesBelowMinusOne)
{
  // Data/fandisk with an SVM decision made from the dihedral angle,
  // d = (angle - 60) / 10: its creases below 50 degrees have d < -1, out of
  // reach of the paper's biases in [-2, 1].
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh =
    vtkFeatureLinesIO::ReadMesh(test::dataFile("fandisk.off"), error);
  ASSERT_TRUE(mesh) << error;
  vtkSmartPointer<vtkPolyData> edges = test::dihedralDecisionLines(mesh, 60.0, 10.0);
  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  labeler->SetDataTermToSVM();
  labeler->SetInputData(edges);
  ASSERT_EQ(test::updateAndCaptureError(labeler), "");
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputConnection(labeler->GetOutputPort());
  truth->SetFileName(test::dataFile("fandisk.edges").c_str());
  ASSERT_EQ(test::updateAndCaptureError(truth), "");
  vtkPolyData* labelled = truth->GetOutput();

  const int values = 40;
  vtkSmartPointer<vtkTable> paper = test::sweepROC(labelled, values, false);
  vtkSmartPointer<vtkTable> extended = test::sweepROC(labelled, values, true);
  EXPECT_EQ(paper->GetFieldData()->GetArray("PaperAUC"), nullptr);
  EXPECT_EQ(paper->GetFieldData()->GetArray("ExtendedSweep"), nullptr);
  EXPECT_EQ(test::tableField(extended, "ExtendedSweep"), 1.0);

  // The added biases are fl::biasesBeyond's for this decision vector.
  std::vector<double> input;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(labelled, "SVMDecision", input));
  const std::vector<double> more = biasesBeyond(input, -2.0, 1.0, values / 2);
  ASSERT_GT(more.size(), 4u);
  EXPECT_EQ(test::tableField(extended, "SweepValues"), static_cast<double>(values + more.size()));
  EXPECT_EQ(test::tableField(extended, "SweepFirst"), std::min(-2.0, more.front()));
  EXPECT_EQ(test::tableField(extended, "SweepLast"), std::max(1.0, more.back()));
  EXPECT_GT(test::tableField(extended, "SweepLast"), 1.0);

  // The paper's points alone give the AUCs of the sweep without extension.
  EXPECT_NEAR(test::tableField(extended, "PaperAUC"), test::tableField(paper, "AUC"), 1e-12);
  EXPECT_NEAR(
    test::tableField(extended, "PaperPartialAUC"), test::tableField(paper, "PartialAUC"), 1e-12);
  // And they are points of the extended curve.
  const std::vector<double> pf = test::tableColumn(paper, "FPR"),
                            pt = test::tableColumn(paper, "TPR"),
                            ef = test::tableColumn(extended, "FPR"),
                            et = test::tableColumn(extended, "TPR"),
                            eb = test::tableColumn(extended, "Threshold");
  for (std::size_t i = 0; i < pf.size(); ++i)
  {
    bool found = false;
    for (std::size_t j = 0; j < ef.size() && !found; ++j)
    {
      found = ef[j] == pf[i] && et[j] == pt[i];
    }
    EXPECT_TRUE(found) << "paper point " << i << " (" << pf[i] << ", " << pt[i] << ")";
  }

  // The paper's curve stops short; the extended one reaches far higher.
  const double paperTop = highestTpr(paper), extendedTop = highestTpr(extended);
  EXPECT_LT(paperTop, 0.95);
  EXPECT_GT(extendedTop, paperTop + 0.03);
  EXPECT_GT(extendedTop, 0.98);
  std::printf("highest TPR: paper %.4f, extended %.4f; AUC paper %.6f, extended %.6f\n", paperTop,
    extendedTop, test::tableField(paper, "AUC"), test::tableField(extended, "AUC"));

  // An added point is the graph cut solved afresh at its bias.
  std::vector<double> truthValues;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(labelled, "GroundTruth", truthValues));
  const std::vector<std::uint8_t> t(truthValues.begin(), truthValues.end());
  for (double bias : { more.back(), more[more.size() / 2] })
  {
    vtkNew<vtkGraphCutEdgeLabeler> solve;
    solve->SetDataTermToSVM();
    solve->SetBias(bias);
    solve->SetInputData(edges);
    ASSERT_EQ(test::updateAndCaptureError(solve), "");
    std::vector<double> labels;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(solve->GetOutput(), "FeatureEdge", labels));
    const BinaryScores s = scoreLabels(std::vector<std::uint8_t>(labels.begin(), labels.end()), t);
    const double fpr = static_cast<double>(s.falsePositives) / (s.falsePositives + s.trueNegatives);
    const double tpr = static_cast<double>(s.truePositives) / (s.truePositives + s.falseNegatives);
    bool found = false;
    for (std::size_t j = 0; j < ef.size() && !found; ++j)
    {
      found = ef[j] == fpr && et[j] == tpr;
    }
    EXPECT_TRUE(found) << "bias " << bias << ": (" << fpr << ", " << tpr << ")";
  }

  // No effect on the dihedral term.
  vtkNew<vtkGraphCutEdgeLabeler> dihedral;
  dihedral->SetDataTermToDihedral();
  dihedral->SetInputData(mesh);
  vtkNew<vtkEdgeGroundTruth> dihedralTruth;
  dihedralTruth->SetInputConnection(dihedral->GetOutputPort());
  dihedralTruth->SetFileName(test::dataFile("fandisk.edges").c_str());
  ASSERT_EQ(test::updateAndCaptureError(dihedralTruth), "");
  vtkSmartPointer<vtkTable> dp = test::sweepROC(dihedralTruth->GetOutput(), 12, false);
  vtkSmartPointer<vtkTable> de = test::sweepROC(dihedralTruth->GetOutput(), 12, true);
  EXPECT_EQ(de->GetFieldData()->GetArray("PaperAUC"), nullptr);
  EXPECT_EQ(test::tableField(de, "SweepValues"), 12.0);
  EXPECT_EQ(test::tableField(de, "AUC"), test::tableField(dp, "AUC"));
}
