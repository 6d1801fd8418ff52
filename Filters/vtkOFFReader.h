// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOFFReader
 * @brief   Reads Object File Format (.off) meshes, keeping the file's vertex order.
 *
 * Point i of the output is vertex i of the file; every face becomes a
 * polygon. OFF, COFF, NOFF and CNOFF headers are accepted (colours and
 * normals are ignored). A file that does not parse is an error that names
 * the line.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "FeatureLinesFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class FEATURELINESFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// 1 when the file starts like an OFF file (for ParaView's reader factory).
  static int CanReadFile(const char* fileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
