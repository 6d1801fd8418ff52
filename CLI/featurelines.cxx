// SPDX-License-Identifier: BSD-3-Clause
// featurelines: the command-line tool (see docs/cli.md).
#include "flCommandFeatures.h"
#include "flCommandFscore.h"
#include "flCommandLine.h"
#include "flCommandTrain.h"

#include "flAtomicFile.h"
#include "flParallel.h"
#include "flStopwatch.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkDihedralHysteresis.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLines.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutSweepROC.h"
#include "vtkMeshNoise.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sys/resource.h>

using namespace fl::cli;

namespace
{

const char* const MainUsage = R"(usage: featurelines COMMAND [ARGS] [--help]

Feature lines (creases, sharp edges) of CAD triangle meshes.

commands:
  detect    IN -o OUT.vtp   write the feature edges of a mesh
  evaluate  IN --truth T    score a method against a ground truth (.edges)
  features  IN -o OUT.vtp   every edge with its per-edge arrays (DihedralAngle, TangentPlaneAngle)
  fscore    MESH...         rank the 43 edge features by F-score (docs/features.md)
  noise     IN -o OUT       add the paper's Gaussian vertex noise
  train     --out MODEL MESH...  train the SVM edge classifier (docs/svm.md)

Meshes: .vtp .vtk .stl .ply .obj .off. Run 'featurelines COMMAND --help'.
)";

const char* const MethodOptionsHelp = R"(methods (--method NAME):
  threshold    dihedral angle >= --angle DEG (default 30), like vtkFeatureEdges
  hysteresis   seeds at >= --high DEG (default 40), grown along >= --low DEG (default 20)
  svm          the paper's SVM on the edge features (the model's: the shipped one has
               the 43 in degrees + mesh context): d(e) > --bias B (default 0),
               model --model FILE (default: the shipped featurelines-default.model)
  dihedral-graphcut  graph cut of the paper's energy with the dihedral data term
               ("dih+G"): --theta-true DEG (default 65) and --mu, --beta, --lambda,
               --sigma (default 2, 1e-3, 15, 10)
  svm-graphcut the svm method's d(e), then the graph cut with the SVM data term
               ("SVM+G"): --bias B added to d(e), --model FILE, and --mu, --beta,
               --lambda, --sigma (default 0.1, 0, 15, 10); creases of >= 30 degrees
               between planar regions at every tangent-plane scale, and isolated
               ones of >= 10 degrees, are feature edges (--no-planar-creases: the
               energy alone; docs/graph-cut.md)
  svm, svm-graphcut: --exact-features computes the tangent-plane angles over every
               triangle of their spheres (default: a fixed sample of the large ones,
               docs/tangent-plane-angle.md)
border and non-manifold edges are always feature edges.
)";

// Options every method-running command accepts.
const std::set<std::string> MethodValueOptions = { "--method", "--angle", "--high", "--low",
  "--threads", "--theta-true", "--mu", "--beta", "--lambda", "--sigma", "--corner-angle", "--model",
  "--bias" };

std::string defaultMethod()
{
  // One default for the CLI and the Feature Lines filter.
  return vtkFeatureLines::GetMethodName(vtkFeatureLines::DefaultMethod());
}

