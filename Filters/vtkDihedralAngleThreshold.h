// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDihedralAngleThreshold
 * @brief   Feature edges by thresholding the dihedral angle (the paper's "thres.").
 *
 * Input: a triangle mesh, or edge lines with `DihedralAngle`. Output: edge
 * lines with `FeatureScore` (the dihedral angle, degrees) and `FeatureEdge`
 * (1 where the angle is at least FeatureAngle; border and non-manifold edges
 * are always 1). The same edges as vtkFeatureEdges with feature, boundary
 * and non-manifold edges on.
 */
#ifndef vtkDihedralAngleThreshold_h
#define vtkDihedralAngleThreshold_h

#include "flThreshold.h"
#include "vtkEdgeLinesAlgorithm.h"

class FEATURELINESFILTERS_EXPORT vtkDihedralAngleThreshold : public vtkEdgeLinesAlgorithm
{
public:
  static vtkDihedralAngleThreshold* New();
  vtkTypeMacro(vtkDihedralAngleThreshold, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Smallest dihedral angle (degrees) of a feature edge. Default 30, as
  /// vtkFeatureEdges.
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

protected:
  vtkDihedralAngleThreshold() = default;
  ~vtkDihedralAngleThreshold() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureAngle = fl::DefaultFeatureAngleDegrees;

private:
  vtkDihedralAngleThreshold(const vtkDihedralAngleThreshold&) = delete;
  void operator=(const vtkDihedralAngleThreshold&) = delete;
};

#endif
