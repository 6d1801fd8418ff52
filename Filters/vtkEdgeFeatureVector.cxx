// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEdgeFeatureVector.h"

#include "vtkTangentPlaneAngle.h"

#include "flSvmModel.h"
#include "vtkFeatureLinesAbort.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <exception>
#include <string>

vtkStandardNewMacro(vtkEdgeFeatureVector);

namespace
{
void printScales(ostream& os, vtkIndent indent, const char* name, const std::vector<double>& s)
{
  os << indent << name << ":";
  for (double v : s)
  {
    os << " " << v;
  }
  os << "\n";
}
} // namespace

vtkEdgeFeatureVector::vtkEdgeFeatureVector()
{
  // Not the paper's features: the invariant set of the shipped model
  // (docs/features.md, "Invariant features").
  this->SetFeatureSet(FEATURES_INVARIANT);
}

void vtkEdgeFeatureVector::SetFeatureSet(int set)
{
  if (set < FEATURES_PAPER || set > FEATURES_INVARIANT)
  {
    vtkErrorMacro(<< "FeatureSet " << set << " is not 0 (paper), 1 (degrees) or 2 (invariant)");
    return;
  }
  const fl::EdgeFeatureParameters p =
    fl::edgeFeatureSetParameters(static_cast<fl::EdgeFeatureSet>(set));
  this->TangentPlaneScales = p.tangentPlane.scales;
  this->CurvatureScales = p.curvatureScales;
  switch (p.tangentPlane.reference)
  {
    case fl::ScaleReference::SmallestSide:
      this->ScaleReference = SMALLEST_SIDE;
      break;
    case fl::ScaleReference::Diagonal:
      this->ScaleReference = DIAGONAL;
      break;
    case fl::ScaleReference::MeanEdgeLength:
      this->ScaleReference = MEAN_EDGE_LENGTH;
      break;
    case fl::ScaleReference::GyrationRadius:
      this->ScaleReference = GYRATION_RADIUS;
      break;
  }
  this->AcceptanceAngle = p.tangentPlane.acceptanceAngle;
  this->TangentPlaneMinimumRadiusFactor = p.tangentPlane.minimumRadiusFactor;
  this->RetestRejected = p.tangentPlane.retestRejected ? 1 : 0;
  this->TangentPlaneSampleBudget = static_cast<int>(p.tangentPlane.sampleBudget);
  this->CurvatureMinimumRadiusFactor = p.curvature.minimumRadiusFactor;
  this->AbsoluteCurvatures = p.curvature.sign == fl::CurvatureSign::Absolute ? 1 : 0;
  this->SaliencyScaleFactor = p.saliency.scaleFactor;
  this->SaliencyCurvature =
    p.saliencyCurvature == fl::SaliencyCurvature::Mean ? SALIENCY_MEAN : SALIENCY_MAX_ABSOLUTE;
  this->AngleEncoding = p.angles == fl::AngleEncoding::Degrees ? ANGLES_DEGREES : ANGLES_COSINE;
  this->MeshContext = p.meshContext ? 1 : 0;
  this->ParallelCrease = p.parallelCrease ? 1 : 0;
  this->ScaleFreeCurvature = p.scaleFreeCurvature ? 1 : 0;
  this->CurvatureBallArea =
    p.curvature.area == fl::BallArea::Disc ? BALL_AREA_DISC : BALL_AREA_MESH;
  this->Modified();
}

void vtkEdgeFeatureVector::AddTangentPlaneScale(double scale)
{
  this->TangentPlaneScales.push_back(scale);
  this->Modified();
}

void vtkEdgeFeatureVector::RemoveAllTangentPlaneScales()
{
  if (!this->TangentPlaneScales.empty())
  {
    this->TangentPlaneScales.clear();
    this->Modified();
  }
}

void vtkEdgeFeatureVector::SetTangentPlaneScales(const std::vector<double>& scales)
{
  if (scales != this->TangentPlaneScales)
  {
    this->TangentPlaneScales = scales;
    this->Modified();
  }
}

