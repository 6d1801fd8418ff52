// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEdgeFeatureVector.h"

#include "vtkTangentPlaneAngle.h"

#include "flSvmModel.h"
#include "vtkFeatureLinesAbort.h"
#include "vtkFeatureLinesSetField.h"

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

// The enumerated settings are the values of fl's enums, in their order.
static_assert(
  vtkEdgeFeatureVector::SMALLEST_SIDE == static_cast<int>(fl::ScaleReference::SmallestSide) &&
  vtkEdgeFeatureVector::GYRATION_RADIUS == static_cast<int>(fl::ScaleReference::GyrationRadius));
static_assert(vtkEdgeFeatureVector::BALL_AREA_MESH == static_cast<int>(fl::BallArea::Mesh) &&
              vtkEdgeFeatureVector::BALL_AREA_DISC == static_cast<int>(fl::BallArea::Disc));
static_assert(
  vtkEdgeFeatureVector::FEATURES_PAPER == static_cast<int>(fl::EdgeFeatureSet::Paper) &&
  vtkEdgeFeatureVector::FEATURES_DEGREES == static_cast<int>(fl::EdgeFeatureSet::Degrees) &&
  vtkEdgeFeatureVector::FEATURES_INVARIANT == static_cast<int>(fl::EdgeFeatureSet::Invariant));
static_assert(vtkEdgeFeatureVector::SALIENCY_MAX_ABSOLUTE ==
                static_cast<int>(fl::SaliencyCurvature::MaxAbsolute) &&
              vtkEdgeFeatureVector::SALIENCY_MEAN == static_cast<int>(fl::SaliencyCurvature::Mean));
static_assert(vtkEdgeFeatureVector::ANGLES_COSINE == static_cast<int>(fl::AngleEncoding::Cosine) &&
              vtkEdgeFeatureVector::ANGLES_DEGREES == static_cast<int>(fl::AngleEncoding::Degrees));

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
  // Not the paper's features: the invariant set of the shipped model
  // (docs/features.md, "Invariant features").
  : Parameters(fl::edgeFeatureSetParameters(fl::EdgeFeatureSet::Invariant))
{
}

void vtkEdgeFeatureVector::SetFeatureSet(int set)
{
  if (set < FEATURES_PAPER || set > FEATURES_INVARIANT)
  {
    vtkErrorMacro(<< "FeatureSet " << set << " is not 0 (paper), 1 (degrees) or 2 (invariant)");
    return;
  }
  this->Parameters = fl::edgeFeatureSetParameters(static_cast<fl::EdgeFeatureSet>(set));
  this->Modified();
}

void vtkEdgeFeatureVector::AddTangentPlaneScale(double scale)
{
  this->Parameters.tangentPlane.scales.push_back(scale);
  this->Modified();
}

void vtkEdgeFeatureVector::RemoveAllTangentPlaneScales()
{
  this->SetTangentPlaneScales({});
}

void vtkEdgeFeatureVector::SetTangentPlaneScales(const std::vector<double>& scales)
{
  vtkFeatureLinesSetField(this, this->Parameters.tangentPlane.scales, scales);
}

void vtkEdgeFeatureVector::AddCurvatureScale(double scale)
{
  this->Parameters.curvatureScales.push_back(scale);
  this->Modified();
}

void vtkEdgeFeatureVector::RemoveAllCurvatureScales()
{
  this->SetCurvatureScales({});
}

void vtkEdgeFeatureVector::SetCurvatureScales(const std::vector<double>& scales)
{
  vtkFeatureLinesSetField(this, this->Parameters.curvatureScales, scales);
}

// The enumerated settings keep any int (their enums hold it): GetParameters
// says which is out of range when the filter runs.
void vtkEdgeFeatureVector::SetScaleReference(int reference)
{
  vtkFeatureLinesSetField(this, this->Parameters.tangentPlane.reference, reference);
}

