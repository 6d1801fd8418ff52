// SPDX-License-Identifier: BSD-3-Clause
// The SVM model file (flSvmModelFile.cxx): round trip, libsvm's section,
// errors on bad files.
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

TEST(SvmModel, SaveLoadRoundTripGivesSameDecisions)
{
  const SvmModel& model = sharedModel().model;
  const std::string path = test::tempFile("svm-roundtrip.model");
  std::string error;
  ASSERT_TRUE(model.save(path, error)) << error;
  SvmModel loaded;
  ASSERT_TRUE(SvmModel::load(path, loaded, error)) << error;
  EXPECT_EQ(loaded.featureNames(), model.featureNames());
  EXPECT_EQ(loaded.featureVersion(), 3);
  EXPECT_EQ(loaded.scaling().minimum, model.scaling().minimum);
  EXPECT_EQ(loaded.scaling().maximum, model.scaling().maximum);
  EXPECT_EQ(loaded.function().coefficients, model.function().coefficients);
  EXPECT_EQ(loaded.function().supportVectors, model.function().supportVectors);
  EXPECT_EQ(loaded.summary().C, model.summary().C);
  EXPECT_EQ(loaded.summary().crossValidatedAuc, model.summary().crossValidatedAuc);
  EXPECT_EQ(loaded.parameters().folds, 3);
  EXPECT_EQ(loaded.parameters().log2Gamma, model.parameters().log2Gamma);
  const Problem test = makeProblem(300, 42);
  EXPECT_EQ(loaded.decisions(test.features), model.decisions(test.features));
  // Writing the loaded model gives the same file.
  std::ostringstream a, b;
  model.write(a);
  loaded.write(b);
  EXPECT_EQ(a.str(), b.str());
}

TEST(SvmModel, LibsvmSectionIsLibsvmsFormatAndDecisionsAgree)
{
  // The [libsvm] section loads in libsvm itself, and svm_predict_values,
  // signed by the model's first label, is d(e): for both label orders.
  const SvmModel swapped = withSwappedLabels(sharedModel().model);
  for (const SvmModel* model : { &sharedModel().model, &swapped })
  {
    std::ostringstream text;
    model->write(text);
    const std::string all = text.str();
    const std::size_t begin = all.find("[libsvm]\n") + 9;
    const std::size_t end = all.find("[end]\n");
    const std::string path = test::tempFile("svm-libsvm-part.model");
    writeText(path, all.substr(begin, end - begin));
    svm_model* libsvm = svm_load_model(path.c_str());
    ASSERT_NE(libsvm, nullptr);
    int labels[2];
    svm_get_labels(libsvm, labels);
    EXPECT_EQ(labels[0], model->function().labels[0]);
    const double sign = labels[0] == SvmModel::FeatureLabel ? 1.0 : -1.0;
    const Problem test = makeProblem(200, 43);
    const std::vector<double> batch = model->decisions(test.features);
    for (std::size_t k = 0; k < test.labels.size(); ++k)
    {
      std::vector<svm_node> x;
      for (std::size_t i = 0; i < Features; ++i)
      {
        x.push_back(
          { static_cast<int>(i + 1), model->scaling().apply(i, test.features[k * Features + i]) });
      }
      x.push_back({ -1, 0.0 });
      double value = 0.0;
      svm_predict_values(libsvm, x.data(), &value);
      EXPECT_NEAR(sign * value, model->decision(&test.features[k * Features]), 1e-12);
      // The batch takes the AVX2 kernel where the processor has it.
      EXPECT_NEAR(sign * value, batch[k], VectorisedKernelTolerance);
    }
    svm_free_and_destroy_model(&libsvm);
  }
}