void vtkEdgeFeatureVector::AddCurvatureScale(double scale)
{
  this->CurvatureScales.push_back(scale);
  this->Modified();
}

void vtkEdgeFeatureVector::RemoveAllCurvatureScales()
{
  if (!this->CurvatureScales.empty())
  {
    this->CurvatureScales.clear();
    this->Modified();
  }
}

void vtkEdgeFeatureVector::SetCurvatureScales(const std::vector<double>& scales)
{
  if (scales != this->CurvatureScales)
  {
    this->CurvatureScales = scales;
    this->Modified();
  }
}

bool vtkEdgeFeatureVector::MatchModel(const char* modelFileName)
{
  std::string path = modelFileName ? modelFileName : "";
  std::string error;
  fl::SvmModel model;
  if ((path.empty() && !fl::findDefaultSvmModel(path, error)) ||
      !fl::SvmModel::load(path, model, error))
  {
    return false;
  }
  fl::EdgeFeatureSet set;
  fl::EdgeFeatureParameters p;
  if (!fl::matchFeatureNames(model.featureNames(), set, p))
  {
    return false;
  }
  this->SetFeatureSet(static_cast<int>(set));
  this->SetAngleEncoding(p.angles == fl::AngleEncoding::Degrees ? ANGLES_DEGREES : ANGLES_COSINE);
  this->SetMeshContext(p.meshContext ? 1 : 0);
  this->SetAbsoluteCurvatures(p.curvature.sign == fl::CurvatureSign::Absolute ? 1 : 0);
  this->SetParallelCrease(p.parallelCrease ? 1 : 0);
  return true;
}

void vtkEdgeFeatureVector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  printScales(os, indent, "TangentPlaneScales", this->TangentPlaneScales);
  printScales(os, indent, "CurvatureScales", this->CurvatureScales);
  os << indent << "ScaleReference: " << this->ScaleReference << "\n";
  os << indent << "AcceptanceAngle: " << this->AcceptanceAngle << "\n";
  os << indent << "TangentPlaneMinimumRadiusFactor: " << this->TangentPlaneMinimumRadiusFactor
     << "\n";
  os << indent << "RetestRejected: " << this->RetestRejected << "\n";
  os << indent << "TangentPlaneSampleBudget: " << this->TangentPlaneSampleBudget << "\n";
  os << indent << "CurvatureMinimumRadiusFactor: " << this->CurvatureMinimumRadiusFactor << "\n";
  os << indent << "AbsoluteCurvatures: " << this->AbsoluteCurvatures << "\n";
  os << indent << "SaliencyScaleFactor: " << this->SaliencyScaleFactor << "\n";
  os << indent << "SaliencyCurvature: " << this->SaliencyCurvature << "\n";
  os << indent << "AngleEncoding: " << this->AngleEncoding << "\n";
  os << indent << "MeshContext: " << this->MeshContext << "\n";
  os << indent << "ParallelCrease: " << this->ParallelCrease << "\n";
  os << indent << "ScaleFreeCurvature: " << this->ScaleFreeCurvature << "\n";
  os << indent << "CurvatureBallArea: " << this->CurvatureBallArea << "\n";
}

