// SPDX-License-Identifier: BSD-3-Clause
// The featurelines command line: train, detect, evaluate (its sweeps and
// --json), features, fscore, and the feature set a model picks. Bad input
// on the command line is in TestBadInput.cxx, outputs that never half-exist
// in TestAtomicFile.cxx.
#include "flEdgeFeatures.h"
#include "flGroundTruth.h"
#include "flMath.h"
#include "flParallel.h"
#include "flROC.h"
#include "flSvmModel.h"
#include "flSvmTraining.h"
#include "flTangentPlaneAngle.h"
#include "flTestMeshes.h"
#include "flTestMeshesTPA.h"
#include "flTestPipelines.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkFeatureLines.h"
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
#include <vtkStringArray.h>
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
/// The number of "name": in a flat JSON object; NaN when absent or null.
double jsonNumber(const std::string& json, const std::string& name)
{
  const std::string key = "\"" + name + "\": ";
  const std::size_t at = json.find(key);
  if (at == std::string::npos || json.compare(at + key.size(), 4, "null") == 0)
  {
    return NAN;
  }
  return std::strtod(json.c_str() + at + key.size(), nullptr);
}

} // namespace

TEST(SvmCli, TrainDetectAndEvaluate)
{
  // Two Data meshes through a list file (relative paths, a group column),
  // a tiny grid; then the unseen bracket.
  const std::string dir = test::tempFile("svm-cli");
  std::filesystem::create_directories(dir);
  const std::string list = dir + "/training.list";
  {
    std::ofstream out(list);
    out << "# mesh truth group\n"
        << std::filesystem::relative(test::dataFile("chamfer_box.off"), dir).string()
        << " - boxes\n"
        << test::dataFile("roof_box.off") << " " << test::dataFile("roof_box.edges")
        << " boxes # the same group\n";
  }
  const std::string model = dir + "/cli.model";
  const std::string cache = dir + "/cache";
  std::filesystem::remove_all(cache);
  const std::string train = "train --out " + model + " " + list + " --cache " + cache +
                            " --folds 3 --log2c 1:5:4 --log2g -5:-3:2 --threads 2";
  std::string output;
  ASSERT_EQ(test::runCli(train, output), 0) << output;
  EXPECT_NE(output.find("2 meshes (1 groups)"), std::string::npos) << output;
  EXPECT_NE(output.find("0 from the cache"), std::string::npos) << output;
  EXPECT_NE(output.find("<- chosen"), std::string::npos) << output;
  SvmModel loaded;
  std::string error;
  ASSERT_TRUE(SvmModel::load(model, loaded, error)) << error;
  // The Edge Feature Vector's defaults (train --features invariant).
  const fl::EdgeFeatureParameters defaults =
    fl::edgeFeatureSetParameters(fl::EdgeFeatureSet::Invariant);
  EXPECT_EQ(loaded.featureNames(), fl::edgeFeatureNames(defaults));
  EXPECT_EQ(loaded.featureVersion(), fl::EdgeFeatureVersion);
  EXPECT_EQ(loaded.featureCount(), 44u);
  EXPECT_EQ(loaded.summary().meshes, 2u);
  EXPECT_EQ(loaded.parameters().folds, 3);
  EXPECT_NEAR(loaded.summary().crossValidatedAuc, printedValue(output, "CV AUC"), 1e-6);
  EXPECT_GT(loaded.summary().crossValidatedAuc, 0.9);
  // Again from the cache: the same model, byte for byte.
  const std::string first = test::fileText(model);
  ASSERT_EQ(test::runCli(train, output), 0) << output;
  EXPECT_NE(output.find("2 from the cache"), std::string::npos) << output;
  EXPECT_EQ(test::fileText(model), first);
  // Sampling by crease: with 100 samples a mesh, half from the edges of at
  // least 10 degrees (a uniform draw gives about their share of the edges),
  // recorded in the model.
  const std::string creasedModel = dir + "/creased.model";
  const std::string capped = " --samples-per-mesh 100 --folds 3 --log2c 1:1:2 --log2g -3:-3:2";
  ASSERT_EQ(
    test::runCli("train --out " + creasedModel + " " + list + " --cache " + cache + capped, output),
    0)
    << output;
  const double uniformCreased = numberAfter(output, "feature, ");
  ASSERT_EQ(test::runCli("train --out " + creasedModel + " " + list + " --cache " + cache + capped +
                           " --creased-share 0.5",
              output),
    0)
    << output;
  EXPECT_EQ(numberAfter(output, "\nsamples"), 200.0) << output;
  EXPECT_EQ(numberAfter(output, "feature, "), 100.0) << output;
  EXPECT_LT(uniformCreased, 60.0) << output;
  SvmModel creased;
  ASSERT_TRUE(SvmModel::load(creasedModel, creased, error)) << error;
  EXPECT_EQ(creased.parameters().creasedShare, 0.5);
  EXPECT_EQ(creased.parameters().creasedAngle, 10.0);
  EXPECT_EQ(loaded.parameters().creasedShare, 0.0);
  EXPECT_NE(
    test::runCli("train --out " + creasedModel + " " + list + " --creased-share 2", output), 0);
  EXPECT_NE(output.find("--creased-share must lie in [0, 1]"), std::string::npos) << output;
  // The local context at another quantile: in the model's feature names.
  const std::string quantileModel = dir + "/quantile.model";
  ASSERT_EQ(test::runCli("train --out " + quantileModel + " " + list + " --cache " + cache +
                           capped + " --context-quantile 0.25",
              output),
    0)
    << output;
  SvmModel quantile;
  ASSERT_TRUE(SvmModel::load(quantileModel, quantile, error)) << error;
  EXPECT_EQ(quantile.featureNames().back(), "local_q25_dihedral_deg");
  EXPECT_NE(
    test::runCli("train --out " + quantileModel + " " + list + " --context-quantile 0.333", output),
    0);
  EXPECT_NE(output.find("local context quantile must be a whole percentage"), std::string::npos)
    << output;
  EXPECT_NE(test::runCli("train --out " + quantileModel + " " + list +
                           " --context-quantile 0.25 --global-context",
              output),
    0);
  EXPECT_NE(output.find("--context-quantile needs the local context"), std::string::npos) << output;

  // The unseen bracket: a model of two boxes ranks its edges far better than
  // chance (0.5) or a flipped sign (1 - AUC); about 0.89 here (the shipped
  // model, trained on the whole data set, does better: docs/svm.md).
  const std::string bracket = test::dataFile("bracket.off");
  const std::string truth = test::dataFile("bracket.edges");
  ASSERT_EQ(test::runCli("evaluate " + bracket + " --truth " + truth + " --method svm --model " +
                           model + " --threads 2",
              output),
    0)
    << output;
  const double auc = printedValue(output, "AUC ");
  EXPECT_GT(auc, 0.85) << output;
  EXPECT_LE(auc, 1.0);
  const std::string lines = dir + "/bracket-svm.vtp";
  ASSERT_EQ(test::runCli("detect " + bracket + " -o " + lines +
                           " --all-edges --method svm --model " + model + " --bias -0.5",
              output),
    0)
    << output;
  std::string ioError;
  vtkSmartPointer<vtkPolyData> written = vtkFeatureLinesIO::ReadMesh(lines, ioError);
  ASSERT_TRUE(written) << ioError;
  std::vector<double> d, label, type;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "SVMDecision", d));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "FeatureEdge", label));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "EdgeType", type));
  std::size_t positives = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    EXPECT_EQ(label[e] != 0.0, d[e] > -0.5 || type[e] != 0.0) << "edge " << e;
    positives += label[e] != 0.0;
  }
  // Between a quarter and twice the bracket's 592 ground-truth edges (236
  // with the calibration weighted by each mesh's class ratio).
  EXPECT_GT(positives, 150u);
  EXPECT_LT(positives, d.size() / 5);
}

