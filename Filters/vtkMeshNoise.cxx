// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshNoise.h"

#include "flNoise.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkMeshNoise);

void vtkMeshNoise::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Normalize: " << this->Normalize << "\n";
}

int vtkMeshNoise::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (input == nullptr || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "the input mesh is empty");
    return 0;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<fl::Vec3> points(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, points[i].data());
  }
  fl::NoiseParameters parameters;
  parameters.sigmaPercent = this->Sigma;
  parameters.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  parameters.normalize = this->Normalize;
  this->UpdateProgress(0.2);
  const std::vector<fl::Vec3> noisy = fl::addGaussianNoise(points, parameters);
  this->UpdateProgress(0.8);

  output->ShallowCopy(input);
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  outPoints->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    outPoints->SetPoint(i, noisy[i].data());
  }
  output->SetPoints(outPoints);
  // Normals of the clean mesh would be wrong on the noisy one.
  output->GetPointData()->SetNormals(nullptr);
  output->GetCellData()->SetNormals(nullptr);
  vtkNew<vtkDoubleArray> sigma;
  sigma->SetName("NoiseSigmaPercent");
  sigma->InsertNextValue(this->Sigma);
  output->GetFieldData()->AddArray(sigma);
  vtkNew<vtkDoubleArray> seed;
  seed->SetName("NoiseSeed");
  seed->InsertNextValue(this->Seed);
  output->GetFieldData()->AddArray(seed);
  this->UpdateProgress(1.0);
  return 1;
}
