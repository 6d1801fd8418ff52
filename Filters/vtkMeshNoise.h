// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshNoise
 * @brief   The paper's noise protocol: optional normalisation, Gaussian vertex noise.
 *
 * Output: the input with the same cells and arrays, its points moved by
 * independent Gaussian noise on each coordinate with standard deviation
 * Sigma % of the largest bounding-box side (after normalisation when
 * Normalize is on: largest side 1, box centred at the origin). Seeded: the
 * same seed gives the same points on every platform.
 */
#ifndef vtkMeshNoise_h
#define vtkMeshNoise_h

#include "FeatureLinesFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class FEATURELINESFILTERS_EXPORT vtkMeshNoise : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshNoise* New();
  vtkTypeMacro(vtkMeshNoise, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Standard deviation in % of the largest bounding-box side. Default 0.5,
  /// the paper's setting.
  vtkSetClampMacro(Sigma, double, 0.0, 100.0);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /// Random seed. Default 1.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Scale to a largest side of 1 (centred at the origin) before adding
  /// noise, as the paper does. Default off.
  vtkSetMacro(Normalize, bool);
  vtkGetMacro(Normalize, bool);
  vtkBooleanMacro(Normalize, bool);
  ///@}

protected:
  vtkMeshNoise() = default;
  ~vtkMeshNoise() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Sigma = 0.5;
  int Seed = 1;
  bool Normalize = false;

private:
  vtkMeshNoise(const vtkMeshNoise&) = delete;
  void operator=(const vtkMeshNoise&) = delete;
};

#endif
