// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDihedralAngleThreshold.h"

#include "flThreshold.h"

#include <vtkCellData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDihedralAngleThreshold);

void vtkDihedralAngleThreshold::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
}

int vtkDihedralAngleThreshold::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = nullptr;
  vtkPolyData* output = nullptr;
  GetPolyData(inputVector, outputVector, input, output);
  vtkEdgeLinesInput data;
  if (!this->PrepareOutput(input, output, false, data))
  {
    return 0;
  }
  this->UpdateProgress(0.5);
  const auto labels = fl::thresholdEdges(data.DihedralAngles, data.Edges.types, this->FeatureAngle);
  AddEdgeArray(output, "FeatureScore", data.DihedralAngles);
  AddEdgeArray(output, "FeatureEdge", labels);
  output->GetCellData()->SetActiveScalars("FeatureEdge");
  AddParameter(output, "Method", std::string("threshold"));
  AddParameter(output, "FeatureAngle", this->FeatureAngle);
  this->UpdateProgress(1.0);
  return 1;
}
