// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTangentPlaneAngle.h"

#include "flTangentPlaneAngle.h"
#include "vtkFeatureLinesAbort.h"
#include "vtkFeatureLinesSetField.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <exception>
#include <string>

vtkStandardNewMacro(vtkTangentPlaneAngle);

// The ScaleReference values are fl::ScaleReference's, in its order.
static_assert(
  vtkTangentPlaneAngle::SMALLEST_SIDE == static_cast<int>(fl::ScaleReference::SmallestSide) &&
  vtkTangentPlaneAngle::DIAGONAL == static_cast<int>(fl::ScaleReference::Diagonal) &&
  vtkTangentPlaneAngle::MEAN_EDGE_LENGTH == static_cast<int>(fl::ScaleReference::MeanEdgeLength) &&
  vtkTangentPlaneAngle::GYRATION_RADIUS == static_cast<int>(fl::ScaleReference::GyrationRadius));

namespace
{
/// Whether the enum holds one of the references (a setter stores any int).
bool isScaleReference(fl::ScaleReference reference)
{
  switch (reference)
  {
    case fl::ScaleReference::SmallestSide:
    case fl::ScaleReference::Diagonal:
    case fl::ScaleReference::MeanEdgeLength:
    case fl::ScaleReference::GyrationRadius:
      return true;
  }
  return false;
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

void vtkTangentPlaneAngle::AddScale(double scale)
{
  this->Parameters.scales.push_back(scale);
  this->Modified();
}

void vtkTangentPlaneAngle::RemoveAllScales()
{
  if (!this->Parameters.scales.empty())
  {
    this->Parameters.scales.clear();
    this->Modified();
  }
}

void vtkTangentPlaneAngle::SetNumberOfScales(int n)
{
  const auto size = static_cast<std::size_t>(std::max(n, 0));
  if (size != this->Parameters.scales.size())
  {
    this->Parameters.scales.resize(size, 0.0);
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
  vtkFeatureLinesSetField(this, this->Parameters.scales[i], scale);
}

double vtkTangentPlaneAngle::GetScale(int i) const
{
  return i >= 0 && i < this->GetNumberOfScales() ? this->Parameters.scales[i] : 0.0;
}

void vtkTangentPlaneAngle::SetScales(const std::vector<double>& scales)
{
  vtkFeatureLinesSetField(this, this->Parameters.scales, scales);
}

void vtkTangentPlaneAngle::SetScaleReference(int reference)
{
  // Any int is kept (the enum holds it): RequestData says when it is none
  // of the references, as for the other settings.
  vtkFeatureLinesSetField(this, this->Parameters.reference, reference);
}

void vtkTangentPlaneAngle::SetAcceptanceAngle(double angle)
{
  vtkFeatureLinesSetField(this, this->Parameters.acceptanceAngle, angle);
}

void vtkTangentPlaneAngle::SetMinimumRadiusFactor(double factor)
{
  vtkFeatureLinesSetField(this, this->Parameters.minimumRadiusFactor, factor);
}

void vtkTangentPlaneAngle::SetRetestRejected(vtkTypeBool retest)
{
  vtkFeatureLinesSetField(this, this->Parameters.retestRejected, retest != 0);
}

void vtkTangentPlaneAngle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scales:";
  for (double s : this->Parameters.scales)
  {
    os << " " << s;
  }
  os << "\n";
  os << indent << "ScaleReference: " << this->GetScaleReference() << "\n";
  os << indent << "AcceptanceAngle: " << this->Parameters.acceptanceAngle << "\n";
  os << indent << "MinimumRadiusFactor: " << this->Parameters.minimumRadiusFactor << "\n";
  os << indent << "RetestRejected: " << this->GetRetestRejected() << "\n";
}

int vtkTangentPlaneAngle::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);

  const fl::TangentPlaneAngleParameters& parameters = this->Parameters;
  if (!isScaleReference(parameters.reference))
  {
    vtkErrorMacro(<< "ScaleReference " << this->GetScaleReference()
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