bool vtkEdgeFeatureVector::GetParameters(
  fl::EdgeFeatureParameters& parameters, std::string& error) const
{
  parameters = fl::EdgeFeatureParameters();
  switch (this->ScaleReference)
  {
    case SMALLEST_SIDE:
      parameters.tangentPlane.reference = fl::ScaleReference::SmallestSide;
      break;
    case DIAGONAL:
      parameters.tangentPlane.reference = fl::ScaleReference::Diagonal;
      break;
    case MEAN_EDGE_LENGTH:
      parameters.tangentPlane.reference = fl::ScaleReference::MeanEdgeLength;
      break;
    case GYRATION_RADIUS:
      parameters.tangentPlane.reference = fl::ScaleReference::GyrationRadius;
      break;
    default:
      error = "ScaleReference " + std::to_string(this->ScaleReference) +
              " is not 0 (smallest side), 1 (diagonal), 2 (mean edge length) or 3 (radius of "
              "gyration)";
      return false;
  }
  switch (this->SaliencyCurvature)
  {
    case SALIENCY_MAX_ABSOLUTE:
      parameters.saliencyCurvature = fl::SaliencyCurvature::MaxAbsolute;
      break;
    case SALIENCY_MEAN:
      parameters.saliencyCurvature = fl::SaliencyCurvature::Mean;
      break;
    default:
      error = "SaliencyCurvature " + std::to_string(this->SaliencyCurvature) +
              " is not 0 (max(|Kmin|, |Kmax|)) or 1 (mean curvature)";
      return false;
  }
  switch (this->AngleEncoding)
  {
    case ANGLES_COSINE:
      parameters.angles = fl::AngleEncoding::Cosine;
      break;
    case ANGLES_DEGREES:
      parameters.angles = fl::AngleEncoding::Degrees;
      break;
    default:
      error = "AngleEncoding " + std::to_string(this->AngleEncoding) +
              " is not 0 (cosines) or 1 (degrees)";
      return false;
  }
  parameters.meshContext = this->MeshContext != 0;
  parameters.parallelCrease = this->ParallelCrease != 0;
  parameters.scaleFreeCurvature = this->ScaleFreeCurvature != 0;
  parameters.curvature.area =
    this->CurvatureBallArea == BALL_AREA_DISC ? fl::BallArea::Disc : fl::BallArea::Mesh;
  parameters.tangentPlane.scales = this->TangentPlaneScales;
  parameters.tangentPlane.acceptanceAngle = this->AcceptanceAngle;
  parameters.tangentPlane.minimumRadiusFactor = this->TangentPlaneMinimumRadiusFactor;
  parameters.tangentPlane.retestRejected = this->RetestRejected != 0;
  parameters.tangentPlane.sampleBudget = static_cast<std::size_t>(this->TangentPlaneSampleBudget);
  parameters.curvatureScales = this->CurvatureScales;
  parameters.curvature.minimumRadiusFactor = this->CurvatureMinimumRadiusFactor;
  parameters.curvature.sign =
    this->AbsoluteCurvatures ? fl::CurvatureSign::Absolute : fl::CurvatureSign::Signed;
  parameters.saliency.scaleFactor = this->SaliencyScaleFactor;
  error = fl::checkEdgeFeatureParameters(parameters);
  return error.empty();
}

