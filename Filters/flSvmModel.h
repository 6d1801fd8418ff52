// SPDX-License-Identifier: BSD-3-Clause
// The SVM edge classifier: a two-class RBF C-SVC trained by libsvm, the
// [-1, 1] scaling of its features, the feature list it was trained on and
// how it was trained, in one text file (format in docs/svm.md). The model
// is defined in flSvmModel.cxx, its kernel sum in flSvmKernel, its file
// format in flSvmModelFile.cxx and the lookup of the shipped model in
// flDefaultModel.
#ifndef flSvmModel_h
#define flSvmModel_h

#include "FeatureLinesFiltersModule.h"
#include "flDefaultModel.h" // the default model lookup, declared with the model for its users
#include "flSvmKernel.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace fl
{

/// Per-feature linear map to [-1, 1] with the minimum and maximum seen in
/// training, as libsvm's svm-scale: x' = -1 + 2 (x - min) / (max - min), and
/// 0 for a feature that was constant in training. Values outside the
/// training range are extrapolated linearly (svm-scale does not clip).
struct FEATURELINESFILTERS_EXPORT FeatureScaling
{
  std::vector<double> minimum;
  std::vector<double> maximum;

  std::size_t size() const { return minimum.size(); }

  /// Range of every column of samples (row-major, featureCount columns).
  static FeatureScaling fromSamples(const std::vector<double>& samples, std::size_t featureCount);

  /// Scaled value of feature i.
  double apply(std::size_t i, double value) const
  {
    const double range = maximum[i] - minimum[i];
    return range > 0.0 ? -1.0 + 2.0 * (value - minimum[i]) / range : 0.0;
  }
};

/// How a model is trained (flSvmTraining.h); recorded in the model file.
struct FEATURELINESFILTERS_EXPORT SvmTrainingParameters
{
  /// Class weight of feature edges; normal edges weigh 1 (the paper: 9).
  double featureWeight = 9.0;
  /// Cross-validation folds of the grid search.
  int folds = 5;
  /// Folds made of whole meshes (their group) instead of stratified random
  /// samples: measures generalisation to unseen parts, not memorisation.
  bool groupFolds = false;
  /// At most this many samples per mesh, class ratio kept (the paper: 5000).
  std::size_t samplesPerMesh = 5000;
  /// Share of each mesh's samples drawn from its creased edges (dihedral
  /// angle >= creasedAngle, either class), the rest from the others; 0:
  /// one draw over all edges (the paper's). On a clean mesh the creased
  /// edges are a few % of it but hold the hard cases (a 35-degree crease
  /// against a 35-degree facet of a coarse cylinder); on a noisy one nearly
  /// every edge is creased and the flat ones are rare: a fixed share
  /// balances both. Needs the dihedral angles (fl::addMeshSamples); the
  /// calibration weights undo the resampling.
  double creasedShare = 0.0;
  /// Dihedral angle, degrees, from which an edge counts as creased.
  double creasedAngle = 10.0;
  /// Stratified subsample of the training set used by the grid search (0 = all).
  std::size_t searchSamples = 8000;
  /// Stratified subsample on which the final model is trained (0 = all).
  std::size_t trainingSamples = 20000;
  /// When the final model has more support vectors than this, it is
  /// retrained on fewer samples (0 = no limit); bounds prediction time.
  std::size_t maxSupportVectors = 3000;
  /// Seed of every random choice (subsampling, folds).
  std::uint32_t seed = 1;
  /// Grid of log2 C and log2 gamma: {min, max, step}.
  std::array<double, 3> log2C = { -1.0, 11.0, 2.0 };
  std::array<double, 3> log2Gamma = { -11.0, 1.0, 2.0 };
  /// Among grid points whose AUC is within this of the best, the one with
  /// the fewest support vectors wins (a smaller model predicts faster).
  double aucTolerance = 0.002;
  /// Shift the decision function by the bias that maximises F1 of d > 0 on
  /// the grid search's pooled held-out decision values (see
  /// SvmTrainingSummary::calibratedBias). The 9-to-1 class weight trades
  /// precision for recall; this puts d = 0 back at the best F1.
  bool calibrateBias = true;
  /// With calibrateBias, also calibrate by mesh context: when the features
  /// include this one (one value per mesh, the mesh-context feature), the
  /// held-out decision values are split into bins of its value and each bin
  /// gets its own best-F1 bias (SvmTrainingSummary::contextBiases). Empty:
  /// no context calibration. Not recorded in the file (the summary is).
  std::string contextFeature = "mesh_median_dihedral_deg";
  /// Worker threads of the grid search (0 = fl::parallelThreads()).
  int threads = 0;
  /// libsvm kernel cache per training run, MB (not recorded in the model).
  double cacheMegabytes = 200.0;
};

/// What training saw and chose; recorded in the model file.
struct FEATURELINESFILTERS_EXPORT SvmTrainingSummary
{
  double C = 0.0;
  double gamma = 0.0;
  double crossValidatedAuc = 0.0; ///< pooled CV decision values of the chosen (C, gamma)
  /// Added to libsvm's decision value (and included in the stored rho):
  /// the offset b maximising F1 of d + b > 0 on the held-out decision values
  /// of the chosen (C, gamma); 0 without calibration. Optional in the file
  /// (models written before it have 0).
  double calibratedBias = 0.0;
  /// Calibration by mesh context (docs/svm.md): when contextFeature names a
  /// feature of the model, d(e) also gets the bias interpolated at that
  /// feature's value, linear between contextKnots (strictly increasing) and
  /// constant beyond; contextBiases are relative to calibratedBias. Empty
  /// (optional in the file): no such term.
  std::string contextFeature;
  std::vector<double> contextKnots;
  std::vector<double> contextBiases;
  std::size_t meshes = 0;
  std::size_t samples = 0;         ///< training set, after per-mesh caps and duplicates
  std::size_t positiveSamples = 0; ///< feature edges among them
  std::size_t searchSamples = 0;   ///< grid search subsample
  std::size_t finalSamples = 0;    ///< samples the final model was trained on
};

class FEATURELINESFILTERS_EXPORT SvmModel
{
public:
  /// libsvm label of the feature class; normal edges are -1.
  static constexpr int FeatureLabel = 1;
  static constexpr int NormalLabel = -1;

  SvmModel() = default;
  /// Assembles a model; check isValid() (or validate) afterwards.
  SvmModel(std::vector<std::string> featureNames, int featureVersion, FeatureScaling scaling,
    SvmDecisionFunction function, SvmTrainingParameters parameters, SvmTrainingSummary summary);

  /// False with a message when the parts do not fit together (sizes, labels,
  /// non-finite numbers, names).
  bool validate(std::string& error) const;
  bool isValid() const;

  const std::vector<std::string>& featureNames() const { return FeatureNames; }
  int featureVersion() const { return FeatureVersion; }
  std::size_t featureCount() const { return FeatureNames.size(); }
  const FeatureScaling& scaling() const { return Scaling; }
  const SvmDecisionFunction& function() const { return Function; }
  const SvmTrainingParameters& parameters() const { return Parameters; }
  const SvmTrainingSummary& summary() const { return Summary; }
  std::size_t supportVectorCount() const { return Function.size(); }

  /// The context term of d(e) at a value of the context feature (0 without
  /// context calibration, or for a non-finite value).
  double contextBias(double value) const;

  /// False with a message naming the first difference when features with
  /// these names and this version are not the ones the model was trained on.
  bool checkFeatures(const std::vector<std::string>& names, int version, std::string& error) const;

  /// d(e) of one raw (unscaled) feature vector: signed distance-like value,
  /// positive = feature edge, whatever libsvm's label order. Non-finite
  /// features count as the middle of their training range (scaled 0).
  double decision(const double* features) const;

  /// d(e) of every row of features (row-major, rows x featureCount()), in
  /// parallel with fl::parallelFor; the same numbers for any thread count.
  /// nonFinite (optional) gets the number of non-finite feature values.
  /// progress (calling thread, between batches of rows) may throw
  /// fl::Cancelled to stop.
  std::vector<double> decisions(const std::vector<double>& features,
    std::size_t* nonFinite = nullptr, const std::function<void(double)>& progress = {}) const;
  /// The same on rows x featureCount() values read in place.
  std::vector<double> decisions(const double* features, std::size_t rows,
    std::size_t* nonFinite = nullptr, const std::function<void(double)>& progress = {}) const;

  /// The same, on the calling thread only (for callers that are already
  /// parallel, like the grid search).
  void decisionsSequential(
    const double* features, std::size_t rows, double* out, std::size_t* nonFinite = nullptr) const;

  /// Writes / reads the model file (docs/svm.md). Errors name the file and
  /// the line.
  bool save(const std::string& path, std::string& error) const;
  static bool load(const std::string& path, SvmModel& model, std::string& error);
  void write(std::ostream& out) const;
  static bool read(
    std::istream& in, const std::string& sourceName, SvmModel& model, std::string& error);

private:
  std::vector<std::string> FeatureNames;
  int FeatureVersion = 0;
  FeatureScaling Scaling;
  SvmDecisionFunction Function;
  SvmTrainingParameters Parameters;
  SvmTrainingSummary Summary;
  // +1 when labels[0] is the feature label, else -1.
  double Sign = 1.0;
  // Column of Summary.contextFeature, -1 when there is no context term.
  std::ptrdiff_t ContextIndex = -1;

  void prepare();
  bool validateContext(std::string& error) const;
};

struct EdgeFeatureParameters;

/// The feature parameters a model was trained with (fl::matchFeatureNames
/// on its feature names), for the model file modelPath or, when it is
/// empty, the shipped default model; false when the model cannot be read or
/// its features are none that a feature set gives.
FEATURELINESFILTERS_EXPORT bool modelFeatureParameters(
  const std::string& modelPath, EdgeFeatureParameters& parameters);

} // namespace fl

#endif
