// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLines.h"

#include "flFeatureLineChains.h"
#include "flMath.h"
#include "flStopwatch.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkDihedralHysteresis.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLinesAbort.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <cmath>

vtkStandardNewMacro(vtkFeatureLines);

namespace
{
const char* const MethodNames[] = { "threshold", "hysteresis", "svm", "dihedral-graphcut",
  "svm-graphcut" };
const char* const OutputModeNames[] = { "feature edges", "all edges", "polylines" };

/// What a stage reported while it ran.
struct StageReport
{
  std::string error;
  vtkFeatureLines* owner = nullptr;
  double from = 0.0, to = 1.0;
};
} // namespace

const char* vtkFeatureLines::GetMethodName(int method)
{
  return method >= THRESHOLD && method <= SVM_GRAPHCUT ? MethodNames[method] : nullptr;
}

int vtkFeatureLines::GetMethodFromName(const std::string& name)
{
  for (int m = THRESHOLD; m <= SVM_GRAPHCUT; ++m)
  {
    if (name == MethodNames[m])
    {
      return m;
    }
  }
  return -1;
}

int vtkFeatureLines::DefaultMethod()
{
  // The paper's full method, SVM+G, with the shipped default model
  // (Data/featurelines-default.model); docs/graph-cut.md has the figures.
  return SVM_GRAPHCUT;
}

vtkFeatureLines::vtkFeatureLines()
{
  this->Method = DefaultMethod();
  vtkNew<vtkDihedralAngleThreshold> threshold;
  this->FeatureAngle = threshold->GetFeatureAngle();
  vtkNew<vtkDihedralHysteresis> hysteresis;
  this->HighAngle = hysteresis->GetHighAngle();
  this->LowAngle = hysteresis->GetLowAngle();
  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  this->SVMMu = labeler->GetSVMMu();
  this->SVMBeta = labeler->GetSVMBeta();
  this->SVMLambda = labeler->GetSVMLambda();
  this->SVMSigma = labeler->GetSVMSigma();
  this->DihedralMu = labeler->GetDihedralMu();
  this->DihedralBeta = labeler->GetDihedralBeta();
  this->DihedralLambda = labeler->GetDihedralLambda();
  this->DihedralSigma = labeler->GetDihedralSigma();
  this->ThetaTrue = labeler->GetThetaTrue();
  this->Bias = labeler->GetBias();
  this->CornerAngle = fl::DefaultCornerAngleDegrees;
}

vtkFeatureLines::~vtkFeatureLines()
{
  this->SetModelFileName(nullptr);
}

void vtkFeatureLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* method = GetMethodName(this->Method);
  os << indent << "Method: " << (method ? method : "?") << "\n";
  os << indent << "OutputMode: " << OutputModeNames[this->OutputMode] << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "HighAngle: " << this->HighAngle << "\n";
  os << indent << "LowAngle: " << this->LowAngle << "\n";
  os << indent << "ModelFileName: " << (this->ModelFileName ? this->ModelFileName : "(default)")
     << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "SVMMu: " << this->SVMMu << "\n";
  os << indent << "SVMBeta: " << this->SVMBeta << "\n";
  os << indent << "SVMLambda: " << this->SVMLambda << "\n";
  os << indent << "SVMSigma: " << this->SVMSigma << "\n";
  os << indent << "PlanarCreases: " << this->PlanarCreases << "\n";
  os << indent << "ExactFeatures: " << this->ExactFeatures << "\n";
  os << indent << "DihedralMu: " << this->DihedralMu << "\n";
  os << indent << "DihedralBeta: " << this->DihedralBeta << "\n";
  os << indent << "DihedralLambda: " << this->DihedralLambda << "\n";
  os << indent << "DihedralSigma: " << this->DihedralSigma << "\n";
  os << indent << "ThetaTrue: " << this->ThetaTrue << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
}

