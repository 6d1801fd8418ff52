// SPDX-License-Identifier: BSD-3-Clause
// The SVM through the featurelines CLI: train, detect, evaluate.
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
std::string readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double printedValue(const std::string& output, const std::string& label)
{
  const std::size_t at = output.find("\n" + label);
  if (at == std::string::npos)
  {
    return NAN;
  }
  return std::strtod(output.c_str() + at + 1 + label.size(), nullptr);
}

/// The number right after the first occurrence of text in output; NaN
/// when there is none.
double numberAfter(const std::string& output, const std::string& text)
{
  const std::size_t at = output.find(text);
  return at == std::string::npos ? NAN : std::strtod(output.c_str() + at + text.size(), nullptr);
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
  const std::string first = readText(model);
  ASSERT_EQ(test::runCli(train, output), 0) << output;
  EXPECT_NE(output.find("2 from the cache"), std::string::npos) << output;
  EXPECT_EQ(readText(model), first);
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
  const std::string text = readText(small);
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