/// The graph-cut methods run through vtkFeatureLines, the one-shot filter, so
/// that its output is the CLI's by construction. stages, when given, gets
/// the filter's stage timings.
vtkSmartPointer<vtkPolyData> runFeatureLines(vtkPolyData* mesh, const Arguments& args,
  const std::string& method, std::vector<vtkFeatureLines::StageTiming>* stages)
{
  vtkNew<vtkFeatureLines> f;
  f->SetMethod(vtkFeatureLines::GetMethodFromName(method));
  f->SetOutputMode(vtkFeatureLines::ALL_EDGES);
  if (args.has("--model"))
  {
    f->SetModelFileName(args.text("--model", "").c_str());
  }
  f->SetBias(args.number("--bias", f->GetBias()));
  f->SetThetaTrue(args.number("--theta-true", f->GetThetaTrue()));
  if (method == "svm-graphcut")
  {
    f->SetSVMMu(args.number("--mu", f->GetSVMMu()));
    f->SetSVMBeta(args.number("--beta", f->GetSVMBeta()));
    f->SetSVMLambda(args.number("--lambda", f->GetSVMLambda()));
    f->SetSVMSigma(args.number("--sigma", f->GetSVMSigma()));
    f->SetPlanarCreases(!args.has("--no-planar-creases"));
  }
  else
  {
    f->SetDihedralMu(args.number("--mu", f->GetDihedralMu()));
    f->SetDihedralBeta(args.number("--beta", f->GetDihedralBeta()));
    f->SetDihedralLambda(args.number("--lambda", f->GetDihedralLambda()));
    f->SetDihedralSigma(args.number("--sigma", f->GetDihedralSigma()));
  }
  f->SetExactFeatures(args.has("--exact-features"));
  f->SetInputData(mesh);
  runAlgorithm(f, method);
  if (stages)
  {
    *stages = f->GetStageTimings();
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(f->GetOutput());
  return result;
}

/// Runs the chosen method on a mesh and returns every edge with its arrays;
/// stages, when given, gets the stage timings of the graph-cut methods.
vtkSmartPointer<vtkPolyData> runMethod(vtkPolyData* mesh, const Arguments& args,
  std::vector<vtkFeatureLines::StageTiming>* stages = nullptr)
{
  const std::string method = args.text("--method", defaultMethod());
  vtkSmartPointer<vtkEdgeLinesAlgorithm> filter;
  if (method == "threshold")
  {
    auto f = vtkSmartPointer<vtkDihedralAngleThreshold>::New();
    f->SetFeatureAngle(args.number("--angle", f->GetFeatureAngle()));
    filter = f;
  }
  else if (method == "hysteresis")
  {
    auto f = vtkSmartPointer<vtkDihedralHysteresis>::New();
    f->SetHighAngle(args.number("--high", f->GetHighAngle()));
    f->SetLowAngle(args.number("--low", f->GetLowAngle()));
    filter = f;
  }
  else if (method == "svm")
  {
    auto f = vtkSmartPointer<vtkSVMEdgeClassifier>::New();
    if (args.has("--model"))
    {
      f->SetModelFileName(args.text("--model", "").c_str());
    }
    f->SetBias(args.number("--bias", f->GetBias()));
    if (mesh->GetCellData()->GetArray("EdgeFeatures") == nullptr)
    {
      // The features first (edge lines that have them already are used as they are).
      auto features = vtkSmartPointer<vtkEdgeFeatureVector>::New();
      features->MatchModel(f->GetModelFileName());
      if (args.has("--exact-features"))
      {
        features->SetTangentPlaneSampleBudget(0);
      }
      features->SetInputData(mesh);
      runAlgorithm(features, "features");
      auto lines = vtkSmartPointer<vtkPolyData>::New();
      lines->ShallowCopy(features->GetOutput());
      f->SetInputData(lines);
      runAlgorithm(f, method);
      auto result = vtkSmartPointer<vtkPolyData>::New();
      result->ShallowCopy(f->GetOutput());
      return result;
    }
    filter = f;
  }
  else if (method == "dihedral-graphcut" || method == "svm-graphcut")
  {
    return runFeatureLines(mesh, args, method, stages);
  }
  else
  {
    throw UsageError("unknown method '" + method +
                     "' (threshold, hysteresis, svm, dihedral-graphcut, svm-graphcut)");
  }
  filter->SetInputData(mesh);
  runAlgorithm(filter, method);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(filter->GetOutput());
  return result;
}

/// Wall and process CPU time of the steps of detect (--timings).
class StageClock
{
public:
  void lap(const char* name)
  {
    this->Laps.push_back({ name, this->Watch.wallSeconds(), this->Watch.cpuSeconds() });
    this->Watch.restart();
  }

  /// One line per step, the method's stages (graph-cut methods) under it,
  /// then the total and the peak resident memory of the process.
  void print(const std::vector<vtkFeatureLines::StageTiming>& stages) const
  {
    std::printf("%-20s %9s %9s\n", "step", "wall s", "CPU s");
    double wall = 0.0, cpu = 0.0;
    for (const vtkFeatureLines::StageTiming& lap : this->Laps)
    {
      std::printf("%-20s %9.3f %9.3f\n", lap.Name.c_str(), lap.WallSeconds, lap.CpuSeconds);
      wall += lap.WallSeconds;
      cpu += lap.CpuSeconds;
      if (lap.Name == "method")
      {
        for (const vtkFeatureLines::StageTiming& stage : stages)
        {
          if (stage.CpuSeconds > 0.0)
          {
            std::printf(
              "  %-18s %9.3f %9.3f\n", stage.Name.c_str(), stage.WallSeconds, stage.CpuSeconds);
          }
          else
          {
            std::printf("  %-18s %9.3f\n", stage.Name.c_str(), stage.WallSeconds);
          }
        }
      }
    }
    std::printf("%-20s %9.3f %9.3f\n", "total", wall, cpu);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("peak RSS %.1f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  }

private:
  std::vector<vtkFeatureLines::StageTiming> Laps;
  fl::Stopwatch Watch;
};

int detect(const std::vector<std::string>& argv)
{
  std::set<std::string> values = MethodValueOptions;
  values.insert({ "-o", "--output" });
  const Arguments args(argv, values,
    { "--all-edges", "--polylines", "--no-planar-creases", "--exact-features", "--timings" });
  if (args.help())
  {
    std::printf(
      "usage: featurelines detect IN -o OUT.vtp [--method NAME] [--all-edges | --polylines]\n"
      "                           [method options] [--threads N] [--timings]\n\n"
      "Writes the feature edges of mesh IN as edge lines (docs/edge-lines-schema.md):\n"
      "the mesh's points and one line per feature edge (every edge with --all-edges)\n"
      "with DihedralAngle, EdgeType, FeatureScore and FeatureEdge cell arrays.\n"
      "--polylines writes the feature lines as polylines instead: chains of feature\n"
      "edges split at ends, junctions and corners (turning angle > --corner-angle DEG,\n"
      "default 60), with FeatureLineId and FeatureLineLength.\n"
      "--timings prints the wall and CPU seconds of each step (read, the method and,\n"
      "for the graph-cut methods, its stages and feature groups, write) and the\n"
      "peak memory of the process.\n\n%s",
      MethodOptionsHelp);
    return 0;
  }
  const std::string in = requireOne(args, "input mesh");
  const std::string out = args.text("-o", args.text("--output", ""));
  if (out.empty())
  {
    throw UsageError("missing -o OUT");
  }
  refuseToOverwriteInputs(out, { in });
  setThreads(args);
  if (args.has("--all-edges") && args.has("--polylines"))
  {
    throw UsageError("--all-edges and --polylines exclude each other");
  }
  StageClock clock;
  vtkSmartPointer<vtkPolyData> mesh = readMesh(in);
  checkPipelineMemory(mesh, in, args.text("--method", defaultMethod()));
  clock.lap("read");
  std::vector<vtkFeatureLines::StageTiming> stages;
  vtkSmartPointer<vtkPolyData> edges = runMethod(mesh, args, &stages);
  clock.lap("method");
  vtkSmartPointer<vtkPolyData> result =
    args.has("--all-edges") ? edges : vtkEdgeLinesAlgorithm::ExtractFeatureEdges(edges);
  if (args.has("--polylines"))
  {
    result = vtkSmartPointer<vtkPolyData>::New();
    std::string error;
    if (!vtkFeatureLines::MakePolylines(
          edges, args.number("--corner-angle", fl::DefaultCornerAngleDegrees), result, error))
    {
      throw UsageError(error);
    }
  }
  writePolyData(result, out);
  clock.lap("write");
  std::vector<double> labels;
  vtkEdgeLinesAlgorithm::GetEdgeArray(edges, "FeatureEdge", labels);
  std::size_t features = 0;
  for (double l : labels)
  {
    features += l != 0.0;
  }
  std::printf("%s: %zu edges, %zu feature edges -> %s\n", escapeControl(in).c_str(), labels.size(),
    features, escapeControl(out).c_str());
  if (args.has("--timings"))
  {
    clock.print(stages);
  }
  return 0;
}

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

int evaluate(const std::vector<std::string>& argv)
{
  std::set<std::string> values = MethodValueOptions;
  values.insert({ "--truth", "--max-fpr", "--curve", "--sweep-values", "--sweep" });
  const Arguments args(argv, values, { "--no-planar-creases", "--exact-features" });
  if (args.help())
  {
    std::printf("usage: featurelines evaluate IN --truth IN.edges [--method NAME]\n"
                "                             [--max-fpr F] [--curve ROC.csv] [method options]\n\n"
                "Prints the ROC AUC of FeatureScore, the AUC over FPR in [0, F] (default\n"
                "0.01) divided by F, and precision, recall and F1 of FeatureEdge.\n"
                "For dihedral-graphcut and svm-graphcut the ROC curve is traced as in the\n"
                "paper: theta_true swept over [0, 180] degrees, or the SVM bias over [-2, 1],\n"
                "--sweep-values N values (default 200), the graph cut re-solved at each;\n"
                "their AUCs, best F1 and --curve come from that sweep (Threshold = the swept\n"
                "value), and 'score AUC' is the ROC AUC of the data term's own score.\n"
                "--sweep extended adds N/2 biases beyond [-2, 1] that reach every decision\n"
                "value, and prints the paper-range AUCs too (docs/evaluation.md).\n\n%s",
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
  const std::string method = args.text("--method", defaultMethod());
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
    const bool svm = method == "svm-graphcut";
    std::printf("best F1         %.6f (%s = %g)\n", value("BestF1"), svm ? "bias" : "theta-true",
      value("BestF1Threshold"));
    std::printf("sweep           %s %g..%g, %.0f values, graph cut re-solved at each\n",
      svm ? "bias" : "theta-true", value("SweepFirst"), value("SweepLast"), value("SweepValues"));
    if (table->GetFieldData()->GetArray("PaperAUC") != nullptr)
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
  if (args.has("--curve"))
  {
    writeCurve(table, args.text("--curve", ""));
  }
  return 0;
}

int noise(const std::vector<std::string>& argv)
{
  const Arguments args(argv, { "-o", "--output", "--sigma", "--seed" }, { "--normalize" });
  if (args.help())
  {
    std::printf("usage: featurelines noise IN -o OUT --sigma PCT [--seed N] [--normalize]\n\n"
                "Adds Gaussian noise to every vertex: standard deviation PCT %% of the largest\n"
                "bounding-box side, per coordinate (the paper uses 0.5). --normalize first\n"
                "scales the mesh to a largest side of 1, centred at the origin. Same seed\n"
                "(default 1), same result. OUT keeps IN's cells and vertex order.\n");
    return 0;
  }
  const std::string in = requireOne(args, "input mesh");
  const std::string out = args.text("-o", args.text("--output", ""));
  if (out.empty() || !args.has("--sigma"))
  {
    throw UsageError("noise needs -o OUT and --sigma PCT");
  }
  refuseToOverwriteInputs(out, { in });
  const double sigma = args.number("--sigma", 0.0);
  if (!(sigma >= 0.0 && sigma <= 100.0))
  {
    throw UsageError("--sigma must lie in [0, 100]");
  }
  const long long seed = args.integer("--seed", 1);
  if (seed < 0 || seed > 2147483647LL)
  {
    throw UsageError("--seed must lie in [0, 2147483647]");
  }
  vtkNew<vtkMeshNoise> filter;
  filter->SetInputData(readMesh(in));
  filter->SetSigma(sigma);
  filter->SetSeed(static_cast<int>(seed));
  filter->SetNormalize(args.has("--normalize"));
  runAlgorithm(filter, "noise");
  writePolyData(filter->GetOutput(), out);
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::map<std::string, Command> commands = {
    { "detect", detect },
    { "evaluate", evaluate },
    { "features", fl::cli::featuresCommand },
    { "fscore", fl::cli::fscoreCommand },
    { "noise", noise },
    { "train", fl::cli::trainCommand },
  };
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::fputs(MainUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const auto command = commands.find(argv[1]);
  if (command == commands.end())
  {
    printDiagnostic("error", std::string("unknown command '") + argv[1] + "' (see --help)");
    return 2;
  }
  // An interrupted command leaves no temporary file behind.
  fl::removeTemporaryFilesOnSignals();
  try
  {
    return command->second(std::vector<std::string>(argv + 2, argv + argc));
  }
  catch (const std::bad_alloc&)
  {
    printDiagnostic("error",
      "out of memory (" + std::to_string(availableMemoryBytes() / 1000000) + " MB available)");
  }
  catch (const std::exception& e)
  {
    printDiagnostic("error", e.what());
  }
  return 1;
}
