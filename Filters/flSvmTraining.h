// SPDX-License-Identifier: BSD-3-Clause
// Training of the SVM edge classifier as in the paper (section 4, NOTES
// "4. Learning"): samples drawn per mesh, RBF C-SVC by libsvm, (C, gamma) by
// grid search with k-fold cross-validation maximising the ROC AUC of the
// decision values. Procedure and defaults in docs/svm.md.
#ifndef flSvmTraining_h
#define flSvmTraining_h

#include "flSvmModel.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fl
{

/// The training samples, mesh after mesh.
struct FEATURELINESFILTERS_EXPORT SvmSampleSet
{
  std::size_t featureCount = 0;
  std::vector<double> features;     ///< row-major, samples x featureCount
  std::vector<std::uint8_t> labels; ///< 1 = feature edge, 0 = normal edge
  std::vector<std::int32_t> groups; ///< group of each sample's mesh (group folds)
  /// The share of its mesh's edges each sample stands for: (edges of its
  /// class) / (samples of its class) / (edges), so that the samples of a
  /// mesh weigh 1 in all and keep the mesh's class ratio, which duplicate
  /// removal and subsampling change. The bias calibrations weigh F1 with
  /// them; empty: every sample weighs 1.
  std::vector<double> weights;
  std::size_t meshes = 0;
  std::size_t edgesSeen = 0;         ///< edges offered by all meshes
  std::size_t nonFiniteRemoved = 0;  ///< edges with a NaN or infinite feature
  std::size_t duplicatesRemoved = 0; ///< same features and label in one mesh
  std::size_t subsampledAway = 0;    ///< beyond samplesPerMesh
  /// Samples of dihedral angle >= creasedAngle (counted when the dihedral
  /// angles are given).
  std::size_t creasedSamples = 0;

  std::size_t size() const { return labels.size(); }
  std::size_t positives() const;
};

/// Adds the edges of one mesh (features row-major, edges x featureCount;
/// labels 0/1): drops edges with a non-finite feature, removes duplicates
/// (same features and label), and keeps at most params.samplesPerMesh of them
/// chosen at random with the class ratio kept (seeded by params.seed and the
/// mesh's position in the set); with params.creasedShare > 0, that share of
/// them from the edges whose dihedralDegrees (one per edge) is at least
/// params.creasedAngle and the rest from the others (dihedralDegrees may be
/// given without, for set.creasedSamples). False with a message on
/// inconsistent sizes.
FEATURELINESFILTERS_EXPORT bool addMeshSamples(SvmSampleSet& set,
  const std::vector<double>& features, const std::vector<std::uint8_t>& labels, std::int32_t group,
  const SvmTrainingParameters& params, std::string& error,
  const std::vector<double>& dihedralDegrees = {});

/// The sample set of `featurelines train` and vtkSVMTrainer, built mesh
/// after mesh from what their edge lines carry: every mesh must have the
/// first one's features (names and version); its truth (one value per edge,
/// non-zero = feature edge) gives the labels; its dihedral angles (degrees,
/// one per edge) are needed when params.creasedShare > 0. The samples go
/// through addMeshSamples.
class FEATURELINESFILTERS_EXPORT SvmSampleAssembler
{
public:
  explicit SvmSampleAssembler(const SvmTrainingParameters& params)
    : Params(params)
  {
  }

  /// Why add refused a mesh; callers word it for their users.
  enum class Problem
  {
    None,
    OtherFeatures,    ///< names or version differ from the first mesh's
    NoDihedralAngles, ///< none given while params.creasedShare > 0
    Samples           ///< addMeshSamples failed: error says why
  };

  /// Adds one mesh's edges (features row-major, edges x names.size()) to
  /// the set as group.
  Problem add(const std::vector<double>& features, const std::vector<std::string>& names,
    int version, const std::vector<double>& truth, const std::vector<double>& dihedralDegrees,
    std::int32_t group, std::string& error);

  const SvmSampleSet& samples() const { return this->Set; }
  /// The features of the set (those of its first mesh).
  const std::vector<std::string>& featureNames() const { return this->Names; }
  int featureVersion() const { return this->Version; }
  /// Feature edges of all meshes added, before sampling.
  std::size_t positiveEdges() const { return this->PositiveEdges; }

private:
  SvmTrainingParameters Params;
  SvmSampleSet Set;
  std::vector<std::string> Names;
  int Version = 0;
  std::size_t PositiveEdges = 0;
};

/// One point of the grid search.
struct FEATURELINESFILTERS_EXPORT SvmGridPoint
{
  double log2C = 0.0;
  double log2Gamma = 0.0;
  double auc = 0.0;            ///< ROC AUC of the pooled cross-validation decision values
  double supportVectors = 0.0; ///< mean over the folds
  double seconds = 0.0;        ///< training and prediction time summed over the folds
};

struct FEATURELINESFILTERS_EXPORT SvmTrainingResult
{
  SvmModel model;
  std::vector<SvmGridPoint> grid;      ///< log2 C major, log2 gamma minor
  std::size_t chosen = 0;              ///< index in grid of the model's (C, gamma)
  std::size_t crossMeshDuplicates = 0; ///< duplicates found between meshes (removed)
  int finalAttempts = 0;               ///< final trainings (more than 1 when the SV cap bit)
  double searchSeconds = 0.0;          ///< wall time of the grid search
  double finalSeconds = 0.0;           ///< wall time of the final training(s)
};

/// fraction in [0, 1] and what is being done; always called on the thread
/// that called trainSvm.
using SvmProgress = std::function<void(double fraction, const std::string& stage)>;

/// The values of one grid axis {min, max, step}: min, min + step, ... <= max.
FEATURELINESFILTERS_EXPORT std::vector<double> gridValues(const std::array<double, 3>& axis);

/// The bias b maximising F1 of d + b > 0 over decision values with labels
/// 0/1 (training uses the held-out values of its grid search): labelling
/// the k highest values feature gives F1 = 2 TP_k / (k + P); b is minus the
/// midpoint between the k-th and the next lower value (the lowest value - 1
/// below the last), the smallest |b| among equal F1, clamped to [-3, 3] so
/// that a few outliers cannot move the whole model. 0 without both classes.
/// weights (empty: 1 each) count each value that many times in TP, k and P.
FEATURELINESFILTERS_EXPORT double bestF1Bias(const std::vector<double>& decisions,
  const std::vector<std::uint8_t>& labels, const std::vector<double>& weights = {});

/// Calibration of the bias by mesh context (not in the paper; docs/svm.md):
/// one bias per bin of context values.
struct FEATURELINESFILTERS_EXPORT ContextCalibration
{
  std::vector<double> knots;  ///< mean context value of each bin, increasing
  std::vector<double> biases; ///< bestF1Bias of the bin minus the global bias
};

/// Sorts the samples by context value and cuts them into consecutive bins
/// of at least minimumPositives feature samples (the last bin takes the
/// rest), never between equal context values (a mesh stays in one bin);
/// each bin gets bestF1Bias of its decision values (with their weights)
/// minus globalBias.
/// Empty (no context term) when fewer than two bins can be made.
FEATURELINESFILTERS_EXPORT ContextCalibration calibrateByContext(
  const std::vector<double>& decisions, const std::vector<std::uint8_t>& labels,
  const std::vector<double>& contexts, double globalBias, std::size_t minimumPositives,
  const std::vector<double>& weights = {});

/// Trains the classifier on set, whose columns are the features named
/// featureNames (version featureVersion):
/// 1. duplicates between meshes removed; scaling = per-feature min/max;
/// 2. grid search over params.log2C x params.log2Gamma on a stratified
///    subsample of params.searchSamples: params.folds-fold cross-validation
///    (stratified random folds, or whole groups with params.groupFolds),
///    AUC of the pooled held-out decision values; folds and grid points run
///    on params.threads worker threads;
/// 3. the chosen point: the fewest support vectors among those within
///    params.aucTolerance of the best AUC;
/// 4. the final model trained with it on a stratified subsample of
///    params.trainingSamples, retrained on fewer samples while it has more
///    than params.maxSupportVectors support vectors (at most 4 times);
/// 5. with params.calibrateBias, the decision function shifted by
///    bestF1Bias of the chosen point's held-out decision values, and, when
///    params.contextFeature is one of the features, a context term from
///    calibrateByContext on the same values (bins of at least a sixth of
///    the positives and 100 of them).
/// Deterministic for a given set and parameters. False with a message when
/// the set cannot be trained on (one class only, fewer samples than folds...).
FEATURELINESFILTERS_EXPORT bool trainSvm(const SvmSampleSet& set,
  const std::vector<std::string>& featureNames, int featureVersion,
  const SvmTrainingParameters& params, SvmTrainingResult& result, std::string& error,
  const SvmProgress& progress = SvmProgress());

} // namespace fl

#endif
