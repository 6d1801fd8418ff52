// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDihedralHysteresis.h"

#include "flThreshold.h"

#include <vtkCellData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDihedralHysteresis);

void vtkDihedralHysteresis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HighAngle: " << this->HighAngle << "\n";
  os << indent << "LowAngle: " << this->LowAngle << "\n";
}

int vtkDihedralHysteresis::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const std::string invalid = fl::checkHysteresis(this->HighAngle, this->LowAngle);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< invalid);
    return 0;
  }
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);
  vtkEdgeLinesInput data;
  if (!this->PrepareOutput(input, output, false, data))
  {
    return 0;
  }
  this->UpdateProgress(0.5);
  const auto labels =
    fl::hysteresisEdges(data.Edges, data.DihedralAngles, this->HighAngle, this->LowAngle);
  AddEdgeArray(output, "FeatureScore", data.DihedralAngles);
  AddEdgeArray(output, "FeatureEdge", labels);
  output->GetCellData()->SetActiveScalars("FeatureEdge");
  AddParameter(output, "Method", std::string("hysteresis"));
  AddParameter(output, "HighAngle", this->HighAngle);
  AddParameter(output, "LowAngle", this->LowAngle);
  this->UpdateProgress(1.0);
  return 1;
}