TEST(SvmCli, ClearErrors)
{
  const std::string dir = test::tempFile("svm-cli-errors");
  std::filesystem::create_directories(dir);
  std::string output;
  // A mesh without ground truth beside it.
  const std::string lonely = dir + "/lonely.off";
  std::filesystem::copy_file(
    test::dataFile("roof_box.off"), lonely, std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(test::runCli("train --out " + dir + "/x.model " + lonely, output), 1);
  EXPECT_NE(
    output.find("ground truth of '" + lonely + "': '" + dir + "/lonely.edges' does not exist"),
    std::string::npos)
    << output;
  EXPECT_EQ(test::runCli("train " + test::dataFile("roof_box.off"), output), 1);
  EXPECT_NE(output.find("missing --out MODEL"), std::string::npos) << output;
  EXPECT_EQ(
    test::runCli("train --out x.model --log2c 1:2 " + test::dataFile("roof_box.off"), output), 1);
  EXPECT_NE(output.find("--log2c needs MIN:MAX:STEP"), std::string::npos) << output;
  const std::string badList = dir + "/bad.list";
  writeText(badList, "a.off b.edges group extra\n");
  EXPECT_EQ(test::runCli("train --out x.model " + badList, output), 1);
  EXPECT_NE(output.find("line 1: expected 'MESH [TRUTH [GROUP]]'"), std::string::npos) << output;
  // Only normal edges: training refuses.
  EXPECT_EQ(test::runCli("train --out " + dir + "/s.model " + test::dataFile("sphere.off") +
                           " --log2c 1:1:1 --log2g -3:-3:1",
              output),
    1);
  EXPECT_NE(output.find("feature and"), std::string::npos) << output;

  // Models that do not fit or do not parse.
  const std::string mesh = test::dataFile("roof_box.off");
  const std::string small = dir + "/four-features.model";
  std::string error;
  ASSERT_TRUE(sharedModel().model.save(small, error)) << error;
  EXPECT_EQ(
    test::runCli("detect " + mesh + " -o " + dir + "/o.vtp --method svm --model " + small, output),
    1);
  // (no variant of the features fits it: the default 44 are computed)
  EXPECT_NE(output.find("the model expects 4 features, got 44"), std::string::npos) << output;
  const std::string corrupt = dir + "/corrupt.model";
  const std::string text = test::fileText(small);
  writeText(corrupt, text.substr(0, text.size() / 2));
  EXPECT_EQ(test::runCli(
              "detect " + mesh + " -o " + dir + "/o.vtp --method svm --model " + corrupt, output),
    1);
  EXPECT_NE(output.find("featurelines: error: model file '" + corrupt + "'"), std::string::npos)
    << output;
  EXPECT_EQ(test::runCli("detect " + mesh + " -o " + dir + "/o.vtp --method svm --model " + dir +
                           "/none.model",
              output),
    1);
  EXPECT_NE(output.find("does not exist"), std::string::npos) << output;
}

TEST(SvmCli, TrainAndTheTrainerAssembleTheSameSamples)
{
  // Two Data meshes with their truth, a one-point grid: `featurelines train`
  // and vtkSVMTrainer (on the Edge Feature Vector's and Edge Ground Truth's
  // outputs) share fl::SvmSampleAssembler, so their samples, and so their
  // model files, are the same.
  const std::string dir = test::tempFile("svm-assembly");
  std::filesystem::create_directories(dir);
  const std::string cliModel = dir + "/cli.model";
  const std::string trainerModel = dir + "/trainer.model";
  const char* const meshes[] = { "chamfer_box", "roof_box" };
  std::string output;
  ASSERT_EQ(test::runCli("train --out " + cliModel + " " + test::dataFile("chamfer_box.off") + " " +
                           test::dataFile("roof_box.off") +
                           " --log2c 1:1:1 --log2g -3:-3:1 --samples-per-mesh 400 --threads 1",
              output),
    0)
    << output;
  vtkNew<vtkSVMTrainer> trainer;
  std::size_t edges = 0;
  for (const char* name : meshes)
  {
    std::string error;
    vtkSmartPointer<vtkPolyData> mesh =
      vtkFeatureLinesIO::ReadMesh(test::dataFile(std::string(name) + ".off"), error);
    ASSERT_TRUE(mesh) << error;
    vtkNew<vtkEdgeFeatureVector> features;
    features->SetInputData(mesh);
    vtkNew<vtkEdgeGroundTruth> truth;
    truth->SetInputConnection(features->GetOutputPort());
    truth->SetFileName(test::dataFile(std::string(name) + ".edges").c_str());
    ASSERT_EQ(test::updateAndCaptureError(truth), "") << name;
    vtkNew<vtkPolyData> lines;
    lines->ShallowCopy(truth->GetOutput());
    edges += static_cast<std::size_t>(lines->GetNumberOfCells());
    trainer->AddInputDataObject(lines);
  }
  trainer->SetOutputFileName(trainerModel.c_str());
  trainer->SetLog2CRange(1.0, 1.0, 1.0);
  trainer->SetLog2GammaRange(-3.0, -3.0, 1.0);
  trainer->SetSamplesPerMesh(400);
  trainer->SetThreads(1);
  ASSERT_EQ(test::updateAndCaptureError(trainer), "");
  // The CLI's summary of the set it assembled: every edge offered.
  EXPECT_NE(
    output.find("2 meshes (2 groups), " + std::to_string(edges) + " edges"), std::string::npos)
    << output;
  const double samples =
    trainer->GetOutput()->GetFieldData()->GetArray("TrainingSamples")->GetComponent(0, 0);
  EXPECT_GT(samples, 100.0);
  const std::string cliText = test::fileText(cliModel);
  ASSERT_FALSE(cliText.empty());
  EXPECT_EQ(cliText, test::fileText(trainerModel));
}

TEST(MatchModel, FeatureLinesAndTheCliUseTheModelsFeatures)
{
  // vtkFeatureLines (SVM and SVM+G) with a cosine 43-feature model and with
  // a degrees 44-feature one; the same d(e) as the explicit chain.
  vtkSmartPointer<vtkPolyData> roof = test::toPolyData(test::dataMesh("roof_box.off"));
  for (const std::string& model : { cosineModel(), degreesModel() })
  {
    vtkNew<vtkFeatureLines> lines;
    lines->SetInputData(roof);
    lines->SetMethod(vtkFeatureLines::SVM);
    lines->SetOutputMode(vtkFeatureLines::ALL_EDGES);
    lines->SetModelFileName(model.c_str());
    ASSERT_EQ(test::updateAndCaptureError(lines), "") << model;
    std::vector<double> d;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(lines->GetOutput(), "SVMDecision", d));
    vtkNew<vtkEdgeFeatureVector> features;
    const bool cosine = model == cosineModel();
    features->SetFeatureSet(vtkEdgeFeatureVector::FEATURES_DEGREES);
    features->SetAngleEncoding(
      cosine ? vtkEdgeFeatureVector::ANGLES_COSINE : vtkEdgeFeatureVector::ANGLES_DEGREES);
    features->SetMeshContext(!cosine);
    features->SetInputData(roof);
    vtkNew<vtkSVMEdgeClassifier> classifier;
    classifier->SetModelFileName(model.c_str());
    classifier->SetInputConnection(features->GetOutputPort());
    ASSERT_EQ(test::updateAndCaptureError(classifier), "");
    std::vector<double> expected;
    ASSERT_TRUE(
      vtkEdgeLinesAlgorithm::GetEdgeArray(classifier->GetOutput(), "SVMDecision", expected));
    EXPECT_EQ(d, expected) << model;
    lines->SetMethod(vtkFeatureLines::SVM_GRAPHCUT);
    EXPECT_EQ(test::updateAndCaptureError(lines), "") << model;
  }

  // featurelines detect --method svm with either model.
  std::string output;
  for (const std::string& model : { cosineModel(), degreesModel() })
  {
    const std::string out = test::tempFile("angle-encoding-detect.vtp");
    std::remove(out.c_str());
    ASSERT_EQ(test::runCli("detect " + test::dataFile("bracket.off") + " -o " + out +
                             " --method svm --all-edges --model " + model,
                output),
      0)
      << output;
    std::string error;
    vtkSmartPointer<vtkPolyData> written = vtkFeatureLinesIO::ReadMesh(out, error);
    ASSERT_TRUE(written) << error;
    std::vector<double> d;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(written, "SVMDecision", d));
    EXPECT_EQ(d.size(), 12648u);
  }

  // train --angles: only cosine and degrees, one line of error otherwise.
  EXPECT_EQ(test::runCli("train --out " + test::tempFile("angle-encoding-bogus.model") + " " +
                           test::dataFile("roof_box.off") + " --angles bogus",
              output),
    1);
  EXPECT_EQ(output, "featurelines: error: --angles must be 'cosine' or 'degrees', got 'bogus'\n");
}