void vtkEdgeFeatureVector::SetSaliencyCurvature(int curvature)
{
  vtkFeatureLinesSetField(this, this->Parameters.saliencyCurvature, curvature);
}

void vtkEdgeFeatureVector::SetAngleEncoding(int encoding)
{
  vtkFeatureLinesSetField(this, this->Parameters.angles, encoding);
}

void vtkEdgeFeatureVector::SetCurvatureBallArea(int area)
{
  vtkFeatureLinesSetField(this, this->Parameters.curvature.area,
    std::min(std::max(area, static_cast<int>(BALL_AREA_MESH)), static_cast<int>(BALL_AREA_DISC)));
}

void vtkEdgeFeatureVector::SetScaleFreeCurvature(vtkTypeBool scaleFree)
{
  vtkFeatureLinesSetField(this, this->Parameters.scaleFreeCurvature, scaleFree != 0);
}

void vtkEdgeFeatureVector::SetAcceptanceAngle(double angle)
{
  vtkFeatureLinesSetField(this, this->Parameters.tangentPlane.acceptanceAngle, angle);
}

void vtkEdgeFeatureVector::SetTangentPlaneMinimumRadiusFactor(double factor)
{
  vtkFeatureLinesSetField(this, this->Parameters.tangentPlane.minimumRadiusFactor, factor);
}

void vtkEdgeFeatureVector::SetRetestRejected(vtkTypeBool retest)
{
  vtkFeatureLinesSetField(this, this->Parameters.tangentPlane.retestRejected, retest != 0);
}

void vtkEdgeFeatureVector::SetTangentPlaneSampleBudget(int budget)
{
  vtkFeatureLinesSetField(this, this->Parameters.tangentPlane.sampleBudget, std::max(budget, 0));
}

void vtkEdgeFeatureVector::SetCurvatureMinimumRadiusFactor(double factor)
{
  vtkFeatureLinesSetField(this, this->Parameters.curvature.minimumRadiusFactor, factor);
}

void vtkEdgeFeatureVector::SetAbsoluteCurvatures(vtkTypeBool absolute)
{
  vtkFeatureLinesSetField(this, this->Parameters.curvature.sign,
    absolute ? fl::CurvatureSign::Absolute : fl::CurvatureSign::Signed);
}

void vtkEdgeFeatureVector::SetSaliencyScaleFactor(double factor)
{
  vtkFeatureLinesSetField(this, this->Parameters.saliency.scaleFactor, factor);
}

void vtkEdgeFeatureVector::SetMeshContext(vtkTypeBool context)
{
  vtkFeatureLinesSetField(this, this->Parameters.meshContext, context != 0);
}

void vtkEdgeFeatureVector::SetLocalContext(vtkTypeBool local)
{
  vtkFeatureLinesSetField(this, this->Parameters.localContext, local != 0);
}

void vtkEdgeFeatureVector::SetLocalContextQuantile(double quantile)
{
  vtkFeatureLinesSetField(this, this->Parameters.localContextQuantile, quantile);
}

void vtkEdgeFeatureVector::SetParallelCrease(vtkTypeBool parallel)
{
  vtkFeatureLinesSetField(this, this->Parameters.parallelCrease, parallel != 0);
}

void vtkEdgeFeatureVector::SetMeanNormalAngle(vtkTypeBool mean)
{
  vtkFeatureLinesSetField(this, this->Parameters.meanNormalAngle, mean != 0);
}

bool vtkEdgeFeatureVector::MatchModel(const char* modelFileName)
{
  fl::EdgeFeatureParameters matched;
  if (!fl::modelFeatureParameters(modelFileName ? modelFileName : "", matched))
  {
    return false;
  }
  this->Parameters = matched;
  this->Modified();
  return true;
}

