// SPDX-License-Identifier: BSD-3-Clause
// FeatureLinesPipeline: an application that composes the FeatureLines VTK
// filters into the paper's method, built against the installed package
// (find_package(FeatureLines), FeatureLines::Filters). See docs/user-guide.md.
//
//   FeatureLinesPipeline IN OUT.vtp [--truth IN.edges] [--no-svm] [--threads N]
//
// Pipeline: read (vtkFeatureLinesIO) -> Edge Feature Vector (the 43
// features, tangent-plane angles included) -> SVM Edge Classifier -> Graph
// Cut (SVM data term, the paper's "SVM+G") -> write, when an SVM model is
// found (the shipped default); otherwise (or with --no-svm) read -> Tangent
// Plane Angle -> Graph Cut (dihedral data term, "dih+G") -> write. The
// Dihedral Angle Threshold baseline runs beside it. Each stage is one entry
// of the list made by BuildPipeline: a new stage is one more entry there.
//
// Prints one "key value..." line per result (parsed by the install test):
//   method NAME                     the featurelines CLI method it equals
//   edges N
//   stage NAME SECONDS FEATURE_EDGES
//   feature-edges NAME N            for the final result and the baseline
//   f1 NAME F1                      with --truth
#include "flParallel.h"
#include "flSvmModel.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkSVMEdgeClassifier.h"
#include "vtkTangentPlaneAngle.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{

/// One stage of the pipeline: a filter whose input is the previous stage's output.
struct Stage
{
  std::string Name;
  vtkSmartPointer<vtkAlgorithm> Filter;
};

/// Counts errors reported by a filter (vtkErrorMacro fires ErrorEvent).
struct ErrorCounter
{
  int Errors = 0;
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCounter*>(clientData);
    ++self->Errors;
    std::fprintf(stderr, "FeatureLinesPipeline: error: %s\n",
      callData ? static_cast<const char*>(callData) : "(no message)");
  }
};

/// The paper's method as a list of stages. Edit here to change it. With an
/// SVM model (the shipped default, found as fl::findDefaultSvmModel says):
/// features -> SVM -> graph cut with the SVM data term ("svm-graphcut", the
/// paper's SVM+G). Without one: tangent-plane angle -> graph cut with the
/// dihedral data term ("dihedral-graphcut", dih+G).
std::vector<Stage> BuildPipeline(bool useSvm, std::string& method)
{
  std::vector<Stage> stages;
  vtkNew<vtkGraphCutEdgeLabeler> graphCut;
  if (useSvm)
  {
    // 1. The features of every edge (the tangent-plane angles at the
    //    paper's 9 scales among them), in the variant the model was trained
    //    on: the shipped model's (degrees, mesh context; the filter's
    //    defaults), or the paper's 43 cosines of an older model.
    vtkNew<vtkEdgeFeatureVector> features;
    features->MatchModel(nullptr);
    stages.push_back({ "features", features.Get() });
    // 2. The SVM's signed decision value d(e) (default model).
    vtkNew<vtkSVMEdgeClassifier> svm;
    stages.push_back({ "svm", svm.Get() });
    // 3. Graph cut with the SVM data term (paper's parameters).
    graphCut->SetDataTermToSVM();
    method = "svm-graphcut";
  }
  else
  {
    // 1. The robust tangent-plane angle at the paper's 9 scales (4, 7, ...,
    //    28 % of the smallest bounding-box side), acceptance angle 23 degrees.
    vtkNew<vtkTangentPlaneAngle> tpa;
    stages.push_back({ "tangent-plane-angle", tpa.Get() });
    // 2. Graph cut with the dihedral data term (paper's eq. 5 and parameters).
    graphCut->SetDataTermToDihedral();
    method = "dihedral-graphcut";
  }
  stages.push_back({ "graph-cut", graphCut.Get() });
  return stages;
}