int vtkEdgeFeatureVector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);

  fl::EdgeFeatureParameters parameters;
  std::string error;
  if (!this->GetParameters(parameters, error))
  {
    vtkErrorMacro(<< "invalid parameters: " << error);
    return 0;
  }
  vtkEdgeLinesInput data;
  if (!this->PrepareOutput(input, output, true, data))
  {
    return 0;
  }
  this->UpdateProgress(0.05);
  if (vtkFeatureLinesAbort::Requested(this, output))
  {
    return 0;
  }
  this->ScaleReferenceLength(data, parameters.tangentPlane.reference);
  parameters.frameScale = data.Frame.scale;
  fl::EdgeFeatures features;
  if (!this->RunReportingErrors(output,
        [&]
        {
          features = fl::computeEdgeFeatures(data.Mesh, data.Edges, data.Geometry, parameters,
            vtkFeatureLinesAbort::Progress(this, 0.05, 0.95));
        }))
  {
    return 0;
  }
  this->Timings = features.timings;

  const auto nf = static_cast<int>(features.numberOfFeatures);
  const auto ne = static_cast<vtkIdType>(data.Edges.size());
  vtkNew<vtkDoubleArray> values;
  values->SetName("EdgeFeatures");
  values->SetNumberOfComponents(nf);
  values->SetNumberOfTuples(ne);
  std::copy(features.values.begin(), features.values.end(), values->GetPointer(0));
  for (int i = 0; i < nf; ++i)
  {
    values->SetComponentName(i, features.names[i].c_str());
  }
  output->GetCellData()->AddArray(values);

  const fl::TangentPlaneAngles& tpa = features.tangentPlaneAngles;
  vtkNew<vtkDoubleArray> angles;
  angles->SetName("TangentPlaneAngle");
  angles->SetNumberOfComponents(static_cast<int>(tpa.numberOfScales));
  angles->SetNumberOfTuples(ne);
  std::copy(tpa.degrees.begin(), tpa.degrees.end(), angles->GetPointer(0));
  for (std::size_t s = 0; s < tpa.numberOfScales; ++s)
  {
    angles->SetComponentName(static_cast<vtkIdType>(s),
      fl::scaleLabel(parameters.tangentPlane.reference, parameters.tangentPlane.scales[s]).c_str());
  }
  output->GetCellData()->AddArray(angles);
  output->GetCellData()->SetActiveScalars("DihedralAngle");
  // The same field data as vtkTangentPlaneAngle's, so that this output can
  // stand in for it; lengths in the input's unit, not in the frame the
  // features were computed in.
  const double referenceLength = data.Frame.toInputLength(features.referenceLength);
  vtkTangentPlaneAngle::WriteParameters(output, parameters.tangentPlane, referenceLength, true);

  vtkNew<vtkIntArray> version;
  version->SetName("EdgeFeaturesVersion");
  version->InsertNextValue(fl::EdgeFeatureVersion);
  output->GetFieldData()->AddArray(version);
  AddParameter(output, "EdgeFeaturesTangentPlaneScales", parameters.tangentPlane.scales);
  AddParameter(output, "EdgeFeaturesCurvatureScales", parameters.curvatureScales);
  std::vector<double> curvatureRadii = features.curvatureRadii;
  for (double& r : curvatureRadii)
  {
    r = data.Frame.toInputLength(r);
  }
  AddParameter(output, "EdgeFeaturesCurvatureRadii", curvatureRadii);
  AddParameter(output, "EdgeFeaturesScaleReference",
    std::string(fl::scaleReferenceName(parameters.tangentPlane.reference)));
  AddParameter(output, "EdgeFeaturesReferenceLength", referenceLength);
  AddParameter(output, "EdgeFeaturesAcceptanceAngle", parameters.tangentPlane.acceptanceAngle);
  AddParameter(output, "EdgeFeaturesTangentPlaneMinimumRadiusFactor",
    parameters.tangentPlane.minimumRadiusFactor);
  AddParameter(
    output, "EdgeFeaturesRetestRejected", parameters.tangentPlane.retestRejected ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesTangentPlaneSampleBudget",
    static_cast<double>(parameters.tangentPlane.sampleBudget));
  AddParameter(
    output, "EdgeFeaturesCurvatureMinimumRadiusFactor", parameters.curvature.minimumRadiusFactor);
  AddParameter(output, "EdgeFeaturesAbsoluteCurvatures",
    parameters.curvature.sign == fl::CurvatureSign::Absolute ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesSaliencyScaleFactor", parameters.saliency.scaleFactor);
  AddParameter(output, "EdgeFeaturesSaliencyCurvature",
    std::string(
      parameters.saliencyCurvature == fl::SaliencyCurvature::Mean ? "mean" : "max-absolute"));
  AddParameter(output, "EdgeFeaturesAngleEncoding",
    std::string(parameters.angles == fl::AngleEncoding::Degrees ? "degrees" : "cosine"));
  AddParameter(output, "EdgeFeaturesMeshContext", parameters.meshContext ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesParallelCrease", parameters.parallelCrease ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesScaleFreeCurvature", parameters.scaleFreeCurvature ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesCurvatureBallArea",
    std::string(parameters.curvature.area == fl::BallArea::Disc ? "disc" : "mesh"));
  this->UpdateProgress(1.0);
  return 1;
}
