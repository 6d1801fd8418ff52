// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTangentPlaneAngle.h"

#include "flTangentPlaneAngle.h"
#include "vtkFeatureLinesAbort.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <exception>
#include <string>

vtkStandardNewMacro(vtkTangentPlaneAngle);

namespace
{
/// The filter's int reference as the estimator's enum; false when out of range.
bool toReference(int value, fl::ScaleReference& reference)
{
  switch (value)
  {
    case vtkTangentPlaneAngle::SMALLEST_SIDE:
      reference = fl::ScaleReference::SmallestSide;
      return true;
    case vtkTangentPlaneAngle::DIAGONAL:
      reference = fl::ScaleReference::Diagonal;
      return true;
    case vtkTangentPlaneAngle::MEAN_EDGE_LENGTH:
      reference = fl::ScaleReference::MeanEdgeLength;
      return true;
    case vtkTangentPlaneAngle::GYRATION_RADIUS:
      reference = fl::ScaleReference::GyrationRadius;
      return true;
    default:
      return false;
  }
}

/// The per-edge, per-scale angles as one multi-component cell array.
vtkSmartPointer<vtkDoubleArray> makeAngleArray(
  const fl::TangentPlaneAngles& angles, const fl::TangentPlaneAngleParameters& parameters)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("TangentPlaneAngle");
  const auto nScales = static_cast<int>(angles.numberOfScales);
  array->SetNumberOfComponents(nScales);
  array->SetNumberOfTuples(static_cast<vtkIdType>(angles.degrees.size() / angles.numberOfScales));
  std::copy(angles.degrees.begin(), angles.degrees.end(), array->GetPointer(0));
  for (int s = 0; s < nScales; ++s)
  {
    array->SetComponentName(s, fl::scaleLabel(parameters.reference, parameters.scales[s]).c_str());
  }
  return array;
}
} // namespace

vtkTangentPlaneAngle::vtkTangentPlaneAngle()
  : Scales(fl::TangentPlaneAngleParameters().scales)
{
}

void vtkTangentPlaneAngle::AddScale(double scale)
{
  this->Scales.push_back(scale);
  this->Modified();
}

void vtkTangentPlaneAngle::RemoveAllScales()
{
  if (!this->Scales.empty())
  {
    this->Scales.clear();
    this->Modified();
  }
}

void vtkTangentPlaneAngle::SetNumberOfScales(int n)
{
  const auto size = static_cast<std::size_t>(std::max(n, 0));
  if (size != this->Scales.size())
  {
    this->Scales.resize(size, 0.0);
    this->Modified();
  }
}

void vtkTangentPlaneAngle::SetScale(int i, double scale)
{
  if (i < 0 || i >= this->GetNumberOfScales())
  {
    vtkErrorMacro(<< "scale index " << i << " out of range [0, " << this->GetNumberOfScales()
                  << ")");
    return;
  }
  if (this->Scales[i] != scale)
  {
    this->Scales[i] = scale;
    this->Modified();
  }
}

double vtkTangentPlaneAngle::GetScale(int i) const
{
  return i >= 0 && i < this->GetNumberOfScales() ? this->Scales[i] : 0.0;
}

void vtkTangentPlaneAngle::SetScales(const std::vector<double>& scales)
{
  if (scales != this->Scales)
  {
    this->Scales = scales;
    this->Modified();
  }
}

void vtkTangentPlaneAngle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scales:";
  for (double s : this->Scales)
  {
    os << " " << s;
  }
  os << "\n";
  os << indent << "ScaleReference: " << this->ScaleReference << "\n";
  os << indent << "AcceptanceAngle: " << this->AcceptanceAngle << "\n";
  os << indent << "MinimumRadiusFactor: " << this->MinimumRadiusFactor << "\n";
  os << indent << "RetestRejected: " << this->RetestRejected << "\n";
}

int vtkTangentPlaneAngle::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);

  fl::TangentPlaneAngleParameters parameters;
  parameters.scales = this->Scales;
  parameters.acceptanceAngle = this->AcceptanceAngle;
  parameters.minimumRadiusFactor = this->MinimumRadiusFactor;
  parameters.retestRejected = this->RetestRejected != 0;
  if (!toReference(this->ScaleReference, parameters.reference))
  {
    vtkErrorMacro(<< "ScaleReference " << this->ScaleReference
                  << " is not 0 (smallest side), 1 (diagonal), 2 (mean edge length) or 3 "
                     "(radius of gyration)");
    return 0;
  }
  const std::string problem = fl::checkTangentPlaneAngleParameters(parameters);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "invalid parameters: " << problem);
    return 0;
  }

  vtkEdgeLinesInput data;
  if (!this->PrepareOutput(input, output, true, data))
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  if (vtkFeatureLinesAbort::Requested(this, output))
  {
    return 0;
  }
  const double referenceLength = this->ScaleReferenceLength(data, parameters.reference);
  fl::TangentPlaneAngles angles;
  if (!this->RunReportingErrors(output,
        [&]
        {
          angles = fl::estimateTangentPlaneAngles(data.Mesh, data.Edges, data.Geometry, parameters,
            vtkFeatureLinesAbort::Progress(this, 0.1, 1.0));
        }))
  {
    return 0;
  }
  this->CandidatesVisited = angles.candidatesVisited;

  output->GetCellData()->AddArray(makeAngleArray(angles, parameters));
  output->GetCellData()->SetActiveScalars("TangentPlaneAngle");
  // Lengths in the input's unit, not in the frame the angles were computed in.
  WriteParameters(output, parameters, data.Frame.toInputLength(referenceLength), false);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTangentPlaneAngle::WriteParameters(vtkPolyData* output,
  const fl::TangentPlaneAngleParameters& parameters, double referenceLength, bool withSampleBudget)
{
  AddParameter(output, "TangentPlaneAngleScales", parameters.scales);
  AddParameter(output, "TangentPlaneAngleRadii", fl::scaleRadii(parameters, referenceLength));
  AddParameter(output, "TangentPlaneAngleScaleReference",
    std::string(fl::scaleReferenceName(parameters.reference)));
  AddParameter(output, "TangentPlaneAngleReferenceLength", referenceLength);
  AddParameter(output, "TangentPlaneAngleAcceptanceAngle", parameters.acceptanceAngle);
  AddParameter(output, "TangentPlaneAngleMinimumRadiusFactor", parameters.minimumRadiusFactor);
  AddParameter(output, "TangentPlaneAngleRetestRejected", parameters.retestRejected ? 1.0 : 0.0);
  if (withSampleBudget)
  {
    AddParameter(
      output, "TangentPlaneAngleSampleBudget", static_cast<double>(parameters.sampleBudget));
  }
}
