// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGraphCutSweepROC
 * @brief   ROC curve of a graph-cut labelling traced as in the paper.
 *
 * The graph-cut methods give labels, not a score, so their ROC curve is
 * traced by sweeping the data term's free parameter and re-solving the cut
 * at each value (paper section 6.3): the SVM bias over [-2, 1] for the SVM
 * term, theta_true over [0, pi] for the dihedral term, NumberOfValues
 * values each (200 by default, as in the paper). Each value gives one
 * operating point (FPR, TPR) of its labels against `GroundTruth`; the curve
 * is fl::rocFromOperatingPoints of them (sorted, (0, 0) and (1, 1) added,
 * the best TPR reached at or below each FPR kept).
 *
 * Input: the edge lines written by the Graph Cut Edge Labeler (or Feature
 * Lines with a graph-cut method) with `GroundTruth` added (Edge Ground
 * Truth). The energy is the one that produced them: data term, mu, beta,
 * lambda, sigma, ordered pairs and fixed border edges are read from the
 * input's field data, the dihedral angles from `DihedralAngle`, the SVM
 * decision values from `SVMDecision`, the turning angles from the points.
 * Only the flow network's terminal capacities change from one value to the
 * next (fl::GraphCutSolver sweeps). The sweep is fl::sweepGraphCutRoc
 * (flGraphCutSweep.h); this filter reads its input and writes the table.
 * It can be aborted between two values (CheckAbort): it then returns 0 with
 * an empty table.
 *
 * Output: a vtkTable with `FPR`, `TPR` and `Threshold` (the swept value at
 * that point: the bias, or theta_true in degrees; +inf and -inf for
 * the added endpoints (0, 0) and (1, 1)), and in its field data: `AUC`, `PartialAUC` (the area over FPR
 * in [0, MaxFPR] divided by MaxFPR), `MaxFPR`, `Positives`, `Negatives`,
 * `SweepParameter` ("Bias" or "ThetaTrue"), `SweepFirst`, `SweepLast`,
 * `SweepValues`, `BestF1` with `BestF1Threshold` (the best F1 over the swept
 * values and its value), `SweepSeconds`, and, when the input has
 * `FeatureEdge`, `Precision`, `Recall`, `F1`, `DefaultFPR`, `DefaultTPR` of
 * that labelling (the method's default operating point).
 */
#ifndef vtkGraphCutSweepROC_h
#define vtkGraphCutSweepROC_h

#include "FeatureLinesFiltersModule.h"

#include <vtkTableAlgorithm.h>

class FEATURELINESFILTERS_EXPORT vtkGraphCutSweepROC : public vtkTableAlgorithm
{
public:
  static vtkGraphCutSweepROC* New();
  vtkTypeMacro(vtkGraphCutSweepROC, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Values of the swept parameter, evenly spaced over the paper's range
  /// (both ends included). Default 200, at least 2.
  vtkSetClampMacro(NumberOfValues, int, 2, 100000);
  vtkGetMacro(NumberOfValues, int);
  ///@}

  ///@{
  /// Extend the SVM bias sweep past the paper's [-2, 1] (default off). The
  /// paper's range only reaches edges with decision values in (-1, 2]: on a
  /// clean mesh whose shallow creases have d < -1 its curve stops short of
  /// TPR 1 and the rest of the area is a straight line to (1, 1). With
  /// this on, NumberOfValues / 2 more biases are added, spread over the
  /// quantiles of the decision values below -1 (bias -d + 1e-9 labels the
  /// edge at d and those above it) and above 2, so that the curve reaches
  /// every edge. The field data then also has `PaperAUC` and
  /// `PaperPartialAUC`, the areas of the paper's points alone. No effect on
  /// the dihedral term, whose theta_true range [0, pi] is already complete.
  vtkSetMacro(ExtendBiasSweep, vtkTypeBool);
  vtkGetMacro(ExtendBiasSweep, vtkTypeBool);
  vtkBooleanMacro(ExtendBiasSweep, vtkTypeBool);
  ///@}

  ///@{
  /// Upper end of the FPR interval of the partial AUC. Default 0.01.
  vtkSetClampMacro(MaxFPR, double, 1e-9, 1.0);
  vtkGetMacro(MaxFPR, double);
  ///@}

protected:
  vtkGraphCutSweepROC() = default;
  ~vtkGraphCutSweepROC() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfValues = 200;
  double MaxFPR = 0.01;
  vtkTypeBool ExtendBiasSweep = 0;

private:
  vtkGraphCutSweepROC(const vtkGraphCutSweepROC&) = delete;
  void operator=(const vtkGraphCutSweepROC&) = delete;
};

#endif
