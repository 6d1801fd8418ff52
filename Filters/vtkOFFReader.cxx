// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOFFReader.h"

#include "flMeshIO.h"
#include "vtkFeatureLinesIO.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <fstream>

vtkStandardNewMacro(vtkOFFReader);

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader()
{
  this->SetFileName(nullptr);
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

int vtkOFFReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  std::string word;
  return (in >> word) && word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0;
}

int vtkOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (this->FileName == nullptr || this->FileName[0] == '\0')
  {
    vtkErrorMacro(<< "no file name given");
    return 0;
  }
  fl::PolygonSoup soup;
  std::string error;
  if (!fl::readOFF(this->FileName, soup, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->UpdateProgress(0.7);
  output->ShallowCopy(vtkFeatureLinesIO::ToPolyData(soup));
  this->UpdateProgress(1.0);
  return 1;
}
