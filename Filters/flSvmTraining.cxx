// SPDX-License-Identifier: BSD-3-Clause
#include "flSvmTraining.h"

#include "flParallel.h"
#include "flROC.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

namespace fl
{

std::size_t SvmSampleSet::positives() const
{
  return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), 1));
}

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Independent random streams, so that changing one choice (say the number
// of meshes) does not shift the random numbers of another.
enum Stream : std::uint32_t
{
  MeshSubsample = 1,
  SearchSubsample = 2,
  Folds = 3,
  FinalSubsample = 4
};

/// mt19937 (whose output the standard fixes) seeded from (seed, stream,
/// index) through splitmix64, with unbiased integers below n.
class Random
{
public:
  Random(std::uint32_t seed, std::uint32_t stream, std::uint64_t index)
  {
    std::uint64_t z = (std::uint64_t(seed) << 32 | stream) ^ (index * 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    this->Engine.seed(static_cast<std::uint32_t>(z ^ (z >> 32)));
  }

  std::size_t below(std::size_t n)
  {
    const std::uint64_t range = std::uint64_t(1) << 32;
    const std::uint64_t limit = range - range % n;
    std::uint64_t r = 0;
    do
    {
      r = this->Engine();
    } while (r >= limit);
    return static_cast<std::size_t>(r % n);
  }

private:
  std::mt19937 Engine;
};

/// k of the items chosen at random, in their original order.
std::vector<std::size_t> chooseSubset(std::vector<std::size_t> items, std::size_t k, Random& random)
{
  if (k >= items.size())
  {
    return items;
  }
  for (std::size_t i = 0; i < k; ++i) // partial Fisher-Yates
  {
    std::swap(items[i], items[i + random.below(items.size() - i)]);
  }
  items.resize(k);
  std::sort(items.begin(), items.end());
  return items;
}

/// At most k of the items with the ratio of labels kept (each class keeps
/// at least one item when it had one and k >= 2), in their original order.
std::vector<std::size_t> stratifiedSubset(const std::vector<std::size_t>& items,
  const std::vector<std::uint8_t>& labels, std::size_t k, Random& random)
{
  if (k == 0 || k >= items.size())
  {
    return items;
  }
  std::vector<std::size_t> positive, negative;
  for (std::size_t i : items)
  {
    (labels[i] ? positive : negative).push_back(i);
  }
  auto keepPositive =
    static_cast<std::size_t>(std::llround(static_cast<double>(k) * positive.size() / items.size()));
  if (k >= 2)
  {
    keepPositive = std::max<std::size_t>(keepPositive, positive.empty() ? 0 : 1);
    keepPositive = std::min(keepPositive, k - (negative.empty() ? 0 : 1));
  }
  keepPositive = std::min(keepPositive, positive.size());
  std::vector<std::size_t> chosen = chooseSubset(positive, keepPositive, random);
  const std::vector<std::size_t> chosenNegative =
    chooseSubset(negative, std::min(k - keepPositive, negative.size()), random);
  chosen.insert(chosen.end(), chosenNegative.begin(), chosenNegative.end());
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

/// Whether edge e counts as creased for the sampling by crease (false
/// without dihedral angles).
bool isCreased(
  const std::vector<double>& dihedralDegrees, std::size_t e, const SvmTrainingParameters& params)
{
  return !dihedralDegrees.empty() && dihedralDegrees[e] >= params.creasedAngle;
}

/// At most params.samplesPerMesh of the items: a share params.creasedShare
/// of them from the creased items (dihedral angle >= params.creasedAngle),
/// the rest from the others, each part with its ratio of labels kept; a
/// part with too few items leaves its surplus to the other.
std::vector<std::size_t> creasedSubset(const std::vector<std::size_t>& items,
  const std::vector<std::uint8_t>& labels, const std::vector<double>& dihedralDegrees,
  const SvmTrainingParameters& params, Random& random)
{
  const std::size_t k = params.samplesPerMesh;
  if (k == 0 || k >= items.size())
  {
    return items;
  }
  std::vector<std::size_t> creased, flat;
  for (std::size_t i : items)
  {
    (isCreased(dihedralDegrees, i, params) ? creased : flat).push_back(i);
  }
  const double share = std::min(1.0, params.creasedShare);
  std::size_t keepCreased =
    std::min(creased.size(), static_cast<std::size_t>(std::llround(share * k)));
  const std::size_t keepFlat = std::min(flat.size(), k - keepCreased);
  keepCreased = std::min(creased.size(), k - keepFlat);
  std::vector<std::size_t> chosen = stratifiedSubset(creased, labels, keepCreased, random);
  const std::vector<std::size_t> chosenFlat = stratifiedSubset(flat, labels, keepFlat, random);
  chosen.insert(chosen.end(), chosenFlat.begin(), chosenFlat.end());
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

/// The first of every run of rows with the same label and features. With
/// weights (one per row of the features, or null), keptWeights receives,
/// for each kept row, the sum of the weights of the rows it stands for.
std::vector<std::size_t> uniqueRows(const double* features, const std::uint8_t* labels,
  std::size_t featureCount, std::vector<std::size_t> rows, const double* weights = nullptr,
  std::vector<double>* keptWeights = nullptr)
{
  auto less = [&](std::size_t a, std::size_t b)
  {
    if (labels[a] != labels[b])
    {
      return labels[a] < labels[b];
    }
    const double* fa = features + a * featureCount;
    const double* fb = features + b * featureCount;
    for (std::size_t i = 0; i < featureCount; ++i)
    {
      if (fa[i] != fb[i])
      {
        return fa[i] < fb[i];
      }
    }
    return a < b; // a total order: the same result for any sort
  };
  auto same = [&](std::size_t a, std::size_t b)
  {
    return labels[a] == labels[b] &&
           std::equal(features + a * featureCount, features + (a + 1) * featureCount,
             features + b * featureCount);
  };
  std::sort(rows.begin(), rows.end(), less);
  std::vector<std::pair<std::size_t, double>> kept; // row, summed weight
  for (std::size_t k = 0; k < rows.size(); ++k)
  {
    const double w = weights ? weights[rows[k]] : 1.0;
    if (k == 0 || !same(rows[k - 1], rows[k]))
    {
      kept.emplace_back(rows[k], w);
    }
    else
    {
      kept.back().second += w;
    }
  }
  std::sort(kept.begin(), kept.end());
  std::vector<std::size_t> out;
  out.reserve(kept.size());
  if (keptWeights)
  {
    keptWeights->clear();
    keptWeights->reserve(kept.size());
  }
  for (const auto& [row, w] : kept)
  {
    out.push_back(row);
    if (keptWeights)
    {
      keptWeights->push_back(w);
    }
  }
  return out;
}

void quiet(const char*) {}
} // namespace

bool addMeshSamples(SvmSampleSet& set, const std::vector<double>& features,
  const std::vector<std::uint8_t>& labels, std::int32_t group, const SvmTrainingParameters& params,
  std::string& error, const std::vector<double>& dihedralDegrees)
{
  const std::size_t n = set.featureCount;
  if (n == 0)
  {
    error = "the sample set's featureCount is 0";
    return false;
  }
  const std::string mesh = "mesh " + std::to_string(set.meshes + 1) + ": ";
  if (features.size() != labels.size() * n)
  {
    error = mesh + std::to_string(features.size()) + " feature values for " +
            std::to_string(labels.size()) + " edges and " + std::to_string(n) + " features";
    return false;
  }
  const bool stratified = params.creasedShare > 0.0;
  if ((stratified || !dihedralDegrees.empty()) && dihedralDegrees.size() != labels.size())
  {
    error = mesh + "sampling by crease needs one dihedral angle per edge (" +
            std::to_string(dihedralDegrees.size()) + " for " + std::to_string(labels.size()) +
            " edges)";
    return false;
  }
  // The stratum of an edge: 1 when creased (stratified sampling only).
  auto stratum = [&](std::size_t e)
  { return stratified && isCreased(dihedralDegrees, e, params) ? 1 : 0; };
  std::vector<std::size_t> rows;
  rows.reserve(labels.size());
  for (std::size_t e = 0; e < labels.size(); ++e)
  {
    if (labels[e] > 1)
    {
      error = mesh + "labels must be 0 or 1";
      return false;
    }
    const double* f = features.data() + e * n;
    if (std::all_of(f, f + n, [](double v) { return std::isfinite(v); }))
    {
      rows.push_back(e);
    }
  }
  set.edgesSeen += labels.size();
  set.nonFiniteRemoved += labels.size() - rows.size();
  const std::size_t finite = rows.size();
  double edgesOf[2][2] = { { 0.0, 0.0 }, { 0.0, 0.0 } }; // [stratum][normal, feature]
  for (std::size_t e : rows)
  {
    edgesOf[stratum(e)][labels[e]] += 1.0;
  }
  rows = uniqueRows(features.data(), labels.data(), n, std::move(rows));
  set.duplicatesRemoved += finite - rows.size();
  Random random(params.seed, MeshSubsample, set.meshes);
  const std::size_t unique = rows.size();
  rows = stratified ? creasedSubset(rows, labels, dihedralDegrees, params, random)
                    : stratifiedSubset(rows, labels, params.samplesPerMesh, random);
  set.subsampledAway += unique - rows.size();
  double samplesOf[2][2] = { { 0.0, 0.0 }, { 0.0, 0.0 } };
  for (std::size_t e : rows)
  {
    samplesOf[stratum(e)][labels[e]] += 1.0;
    set.creasedSamples += isCreased(dihedralDegrees, e, params);
  }
  for (std::size_t e : rows)
  {
    set.features.insert(
      set.features.end(), features.begin() + e * n, features.begin() + (e + 1) * n);
    set.labels.push_back(labels[e]);
    set.groups.push_back(group);
    // The share of the mesh's edges this sample stands for: duplicates and
    // subsampling change the class ratio (flat edges of a clean mesh are
    // mostly duplicates) and the sampling by crease the ratio of creased
    // edges; the weights restore both for the calibration.
    const int s = stratum(e);
    set.weights.push_back(
      edgesOf[s][labels[e]] / samplesOf[s][labels[e]] / static_cast<double>(finite));
  }
  ++set.meshes;
  return true;
}

std::vector<double> gridValues(const std::array<double, 3>& axis)
{
  std::vector<double> values;
  if (!(axis[2] > 0.0) || !(axis[1] >= axis[0]) || !std::isfinite(axis[0]) ||
      !std::isfinite(axis[1]))
  {
    return values;
  }
  const double count = std::floor((axis[1] - axis[0]) / axis[2] + 1e-9) + 1.0;
  for (int i = 0; i < count && i < 1000; ++i)
  {
    values.push_back(axis[0] + i * axis[2]);
  }
  return values;
}

namespace
{
/// Scaled samples in libsvm's sparse layout (zeros left out), one
/// -1-terminated run of nodes per sample.
class NodeStore
{
public:
  NodeStore(const std::vector<double>& scaled, std::size_t featureCount,
    const std::vector<std::size_t>& rows)
  {
    this->Starts.reserve(rows.size());
    for (std::size_t r : rows)
    {
      this->Starts.push_back(this->Nodes.size());
      for (std::size_t i = 0; i < featureCount; ++i)
      {
        const double v = scaled[r * featureCount + i];
        if (v != 0.0)
        {
          this->Nodes.push_back({ static_cast<int>(i + 1), v });
        }
      }
      this->Nodes.push_back({ -1, 0.0 });
    }
  }

  /// Nodes of the k-th row given to the constructor.
  svm_node* row(std::size_t k) { return this->Nodes.data() + this->Starts[k]; }

private:
  std::vector<svm_node> Nodes;
  std::vector<std::size_t> Starts;
};

svm_parameter makeParameter(
  double log2C, double log2Gamma, const SvmTrainingParameters& params, int* labels, double* weights)
{
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.degree = 3;
  p.gamma = std::exp2(log2Gamma);
  p.coef0 = 0.0;
  p.cache_size = params.cacheMegabytes;
  p.eps = 1e-3; // libsvm's default
  p.C = std::exp2(log2C);
  labels[0] = SvmModel::FeatureLabel;
  labels[1] = SvmModel::NormalLabel;
  weights[0] = params.featureWeight;
  weights[1] = 1.0;
  p.nr_weight = 2;
  p.weight_label = labels;
  p.weight = weights;
  p.nu = 0.5;
  p.p = 0.1;
  p.shrinking = 1;
  p.probability = 0;
  return p;
}

/// Trains on the given rows of the node store (labels 0/1) and returns the
/// dense decision function; the libsvm model is freed before returning.
bool trainOne(NodeStore& nodes, const std::vector<std::size_t>& storeRows,
  const std::vector<std::uint8_t>& rowLabels, std::size_t featureCount, double log2C,
  double log2Gamma, const SvmTrainingParameters& params, SvmDecisionFunction& function,
  std::string& error)
{
  std::vector<double> y(storeRows.size());
  std::vector<svm_node*> x(storeRows.size());
  for (std::size_t k = 0; k < storeRows.size(); ++k)
  {
    x[k] = nodes.row(storeRows[k]);
    y[k] = rowLabels[k] ? SvmModel::FeatureLabel : SvmModel::NormalLabel;
  }
  svm_problem problem{ static_cast<int>(storeRows.size()), y.data(), x.data() };
  int labels[2];
  double weights[2];
  const svm_parameter parameter = makeParameter(log2C, log2Gamma, params, labels, weights);
  if (const char* message = svm_check_parameter(&problem, &parameter))
  {
    error = std::string("libsvm: ") + message;
    return false;
  }
  svm_model* model = svm_train(&problem, &parameter);
  if (model == nullptr || svm_get_nr_class(model) != 2)
  {
    error = "libsvm did not return a two-class model (is one class missing?)";
    if (model)
    {
      svm_free_and_destroy_model(&model);
    }
    return false;
  }
  // The model points into the node store: copy it out while both live.
  function = SvmDecisionFunction();
  function.gamma = model->param.gamma;
  function.rho = model->rho[0];
  svm_get_labels(model, function.labels.data());
  function.classSupportVectors = { static_cast<std::size_t>(model->nSV[0]),
    static_cast<std::size_t>(model->nSV[1]) };
  const auto l = static_cast<std::size_t>(model->l);
  function.coefficients.assign(model->sv_coef[0], model->sv_coef[0] + l);
  function.supportVectors.assign(l * featureCount, 0.0);
  for (std::size_t s = 0; s < l; ++s)
  {
    for (const svm_node* p = model->SV[s]; p->index != -1; ++p)
    {
      function.supportVectors[s * featureCount + static_cast<std::size_t>(p->index - 1)] = p->value;
    }
  }
  svm_free_and_destroy_model(&model);
  return true;
}

/// The samples the grid search and final training work on, scaled.
struct PreparedSet
{
  std::size_t featureCount = 0;
  std::vector<double> scaled; ///< row-major, the unique samples
  std::vector<std::uint8_t> labels;
  std::vector<std::int32_t> groups;
  /// Share of the edges of its mesh each sample stands for (fl::SvmSampleSet::
  /// weights, duplicates merged), or 1 when the set has none.
  std::vector<double> weights;
  FeatureScaling scaling;
};

/// Fold of each row of subset (indices into the prepared set).
bool assignFolds(const PreparedSet& data, const std::vector<std::size_t>& subset,
  const SvmTrainingParameters& params, std::vector<int>& fold, std::string& error)
{
  const auto k = static_cast<std::size_t>(params.folds);
  fold.assign(subset.size(), 0);
  Random random(params.seed, Folds, 0);
  if (!params.groupFolds)
  {
    // Stratified: each class shuffled and dealt out round robin.
    for (std::uint8_t label : { std::uint8_t(1), std::uint8_t(0) })
    {
      std::vector<std::size_t> members;
      for (std::size_t r = 0; r < subset.size(); ++r)
      {
        if (data.labels[subset[r]] == label)
        {
          members.push_back(r);
        }
      }
      for (std::size_t i = members.size(); i > 1; --i)
      {
        std::swap(members[i - 1], members[random.below(i)]);
      }
      for (std::size_t i = 0; i < members.size(); ++i)
      {
        fold[members[i]] = static_cast<int>(i % k);
      }
    }
    return true;
  }
  // Whole groups: in random order, largest first, each to the fold that has
  // the fewest samples so far.
  std::map<std::int32_t, std::size_t> sizes;
  for (std::size_t r : subset)
  {
    ++sizes[data.groups[r]];
  }
  if (sizes.size() < k)
  {
    error = "group folds need at least as many groups (meshes) as folds: " +
            std::to_string(sizes.size()) + " groups for " + std::to_string(k) + " folds";
    return false;
  }
  std::vector<std::pair<std::int32_t, std::size_t>> groups(sizes.begin(), sizes.end());
  for (std::size_t i = groups.size(); i > 1; --i)
  {
    std::swap(groups[i - 1], groups[random.below(i)]);
  }
  std::stable_sort(
    groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::size_t> foldSize(k, 0);
  std::map<std::int32_t, int> groupFold;
  for (const auto& g : groups)
  {
    const auto smallest =
      static_cast<int>(std::min_element(foldSize.begin(), foldSize.end()) - foldSize.begin());
    groupFold[g.first] = smallest;
    foldSize[smallest] += g.second;
  }
  for (std::size_t r = 0; r < subset.size(); ++r)
  {
    fold[r] = groupFold[data.groups[subset[r]]];
  }
  return true;
}

/// The cross-validation of one grid search: what every task needs.
struct Search
{
  const PreparedSet* data = nullptr;
  const SvmTrainingParameters* params = nullptr;
  std::vector<std::size_t> subset; ///< rows of the prepared set
  std::vector<int> fold;           ///< fold of each subset row
  std::vector<double> log2C, log2Gamma;
  std::unique_ptr<NodeStore> nodes; ///< of the subset rows, in subset order
  // Per fold: subset positions held out, their scaled rows, and the
  // positions and labels of the rows trained on.
  std::vector<std::vector<std::size_t>> heldOut;
  std::vector<std::vector<double>> heldOutRows;
  std::vector<std::vector<std::size_t>> trainRows;
  std::vector<std::vector<std::uint8_t>> trainLabels;
  // Results: pooled decisions per grid point, support vectors and time per task.
  std::vector<std::vector<double>> decisions;
  std::vector<std::size_t> supportVectors;
  std::vector<double> seconds;
  std::vector<std::string> errors;

  std::size_t points() const { return log2C.size() * log2Gamma.size(); }
  std::size_t tasks() const { return points() * static_cast<std::size_t>(params->folds); }
};

bool prepareSearch(Search& s, std::string& error)
{
  const PreparedSet& data = *s.data;
  const auto k = static_cast<std::size_t>(s.params->folds);
  if (!assignFolds(data, s.subset, *s.params, s.fold, error))
  {
    return false;
  }
  s.nodes = std::make_unique<NodeStore>(data.scaled, data.featureCount, s.subset);
  s.heldOut.assign(k, {});
  s.heldOutRows.assign(k, {});
  s.trainRows.assign(k, {});
  s.trainLabels.assign(k, {});
  for (std::size_t r = 0; r < s.subset.size(); ++r)
  {
    const std::size_t row = s.subset[r];
    const auto f = static_cast<std::size_t>(s.fold[r]);
    s.heldOut[f].push_back(r);
    s.heldOutRows[f].insert(s.heldOutRows[f].end(), data.scaled.begin() + row * data.featureCount,
      data.scaled.begin() + (row + 1) * data.featureCount);
    for (std::size_t g = 0; g < k; ++g)
    {
      if (g != f)
      {
        s.trainRows[g].push_back(r);
        s.trainLabels[g].push_back(data.labels[row]);
      }
    }
  }
  for (std::size_t f = 0; f < k; ++f)
  {
    const std::size_t pos =
      static_cast<std::size_t>(std::count(s.trainLabels[f].begin(), s.trainLabels[f].end(), 1));
    if (pos == 0 || pos == s.trainLabels[f].size() || s.heldOut[f].empty())
    {
      error = "cross-validation fold " + std::to_string(f + 1) +
              " is empty or trains on one class only (too few samples or groups)";
      return false;
    }
  }
  s.decisions.assign(s.points(), std::vector<double>(s.subset.size(), 0.0));
  s.supportVectors.assign(s.tasks(), 0);
  s.seconds.assign(s.tasks(), 0.0);
  s.errors.assign(s.tasks(), std::string());
  return true;
}

/// Task t: grid point t / folds, fold t % folds.
void runTask(Search& s, std::size_t t)
{
  const auto k = static_cast<std::size_t>(s.params->folds);
  const std::size_t point = t / k, f = t % k;
  const double log2C = s.log2C[point / s.log2Gamma.size()];
  const double log2Gamma = s.log2Gamma[point % s.log2Gamma.size()];
  const Clock::time_point start = Clock::now();
  SvmDecisionFunction function;
  if (!trainOne(*s.nodes, s.trainRows[f], s.trainLabels[f], s.data->featureCount, log2C, log2Gamma,
        *s.params, function, s.errors[t]))
  {
    return;
  }
  std::vector<double> values(s.heldOut[f].size());
  function.evaluate(s.heldOutRows[f].data(), values.size(), values.data());
  const double sign = function.labels[0] == SvmModel::FeatureLabel ? 1.0 : -1.0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    s.decisions[point][s.heldOut[f][i]] = sign * values[i]; // disjoint per fold
  }
  s.supportVectors[t] = function.size();
  s.seconds[t] = secondsSince(start);
}

/// Runs every task on worker threads; progress is reported from here, the
/// calling thread, as tasks finish.
bool runSearch(
  Search& s, int threads, const SvmProgress& progress, double from, double to, std::string& error)
{
  const std::size_t total = s.tasks();
  std::atomic<std::size_t> next{ 0 };
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t done = 0;
  auto worker = [&]()
  {
    for (std::size_t t = next++; t < total; t = next++)
    {
      try
      {
        runTask(s, t);
      }
      catch (const std::exception& e)
      {
        s.errors[t] = e.what();
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
      }
      finished.notify_one();
    }
  };
  const auto count = static_cast<std::size_t>(std::max(1, threads));
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < std::min(count, total); ++i)
  {
    pool.emplace_back(worker);
  }
  // progress may throw (fl::Cancelled): no task starts after that, the
  // running ones finish, and the exception leaves once every worker is joined.
  std::exception_ptr stopped;
  {
    std::unique_lock<std::mutex> lock(mutex);
    std::size_t reported = 0;
    while (done < total && !stopped)
    {
      finished.wait(lock, [&] { return done != reported; });
      reported = done;
      lock.unlock();
      if (progress)
      {
        try
        {
          progress(from + (to - from) * reported / total,
            "grid search (" + std::to_string(reported) + "/" + std::to_string(total) + " fits)");
        }
        catch (...)
        {
          stopped = std::current_exception();
          next = total;
        }
      }
      lock.lock();
    }
  }
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (stopped)
  {
    std::rethrow_exception(stopped);
  }
  for (std::size_t t = 0; t < total; ++t)
  {
    if (!s.errors[t].empty())
    {
      error = "grid search: " + s.errors[t];
      return false;
    }
  }
  return true;
}

std::size_t choosePoint(const std::vector<SvmGridPoint>& grid, double tolerance)
{
  double best = -std::numeric_limits<double>::infinity();
  for (const SvmGridPoint& p : grid)
  {
    if (p.auc > best)
    {
      best = p.auc;
    }
  }
  std::size_t chosen = 0;
  bool any = false;
  for (std::size_t i = 0; i < grid.size(); ++i)
  {
    const SvmGridPoint& p = grid[i];
    if (!(p.auc >= best - tolerance))
    {
      continue;
    }
    const SvmGridPoint& c = grid[chosen];
    if (!any || p.supportVectors < c.supportVectors ||
        (p.supportVectors == c.supportVectors && p.auc > c.auc))
    {
      chosen = i;
      any = true;
    }
  }
  return chosen;
}

bool checkInputs(const SvmSampleSet& set, const std::vector<std::string>& featureNames,
  const SvmTrainingParameters& params, std::string& error)
{
  const std::size_t n = set.featureCount;
  if (n == 0 || featureNames.size() != n)
  {
    error = "the samples have " + std::to_string(n) + " features but " +
            std::to_string(featureNames.size()) + " feature names were given";
  }
  else if (set.features.size() != set.size() * n || set.groups.size() != set.size())
  {
    error = "the sample set's arrays have inconsistent sizes";
  }
  else if (params.folds < 2)
  {
    error = "cross-validation needs at least 2 folds";
  }
  else if (!(params.featureWeight > 0.0) || !std::isfinite(params.featureWeight))
  {
    error = "the feature class weight must be positive";
  }
  else if (!(params.cacheMegabytes > 0.0))
  {
    error = "the kernel cache size must be positive";
  }
  else if (!(params.aucTolerance >= 0.0))
  {
    error = "the AUC tolerance must be >= 0";
  }
  else if (gridValues(params.log2C).empty() || gridValues(params.log2Gamma).empty())
  {
    error = "a grid axis {min, max, step} needs step > 0 and max >= min";
  }
  else
  {
    return true;
  }
  return false;
}
} // namespace

double bestF1Bias(const std::vector<double>& decisions, const std::vector<std::uint8_t>& labels,
  const std::vector<double>& weights)
{
  std::vector<std::size_t> order(decisions.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return decisions[a] > decisions[b]; });
  auto weight = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double positives = 0.0, total = 0.0;
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    positives += labels[i] ? weight(i) : 0.0;
    total += weight(i);
  }
  if (!(positives > 0.0) || !(total - positives > 0.0))
  {
    return 0.0;
  }
  double bestF1 = -1.0, bestBias = 0.0, truePositives = 0.0, labelled = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    truePositives += labels[order[k]] ? weight(order[k]) : 0.0;
    labelled += weight(order[k]);
    if (k + 1 < order.size() && decisions[order[k + 1]] == decisions[order[k]])
    {
      continue; // a threshold can only fall between different values
    }
    const double lower = k + 1 < order.size() ? decisions[order[k + 1]] : decisions[order[k]] - 1.0;
    const double bias = std::max(-3.0, std::min(3.0, -0.5 * (decisions[order[k]] + lower)));
    const double f1 = 2.0 * truePositives / (labelled + positives);
    if (f1 > bestF1 + 1e-12 ||
        (std::abs(f1 - bestF1) <= 1e-12 && std::abs(bias) < std::abs(bestBias)))
    {
      bestF1 = f1;
      bestBias = bias;
    }
  }
  return bestBias;
}

