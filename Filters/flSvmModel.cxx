// SPDX-License-Identifier: BSD-3-Clause
#include "flSvmModel.h"

#include "flBatchedFor.h"
#include "flEdgeFeatures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>

namespace fl
{

FeatureScaling FeatureScaling::fromSamples(
  const std::vector<double>& samples, std::size_t featureCount)
{
  FeatureScaling s;
  s.minimum.assign(featureCount, 0.0);
  s.maximum.assign(featureCount, 0.0);
  const std::size_t rows = featureCount ? samples.size() / featureCount : 0;
  for (std::size_t i = 0; i < featureCount; ++i)
  {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::size_t r = 0; r < rows; ++r)
    {
      const double v = samples[r * featureCount + i];
      if (std::isfinite(v))
      {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    if (lo <= hi)
    {
      s.minimum[i] = lo;
      s.maximum[i] = hi;
    }
  }
  return s;
}

namespace
{
bool finite(const std::vector<double>& values)
{
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

bool validName(const std::string& name)
{
  return !name.empty() && name.find_first_of("\n\r") == std::string::npos &&
         !std::isspace(static_cast<unsigned char>(name.front())) &&
         !std::isspace(static_cast<unsigned char>(name.back()));
}
} // namespace

SvmModel::SvmModel(std::vector<std::string> featureNames, int featureVersion,
  FeatureScaling scaling, SvmDecisionFunction function, SvmTrainingParameters parameters,
  SvmTrainingSummary summary)
  : FeatureNames(std::move(featureNames))
  , FeatureVersion(featureVersion)
  , Scaling(std::move(scaling))
  , Function(std::move(function))
  , Parameters(parameters)
  , Summary(summary)
{
  this->prepare();
}

void SvmModel::prepare()
{
  this->Sign = this->Function.labels[0] == FeatureLabel ? 1.0 : -1.0;
  this->ContextIndex = -1;
  const auto it =
    std::find(this->FeatureNames.begin(), this->FeatureNames.end(), this->Summary.contextFeature);
  if (!this->Summary.contextFeature.empty() && it != this->FeatureNames.end() &&
      !this->Summary.contextKnots.empty())
  {
    this->ContextIndex = it - this->FeatureNames.begin();
  }
}

double SvmModel::contextBias(double value) const
{
  const std::vector<double>& knots = this->Summary.contextKnots;
  const std::vector<double>& biases = this->Summary.contextBiases;
  if (this->ContextIndex < 0 || !std::isfinite(value))
  {
    return 0.0;
  }
  if (value <= knots.front())
  {
    return biases.front();
  }
  if (value >= knots.back())
  {
    return biases.back();
  }
  const std::size_t k =
    static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), value) - knots.begin());
  const double t = (value - knots[k - 1]) / (knots[k] - knots[k - 1]);
  return biases[k - 1] + t * (biases[k] - biases[k - 1]);
}

bool SvmModel::validate(std::string& error) const
{
  const std::size_t n = this->featureCount();
  const SvmDecisionFunction& f = this->Function;
  std::set<std::string> seen;
  for (const std::string& name : this->FeatureNames)
  {
    if (!validName(name))
    {
      error = "invalid feature name '" + name + "'";
      return false;
    }
    if (!seen.insert(name).second)
    {
      error = "feature name '" + name + "' appears twice";
      return false;
    }
  }
  if (n == 0)
  {
    error = "the model has no features";
  }
  else if (this->Scaling.minimum.size() != n || this->Scaling.maximum.size() != n)
  {
    error = "the scaling has " + std::to_string(this->Scaling.size()) + " features, not " +
            std::to_string(n);
  }
  else if (!finite(this->Scaling.minimum) || !finite(this->Scaling.maximum))
  {
    error = "the scaling has a non-finite bound";
  }
  else if (!std::equal(this->Scaling.minimum.begin(), this->Scaling.minimum.end(),
             this->Scaling.maximum.begin(), [](double lo, double hi) { return lo <= hi; }))
  {
    error = "the scaling has a minimum above its maximum";
  }
  else if (!(f.gamma > 0.0) || !std::isfinite(f.gamma) || !std::isfinite(f.rho))
  {
    error = "gamma must be positive and rho finite";
  }
  else if (!((f.labels[0] == FeatureLabel && f.labels[1] == NormalLabel) ||
             (f.labels[0] == NormalLabel && f.labels[1] == FeatureLabel)))
  {
    error = "the labels must be 1 (feature) and -1 (normal)";
  }
  else if (f.size() == 0 || f.classSupportVectors[0] + f.classSupportVectors[1] != f.size())
  {
    error = "the support vector counts do not add up";
  }
  else if (f.supportVectors.size() != f.size() * n)
  {
    error = "the support vectors do not have " + std::to_string(n) + " features each";
  }
  else if (!finite(f.coefficients) || !finite(f.supportVectors))
  {
    error = "the support vectors have a non-finite number";
  }
  else
  {
    return this->validateContext(error);
  }
  return false;
}

