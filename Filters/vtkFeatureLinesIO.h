// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFeatureLinesIO
 * @brief   Reading meshes and writing results the way FeatureLines needs.
 *
 * Mesh formats by extension: .vtp, .vtk (legacy polydata), .stl, .ply, .obj
 * and .off. OBJ and OFF use this project's readers, which keep the file's
 * vertex order (point i is vertex i). Every .vtp is written with inline
 * binary data: this platform's ParaView cannot read appended data back.
 */
#ifndef vtkFeatureLinesIO_h
#define vtkFeatureLinesIO_h

#include "FeatureLinesFiltersModule.h"
#include "flMeshIO.h"

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

class FEATURELINESFILTERS_EXPORT vtkFeatureLinesIO : public vtkObject
{
public:
  static vtkFeatureLinesIO* New();
  vtkTypeMacro(vtkFeatureLinesIO, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Reads a mesh; nullptr and error set when the file is missing, of an
  /// unknown type or does not parse.
  static vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& error);

  /// Writes polydata by extension: .vtp (inline binary), .vtk (legacy
  /// binary), .off (polygons only), .ply, .stl.
  static bool WritePolyData(vtkPolyData* data, const std::string& path, std::string& error);

  /// Polygons of a soup as vtkPolyData (double points, file order).
  static vtkSmartPointer<vtkPolyData> ToPolyData(const fl::PolygonSoup& soup);

  /// Lower-case extension of path without the dot ("" when none).
  static std::string Extension(const std::string& path);

protected:
  vtkFeatureLinesIO() = default;
  ~vtkFeatureLinesIO() override = default;

private:
  vtkFeatureLinesIO(const vtkFeatureLinesIO&) = delete;
  void operator=(const vtkFeatureLinesIO&) = delete;
};

#endif