ContextCalibration calibrateByContext(const std::vector<double>& decisions,
  const std::vector<std::uint8_t>& labels, const std::vector<double>& contexts, double globalBias,
  std::size_t minimumPositives, const std::vector<double>& weights)
{
  ContextCalibration out;
  const std::size_t n = decisions.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return contexts[a] < contexts[b]; });
  std::size_t remainingPositives =
    static_cast<std::size_t>(std::count(labels.begin(), labels.end(), 1));
  std::vector<std::pair<std::size_t, std::size_t>> bins; // [first, last) in order
  std::size_t first = 0, positives = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    positives += labels[order[k]];
    const bool boundary = k + 1 == n || contexts[order[k + 1]] != contexts[order[k]];
    const bool enough =
      positives >= minimumPositives && remainingPositives - positives >= minimumPositives;
    if (k + 1 == n || (boundary && enough))
    {
      bins.emplace_back(first, k + 1);
      remainingPositives -= positives;
      first = k + 1;
      positives = 0;
    }
  }
  if (bins.size() < 2)
  {
    return out;
  }
  for (const auto& [begin, end] : bins)
  {
    std::vector<double> d, w;
    std::vector<std::uint8_t> l;
    double sum = 0.0;
    for (std::size_t k = begin; k < end; ++k)
    {
      d.push_back(decisions[order[k]]);
      l.push_back(labels[order[k]]);
      if (!weights.empty())
      {
        w.push_back(weights[order[k]]);
      }
      sum += contexts[order[k]];
    }
    out.knots.push_back(sum / static_cast<double>(end - begin));
    out.biases.push_back(bestF1Bias(d, l, w) - globalBias);
  }
  return out;
}