vtkSmartPointer<vtkPolyData> vtkFeatureLines::RunStage(
  vtkAlgorithm* stage, vtkPolyData* input, const char* name, double from, double to)
{
  StageReport report;
  report.owner = this;
  report.from = from;
  report.to = to;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&report);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* text)
    {
      auto* r = static_cast<StageReport*>(client);
      if (r->error.empty())
      {
        r->error = text ? static_cast<const char*>(text) : "failed";
      }
    });
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&report);
  onProgress->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      auto* r = static_cast<StageReport*>(client);
      const double fraction = data ? *static_cast<double*>(data) : 0.0;
      // Aborting Feature Lines aborts the stage that is running; what the
      // stage reports after that (its pipeline's final 1) is not progress.
      if (!r->owner->GetAbortExecute())
      {
        r->owner->UpdateProgress(r->from + (r->to - r->from) * fraction);
      }
      if (r->owner->CheckAbort())
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  // The executive's "returned failure" repeats the stage's error: drop it.
  vtkNew<vtkCallbackCommand> ignore;
  const unsigned long errorTag = stage->AddObserver(vtkCommand::ErrorEvent, onError);
  const unsigned long progressTag = stage->AddObserver(vtkCommand::ProgressEvent, onProgress);
  const unsigned long executiveTag =
    stage->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
  stage->SetInputDataObject(0, input);
  const fl::Stopwatch watch;
  stage->Update();
  this->StageTimings.push_back({ name, watch.wallSeconds(), watch.cpuSeconds() });
  stage->RemoveObserver(errorTag);
  stage->RemoveObserver(progressTag);
  stage->GetExecutive()->RemoveObserver(executiveTag);
  if (!report.error.empty())
  {
    vtkErrorMacro(<< name << ": " << report.error);
    return nullptr;
  }
  if (vtkFeatureLinesAbort::Requested(this, nullptr))
  {
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(stage->GetOutputDataObject(0));
  this->UpdateProgress(to);
  return result;
}

vtkSmartPointer<vtkPolyData> vtkFeatureLines::RunMethod(vtkPolyData* mesh)
{
  switch (this->Method)
  {
    case THRESHOLD:
    {
      vtkNew<vtkDihedralAngleThreshold> f;
      f->SetFeatureAngle(this->FeatureAngle);
      return this->RunStage(f, mesh, "threshold", 0.0, 0.9);
    }
    case HYSTERESIS:
    {
      vtkNew<vtkDihedralHysteresis> f;
      f->SetHighAngle(this->HighAngle);
      f->SetLowAngle(this->LowAngle);
      return this->RunStage(f, mesh, "hysteresis", 0.0, 0.9);
    }
    case DIHEDRAL_GRAPHCUT:
    {
      vtkNew<vtkGraphCutEdgeLabeler> f;
      f->SetDataTermToDihedral();
      f->SetDihedralMu(this->DihedralMu);
      f->SetDihedralBeta(this->DihedralBeta);
      f->SetDihedralLambda(this->DihedralLambda);
      f->SetDihedralSigma(this->DihedralSigma);
      f->SetThetaTrue(this->ThetaTrue);
      return this->RunStage(f, mesh, "graph cut", 0.0, 0.9);
    }
    case SVM:
    case SVM_GRAPHCUT:
    {
      vtkNew<vtkEdgeFeatureVector> features;
      features->MatchModel(this->ModelFileName);
      if (this->ExactFeatures)
      {
        features->SetTangentPlaneSampleBudget(0);
      }
      vtkSmartPointer<vtkPolyData> lines =
        this->RunStage(features, mesh, "edge features", 0.0, 0.7);
      if (!lines)
      {
        return nullptr;
      }
      const fl::EdgeFeatureTimings& groups = features->GetTimings();
      for (const auto& group : { std::make_pair("  first four", groups.firstFour),
             std::make_pair("  tangent plane", groups.tangentPlane),
             std::make_pair("  curvature", groups.curvature),
             std::make_pair("  saliency", groups.saliency) })
      {
        this->StageTimings.push_back({ group.first, group.second, 0.0 });
      }
      vtkNew<vtkSVMEdgeClassifier> svm;
      svm->SetModelFileName(this->ModelFileName);
      if (this->Method == SVM)
      {
        svm->SetBias(this->Bias);
        return this->RunStage(svm, lines, "SVM", 0.7, 0.9);
      }
      lines = this->RunStage(svm, lines, "SVM", 0.7, 0.8);
      if (!lines)
      {
        return nullptr;
      }
      vtkNew<vtkGraphCutEdgeLabeler> f;
      f->SetDataTermToSVM();
      f->SetSVMMu(this->SVMMu);
      f->SetSVMBeta(this->SVMBeta);
      f->SetSVMLambda(this->SVMLambda);
      f->SetSVMSigma(this->SVMSigma);
      f->SetPlanarCreases(this->PlanarCreases);
      f->SetBias(this->Bias);
      return this->RunStage(f, lines, "graph cut", 0.8, 0.9);
    }
    default:
      vtkErrorMacro(<< "unknown method " << this->Method);
      return nullptr;
  }
}

