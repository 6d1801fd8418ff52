// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDihedralHysteresis
 * @brief   Feature edges by hysteresis thresholding of the dihedral angle ("Hys.").
 *
 * Edges whose dihedral angle is at least HighAngle seed feature lines (so do
 * border and non-manifold edges); the lines grow through edges sharing a
 * vertex with a feature edge whose angle is at least LowAngle. Output:
 * `FeatureScore` (dihedral angle, degrees) and `FeatureEdge`.
 */
#ifndef vtkDihedralHysteresis_h
#define vtkDihedralHysteresis_h

#include "flThreshold.h"
#include "vtkEdgeLinesAlgorithm.h"

class FEATURELINESFILTERS_EXPORT vtkDihedralHysteresis : public vtkEdgeLinesAlgorithm
{
public:
  static vtkDihedralHysteresis* New();
  vtkTypeMacro(vtkDihedralHysteresis, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Seed threshold in degrees. Default 40.
  vtkSetMacro(HighAngle, double);
  vtkGetMacro(HighAngle, double);
  ///@}

  ///@{
  /// Growth threshold in degrees, at most HighAngle. Default 20.
  vtkSetMacro(LowAngle, double);
  vtkGetMacro(LowAngle, double);
  ///@}

protected:
  vtkDihedralHysteresis() = default;
  ~vtkDihedralHysteresis() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HighAngle = fl::DefaultHysteresisHighDegrees;
  double LowAngle = fl::DefaultHysteresisLowDegrees;

private:
  vtkDihedralHysteresis(const vtkDihedralHysteresis&) = delete;
  void operator=(const vtkDihedralHysteresis&) = delete;
};

#endif