TEST(SvmModel, BadFilesGiveClearErrors)
{
  const SvmModel& model = sharedModel().model;
  std::ostringstream out;
  model.write(out);
  const std::string good = out.str();
  SvmModel loaded;
  std::string error;

  EXPECT_FALSE(SvmModel::load(test::tempFile("no-such.model"), loaded, error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;

  EXPECT_NE(loadError("").find("empty file"), std::string::npos);
  EXPECT_NE(loadError("hello\n").find("expected 'key = value'"), std::string::npos);
  EXPECT_NE(loadError("svm_type c_svc\n").find("expected 'key = value'"), std::string::npos);

  // Truncated anywhere: in the header, the scaling, libsvm's header, the SVs.
  for (const char* cut : { "\nC = ", "\n2 ", "\ntotal_sv", "\nSV\n" })
  {
    const std::string text = good.substr(0, good.find(cut) + 1);
    error = loadError(text);
    EXPECT_TRUE(error.find("truncated") != std::string::npos ||
                error.find("lacks the key") != std::string::npos)
      << cut << ": " << error;
  }
  const std::string noEnd = good.substr(0, good.find("[end]"));
  EXPECT_NE(loadError(noEnd).find("is truncated"), std::string::npos);
  const std::string halfSv = good.substr(0, good.find("[end]") - 20);
  error = loadError(halfSv);
  EXPECT_TRUE(error.find("bad support vector") != std::string::npos ||
              error.find("is truncated") != std::string::npos)
    << error;

  error = loadError(replaceLine(good, "gamma = ", "gamma = 0.5x"));
  EXPECT_NE(error.find("'gamma = 0.5x': expected a finite number"), std::string::npos) << error;
  error = loadError(replaceLine(good, "cv_auc = ", "cv_auc = nan"));
  EXPECT_NE(error.find("cv_auc"), std::string::npos) << error;
  error = loadError(replaceLine(good, "1 ", "1 abc 1 feature 1"));
  EXPECT_NE(error.find("bad minimum/maximum"), std::string::npos) << error;
  error = loadError(replaceLine(good, "feature_count = ", "feature_count = 5"));
  EXPECT_NE(error.find("the scaling table has 4 lines but feature_count is 5"), std::string::npos)
    << error;
  error = loadError(replaceLine(good, "feature_count = ", "feature_count = 3"));
  EXPECT_NE(error.find("expected '[libsvm]' after 3 scaling lines"), std::string::npos) << error;
  error = loadError(replaceLine(good, "folds = ", "folds = 3\nfolds = 3"));
  EXPECT_NE(error.find("appears twice"), std::string::npos) << error;
  error = loadError(replaceLine(good, "seed = ", "colour = blue"));
  EXPECT_NE(error.find("unknown key 'colour'"), std::string::npos) << error;
  error = loadError(replaceLine(good, "format = ", "format = featurelines-svm-model 2"));
  EXPECT_NE(error.find("format version 2"), std::string::npos) << error;
  error = loadError(replaceLine(good, "kernel_type", "kernel_type linear"));
  EXPECT_NE(error.find("kernel_type must be rbf"), std::string::npos) << error;
  error = loadError(replaceLine(good, "total_sv", "total_sv 3"));
  EXPECT_NE(
    error.find("nr_sv must be two positive counts adding up to total_sv"), std::string::npos)
    << error;
  const std::size_t libsvm = good.find("[libsvm]");
  error =
    loadError(good.substr(0, libsvm) + replaceLine(good.substr(libsvm), "gamma ", "gamma 123"));
  EXPECT_NE(error.find("in the libsvm section"), std::string::npos) << error;
  // A support vector naming feature 9 of 4.
  const std::size_t sv = good.find("\nSV\n") + 4;
  error = loadError(good.substr(0, sv) + "1 9:0.5\n" + good.substr(good.find('\n', sv) + 1));
  EXPECT_NE(error.find("indices 1..4"), std::string::npos) << error;
  // Data after the last support vector.
  error = loadError(replaceLine(good, "[end]", "1 1:0.5\n[end]"));
  EXPECT_NE(error.find("got more data"), std::string::npos) << error;

  // Features that do not fit the model.
  EXPECT_TRUE(model.checkFeatures(featureNames(), 3, error)) << error;
  EXPECT_FALSE(model.checkFeatures(featureNames(5), 3, error));
  EXPECT_NE(error.find("expects 4 features, got 5"), std::string::npos) << error;
  std::vector<std::string> renamed = featureNames();
  renamed[2] = "curvature";
  EXPECT_FALSE(model.checkFeatures(renamed, 3, error));
  EXPECT_NE(
    error.find("feature 3 is 'curvature' but the model expects 'feature 3'"), std::string::npos)
    << error;
  EXPECT_FALSE(model.checkFeatures(featureNames(), 4, error));
  EXPECT_NE(error.find("version 4 but the model was trained on version 3"), std::string::npos)
    << error;
}

TEST(SvmModel, SupportVectorCountsAreNotTrusted)
{
  const SvmModel& model = sharedModel().model;
  std::ostringstream out;
  model.write(out);
  const std::string good = out.str();
  const std::size_t total = model.supportVectorCount();
  // 2e9 support vectors claimed, a few given: it used to allocate
  // 2e9 x 4 doubles (64 GB) before reading the first one.
  std::string huge = replaceLine(good, "total_sv", "total_sv 2000000000");
  huge = replaceLine(huge, "nr_sv", "nr_sv 1 1999999999");
  huge = replaceLine(huge, "support_vectors = ", "support_vectors = 2000000000");
  std::string error = loadError(huge);
  EXPECT_NE(error.find("only " + std::to_string(total) +
                       " support vectors before [end], total_sv is 2000000000"),
    std::string::npos)
    << error;
  // Class counts whose sum overflows (signed overflow, found by UBSan).
  error = loadError(replaceLine(good, "nr_sv", "nr_sv 9223372036854775807 9223372036854775807"));
  EXPECT_NE(
    error.find("nr_sv must be two positive counts adding up to total_sv"), std::string::npos)
    << error;
}