void vtkEdgeFeatureVector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const fl::EdgeFeatureParameters& p = this->Parameters;
  printScales(os, indent, "TangentPlaneScales", p.tangentPlane.scales);
  printScales(os, indent, "CurvatureScales", p.curvatureScales);
  os << indent << "ScaleReference: " << this->GetScaleReference() << "\n";
  os << indent << "AcceptanceAngle: " << p.tangentPlane.acceptanceAngle << "\n";
  os << indent << "TangentPlaneMinimumRadiusFactor: " << p.tangentPlane.minimumRadiusFactor << "\n";
  os << indent << "RetestRejected: " << this->GetRetestRejected() << "\n";
  os << indent << "TangentPlaneSampleBudget: " << p.tangentPlane.sampleBudget << "\n";
  os << indent << "TangentPlaneRingThinning: " << p.tangentPlane.ringThinning << "\n";
  os << indent << "CurvatureMinimumRadiusFactor: " << p.curvature.minimumRadiusFactor << "\n";
  os << indent << "AbsoluteCurvatures: " << this->GetAbsoluteCurvatures() << "\n";
  os << indent << "SaliencyScaleFactor: " << p.saliency.scaleFactor << "\n";
  os << indent << "SaliencyCurvature: " << this->GetSaliencyCurvature() << "\n";
  os << indent << "AngleEncoding: " << this->GetAngleEncoding() << "\n";
  os << indent << "MeshContext: " << this->GetMeshContext() << "\n";
  os << indent << "LocalContext: " << this->GetLocalContext() << "\n";
  os << indent << "LocalContextQuantile: " << this->GetLocalContextQuantile() << "\n";
  os << indent << "ParallelCrease: " << this->GetParallelCrease() << "\n";
  os << indent << "MeanNormalAngle: " << this->GetMeanNormalAngle() << "\n";
  os << indent << "ScaleFreeCurvature: " << this->GetScaleFreeCurvature() << "\n";
  os << indent << "CurvatureBallArea: " << this->GetCurvatureBallArea() << "\n";
}

bool vtkEdgeFeatureVector::GetParameters(
  fl::EdgeFeatureParameters& parameters, std::string& error) const
{
  parameters = this->Parameters;
  const int reference = this->GetScaleReference();
  if (reference < SMALLEST_SIDE || reference > GYRATION_RADIUS)
  {
    error = "ScaleReference " + std::to_string(reference) +
            " is not 0 (smallest side), 1 (diagonal), 2 (mean edge length) or 3 (radius of "
            "gyration)";
    return false;
  }
  const int saliency = this->GetSaliencyCurvature();
  if (saliency != SALIENCY_MAX_ABSOLUTE && saliency != SALIENCY_MEAN)
  {
    error = "SaliencyCurvature " + std::to_string(saliency) +
            " is not 0 (max(|Kmin|, |Kmax|)) or 1 (mean curvature)";
    return false;
  }
  const int encoding = this->GetAngleEncoding();
  if (encoding != ANGLES_COSINE && encoding != ANGLES_DEGREES)
  {
    error = "AngleEncoding " + std::to_string(encoding) + " is not 0 (cosines) or 1 (degrees)";
    return false;
  }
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
  AddParameter(output, "EdgeFeaturesTangentPlaneRingThinning",
    static_cast<double>(parameters.tangentPlane.ringThinning));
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
  AddParameter(output, "EdgeFeaturesLocalContext",
    parameters.meshContext && parameters.localContext ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesLocalContextQuantile", parameters.localContextQuantile);
  AddParameter(output, "EdgeFeaturesParallelCrease", parameters.parallelCrease ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesMeanNormalAngle", parameters.meanNormalAngle ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesScaleFreeCurvature", parameters.scaleFreeCurvature ? 1.0 : 0.0);
  AddParameter(output, "EdgeFeaturesCurvatureBallArea",
    std::string(parameters.curvature.area == fl::BallArea::Disc ? "disc" : "mesh"));
  this->UpdateProgress(1.0);
  return 1;
}
