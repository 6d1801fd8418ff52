// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEdgeGroundTruth.h"

#include "flGroundTruth.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkEdgeGroundTruth);

vtkEdgeGroundTruth::~vtkEdgeGroundTruth()
{
  this->SetFileName(nullptr);
}

void vtkEdgeGroundTruth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

int vtkEdgeGroundTruth::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->FileName == nullptr || this->FileName[0] == '\0')
  {
    vtkErrorMacro(<< "no ground-truth file given");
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
  std::vector<std::uint8_t> labels;
  std::string error;
  if (!fl::readGroundTruth(this->FileName, data.Edges, labels, error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  AddEdgeArray(output, "GroundTruth", labels);
  AddParameter(output, "GroundTruthFile", std::string(this->FileName));
  this->UpdateProgress(1.0);
  return 1;
}