long CountFeatureEdges(vtkPolyData* lines)
{
  vtkDataArray* feature = lines->GetCellData()->GetArray("FeatureEdge");
  if (!feature)
  {
    return -1;
  }
  long n = 0;
  for (vtkIdType i = 0; i < feature->GetNumberOfTuples(); ++i)
  {
    n += feature->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  return n;
}

/// Runs filter, reporting its errors; false on failure.
bool Run(vtkAlgorithm* filter)
{
  ErrorCounter counter;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(&ErrorCounter::Callback);
  onError->SetClientData(&counter);
  const unsigned long tag = filter->AddObserver(vtkCommand::ErrorEvent, onError);
  const int ok = filter->GetExecutive()->Update();
  filter->RemoveObserver(tag);
  return ok != 0 && counter.Errors == 0;
}

/// F1 of FeatureEdge against the ground truth file (-1 on failure).
double F1(vtkPolyData* lines, const std::string& truthFile)
{
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputData(lines);
  truth->SetFileName(truthFile.c_str());
  vtkNew<vtkEdgeClassificationROC> roc;
  roc->SetInputConnection(truth->GetOutputPort());
  if (!Run(roc))
  {
    return -1.0;
  }
  vtkDataArray* f1 = roc->GetOutput()->GetFieldData()->GetArray("F1");
  return f1 ? f1->GetTuple1(0) : -1.0;
}

int Usage()
{
  std::fprintf(stderr,
    "usage: FeatureLinesPipeline IN OUT.vtp [--truth IN.edges] [--no-svm] [--threads N]\n"
    "  IN: .off .obj .vtp .vtk .stl .ply triangle mesh; OUT: every edge with its arrays\n");
  return 1;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    return Usage();
  }
  const std::string input = argv[1];
  const std::string output = argv[2];
  std::string truthFile;
  int threads = 0;
  bool noSvm = false;
  for (int i = 3; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--truth" && i + 1 < argc)
    {
      truthFile = argv[++i];
    }
    else if (arg == "--no-svm")
    {
      noSvm = true;
    }
    else if (arg == "--threads" && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else
    {
      return Usage();
    }
  }
  fl::initializeParallel(threads);

  std::string error;
  vtkSmartPointer<vtkPolyData> mesh = vtkFeatureLinesIO::ReadMesh(input, error);
  if (!mesh)
  {
    std::fprintf(stderr, "FeatureLinesPipeline: error: %s\n", error.c_str());
    return 1;
  }

  // The pipeline proper.
  std::string modelPath;
  std::string modelError;
  const bool useSvm = !noSvm && fl::findDefaultSvmModel(modelPath, modelError);
  std::string method;
  std::vector<Stage> stages = BuildPipeline(useSvm, method);
  std::printf("method %s\n", method.c_str());
  stages.front().Filter->SetInputDataObject(mesh);
  for (std::size_t s = 1; s < stages.size(); ++s)
  {
    stages[s].Filter->SetInputConnection(stages[s - 1].Filter->GetOutputPort());
  }
  // Stage by stage, so that each one is timed.
  for (const Stage& stage : stages)
  {
    const auto start = std::chrono::steady_clock::now();
    if (!Run(stage.Filter))
    {
      std::fprintf(stderr, "FeatureLinesPipeline: error: stage %s failed\n", stage.Name.c_str());
      return 1;
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto* out = vtkPolyData::SafeDownCast(stage.Filter->GetOutputDataObject(0));
    std::printf("stage %s %.3f %ld\n", stage.Name.c_str(), seconds, CountFeatureEdges(out));
  }
  vtkPolyData* result = vtkPolyData::SafeDownCast(stages.back().Filter->GetOutputDataObject(0));

  // The baseline beside it: the dihedral angle threshold (30 degrees).
  vtkNew<vtkDihedralAngleThreshold> threshold;
  threshold->SetInputData(mesh);
  if (!Run(threshold))
  {
    return 1;
  }

  std::printf("edges %lld\n", static_cast<long long>(result->GetNumberOfCells()));
  std::printf("feature-edges %s %ld\n", stages.back().Name.c_str(), CountFeatureEdges(result));
  std::printf("feature-edges threshold %ld\n", CountFeatureEdges(threshold->GetOutput()));
  if (!truthFile.empty())
  {
    const double f1Result = F1(result, truthFile);
    const double f1Threshold = F1(threshold->GetOutput(), truthFile);
    if (f1Result < 0.0 || f1Threshold < 0.0)
    {
      return 1;
    }
    std::printf("f1 %s %.4f\n", stages.back().Name.c_str(), f1Result);
    std::printf("f1 threshold %.4f\n", f1Threshold);
  }

  if (!vtkFeatureLinesIO::WritePolyData(result, output, error))
  {
    std::fprintf(stderr, "FeatureLinesPipeline: error: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", output.c_str());
  return 0;
}
