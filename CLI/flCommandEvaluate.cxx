// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandLine.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkGraphCutSweepROC.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace fl::cli
{
namespace
{
/// A flat JSON object of numbers and strings, in the order they are added;
/// NaN and infinities (no feature edge in the truth, ...) are null.
class JsonObject
{
public:
  void number(const char* name, double value)
  {
    char buffer[32] = "null";
    if (std::isfinite(value))
    {
      std::snprintf(buffer, sizeof buffer, "%.17g", value);
    }
    this->add(name, buffer);
  }

  void text(const char* name, const std::string& value)
  {
    std::string quoted = "\"";
    for (const char c : value)
    {
      if (c == '"' || c == '\\')
      {
        quoted += '\\';
        quoted += c;
      }
      else if (static_cast<unsigned char>(c) < 0x20)
      {
        char escape[8];
        std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
        quoted += escape;
      }
      else
      {
        quoted += c;
      }
    }
    this->add(name, quoted + "\"");
  }

  std::string str() const { return "{" + this->Body + "}"; }

private:
  void add(const char* name, const std::string& value)
  {
    this->Body += (this->Body.empty() ? "\"" : ", \"") + std::string(name) + "\": " + value;
  }

  std::string Body;
};

void writeCurve(vtkTable* curve, const std::string& path)
{
  writeTextFile(path,
    [&](std::ostream& out)
    {
      out.precision(10);
      out << "fpr,tpr,threshold\n";
      for (vtkIdType i = 0; i < curve->GetNumberOfRows(); ++i)
      {
        out << curve->GetValueByName(i, "FPR").ToDouble() << ','
            << curve->GetValueByName(i, "TPR").ToDouble() << ','
            << curve->GetValueByName(i, "Threshold").ToDouble() << '\n';
      }
    });
}

} // namespace

int evaluateCommand(const std::vector<std::string>& argv)
{
  std::set<std::string> values = methodValueOptions();
  values.insert({ "--truth", "--max-fpr", "--curve", "--sweep-values", "--sweep" });
  const Arguments args(argv, values,
    { "--no-planar-creases", "--no-clean-part-creases", "--no-fragment-removal", "--exact-features",
      "--json" });
  if (args.help())
  {
    std::printf("usage: featurelines evaluate IN --truth IN.edges [--method NAME]\n"
                "                             [--max-fpr F] [--curve ROC.csv] [method options]\n"
                "                             [--json]\n\n"
                "Prints the ROC AUC of FeatureScore, the AUC over FPR in [0, F] (default\n"
                "0.01) divided by F, and precision, recall and F1 of FeatureEdge.\n"
                "For dihedral-graphcut and svm-graphcut the ROC curve is traced as in the\n"
                "paper: theta_true swept over [0, 180] degrees, or the SVM bias over [-2, 1],\n"
                "--sweep-values N values (default 200), the graph cut re-solved at each;\n"
                "their AUCs, best F1 and --curve come from that sweep (Threshold = the swept\n"
                "value), and 'score AUC' is the ROC AUC of the data term's own score.\n"
                "--sweep extended adds N/2 biases beyond [-2, 1] that reach every decision\n"
                "value, and prints the paper-range AUCs too (docs/evaluation.md).\n"
                "--json prints the same figures as one JSON object instead (names in\n"
                "docs/cli.md).\n\n%s",
      MethodOptionsHelp);
    return 0;
  }
  const std::string in = requireOne(args, "input mesh");
  const std::string truthFile = args.text("--truth", "");
  if (truthFile.empty())
  {
    throw UsageError("missing --truth IN.edges");
  }
  const double maxFpr = args.number("--max-fpr", 0.01);
  if (!(maxFpr > 0.0 && maxFpr <= 1.0))
  {
    throw UsageError("--max-fpr must lie in (0, 1]");
  }
  const std::string method = methodOption(args);
  const bool graphCut = method == "dihedral-graphcut" || method == "svm-graphcut";
  const long long sweepValues = args.integer("--sweep-values", 200);
  if (sweepValues < 2 || sweepValues > 100000)
  {
    throw UsageError("--sweep-values must lie in [2, 100000]");
  }
  const std::string sweepRange = args.text("--sweep", "paper");
  if (sweepRange != "paper" && sweepRange != "extended")
  {
    throw UsageError("--sweep must be 'paper' or 'extended', got '" + sweepRange + "'");
  }
  setThreads(args);
  vtkSmartPointer<vtkPolyData> mesh = readMesh(in);
  checkPipelineMemory(mesh, in, method);
  const auto methodStart = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkPolyData> edges = runMethod(mesh, args);
  const double methodSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - methodStart).count();
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputData(edges);
  truth->SetFileName(truthFile.c_str());
  runAlgorithm(truth, "ground truth");
  vtkNew<vtkEdgeClassificationROC> roc;
  roc->SetInputConnection(truth->GetOutputPort());
  roc->SetMaxFPR(maxFpr);
  const auto rocStart = std::chrono::steady_clock::now();
  runAlgorithm(roc, "ROC");
  vtkTable* table = roc->GetOutput();
  vtkNew<vtkGraphCutSweepROC> sweep;
  if (graphCut)
  {
    sweep->SetInputConnection(truth->GetOutputPort());
    sweep->SetMaxFPR(maxFpr);
    sweep->SetNumberOfValues(static_cast<int>(sweepValues));
    sweep->SetExtendBiasSweep(sweepRange == "extended");
    runAlgorithm(sweep, "graph-cut sweep");
  }
  const double rocSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - rocStart).count();
  const double scoreAuc = table->GetFieldData()->GetArray("AUC")->GetComponent(0, 0);
  if (graphCut)
  {
    table = sweep->GetOutput();
  }
  auto value = [&](const char* name)
  { return table->GetFieldData()->GetArray(name)->GetComponent(0, 0); };
  const bool svm = method == "svm-graphcut";
  const bool paperRange = graphCut && table->GetFieldData()->GetArray("PaperAUC") != nullptr;
  if (args.has("--json"))
  {
    JsonObject json;
    json.text("mesh", in);
    json.text("method", method);
    json.number("edges", static_cast<double>(edges->GetNumberOfCells()));
    json.number("truth_feature_edges", value("Positives"));
    json.number("max_fpr", maxFpr);
    json.number("auc", value("AUC"));
    json.number("partial_auc", value("PartialAUC"));
    json.number("precision", value("Precision"));
    json.number("recall", value("Recall"));
    json.number("f1", value("F1"));
    json.number("best_f1", value("BestF1"));
    json.number("best_f1_threshold", value("BestF1Threshold"));
    if (graphCut)
    {
      json.text("sweep_parameter", svm ? "bias" : "theta-true");
      json.number("sweep_first", value("SweepFirst"));
      json.number("sweep_last", value("SweepLast"));
      json.number("sweep_values", value("SweepValues"));
      if (paperRange)
      {
        json.number("paper_auc", value("PaperAUC"));
        json.number("paper_partial_auc", value("PaperPartialAUC"));
      }
      json.number("score_auc", scoreAuc);
      json.number("default_fpr", value("DefaultFPR"));
      json.number("default_tpr", value("DefaultTPR"));
    }
    json.number("method_seconds", methodSeconds);
    json.number("roc_seconds", rocSeconds);
    std::printf("%s\n", json.str().c_str());
  }
  else
  {
    std::printf("mesh            %s\n", escapeControl(in).c_str());
    std::printf("method          %s\n", method.c_str());
    std::printf("edges           %lld\n", static_cast<long long>(edges->GetNumberOfCells()));
    std::printf("feature edges   %.0f (truth)\n", value("Positives"));
    std::printf("AUC             %.6f\n", value("AUC"));
    char partialLabel[64];
    std::snprintf(partialLabel, sizeof partialLabel, "AUC[0,%g]", maxFpr);
    std::printf("%-16s%.6f\n", partialLabel, value("PartialAUC"));
    std::printf("precision       %.6f\n", value("Precision"));
    std::printf("recall          %.6f\n", value("Recall"));
    std::printf("F1              %.6f\n", value("F1"));
    if (graphCut)
    {
      std::printf("best F1         %.6f (%s = %g)\n", value("BestF1"), svm ? "bias" : "theta-true",
        value("BestF1Threshold"));
      std::printf("sweep           %s %g..%g, %.0f values, graph cut re-solved at each\n",
        svm ? "bias" : "theta-true", value("SweepFirst"), value("SweepLast"), value("SweepValues"));
      if (paperRange)
      {
        std::printf("paper AUC       %.6f (biases in [-2, 1] only)\n", value("PaperAUC"));
        std::printf("paper AUC[0,%g] %.6f\n", maxFpr, value("PaperPartialAUC"));
      }
      std::printf("score AUC       %.6f (FeatureScore, no graph cut)\n", scoreAuc);
      std::printf("default FPR     %.6g\n", value("DefaultFPR"));
      std::printf("default TPR     %.6g\n", value("DefaultTPR"));
    }
    else
    {
      std::printf(
        "best F1         %.6f (FeatureScore >= %g)\n", value("BestF1"), value("BestF1Threshold"));
    }
    std::printf("seconds         method %.3f, ROC %.3f\n", methodSeconds, rocSeconds);
  }
  if (args.has("--curve"))
  {
    writeCurve(table, args.text("--curve", ""));
  }
  return 0;
}

} // namespace fl::cli
