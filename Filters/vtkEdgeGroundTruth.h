// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEdgeGroundTruth
 * @brief   Adds the `GroundTruth` array (0/1 per edge) read from a NAME.edges file.
 *
 * Input: a triangle mesh or edge lines. Output: edge lines with `GroundTruth`.
 * Every pair in the file must be an edge of the mesh (otherwise the file
 * belongs to another mesh, and that is an error).
 */
#ifndef vtkEdgeGroundTruth_h
#define vtkEdgeGroundTruth_h

#include "vtkEdgeLinesAlgorithm.h"

class FEATURELINESFILTERS_EXPORT vtkEdgeGroundTruth : public vtkEdgeLinesAlgorithm
{
public:
  static vtkEdgeGroundTruth* New();
  vtkTypeMacro(vtkEdgeGroundTruth, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The .edges file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  vtkEdgeGroundTruth() = default;
  ~vtkEdgeGroundTruth() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkEdgeGroundTruth(const vtkEdgeGroundTruth&) = delete;
  void operator=(const vtkEdgeGroundTruth&) = delete;
};

#endif