bool vtkFeatureLines::MakePolylines(
  vtkPolyData* edgeLines, double cornerAngleDegrees, vtkPolyData* output, std::string& error)
{
  std::vector<double> labels;
  if (!vtkEdgeLinesAlgorithm::GetEdgeArray(edgeLines, "FeatureEdge", labels))
  {
    error = "the edge lines have no 'FeatureEdge' cell array with one value per edge";
    return false;
  }
  vtkCellArray* lines = edgeLines->GetLines();
  if (edgeLines->GetNumberOfCells() != lines->GetNumberOfCells())
  {
    error = "the edge lines have cells other than lines";
    return false;
  }
  std::vector<std::array<std::int32_t, 2>> edges;
  edges.reserve(static_cast<std::size_t>(lines->GetNumberOfCells()));
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
    {
      if (count != 2)
      {
        error = "the edge lines have a line cell of " + std::to_string(count) + " points";
        return false;
      }
      edges.push_back({ static_cast<std::int32_t>(ids[0]), static_cast<std::int32_t>(ids[1]) });
    }
  }
  fl::CoordinateFrame frame;
  const std::vector<fl::Vec3> points =
    vtkEdgeLinesAlgorithm::ReadPointsInOwnFrame(edgeLines, &frame);
  std::vector<std::uint8_t> isFeature(labels.size());
  for (std::size_t e = 0; e < labels.size(); ++e)
  {
    isFeature[e] = labels[e] != 0.0;
  }
  std::vector<fl::FeatureLineChain> chains;
  error =
    fl::chainFeatureLines(points, edges, isFeature, fl::toRadians(cornerAngleDegrees), chains);
  if (!error.empty())
  {
    return false;
  }

  output->Initialize();
  output->SetPoints(edgeLines->GetPoints());
  vtkNew<vtkCellArray> polylines;
  vtkNew<vtkIntArray> ids;
  ids->SetName("FeatureLineId");
  vtkNew<vtkDoubleArray> lengths;
  lengths->SetName("FeatureLineLength");
  vtkNew<vtkIntArray> edgeCounts;
  edgeCounts->SetName("FeatureLineEdges");
  vtkNew<vtkUnsignedCharArray> closed;
  closed->SetName("FeatureLineClosed");
  for (std::size_t c = 0; c < chains.size(); ++c)
  {
    const fl::FeatureLineChain& chain = chains[c];
    polylines->InsertNextCell(static_cast<vtkIdType>(chain.vertices.size()));
    for (std::int32_t v : chain.vertices)
    {
      polylines->InsertCellPoint(v);
    }
    ids->InsertNextValue(static_cast<int>(c));
    lengths->InsertNextValue(frame.toInputLength(chain.length));
    edgeCounts->InsertNextValue(static_cast<int>(chain.edges.size()));
    closed->InsertNextValue(chain.closed ? 1 : 0);
  }
  output->SetLines(polylines);
  output->GetCellData()->AddArray(ids);
  output->GetCellData()->AddArray(lengths);
  output->GetCellData()->AddArray(edgeCounts);
  output->GetCellData()->AddArray(closed);
  output->GetCellData()->SetActiveScalars("FeatureLineId");
  output->GetFieldData()->ShallowCopy(edgeLines->GetFieldData());
  vtkEdgeLinesAlgorithm::AddParameter(output, "CornerAngle", cornerAngleDegrees);
  return true;
}

int vtkFeatureLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (input == nullptr || (input->GetNumberOfPolys() == 0 && input->GetNumberOfStrips() == 0))
  {
    vtkErrorMacro(<< "Feature Lines needs a triangle mesh (polygons); the input has none");
    return 0;
  }
  if (this->OutputMode == POLYLINES && !(this->CornerAngle >= 0.0 && this->CornerAngle <= 180.0))
  {
    vtkErrorMacro(<< "CornerAngle must lie in [0, 180] degrees (got " << this->CornerAngle << ")");
    return 0;
  }
  // Stages see a shallow copy: they must not hold on to our input.
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(input);
  this->StageTimings.clear();
  vtkSmartPointer<vtkPolyData> edges = this->RunMethod(mesh);
  if (!edges || vtkFeatureLinesAbort::Requested(this, output))
  {
    output->Initialize(); // an error, or aborted
    return 0;
  }
  switch (this->OutputMode)
  {
    case ALL_EDGES:
      output->ShallowCopy(edges);
      break;
    case POLYLINES:
    {
      std::string error;
      if (!MakePolylines(edges, this->CornerAngle, output, error))
      {
        vtkErrorMacro(<< "polylines: " << error);
        return 0;
      }
      break;
    }
    default:
      output->ShallowCopy(vtkEdgeLinesAlgorithm::ExtractFeatureEdges(edges));
  }
  this->UpdateProgress(1.0);
  return 1;
}
