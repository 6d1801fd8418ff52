// SPDX-License-Identifier: BSD-3-Clause
// The CLI's input path for every mesh format (vtkFeatureLinesIO::ReadMesh:
// VTK's STL ASCII/binary, PLY, legacy VTK and VTP readers, this project's
// OBJ and OFF readers), then the conversion of what was read to a triangle
// mesh and its edge topology (the dihedral threshold filter, the first
// thing detect runs). Byte 0 picks the format; the rest is the file.
#include "flFuzzInput.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkFeatureLinesIO.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool initialized = []
  {
    fl::fuzz::silenceVtk();
    return true;
  }();
  (void)initialized;
  if (size == 0)
  {
    return 0;
  }
  static const char* const extensions[] = { "stl", "ply", "vtk", "vtp", "obj", "off" };
  const std::string path = fl::fuzz::writeInput(data + 1, size - 1, extensions[data[0] % 6]);
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh = vtkFeatureLinesIO::ReadMesh(path, error);
  if (!mesh)
  {
    if (error.empty())
    {
      std::abort();
    }
    return 0;
  }
  vtkNew<vtkDihedralAngleThreshold> threshold;
  threshold->SetInputData(mesh);
  threshold->Update();
  return 0;
}