bool trainSvm(const SvmSampleSet& set, const std::vector<std::string>& featureNames,
  int featureVersion, const SvmTrainingParameters& params, SvmTrainingResult& result,
  std::string& error, const SvmProgress& progress)
{
  result = SvmTrainingResult();
  if (!checkInputs(set, featureNames, params, error))
  {
    return false;
  }
  auto report = [&](double fraction, const std::string& stage)
  {
    if (progress)
    {
      progress(fraction, stage);
    }
  };
  report(0.0, "preparing samples");
  svm_set_print_string_function(&quiet);
  const std::size_t n = set.featureCount;

  // 1. One copy of each sample (meshes can share flat or identical edges).
  std::vector<std::size_t> all(set.size());
  std::iota(all.begin(), all.end(), 0);
  const bool weighted = set.weights.size() == set.size();
  PreparedSet data;
  const std::vector<std::size_t> unique = uniqueRows(set.features.data(), set.labels.data(), n, all,
    weighted ? set.weights.data() : nullptr, &data.weights);
  result.crossMeshDuplicates = set.size() - unique.size();
  data.featureCount = n;
  std::vector<double> raw;
  raw.reserve(unique.size() * n);
  for (std::size_t r : unique)
  {
    raw.insert(raw.end(), set.features.begin() + r * n, set.features.begin() + (r + 1) * n);
    data.labels.push_back(set.labels[r]);
    data.groups.push_back(set.groups[r]);
  }
  const std::size_t positives =
    static_cast<std::size_t>(std::count(data.labels.begin(), data.labels.end(), 1));
  const auto folds = static_cast<std::size_t>(params.folds);
  if (positives < folds || data.labels.size() - positives < folds)
  {
    error = "training needs at least " + std::to_string(folds) +
            " (the number of folds) feature and normal samples; got " + std::to_string(positives) +
            " feature and " + std::to_string(data.labels.size() - positives) + " normal samples";
    return false;
  }
  data.scaling = FeatureScaling::fromSamples(raw, n);
  data.scaled.resize(raw.size());
  for (std::size_t r = 0; r < data.labels.size(); ++r)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      data.scaled[r * n + i] = data.scaling.apply(i, raw[r * n + i]);
    }
  }
  // The raw context value of every sample, for the context calibration.
  const auto contextColumn =
    std::find(featureNames.begin(), featureNames.end(), params.contextFeature) -
    featureNames.begin();
  const bool byContext = params.calibrateBias && !params.contextFeature.empty() &&
                         static_cast<std::size_t>(contextColumn) < n;
  std::vector<double> contexts;
  if (byContext)
  {
    for (std::size_t r = 0; r < data.labels.size(); ++r)
    {
      contexts.push_back(raw[r * n + static_cast<std::size_t>(contextColumn)]);
    }
  }
  raw.clear();
  raw.shrink_to_fit();
  std::vector<std::size_t> rows(data.labels.size());
  std::iota(rows.begin(), rows.end(), 0);

  // 2. Grid search with cross-validation on a subsample.
  const Clock::time_point searchStart = Clock::now();
  Search search;
  search.data = &data;
  search.params = &params;
  Random searchRandom(params.seed, SearchSubsample, 0);
  search.subset = stratifiedSubset(rows, data.labels, params.searchSamples, searchRandom);
  search.log2C = gridValues(params.log2C);
  search.log2Gamma = gridValues(params.log2Gamma);
  if (!prepareSearch(search, error))
  {
    return false;
  }
  const int threads = params.threads > 0 ? params.threads : parallelThreads();
  if (!runSearch(search, threads, progress, 0.02, 0.85, error))
  {
    return false;
  }
  std::vector<std::uint8_t> subsetLabels;
  std::vector<double> subsetWeights;
  for (std::size_t r : search.subset)
  {
    subsetLabels.push_back(data.labels[r]);
    subsetWeights.push_back(data.weights[r]);
  }
  for (std::size_t point = 0; point < search.points(); ++point)
  {
    SvmGridPoint p;
    p.log2C = search.log2C[point / search.log2Gamma.size()];
    p.log2Gamma = search.log2Gamma[point % search.log2Gamma.size()];
    p.auc = rocArea(computeRoc(search.decisions[point], subsetLabels), 1.0);
    for (std::size_t f = 0; f < folds; ++f)
    {
      p.supportVectors += static_cast<double>(search.supportVectors[point * folds + f]) / folds;
      p.seconds += search.seconds[point * folds + f];
    }
    result.grid.push_back(p);
  }
  result.chosen = choosePoint(result.grid, params.aucTolerance);
  const double calibratedBias =
    params.calibrateBias ? bestF1Bias(search.decisions[result.chosen], subsetLabels, subsetWeights)
                         : 0.0;
  ContextCalibration context;
  if (byContext)
  {
    std::vector<double> subsetContexts;
    for (std::size_t r : search.subset)
    {
      subsetContexts.push_back(contexts[r]);
    }
    const auto subsetPositives =
      static_cast<std::size_t>(std::count(subsetLabels.begin(), subsetLabels.end(), 1));
    context = calibrateByContext(search.decisions[result.chosen], subsetLabels, subsetContexts,
      calibratedBias, std::max<std::size_t>(100, subsetPositives / 6), subsetWeights);
  }
  result.searchSeconds = secondsSince(searchStart);
  const SvmGridPoint& best = result.grid[result.chosen];
  const std::size_t searchSize = search.subset.size();
  search = Search(); // frees the search's copies before the final training

  // 3. The final model, retrained on fewer samples while it is too large.
  const Clock::time_point finalStart = Clock::now();
  Random finalRandom(params.seed, FinalSubsample, 0);
  std::vector<std::size_t> finalRows =
    stratifiedSubset(rows, data.labels, params.trainingSamples, finalRandom);
  SvmDecisionFunction function;
  for (int attempt = 1; attempt <= 4; ++attempt)
  {
    report(0.85 + 0.03 * (attempt - 1),
      "training the final model on " + std::to_string(finalRows.size()) + " samples");
    NodeStore nodes(data.scaled, n, finalRows);
    std::vector<std::size_t> storeRows(finalRows.size());
    std::iota(storeRows.begin(), storeRows.end(), 0);
    std::vector<std::uint8_t> finalLabels;
    for (std::size_t r : finalRows)
    {
      finalLabels.push_back(data.labels[r]);
    }
    if (!trainOne(
          nodes, storeRows, finalLabels, n, best.log2C, best.log2Gamma, params, function, error))
    {
      return false;
    }
    result.finalAttempts = attempt;
    const std::size_t cap = params.maxSupportVectors;
    if (cap == 0 || function.size() <= cap || attempt == 4)
    {
      break;
    }
    // Support vectors grow about linearly with the samples: aim 10 % below.
    const auto smaller =
      static_cast<std::size_t>(0.9 * static_cast<double>(finalRows.size()) * cap / function.size());
    if (smaller < 2 * folds)
    {
      break;
    }
    finalRows = stratifiedSubset(finalRows, data.labels, smaller, finalRandom);
  }
  result.finalSeconds = secondsSince(finalStart);

  // d = sign (f - rho), sign +1 when libsvm's first label is the feature
  // label: d + b = sign (f - (rho - sign b)).
  const double sign = function.labels[0] == SvmModel::FeatureLabel ? 1.0 : -1.0;
  function.rho -= sign * calibratedBias;
  SvmTrainingSummary summary;
  summary.calibratedBias = calibratedBias;
  if (!context.knots.empty())
  {
    summary.contextFeature = params.contextFeature;
    summary.contextKnots = context.knots;
    summary.contextBiases = context.biases;
  }
  summary.C = std::exp2(best.log2C);
  summary.gamma = function.gamma;
  summary.crossValidatedAuc = best.auc;
  summary.meshes = set.meshes;
  summary.samples = data.labels.size();
  summary.positiveSamples = positives;
  summary.searchSamples = searchSize;
  summary.finalSamples = finalRows.size();
  result.model =
    SvmModel(featureNames, featureVersion, data.scaling, std::move(function), params, summary);
  std::string invalid;
  if (!result.model.validate(invalid))
  {
    error = "the trained model is invalid: " + invalid;
    return false;
  }
  report(1.0, "done");
  return true;
}

} // namespace fl
