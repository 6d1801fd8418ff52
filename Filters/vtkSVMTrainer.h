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
#include "flSvmModel.h"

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
  /// inputs rather than stratified random samples (default off). Folds are
  /// clamped to [2, 100].
  void SetFolds(int folds);
  int GetFolds() const { return this->Parameters.folds; }
  void SetGroupFolds(bool groups);
  bool GetGroupFolds() const { return this->Parameters.groupFolds; }
  void GroupFoldsOn() { this->SetGroupFolds(true); }
  void GroupFoldsOff() { this->SetGroupFolds(false); }
  ///@}

  ///@{
  /// Sample caps: per mesh (default 5000, the paper), grid search subsample
  /// (default 8000), final training subsample (default 20000); 0 = no cap.
  /// A negative value is refused with an error, the setting kept.
  void SetSamplesPerMesh(int samples);
  int GetSamplesPerMesh() const { return static_cast<int>(this->Parameters.samplesPerMesh); }
  void SetSearchSamples(int samples);
  int GetSearchSamples() const { return static_cast<int>(this->Parameters.searchSamples); }
  void SetTrainingSamples(int samples);
  int GetTrainingSamples() const { return static_cast<int>(this->Parameters.trainingSamples); }
  ///@}

  ///@{
  /// Share of each mesh's samples drawn from its creased edges (dihedral
  /// angle >= 10 degrees, either class; default 0: one draw over all
  /// edges). Needs the inputs' DihedralAngle cell array (docs/svm.md).
  void SetCreasedShare(double share);
  double GetCreasedShare() const { return this->Parameters.creasedShare; }
  ///@}

  ///@{
  /// Support vector budget of the final model (default 3000, 0 = none); a
  /// negative value is refused.
  void SetMaxSupportVectors(int budget);
  int GetMaxSupportVectors() const { return static_cast<int>(this->Parameters.maxSupportVectors); }
  ///@}

  ///@{
  /// Class weight of feature edges, normal edges weighing 1 (default 9).
  void SetFeatureWeight(double weight);
  double GetFeatureWeight() const { return this->Parameters.featureWeight; }
  ///@}

  ///@{
  /// Grid axes {min, max, step} of log2 C (default -1 11 2) and log2 gamma
  /// (default -11 1 2).
  void SetLog2CRange(double min, double max, double step);
  void SetLog2CRange(const double range[3]) { this->SetLog2CRange(range[0], range[1], range[2]); }
  const double* GetLog2CRange() const VTK_SIZEHINT(3) { return this->Parameters.log2C.data(); }
  void SetLog2GammaRange(double min, double max, double step);
  void SetLog2GammaRange(const double range[3])
  {
    this->SetLog2GammaRange(range[0], range[1], range[2]);
  }
  const double* GetLog2GammaRange() const VTK_SIZEHINT(3)
  {
    return this->Parameters.log2Gamma.data();
  }
  ///@}

  ///@{
  /// Points within this AUC of the best compete on model size (default 0.002).
  void SetAucTolerance(double tolerance);
  double GetAucTolerance() const { return this->Parameters.aucTolerance; }
  ///@}

  ///@{
  /// Shift the model's constant term to the bias of best F1 on the
  /// cross-validation decision values (default on; docs/svm.md, step 6).
  void SetCalibrateBias(bool calibrate);
  bool GetCalibrateBias() const { return this->Parameters.calibrateBias; }
  void CalibrateBiasOn() { this->SetCalibrateBias(true); }
  void CalibrateBiasOff() { this->SetCalibrateBias(false); }
  ///@}

  ///@{
  /// Seed of the random choices (default 1; a negative one is refused) and
  /// worker threads (0 = all).
  void SetSeed(int seed);
  int GetSeed() const { return static_cast<int>(this->Parameters.seed); }
  void SetThreads(int threads);
  int GetThreads() const { return this->Parameters.threads; }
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
  /// The one home of every training setting: the setters write its fields;
  /// the defaults are fl's.
  fl::SvmTrainingParameters Parameters;
  double CrossValidatedAUC = 0.0;
  double CalibratedBias = 0.0;
  int NumberOfSupportVectors = 0;

private:
  /// field = value for a count >= 0; false after vtkErrorMacro otherwise.
  bool SetCount(std::size_t& field, int value, const char* name);

  vtkSVMTrainer(const vtkSVMTrainer&) = delete;
  void operator=(const vtkSVMTrainer&) = delete;
};

#endif
