// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEdgeClassificationROC
 * @brief   ROC curve and AUC of an edge score against the ground truth.
 *
 * Input: edge lines with a score array (default `FeatureScore`, higher =
 * more likely a feature) and `GroundTruth`. Output: a vtkTable with columns
 * `FPR`, `TPR` and `Threshold` (one row per distinct score; ParaView shows it
 * in a line chart view), and in its field data: `AUC`, `PartialAUC` (the area
 * over FPR in [0, MaxFPR] divided by MaxFPR, so 1 is perfect), `MaxFPR`,
 * `BestF1` with `BestF1Threshold`, `Positives`, `Negatives`, and when the
 * input has `FeatureEdge`: `Precision`, `Recall`, `F1` of that labelling.
 */
#ifndef vtkEdgeClassificationROC_h
#define vtkEdgeClassificationROC_h

#include "FeatureLinesFiltersModule.h"

#include <vtkTableAlgorithm.h>

#include <vector>

class vtkTable;

class FEATURELINESFILTERS_EXPORT vtkEdgeClassificationROC : public vtkTableAlgorithm
{
public:
  static vtkEdgeClassificationROC* New();
  vtkTypeMacro(vtkEdgeClassificationROC, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Cell array holding the score. Default `FeatureScore`.
  vtkSetStringMacro(ScoreArrayName);
  vtkGetStringMacro(ScoreArrayName);
  ///@}

  ///@{
  /// Upper end of the FPR interval of the partial AUC. Default 0.01.
  vtkSetClampMacro(MaxFPR, double, 1e-9, 1.0);
  vtkGetMacro(MaxFPR, double);
  ///@}

  /// Table helpers shared by the ROC filters: a double column, and a
  /// one-value double array in the table's field data.
  static void AddColumn(vtkTable* table, const char* name, const std::vector<double>& values);
  static void AddValue(vtkTable* table, const char* name, double value);

protected:
  vtkEdgeClassificationROC();
  ~vtkEdgeClassificationROC() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* ScoreArrayName = nullptr;
  double MaxFPR = 0.01;

private:
  vtkEdgeClassificationROC(const vtkEdgeClassificationROC&) = delete;
  void operator=(const vtkEdgeClassificationROC&) = delete;
};

#endif