TEST(EvaluateCli, ExtendedSweepPrintsThePaperAuc)
{
  const std::string base =
    "evaluate " + test::dataFile("bracket.off") + " --truth " + test::dataFile("bracket.edges") +
    " --method svm-graphcut --sweep-values 40 --threads 2 --model " + degreesModel();
  std::string paper, extended, output;
  ASSERT_EQ(test::runCli(base, paper), 0) << paper;
  ASSERT_EQ(test::runCli(base + " --sweep paper", output), 0) << output;
  EXPECT_EQ(printedValue(output, "AUC "), printedValue(paper, "AUC "));
  EXPECT_EQ(paper.find("paper AUC"), std::string::npos) << paper;
  ASSERT_EQ(test::runCli(base + " --sweep extended", extended), 0) << extended;
  // The paper-range lines, equal to the paper sweep's AUCs as printed.
  ASSERT_NE(extended.find("\npaper AUC       "), std::string::npos) << extended;
  ASSERT_NE(extended.find("\npaper AUC[0,0.01] "), std::string::npos) << extended;
  EXPECT_EQ(printedValue(extended, "paper AUC       "), printedValue(paper, "AUC "));
  EXPECT_EQ(printedValue(extended, "paper AUC[0,0.01] "), printedValue(paper, "AUC[0,0.01]"));
  EXPECT_GT(printedValue(paper, "AUC "), 0.9);
  // More values than the 40 of the paper's range.
  const std::size_t at = extended.find(" values, graph cut");
  ASSERT_NE(at, std::string::npos);
  const std::size_t start = extended.rfind(' ', at - 1);
  EXPECT_GT(std::stoi(extended.substr(start + 1, at - start - 1)), 40) << extended;

  // A bad --sweep: exit 1, one line.
  EXPECT_EQ(test::runCli(base + " --sweep bogus", output), 1);
  EXPECT_EQ(output, "featurelines: error: --sweep must be 'paper' or 'extended', got 'bogus'\n");
  EXPECT_EQ(lineCount(output), 1u);
}

