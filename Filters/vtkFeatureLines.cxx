// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLines.h"

#include "flFeatureLineChains.h"
#include "flGraphCut.h"
#include "flMath.h"
#include "flStopwatch.h"
#include "flThreshold.h"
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
  std::vector<std::string> warnings;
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
  // The stages' defaults, from the fl algorithms they run.
  this->Method = DefaultMethod();
  this->FeatureAngle = fl::DefaultFeatureAngleDegrees;
  this->HighAngle = fl::DefaultHysteresisHighDegrees;
  this->LowAngle = fl::DefaultHysteresisLowDegrees;
  const auto svm = fl::GraphCutParameters::paperDefaults(fl::GraphCutDataTerm::SVM);
  const auto dihedral = fl::GraphCutParameters::paperDefaults(fl::GraphCutDataTerm::Dihedral);
  double* const terms[2][4] = { { &this->SVMMu, &this->SVMBeta, &this->SVMLambda, &this->SVMSigma },
    { &this->DihedralMu, &this->DihedralBeta, &this->DihedralLambda, &this->DihedralSigma } };
  for (int t = 0; t < 2; ++t)
  {
    const fl::GraphCutParameters& p = t == 0 ? svm : dihedral;
    *terms[t][0] = p.mu;
    *terms[t][1] = p.beta;
    *terms[t][2] = p.lambda;
    *terms[t][3] = p.sigma;
  }
  this->Bias = svm.bias;
  this->ThetaTrue = dihedral.thetaTrue * fl::DegreesPerRadian;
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
  os << indent << "CleanPartCreases: " << this->CleanPartCreases << "\n";
  os << indent << "FragmentRemoval: " << this->FragmentRemoval << "\n";
  os << indent << "ExactFeatures: " << this->ExactFeatures << "\n";
  os << indent << "DihedralMu: " << this->DihedralMu << "\n";
  os << indent << "DihedralBeta: " << this->DihedralBeta << "\n";
  os << indent << "DihedralLambda: " << this->DihedralLambda << "\n";
  os << indent << "DihedralSigma: " << this->DihedralSigma << "\n";
  os << indent << "ThetaTrue: " << this->ThetaTrue << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
}

std::string vtkFeatureLines::GetMessageText(const char* eventText)
{
  std::string text = eventText ? eventText : "";
  const std::size_t colon = text.find("): ");
  if (colon != std::string::npos)
  {
    text = text.substr(colon + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
  {
    text.pop_back();
  }
  return text;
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
  // A stage's warnings become this filter's, without VTK's "file, line,
  // class (address)" header.
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&report);
  onWarning->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* data)
    {
      static_cast<StageReport*>(client)->warnings.push_back(
        GetMessageText(static_cast<const char*>(data)));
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
  const unsigned long warningTag = stage->AddObserver(vtkCommand::WarningEvent, onWarning);
  const unsigned long progressTag = stage->AddObserver(vtkCommand::ProgressEvent, onProgress);
  const unsigned long executiveTag =
    stage->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
  stage->SetInputDataObject(0, input);
  const fl::Stopwatch watch;
  stage->Update();
  this->StageTimings.push_back({ name, watch.wallSeconds(), watch.cpuSeconds() });
  stage->RemoveObserver(errorTag);
  stage->RemoveObserver(warningTag);
  stage->RemoveObserver(progressTag);
  stage->GetExecutive()->RemoveObserver(executiveTag);
  for (const std::string& warning : report.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!report.error.empty())
  {
    this->StageError = GetMessageText(report.error.c_str());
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
      vtkSmartPointer<vtkPolyData> lines = mesh;
      // Edge lines that carry their features already are used as they are.
      if (mesh->GetCellData()->GetArray("EdgeFeatures") == nullptr)
      {
        vtkNew<vtkEdgeFeatureVector> features;
        features->MatchModel(this->ModelFileName);
        if (this->ExactFeatures)
        {
          features->SetTangentPlaneSampleBudget(0);
        }
        lines = this->RunStage(features, mesh, "edge features", 0.0, 0.7);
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
      f->SetCleanPartCreases(this->CleanPartCreases);
      f->SetFragmentRemoval(this->FragmentRemoval);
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
  // The threshold, hysteresis and SVM methods leave the checks of their
  // input to their first stage, whose messages say what is wrong (empty,
  // NaN coordinates, no polygons, ...); the graph cuts need a mesh here.
  const bool graphCut = this->Method == DIHEDRAL_GRAPHCUT || this->Method == SVM_GRAPHCUT;
  if (input == nullptr ||
      (graphCut && input->GetNumberOfPolys() == 0 && input->GetNumberOfStrips() == 0 &&
        !vtkEdgeLinesAlgorithm::IsEdgeLines(input)))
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
  this->StageError.clear();
  this->NumberOfEdges = 0;
  this->NumberOfFeatureEdges = 0;
  vtkSmartPointer<vtkPolyData> edges = this->RunMethod(mesh);
  if (!edges || vtkFeatureLinesAbort::Requested(this, output))
  {
    output->Initialize(); // an error, or aborted
    return 0;
  }
  std::vector<double> labels;
  vtkEdgeLinesAlgorithm::GetEdgeArray(edges, "FeatureEdge", labels);
  this->NumberOfEdges = static_cast<vtkIdType>(labels.size());
  for (double label : labels)
  {
    this->NumberOfFeatureEdges += label != 0.0;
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
