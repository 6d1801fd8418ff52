// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSVMTrainer
 * @brief   Trains the SVM edge classifier and writes its model file.
 *
 * Inputs (one port, repeatable: one connection per training mesh): edge
 * lines with the `EdgeFeatures` cell array (vtkEdgeFeatureVector), its
 * `EdgeFeaturesVersion` field data, and a `GroundTruth` cell array (0/1,
 * vtkEdgeGroundTruth). Every input must have the same feature names and
 * version.
 *
 * Runs fl::trainSvm (flSvmTraining.h, docs/svm.md): samples per mesh, grid
 * search of (C, gamma) by cross-validated ROC AUC, final model; writes the
 * model to OutputFileName. Each connection is one group for GroupFolds.
 *
 * Output: a vtkTable with one row per grid point: Log2C, Log2Gamma, C,
 * Gamma, AUC, SupportVectors (mean over folds), Seconds, Chosen (1 for the
 * model's point). Its field data holds CrossValidatedAUC, SupportVectors,
 * TrainingSamples, FinalSamples, SearchSeconds and FinalSeconds.
 */
#ifndef vtkSVMTrainer_h
#define vtkSVMTrainer_h

#include "FeatureLinesFiltersModule.h"

#include <vtkTableAlgorithm.h>

class FEATURELINESFILTERS_EXPORT vtkSVMTrainer : public vtkTableAlgorithm
{
public:
  static vtkSVMTrainer* New();
  vtkTypeMacro(vtkSVMTrainer, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Where the model is written (required).
  vtkSetStringMacro(OutputFileName);
  vtkGetStringMacro(OutputFileName);
  ///@}

  ///@{
  /// Cross-validation folds (default 5) and whether they are made of whole
  /// inputs rather than stratified random samples (default off).
  vtkSetClampMacro(Folds, int, 2, 100);
  vtkGetMacro(Folds, int);
  vtkSetMacro(GroupFolds, bool);
  vtkGetMacro(GroupFolds, bool);
  vtkBooleanMacro(GroupFolds, bool);
  ///@}

  ///@{
  /// Sample caps: per mesh (default 5000, the paper), grid search subsample
  /// (default 8000), final training subsample (default 20000); 0 = no cap.
  vtkSetMacro(SamplesPerMesh, int);
  vtkGetMacro(SamplesPerMesh, int);
  vtkSetMacro(SearchSamples, int);
  vtkGetMacro(SearchSamples, int);
  vtkSetMacro(TrainingSamples, int);
  vtkGetMacro(TrainingSamples, int);
  ///@}

  ///@{
  /// Share of each mesh's samples drawn from its creased edges (dihedral
  /// angle >= 10 degrees, either class; default 0: one draw over all
  /// edges). Needs the inputs' DihedralAngle cell array (docs/svm.md).
  vtkSetClampMacro(CreasedShare, double, 0.0, 1.0);
  vtkGetMacro(CreasedShare, double);
  ///@}

  ///@{
  /// Support vector budget of the final model (default 3000, 0 = none).
  vtkSetMacro(MaxSupportVectors, int);
  vtkGetMacro(MaxSupportVectors, int);
  ///@}

  ///@{
  /// Class weight of feature edges, normal edges weighing 1 (default 9).
  vtkSetMacro(FeatureWeight, double);
  vtkGetMacro(FeatureWeight, double);
  ///@}

  ///@{
  /// Grid axes {min, max, step} of log2 C (default -1 11 2) and log2 gamma
  /// (default -11 1 2).
  vtkSetVector3Macro(Log2CRange, double);
  vtkGetVector3Macro(Log2CRange, double);
  vtkSetVector3Macro(Log2GammaRange, double);
  vtkGetVector3Macro(Log2GammaRange, double);
  ///@}

  ///@{
  /// Points within this AUC of the best compete on model size (default 0.002).
  vtkSetMacro(AucTolerance, double);
  vtkGetMacro(AucTolerance, double);
  ///@}

  ///@{
  /// Shift the model's constant term to the bias of best F1 on the
  /// cross-validation decision values (default on; docs/svm.md, step 6).
  vtkSetMacro(CalibrateBias, bool);
  vtkGetMacro(CalibrateBias, bool);
  vtkBooleanMacro(CalibrateBias, bool);
  ///@}

  ///@{
  /// Seed of the random choices (default 1) and worker threads (0 = all).
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  vtkSetMacro(Threads, int);
  vtkGetMacro(Threads, int);
  ///@}

  ///@{
  /// Results of the last run.
  vtkGetMacro(CrossValidatedAUC, double);
  vtkGetMacro(CalibratedBias, double);
  vtkGetMacro(NumberOfSupportVectors, int);
  ///@}

protected:
  vtkSVMTrainer();
  ~vtkSVMTrainer() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* OutputFileName = nullptr;
  int Folds = 5;
  bool GroupFolds = false;
  int SamplesPerMesh = 5000;
  double CreasedShare = 0.0;
  int SearchSamples = 8000;
  int TrainingSamples = 20000;
  int MaxSupportVectors = 3000;
  double FeatureWeight = 9.0;
  double Log2CRange[3] = { -1.0, 11.0, 2.0 };
  double Log2GammaRange[3] = { -11.0, 1.0, 2.0 };
  double AucTolerance = 0.002;
  bool CalibrateBias = true;
  int Seed = 1;
  int Threads = 0;
  double CrossValidatedAUC = 0.0;
  double CalibratedBias = 0.0;
  int NumberOfSupportVectors = 0;

private:
  vtkSVMTrainer(const vtkSVMTrainer&) = delete;
  void operator=(const vtkSVMTrainer&) = delete;
};

#endif