TEST(FeaturesCli, WritesTheEdgeFeatures)
{
  const TriangleMesh mesh = test::withNoise(test::creasedPlane(12, 50.0), 0.5, 4);
  const std::string in = test::tempFile("features-cli.off");
  const std::string out = test::tempFile("features-cli.vtp");
  std::string error;
  ASSERT_TRUE(writeOFF(in, mesh, error)) << error;
  std::remove(out.c_str());
  std::string log;
  ASSERT_EQ(test::runCli("features " + in + " -o " + out + " --threads 2", log), 0) << log;
  // The Edge Feature Vector's defaults: the invariant set.
  const EdgeFeatureParameters defaults = edgeFeatureSetParameters(EdgeFeatureSet::Invariant);
  EXPECT_NE(log.find("EdgeFeatures[44]"), std::string::npos) << log;
  vtkSmartPointer<vtkPolyData> lines = vtkFeatureLinesIO::ReadMesh(out, error);
  ASSERT_NE(lines, nullptr) << error;
  std::vector<double> values;
  std::vector<std::string> names;
  int version = 0;
  ASSERT_TRUE(vtkSVMEdgeClassifier::ReadEdgeFeatures(lines, values, names, version, error))
    << error;
  EXPECT_EQ(names, edgeFeatureNames(defaults));
  EXPECT_EQ(version, EdgeFeatureVersion);
  // The same numbers as the algorithm on the mesh read back from the .off.
  std::string warning;
  TriangleMesh back;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::ConvertToTriangleMesh(
    vtkFeatureLinesIO::ReadMesh(in, error), back, error, warning));
  const test::PreparedMesh p(back, true); // oriented as the CLI's filter orients it
  const EdgeFeatures f = p.features(defaults);
  ASSERT_EQ(values.size(), f.values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    ASSERT_EQ(values[i], f.values[i]) << f.names[i % 44] << " edge " << i / 44;
  }
}