bool SvmModel::validateContext(std::string& error) const
{
  const SvmTrainingSummary& s = this->Summary;
  if (s.contextFeature.empty())
  {
    if (!s.contextKnots.empty() || !s.contextBiases.empty())
    {
      error = "context knots and biases without a context feature";
      return false;
    }
    return true;
  }
  if (std::find(this->FeatureNames.begin(), this->FeatureNames.end(), s.contextFeature) ==
      this->FeatureNames.end())
  {
    error = "the context feature '" + s.contextFeature + "' is not a feature of the model";
  }
  else if (s.contextKnots.empty() || s.contextKnots.size() != s.contextBiases.size())
  {
    error = "the context calibration needs as many biases as knots, at least one";
  }
  else if (!finite(s.contextKnots) || !finite(s.contextBiases))
  {
    error = "the context calibration has a non-finite number";
  }
  else if (std::adjacent_find(s.contextKnots.begin(), s.contextKnots.end(),
             [](double a, double b) { return !(a < b); }) != s.contextKnots.end())
  {
    error = "the context knots must be strictly increasing";
  }
  else
  {
    return true;
  }
  return false;
}

bool SvmModel::isValid() const
{
  std::string error;
  return this->validate(error);
}

bool SvmModel::checkFeatures(
  const std::vector<std::string>& names, int version, std::string& error) const
{
  if (names.size() != this->featureCount())
  {
    error = "the model expects " + std::to_string(this->featureCount()) + " features, got " +
            std::to_string(names.size());
    return false;
  }
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    if (names[i] != this->FeatureNames[i])
    {
      error = "feature " + std::to_string(i + 1) + " is '" + names[i] +
              "' but the model expects '" + this->FeatureNames[i] + "'";
      return false;
    }
  }
  if (version != this->FeatureVersion)
  {
    error = "the features are version " + std::to_string(version) +
            " but the model was trained on version " + std::to_string(this->FeatureVersion) +
            " (retrain the model)";
    return false;
  }
  return true;
}

double SvmModel::decision(const double* features) const
{
  // libsvm's k_function: exp(-gamma |x - sv|^2), summed in libsvm's order.
  const std::size_t n = this->featureCount();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    x[i] = std::isfinite(features[i]) ? this->Scaling.apply(i, features[i]) : 0.0;
  }
  double sum = 0.0;
  for (std::size_t s = 0; s < this->Function.size(); ++s)
  {
    const double* sv = this->Function.supportVectors.data() + s * n;
    double d2 = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double d = x[i] - sv[i];
      d2 += d * d;
    }
    sum += this->Function.coefficients[s] * std::exp(-this->Function.gamma * d2);
  }
  const double context =
    this->ContextIndex >= 0 ? this->contextBias(features[this->ContextIndex]) : 0.0;
  return this->Sign * (sum - this->Function.rho) + context;
}

void SvmModel::decisionsSequential(
  const double* features, std::size_t rows, double* out, std::size_t* nonFinite) const
{
  const std::size_t n = this->featureCount();
  std::vector<double> scaled(rows * n, 0.0);
  std::size_t bad = 0;
  for (std::size_t r = 0; r < rows; ++r)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const double v = features[r * n + i];
      if (std::isfinite(v))
      {
        scaled[r * n + i] = this->Scaling.apply(i, v);
      }
      else
      {
        ++bad; // left at 0, the middle of the training range
      }
    }
  }
  this->Function.evaluate(scaled.data(), rows, out);
  for (std::size_t r = 0; r < rows; ++r)
  {
    out[r] *= this->Sign;
    if (this->ContextIndex >= 0)
    {
      out[r] += this->contextBias(features[r * n + static_cast<std::size_t>(this->ContextIndex)]);
    }
  }
  if (nonFinite)
  {
    *nonFinite = bad;
  }
}

std::vector<double> SvmModel::decisions(const std::vector<double>& features, std::size_t* nonFinite,
  const std::function<void(double)>& progress) const
{
  const std::size_t n = this->featureCount();
  return this->decisions(features.data(), n ? features.size() / n : 0, nonFinite, progress);
}

std::vector<double> SvmModel::decisions(const double* features, std::size_t rows,
  std::size_t* nonFinite, const std::function<void(double)>& progress) const
{
  constexpr std::size_t BlockRows = SvmDecisionFunction::BlockRows;
  const std::size_t n = this->featureCount();
  std::vector<double> out(rows, 0.0);
  const std::size_t blocks = (rows + BlockRows - 1) / BlockRows;
  std::vector<std::size_t> badPerBlock(blocks, 0); // counted at each chunk's first block
  // Chunks are whole blocks, so every block is computed the same way
  // whatever the number of threads. Batches of 16 blocks (1024 rows, each
  // against every support vector) let progress and an abort come through.
  batchedParallelFor(
    blocks,
    [&](std::size_t begin, std::size_t end)
    {
      const std::size_t first = begin * BlockRows;
      const std::size_t count = std::min(end * BlockRows, rows) - first;
      this->decisionsSequential(
        features + first * n, count, out.data() + first, &badPerBlock[begin]);
    },
    progress, 0.0, 1.0, 20, 16);
  if (nonFinite)
  {
    *nonFinite = 0;
    for (std::size_t b : badPerBlock)
    {
      *nonFinite += b;
    }
  }
  return out;
}

bool modelFeatureParameters(const std::string& modelPath, EdgeFeatureParameters& parameters)
{
  std::string path = modelPath;
  std::string error;
  SvmModel model;
  if ((path.empty() && !findDefaultSvmModel(path, error)) || !SvmModel::load(path, model, error))
  {
    return false;
  }
  EdgeFeatureSet set;
  return matchFeatureNames(model.featureNames(), set, parameters);
}

} // namespace fl