TEST(FScoreCli, RanksFeaturesOfLabelledMeshes)
{
  // cos_dihedral does not depend on the mesh's scale: the CLI's F-score of
  // it on the normalised mesh is the one computed here on the file.
  const std::string mesh = test::dataFile("fandisk.off");
  std::string error, warning;
  vtkSmartPointer<vtkPolyData> data = vtkFeatureLinesIO::ReadMesh(mesh, error);
  ASSERT_NE(data, nullptr) << error;
  TriangleMesh triangles;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::ConvertToTriangleMesh(data, triangles, error, warning));
  const test::PreparedMesh p(triangles);
  std::vector<std::uint8_t> labels;
  ASSERT_TRUE(readGroundTruth(test::dataFile("fandisk.edges"), p.edges, labels, error)) << error;
  EdgeFeatureParameters parameters;
  parameters.tangentPlane.scales = { 4 };
  const EdgeFeatures f = p.features(parameters);
  const double expected = fScores(f.values, f.numberOfFeatures, labels)[0];

  std::string output;
  ASSERT_EQ(test::runCli("fscore " + mesh + " " + test::dataFile("sphere.off") + " --csv " +
                           test::tempFile("fscore.csv"),
              output),
    0)
    << output;
  EXPECT_NE(output.find("left out, fewer than two feature edges"), std::string::npos) << output;
  EXPECT_NE(output.find("tangent plane"), std::string::npos);
  std::ifstream csv(test::tempFile("fscore.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "feature,group,clean");
  int rows = 0;
  while (std::getline(csv, line))
  {
    ++rows;
    if (line.rfind("cos_dihedral,", 0) == 0)
    {
      const double printed = std::stod(line.substr(line.rfind(',') + 1));
      EXPECT_NEAR(printed, expected, 1e-8 * expected) << line;
    }
  }
  EXPECT_EQ(rows, 43);

  // --median: the median of the per-mesh F-scores (three meshes here).
  std::vector<double> perMesh;
  for (const char* name : { "fandisk", "chamfer_box", "roof_box" })
  {
    vtkSmartPointer<vtkPolyData> m =
      vtkFeatureLinesIO::ReadMesh(test::dataFile(std::string(name) + ".off"), error);
    ASSERT_NE(m, nullptr) << error;
    TriangleMesh t;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::ConvertToTriangleMesh(m, t, error, warning));
    const test::PreparedMesh q(t);
    std::vector<std::uint8_t> l;
    ASSERT_TRUE(readGroundTruth(test::dataFile(std::string(name) + ".edges"), q.edges, l, error));
    const EdgeFeatures g = q.features(parameters);
    perMesh.push_back(fScores(g.values, g.numberOfFeatures, l)[0]);
  }
  std::sort(perMesh.begin(), perMesh.end());
  ASSERT_EQ(test::runCli("fscore " + mesh + " " + test::dataFile("chamfer_box.off") + " " +
                           test::dataFile("roof_box.off") + " --median --csv " +
                           test::tempFile("fscore-median.csv"),
              output),
    0)
    << output;
  EXPECT_NE(output.find("median over the scored meshes"), std::string::npos) << output;
  std::ifstream medianCsv(test::tempFile("fscore-median.csv"));
  bool found = false;
  while (std::getline(medianCsv, line))
  {
    if (line.rfind("cos_dihedral,", 0) == 0)
    {
      found = true;
      EXPECT_NEAR(std::stod(line.substr(line.rfind(',') + 1)), perMesh[1], 1e-8 * perMesh[1]);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_NE(test::runCli("fscore " + mesh + " --median --pooled", output), 0);

  // Bad input: a mesh without ground truth, a --truth count that does not fit.
  EXPECT_NE(test::runCli("fscore " + test::tempFile("missing.off"), output), 0);
  EXPECT_NE(output.find("featurelines: error:"), std::string::npos) << output;
  EXPECT_NE(test::runCli("fscore " + mesh + " --truth a.edges --truth b.edges", output), 0);
  EXPECT_NE(output.find("one --truth per mesh"), std::string::npos) << output;
  EXPECT_NE(test::runCli("fscore " + mesh + " --noise -1", output), 0);
}

TEST(TangentPlaneAngle, CliFeaturesCommand)
{
  const TriangleMesh mesh = test::withNoise(test::foldedStrip(8, { 0.0 }, { 60.0 }));
  const std::string in = test::tempFile("tpa-cli-strip.off");
  const std::string out = test::tempFile("tpa-cli-strip.vtp");
  std::string error;
  ASSERT_TRUE(writeOFF(in, mesh, error)) << error;
  std::remove(out.c_str());
  std::string log;
  ASSERT_EQ(test::runCli("features " + in + " -o " + out +
                           " --scales 3,10,25 --reference diagonal --acceptance 30 --threads 2",
              log),
    0)
    << log;
  EXPECT_NE(log.find("TangentPlaneAngle[3]"), std::string::npos) << log;

  vtkSmartPointer<vtkPolyData> lines = vtkFeatureLinesIO::ReadMesh(out, error);
  ASSERT_NE(lines, nullptr) << error;
  // The estimator run here with the same options gives the same numbers.
  const test::PreparedMesh p(mesh, true);
  TangentPlaneAngleParameters parameters;
  parameters.scales = { 3, 10, 25 };
  parameters.reference = ScaleReference::Diagonal;
  parameters.acceptanceAngle = 30.0;
  const TangentPlaneAngles expected =
    estimateTangentPlaneAngles(p.mesh, p.edges, p.geometry, parameters);
  const std::vector<double> dihedralAngles = computeDihedralAngles(p.edges, p.geometry);
  ASSERT_EQ(lines->GetNumberOfLines(), static_cast<vtkIdType>(p.edges.size()));
  ASSERT_EQ(lines->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.points.size()));
  vtkDataArray* tpa = lines->GetCellData()->GetArray("TangentPlaneAngle");
  vtkDataArray* dihedral = lines->GetCellData()->GetArray("DihedralAngle");
  ASSERT_NE(tpa, nullptr);
  ASSERT_NE(dihedral, nullptr);
  ASSERT_NE(lines->GetCellData()->GetArray("EdgeType"), nullptr);
  ASSERT_EQ(tpa->GetNumberOfComponents(), 3);
  EXPECT_STREQ(tpa->GetComponentName(0), "3%");
  EXPECT_STREQ(tpa->GetComponentName(2), "25%");
  for (vtkIdType e = 0; e < tpa->GetNumberOfTuples(); ++e)
  {
    ASSERT_EQ(dihedral->GetComponent(e, 0), dihedralAngles[e]) << e;
    for (int s = 0; s < 3; ++s)
    {
      ASSERT_EQ(tpa->GetComponent(e, s), expected.at(e, s)) << e << " " << s;
    }
  }
  auto* reference = vtkStringArray::SafeDownCast(
    lines->GetFieldData()->GetAbstractArray("TangentPlaneAngleScaleReference"));
  ASSERT_NE(reference, nullptr);
  EXPECT_EQ(reference->GetValue(0), "diagonal");

  // Bad options: one line, non-zero exit, no output written.
  const std::string bad = test::tempFile("tpa-cli-bad.vtp");
  for (const std::string options : { "--scales 7,4", "--scales 4,x", "--reference largest",
         "--acceptance 0", "--min-radius-factor -1" })
  {
    std::remove(bad.c_str());
    EXPECT_EQ(test::runCli("features " + in + " -o " + bad + " " + options, log), 1) << options;
    EXPECT_NE(log.find("featurelines: error:"), std::string::npos) << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_FALSE(vtkFeatureLinesIO::ReadMesh(bad, error)) << options;
  }
  EXPECT_NE(test::runCli("features " + in, log), 0);
  EXPECT_NE(log.find("missing -o"), std::string::npos) << log;
}

TEST(FeatureLines, DetectReportsItsStagesAndRunsExact)
{
  // --timings: one line per step and stage, with numbers that add up.
  const std::string mesh = test::dataFile("bracket.off");
  std::string log;
  ASSERT_EQ(
    test::runCli("detect " + mesh + " -o " + test::tempFile("timed.vtp") + " --timings", log), 0)
    << log;
  const auto seconds = [&log](const std::string& step)
  {
    const std::size_t at = log.find("\n" + step + " ");
    if (at == std::string::npos)
    {
      return -1.0;
    }
    return std::stod(log.substr(at + step.size() + 2));
  };
  for (const char* step : { "read", "method", "  edge features", "    tangent plane",
         "    curvature", "  SVM", "  graph cut", "write", "total" })
  {
    EXPECT_GE(seconds(step), 0.0) << step << "\n" << log;
  }
  EXPECT_LE(seconds("    tangent plane"), seconds("  edge features") + 1e-3) << log;
  EXPECT_LE(seconds("  edge features") + seconds("  SVM") + seconds("  graph cut"),
    seconds("method") + 1e-3)
    << log;
  EXPECT_NEAR(seconds("read") + seconds("method") + seconds("write"), seconds("total"), 2e-3)
    << log;
  EXPECT_NE(log.find("peak RSS"), std::string::npos) << log;
  // --exact-features: the bracket's spheres are below the sample budget,
  // so the same feature edges.
  std::string exactLog;
  ASSERT_EQ(
    test::runCli(
      "detect " + mesh + " -o " + test::tempFile("exact.vtp") + " --exact-features", exactLog),
    0)
    << exactLog;
  EXPECT_NE(exactLog.find("584 feature edges"), std::string::npos) << exactLog;
  EXPECT_NE(log.find("584 feature edges"), std::string::npos) << log;
  EXPECT_NE(test::runCli(
              "features " + mesh + " -o " + test::tempFile("f.vtp") + " --sample-budget -3", log),
    0);
  EXPECT_NE(log.find("--sample-budget must be a whole number >= 0"), std::string::npos) << log;
}

TEST(FeatureLines, EvaluateJsonHasTheTextFigures)
{
  const std::string mesh = test::dataFile("fandisk.off");
  const std::string truthFile = test::dataFile("fandisk.edges");
  struct Case
  {
    std::string options;
    bool graphCut;
  };
  for (const Case& c : { Case{ "--method threshold --angle 25", false },
         Case{ "--method dihedral-graphcut --sweep-values 20 --max-fpr 0.05", true },
         Case{ "--method svm-graphcut --sweep extended --sweep-values 12", true } })
  {
    const std::string command =
      "evaluate " + mesh + " --truth " + truthFile + " --threads 1 " + c.options;
    std::string text, json;
    ASSERT_EQ(test::runCli(command, text), 0) << text;
    ASSERT_EQ(test::runCli(command + " --json", json), 0) << json;
    // One object on stdout, nothing else (the progress bars are on stderr,
    // which runCli captures too: keep the object's line).
    const std::size_t open = json.find("{\"mesh\": ");
    ASSERT_NE(open, std::string::npos) << json;
    json = json.substr(open, json.find('\n', open) - open);
    ASSERT_EQ(json.back(), '}') << json;
    EXPECT_NE(json.find("\"mesh\": \"" + mesh + "\""), std::string::npos) << json;
    text = "\n" + text;
    EXPECT_EQ(jsonNumber(json, "edges"), test::printedValue(text, "edges")) << c.options;
    EXPECT_EQ(jsonNumber(json, "truth_feature_edges"), test::printedValue(text, "feature edges"));
    for (const auto& figure : std::vector<std::pair<std::string, std::string>>{ { "auc", "AUC " },
           { "precision", "precision" }, { "recall", "recall" }, { "f1", "F1 " },
           { "best_f1", "best F1" } })
    {
      const double value = jsonNumber(json, figure.first);
      EXPECT_NEAR(value, test::printedValue(text, figure.second), 5e-7)
        << c.options << " " << figure.first;
      EXPECT_GT(value, 0.3) << c.options << " " << figure.first;
    }
    const double maxFpr = jsonNumber(json, "max_fpr");
    char partialLabel[64];
    std::snprintf(partialLabel, sizeof partialLabel, "AUC[0,%g]", maxFpr);
    EXPECT_NEAR(jsonNumber(json, "partial_auc"), test::printedValue(text, partialLabel), 5e-7);
    if (!c.graphCut)
    {
      // The figures are the ROC filter's on the method's edges.
      vtkNew<vtkFeatureLines> filter;
      std::string error;
      filter->SetInputData(vtkFeatureLinesIO::ReadMesh(mesh, error));
      filter->SetMethod(vtkFeatureLines::THRESHOLD);
      filter->SetFeatureAngle(25.0);
      filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
      vtkNew<vtkEdgeGroundTruth> truth;
      truth->SetInputConnection(filter->GetOutputPort());
      truth->SetFileName(truthFile.c_str());
      vtkNew<vtkEdgeClassificationROC> roc;
      roc->SetInputConnection(truth->GetOutputPort());
      ASSERT_EQ(test::updateAndCaptureError(roc), "");
      vtkFieldData* fd = roc->GetOutput()->GetFieldData();
      EXPECT_EQ(jsonNumber(json, "auc"), fd->GetArray("AUC")->GetComponent(0, 0));
      EXPECT_EQ(jsonNumber(json, "partial_auc"), fd->GetArray("PartialAUC")->GetComponent(0, 0));
      EXPECT_EQ(jsonNumber(json, "f1"), fd->GetArray("F1")->GetComponent(0, 0));
      EXPECT_EQ(
        jsonNumber(json, "best_f1_threshold"), fd->GetArray("BestF1Threshold")->GetComponent(0, 0));
      EXPECT_EQ(json.find("sweep_first"), std::string::npos) << json;
      continue;
    }
    EXPECT_NEAR(jsonNumber(json, "score_auc"), test::printedValue(text, "score AUC"), 5e-7);
    const bool svm = c.options.find("svm") != std::string::npos;
    EXPECT_NE(json.find(std::string("\"sweep_parameter\": \"") + (svm ? "bias" : "theta-true")),
      std::string::npos)
      << json;
    const std::size_t sweep = text.find("\nsweep ");
    ASSERT_NE(sweep, std::string::npos) << text;
    char expected[160];
    std::snprintf(expected, sizeof expected, "%s %g..%g, %.0f values", svm ? "bias" : "theta-true",
      jsonNumber(json, "sweep_first"), jsonNumber(json, "sweep_last"),
      jsonNumber(json, "sweep_values"));
    EXPECT_NE(text.find(expected, sweep), std::string::npos) << expected << "\n" << text;
    EXPECT_NEAR(jsonNumber(json, "default_fpr"), test::printedValue(text, "default FPR"),
      1e-5 * std::max(1e-3, jsonNumber(json, "default_fpr")));
    EXPECT_NEAR(jsonNumber(json, "default_tpr"), test::printedValue(text, "default TPR"), 1e-5);
    if (svm)
    {
      EXPECT_NEAR(jsonNumber(json, "paper_auc"), test::printedValue(text, "paper AUC "), 5e-7);
      EXPECT_GT(jsonNumber(json, "paper_auc"), 0.3);
    }
    else
    {
      EXPECT_EQ(json.find("paper_auc"), std::string::npos) << json;
    }
  }
}
