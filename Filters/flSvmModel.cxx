// SPDX-License-Identifier: BSD-3-Clause
#include "flSvmModel.h"

#include "flParallel.h"

#include <Eigen/Core>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#ifndef FEATURELINES_SOURCE_DATA_DIR
#define FEATURELINES_SOURCE_DATA_DIR ""
#endif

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
// Rows of a prediction block: every block is padded to this many rows so
// that its arithmetic does not depend on where thread chunks begin.
constexpr std::size_t BlockRows = 64;

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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
#if defined(__SSE2__)
/// exp(x) of two lanes with x <= 0 (the RBF kernel's range): Cody-Waite
/// reduction by ln 2 and a degree-12 Taylor polynomial, within 4e-16 of
/// std::exp, 0 below -708. Several times faster than std::exp (the
/// exponentials are half the cost of prediction).
inline __m128d expNonPositive(__m128d x)
{
  const __m128d lowest = _mm_set1_pd(-708.0);
  const __m128d inRange = _mm_cmpge_pd(x, lowest);
  x = _mm_max_pd(x, lowest);
  const __m128i n32 = _mm_cvtpd_epi32(_mm_mul_pd(x, _mm_set1_pd(1.4426950408889634)));
  const __m128d n = _mm_cvtepi32_pd(n32);
  __m128d r = _mm_sub_pd(x, _mm_mul_pd(n, _mm_set1_pd(6.93145751953125e-1)));
  r = _mm_sub_pd(r, _mm_mul_pd(n, _mm_set1_pd(1.42860682030941723212e-6)));
  static constexpr double taylor[13] = { 1.0, 1.0, 1.0 / 2, 1.0 / 6, 1.0 / 24, 1.0 / 120, 1.0 / 720,
    1.0 / 5040, 1.0 / 40320, 1.0 / 362880, 1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600 };
  __m128d p = _mm_set1_pd(taylor[12]);
  for (int k = 11; k >= 0; --k)
  {
    p = _mm_add_pd(_mm_mul_pd(p, r), _mm_set1_pd(taylor[k]));
  }
  // 2^n built in the exponent bits: n + 1023 widened to 64 bits, shifted.
  const __m128i biased = _mm_add_epi32(n32, _mm_set1_epi32(1023));
  const __m128i bits = _mm_slli_epi64(_mm_unpacklo_epi32(biased, _mm_setzero_si128()), 52);
  return _mm_and_pd(_mm_mul_pd(p, _mm_castsi128_pd(bits)), inRange);
}
#endif

/// sum_s coefficients[s] exp(-gamma max(0, |x|^2 + |s|^2 - 2 dots[s])),
/// always in the same order of operations (two interleaved partial sums).
double kernelSum(const double* dots, const double* svNorms, const double* coefficients,
  std::size_t m, double xNorm, double gamma)
{
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d two = _mm_set1_pd(2.0);
  const __m128d negGamma = _mm_set1_pd(-gamma);
  const __m128d norm = _mm_set1_pd(xNorm);
  __m128d sum = zero;
  std::size_t s = 0;
  for (; s + 2 <= m; s += 2)
  {
    const __m128d d2 = _mm_sub_pd(
      _mm_add_pd(norm, _mm_loadu_pd(svNorms + s)), _mm_mul_pd(two, _mm_loadu_pd(dots + s)));
    const __m128d k = expNonPositive(_mm_mul_pd(negGamma, _mm_max_pd(d2, zero)));
    sum = _mm_add_pd(sum, _mm_mul_pd(_mm_loadu_pd(coefficients + s), k));
  }
  double lanes[2];
  _mm_storeu_pd(lanes, sum);
  double total = lanes[0] + lanes[1];
  if (s < m) // the odd last one, through the same exp
  {
    const double d2 = std::max(0.0, xNorm + svNorms[s] - 2.0 * dots[s]);
    _mm_storeu_pd(lanes, expNonPositive(_mm_set1_pd(-gamma * d2)));
    total += coefficients[s] * lanes[0];
  }
  return total;
#else
  double total = 0.0;
  for (std::size_t s = 0; s < m; ++s)
  {
    total += coefficients[s] * std::exp(-gamma * std::max(0.0, xNorm + svNorms[s] - 2.0 * dots[s]));
  }
  return total;
#endif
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

void SvmDecisionFunction::evaluate(const double* scaledRows, std::size_t rows, double* out) const
{
  const std::size_t m = this->size();
  if (m == 0 || rows == 0)
  {
    std::fill(out, out + rows, -this->rho);
    return;
  }
  const std::size_t n = this->supportVectors.size() / m;
  const Eigen::Map<const RowMatrix> sv(
    this->supportVectors.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  const Eigen::RowVectorXd svNorms = sv.rowwise().squaredNorm().transpose();
  // One set of buffers for all the blocks of this call.
  RowMatrix x(BlockRows, n);
  RowMatrix kernel(BlockRows, m);
  for (std::size_t first = 0; first < rows; first += BlockRows)
  {
    const std::size_t count = std::min(BlockRows, rows - first);
    x.setZero();
    std::copy(scaledRows + first * n, scaledRows + (first + count) * n, x.data());
    // |x - s|^2 = |x|^2 + |s|^2 - 2 x.s with the dot products as one matrix
    // product: the cost of prediction is there.
    kernel.noalias() = x * sv.transpose();
    for (std::size_t r = 0; r < count; ++r)
    {
      out[first + r] = kernelSum(kernel.row(r).data(), svNorms.data(), this->coefficients.data(), m,
                         x.row(r).squaredNorm(), this->gamma) -
                       this->rho;
    }
  }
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

std::vector<double> SvmModel::decisions(
  const std::vector<double>& features, std::size_t* nonFinite) const
{
  const std::size_t n = this->featureCount();
  const std::size_t rows = n ? features.size() / n : 0;
  std::vector<double> out(rows, 0.0);
  const std::size_t blocks = (rows + BlockRows - 1) / BlockRows;
  std::vector<std::size_t> badPerBlock(blocks, 0); // counted at each chunk's first block
  // Chunks are whole blocks, so every block is computed the same way
  // whatever the number of threads.
  parallelFor(0, blocks,
    [&](std::size_t begin, std::size_t end)
    {
      const std::size_t first = begin * BlockRows;
      const std::size_t count = std::min(end * BlockRows, rows) - first;
      this->decisionsSequential(
        features.data() + first * n, count, out.data() + first, &badPerBlock[begin]);
    });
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

// ---------------------------------------------------------------------------
// Model file (docs/svm.md).

namespace
{
constexpr const char* FormatName = "featurelines-svm-model";
constexpr int FormatVersion = 1;

/// Shortest text that reads back as the same double.
std::string num(double v)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

bool parseDouble(const std::string& text, double& value)
{
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+')
  {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

bool parseInteger(const std::string& text, long long& value)
{
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

std::string trim(const std::string& s)
{
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos)
  {
    return std::string();
  }
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> tokens;
  std::istringstream in(s);
  std::string t;
  while (in >> t)
  {
    tokens.push_back(t);
  }
  return tokens;
}

std::string triple(const std::array<double, 3>& v)
{
  return num(v[0]) + " " + num(v[1]) + " " + num(v[2]);
}

/// Reads the file line by line, counting lines for error messages.
class LineReader
{
public:
  LineReader(std::istream& in, std::string source)
    : In(in)
    , Source(std::move(source))
  {
  }

  /// Next line (trailing '\r' removed); false at the end of the file.
  bool next(std::string& line)
  {
    if (!std::getline(this->In, line))
    {
      return false;
    }
    ++this->Line;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    return true;
  }

  /// Next line that is neither blank nor a '#' comment.
  bool nextContent(std::string& line)
  {
    while (this->next(line))
    {
      const std::string t = trim(line);
      if (!t.empty() && t[0] != '#')
      {
        line = t;
        return true;
      }
    }
    return false;
  }

  bool fail(std::string& error, const std::string& what) const
  {
    error = "model file '" + this->Source + "': line " + std::to_string(this->Line) + ": " + what;
    return false;
  }

  bool truncated(std::string& error, const std::string& expected) const
  {
    error = "model file '" + this->Source + "' is truncated: it ends after line " +
            std::to_string(this->Line) + " where " + expected + " was expected";
    return false;
  }

private:
  std::istream& In;
  std::string Source;
  int Line = 0;
};

/// The key = value lines of the header, in the order they are written.
struct Header
{
  std::map<std::string, std::string> values;
};

bool readHeader(LineReader& reader, Header& header, std::string& error)
{
  static const std::set<std::string> keys = { "format", "feature_version", "feature_count",
    "feature_label", "C", "gamma", "feature_weight", "folds", "group_folds", "samples_per_mesh",
    "search_samples", "training_samples", "max_support_vectors", "seed", "grid_log2_c",
    "grid_log2_gamma", "auc_tolerance", "cv_auc", "training_meshes", "training_set_samples",
    "training_set_positives", "search_set_samples", "final_samples", "support_vectors",
    "calibrated_bias", "context_feature", "context_knots", "context_biases", "creased_share",
    "creased_angle" };
  static const std::set<std::string> optional = { "calibrated_bias", "context_feature",
    "context_knots", "context_biases", "creased_share", "creased_angle" };
  std::string line;
  bool first = true;
  while (true)
  {
    if (!reader.nextContent(line))
    {
      return first ? reader.fail(error, "empty file, not a FeatureLines SVM model")
                   : reader.truncated(error, "the [scaling] section");
    }
    if (line == "[scaling]")
    {
      break;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      return reader.fail(error, "expected 'key = value', got '" + line + "'");
    }
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (first && key != "format")
    {
      return reader.fail(
        error, "not a FeatureLines SVM model (no 'format = " + std::string(FormatName) + " " +
                 std::to_string(FormatVersion) + "' line first)");
    }
    first = false;
    if (!keys.count(key))
    {
      return reader.fail(error, "unknown key '" + key + "'");
    }
    if (!header.values.emplace(key, value).second)
    {
      return reader.fail(error, "key '" + key + "' appears twice");
    }
  }
  for (const std::string& key : keys)
  {
    if (!header.values.count(key) && !optional.count(key))
    {
      return reader.fail(error, "the header lacks the key '" + key + "'");
    }
  }
  return true;
}

/// Typed access to the header with messages naming the key.
class HeaderValues
{
public:
  HeaderValues(const Header& header, const std::string& source, std::string& error)
    : H(header)
    , Source(source)
    , Error(error)
  {
  }

  bool real(const char* key, double& value)
  {
    if (!parseDouble(this->H.values.at(key), value))
    {
      return this->bad(key, "a finite number");
    }
    return true;
  }

  bool integer(const char* key, long long low, long long high, long long& value)
  {
    if (!parseInteger(this->H.values.at(key), value) || value < low || value > high)
    {
      return this->bad(
        key, "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
    }
    return true;
  }

  template <typename T>
  bool count(const char* key, T& value)
  {
    long long v = 0;
    if (!this->integer(key, 0, std::numeric_limits<std::int32_t>::max(), v))
    {
      return false;
    }
    value = static_cast<T>(v);
    return true;
  }

  bool grid(const char* key, std::array<double, 3>& value)
  {
    const std::vector<std::string> t = split(this->H.values.at(key));
    if (t.size() != 3 || !parseDouble(t[0], value[0]) || !parseDouble(t[1], value[1]) ||
        !parseDouble(t[2], value[2]))
    {
      return this->bad(key, "three numbers 'min max step'");
    }
    return true;
  }

private:
  bool bad(const char* key, const std::string& expected)
  {
    this->Error = "model file '" + this->Source + "': '" + key + " = " + this->H.values.at(key) +
                  "': expected " + expected;
    return false;
  }

  const Header& H;
  const std::string& Source;
  std::string& Error;
};

struct ParsedHeader
{
  std::size_t featureCount = 0;
  std::size_t supportVectors = 0;
};

/// The optional context calibration keys (all three or none).
bool readContext(
  const Header& header, const std::string& source, SvmTrainingSummary& s, std::string& error)
{
  const int present =
    static_cast<int>(header.values.count("context_feature") + header.values.count("context_knots") +
                     header.values.count("context_biases"));
  if (present == 0)
  {
    return true;
  }
  if (present != 3)
  {
    error =
      "model file '" + source + "': context_feature, context_knots and context_biases go together";
    return false;
  }
  s.contextFeature = trim(header.values.at("context_feature"));
  for (const char* key : { "context_knots", "context_biases" })
  {
    std::vector<double>& values =
      std::string(key) == "context_knots" ? s.contextKnots : s.contextBiases;
    for (const std::string& item : split(header.values.at(key)))
    {
      double x = 0.0;
      if (!parseDouble(item, x))
      {
        error = "model file '" + source + "': " + key + " has '" + item + "', not a number";
        return false;
      }
      values.push_back(x);
    }
  }
  return true;
}

bool interpretHeader(const Header& header, const std::string& source, int& featureVersion,
  SvmTrainingParameters& p, SvmTrainingSummary& s, ParsedHeader& parsed, std::string& error)
{
  const std::vector<std::string> format = split(header.values.at("format"));
  if (format.size() != 2 || format[0] != FormatName)
  {
    error = "model file '" + source + "' is not a FeatureLines SVM model (format '" +
            header.values.at("format") + "')";
    return false;
  }
  if (format[1] != std::to_string(FormatVersion))
  {
    error = "model file '" + source + "' has format version " + format[1] +
            "; this FeatureLines reads version " + std::to_string(FormatVersion);
    return false;
  }
  HeaderValues v(header, source, error);
  long long version = 0, label = 0, folds = 0, group = 0, seed = 0;
  if (!v.integer("feature_version", std::numeric_limits<int>::min(),
        std::numeric_limits<int>::max(), version) ||
      !v.count("feature_count", parsed.featureCount) ||
      !v.integer("feature_label", SvmModel::FeatureLabel, SvmModel::FeatureLabel, label) ||
      !v.real("C", s.C) || !v.real("gamma", s.gamma) ||
      !v.real("feature_weight", p.featureWeight) || !v.integer("folds", 2, 1000, folds) ||
      !v.integer("group_folds", 0, 1, group) || !v.count("samples_per_mesh", p.samplesPerMesh) ||
      !v.count("search_samples", p.searchSamples) ||
      !v.count("training_samples", p.trainingSamples) ||
      !v.count("max_support_vectors", p.maxSupportVectors) ||
      !v.integer("seed", 0, std::numeric_limits<std::uint32_t>::max(), seed) ||
      !v.grid("grid_log2_c", p.log2C) || !v.grid("grid_log2_gamma", p.log2Gamma) ||
      !v.real("auc_tolerance", p.aucTolerance) || !v.real("cv_auc", s.crossValidatedAuc) ||
      !v.count("training_meshes", s.meshes) || !v.count("training_set_samples", s.samples) ||
      !v.count("training_set_positives", s.positiveSamples) ||
      !v.count("search_set_samples", s.searchSamples) ||
      !v.count("final_samples", s.finalSamples) ||
      !v.count("support_vectors", parsed.supportVectors) ||
      (header.values.count("calibrated_bias") && !v.real("calibrated_bias", s.calibratedBias)) ||
      (header.values.count("creased_share") && !v.real("creased_share", p.creasedShare)) ||
      (header.values.count("creased_angle") && !v.real("creased_angle", p.creasedAngle)) ||
      !readContext(header, source, s, error))
  {
    return false;
  }
  featureVersion = static_cast<int>(version);
  p.folds = static_cast<int>(folds);
  p.groupFolds = group != 0;
  p.seed = static_cast<std::uint32_t>(seed);
  if (parsed.featureCount == 0)
  {
    error = "model file '" + source + "': feature_count must be positive";
    return false;
  }
  return true;
}

bool readScaling(LineReader& reader, std::size_t featureCount, std::vector<std::string>& names,
  FeatureScaling& scaling, std::string& error)
{
  std::string line;
  for (std::size_t i = 0; i < featureCount; ++i)
  {
    if (!reader.nextContent(line))
    {
      return reader.truncated(error, "scaling line " + std::to_string(i + 1));
    }
    if (line == "[libsvm]")
    {
      return reader.fail(error, "the scaling table has " + std::to_string(i) +
                                  " lines but feature_count is " + std::to_string(featureCount));
    }
    // "index minimum maximum name": the name is the rest of the line.
    std::istringstream in(line);
    std::string index, lo, hi;
    in >> index >> lo >> hi;
    std::string name;
    std::getline(in, name);
    name = trim(name);
    double minimum = 0.0, maximum = 0.0;
    long long k = 0;
    if (!parseInteger(index, k) || k != static_cast<long long>(i + 1))
    {
      return reader.fail(error, "expected scaling line " + std::to_string(i + 1) +
                                  " 'index minimum maximum name', got '" + line + "'");
    }
    if (!parseDouble(lo, minimum) || !parseDouble(hi, maximum) || minimum > maximum)
    {
      return reader.fail(error, "bad minimum/maximum in '" + line + "'");
    }
    if (name.empty())
    {
      return reader.fail(error, "feature " + std::to_string(i + 1) + " has no name");
    }
    names.push_back(name);
    scaling.minimum.push_back(minimum);
    scaling.maximum.push_back(maximum);
  }
  if (!reader.nextContent(line))
  {
    return reader.truncated(error, "the [libsvm] section");
  }
  if (line != "[libsvm]")
  {
    return reader.fail(error, "expected '[libsvm]' after " + std::to_string(featureCount) +
                                " scaling lines (feature_count), got '" + line + "'");
  }
  return true;
}

/// One "keyword values..." line of libsvm's header.
bool expectLibsvmLine(LineReader& reader, const char* keyword, std::size_t valueCount,
  std::vector<std::string>& values, std::string& error)
{
  std::string line;
  if (!reader.nextContent(line))
  {
    return reader.truncated(error, std::string("libsvm's '") + keyword + "' line");
  }
  values = split(line);
  if (values.empty() || values[0] != keyword || values.size() != valueCount + 1)
  {
    return reader.fail(error, std::string("expected libsvm's '") + keyword + "' line with " +
                                std::to_string(valueCount) + " value(s), got '" + line + "'");
  }
  values.erase(values.begin());
  return true;
}

bool readLibsvmHeader(
  LineReader& reader, SvmDecisionFunction& f, std::size_t& total, std::string& error)
{
  std::vector<std::string> v;
  long long a = 0, b = 0;
  if (!expectLibsvmLine(reader, "svm_type", 1, v, error))
    return false;
  if (v[0] != "c_svc")
    return reader.fail(error, "svm_type must be c_svc, got '" + v[0] + "'");
  if (!expectLibsvmLine(reader, "kernel_type", 1, v, error))
    return false;
  if (v[0] != "rbf")
    return reader.fail(error, "kernel_type must be rbf, got '" + v[0] + "'");
  if (!expectLibsvmLine(reader, "gamma", 1, v, error))
    return false;
  if (!parseDouble(v[0], f.gamma) || !(f.gamma > 0.0))
    return reader.fail(error, "gamma must be a positive number, got '" + v[0] + "'");
  if (!expectLibsvmLine(reader, "nr_class", 1, v, error))
    return false;
  if (v[0] != "2")
    return reader.fail(error, "nr_class must be 2, got '" + v[0] + "'");
  if (!expectLibsvmLine(reader, "total_sv", 1, v, error))
    return false;
  if (!parseInteger(v[0], a) || a < 1 || a > std::numeric_limits<std::int32_t>::max())
    return reader.fail(error, "total_sv must be a positive integer, got '" + v[0] + "'");
  total = static_cast<std::size_t>(a);
  if (!expectLibsvmLine(reader, "rho", 1, v, error))
    return false;
  if (!parseDouble(v[0], f.rho))
    return reader.fail(error, "rho must be a finite number, got '" + v[0] + "'");
  if (!expectLibsvmLine(reader, "label", 2, v, error))
    return false;
  if (!parseInteger(v[0], a) || !parseInteger(v[1], b) || a == b ||
      std::min(a, b) != SvmModel::NormalLabel || std::max(a, b) != SvmModel::FeatureLabel)
    return reader.fail(error, "label must be '1 -1' or '-1 1'");
  f.labels = { static_cast<int>(a), static_cast<int>(b) };
  if (!expectLibsvmLine(reader, "nr_sv", 2, v, error))
    return false;
  // Each count checked before the sum, which could overflow.
  const auto most = static_cast<long long>(total);
  if (!parseInteger(v[0], a) || !parseInteger(v[1], b) || a < 1 || b < 1 || a > most || b > most ||
      static_cast<std::size_t>(a + b) != total)
    return reader.fail(error, "nr_sv must be two positive counts adding up to total_sv");
  f.classSupportVectors = { static_cast<std::size_t>(a), static_cast<std::size_t>(b) };
  std::string line;
  if (!reader.nextContent(line))
    return reader.truncated(error, "libsvm's 'SV' line");
  if (line != "SV")
    return reader.fail(error, "expected libsvm's 'SV' line, got '" + line + "'");
  return true;
}

/// "coefficient index:value ..." with 1 <= index <= featureCount increasing;
/// absent indices are 0 (libsvm's sparse format).
bool parseSupportVector(
  const std::string& line, std::size_t featureCount, double& coefficient, double* sv)
{
  std::istringstream in(line);
  std::string token;
  if (!(in >> token) || !parseDouble(token, coefficient))
  {
    return false;
  }
  std::fill(sv, sv + featureCount, 0.0);
  long long previous = 0;
  while (in >> token)
  {
    const std::size_t colon = token.find(':');
    long long index = 0;
    double value = 0.0;
    if (colon == std::string::npos || !parseInteger(token.substr(0, colon), index) ||
        !parseDouble(token.substr(colon + 1), value) || index <= previous ||
        index > static_cast<long long>(featureCount))
    {
      return false;
    }
    sv[index - 1] = value;
    previous = index;
  }
  return true;
}

bool readSupportVectors(
  LineReader& reader, std::size_t featureCount, SvmDecisionFunction& f, std::string& error)
{
  const std::size_t total = f.classSupportVectors[0] + f.classSupportVectors[1];
  // Grown as the lines come, not sized from total_sv: a header that claims
  // 2e9 support vectors must not allocate for them before they are read.
  f.coefficients.clear();
  f.supportVectors.clear();
  std::string line;
  for (std::size_t s = 0; s < total; ++s)
  {
    f.coefficients.resize(s + 1);
    f.supportVectors.resize((s + 1) * featureCount);
    if (!reader.nextContent(line))
    {
      return reader.truncated(
        error, "support vector " + std::to_string(s + 1) + " of " + std::to_string(total));
    }
    if (line == "[end]")
    {
      return reader.fail(error, "only " + std::to_string(s) +
                                  " support vectors before [end], total_sv is " +
                                  std::to_string(total));
    }
    if (!parseSupportVector(
          line, featureCount, f.coefficients[s], f.supportVectors.data() + s * featureCount))
    {
      return reader.fail(
        error, "bad support vector (expected 'coefficient index:value ...' with indices 1.." +
                 std::to_string(featureCount) + " increasing)");
    }
  }
  if (!reader.nextContent(line))
  {
    return reader.truncated(error, "'[end]'");
  }
  if (line != "[end]")
  {
    return reader.fail(
      error, "expected '[end]' after " + std::to_string(total) + " support vectors, got more data");
  }
  return true;
}
} // namespace

void SvmModel::write(std::ostream& out) const
{
  const SvmTrainingParameters& p = this->Parameters;
  const SvmTrainingSummary& s = this->Summary;
  const SvmDecisionFunction& f = this->Function;
  out << "# FeatureLines SVM edge classifier; format described in docs/svm.md.\n"
      << "# Decision d(e) > 0 means feature edge. Class weights: feature edges\n"
      << "# feature_weight, normal edges 1.\n"
      << "format = " << FormatName << " " << FormatVersion << "\n"
      << "feature_version = " << this->FeatureVersion << "\n"
      << "feature_count = " << this->featureCount() << "\n"
      << "feature_label = " << FeatureLabel << "\n"
      << "C = " << num(s.C) << "\n"
      << "gamma = " << num(s.gamma) << "\n"
      << "feature_weight = " << num(p.featureWeight) << "\n"
      << "folds = " << p.folds << "\n"
      << "group_folds = " << (p.groupFolds ? 1 : 0) << "\n"
      << "samples_per_mesh = " << p.samplesPerMesh << "\n";
  if (p.creasedShare > 0.0)
  {
    out << "creased_share = " << num(p.creasedShare) << "\n"
        << "creased_angle = " << num(p.creasedAngle) << "\n";
  }
  out << "search_samples = " << p.searchSamples << "\n"
      << "training_samples = " << p.trainingSamples << "\n"
      << "max_support_vectors = " << p.maxSupportVectors << "\n"
      << "seed = " << p.seed << "\n"
      << "grid_log2_c = " << triple(p.log2C) << "\n"
      << "grid_log2_gamma = " << triple(p.log2Gamma) << "\n"
      << "auc_tolerance = " << num(p.aucTolerance) << "\n"
      << "cv_auc = " << num(s.crossValidatedAuc) << "\n"
      << "calibrated_bias = " << num(s.calibratedBias) << "\n";
  if (!s.contextFeature.empty())
  {
    out << "context_feature = " << s.contextFeature << "\n"
        << "context_knots =";
    for (double k : s.contextKnots)
    {
      out << " " << num(k);
    }
    out << "\ncontext_biases =";
    for (double b : s.contextBiases)
    {
      out << " " << num(b);
    }
    out << "\n";
  }
  out << "training_meshes = " << s.meshes << "\n"
      << "training_set_samples = " << s.samples << "\n"
      << "training_set_positives = " << s.positiveSamples << "\n"
      << "search_set_samples = " << s.searchSamples << "\n"
      << "final_samples = " << s.finalSamples << "\n"
      << "support_vectors = " << f.size() << "\n"
      << "[scaling]\n"
      << "# index minimum maximum name\n";
  for (std::size_t i = 0; i < this->featureCount(); ++i)
  {
    out << (i + 1) << " " << num(this->Scaling.minimum[i]) << " " << num(this->Scaling.maximum[i])
        << " " << this->FeatureNames[i] << "\n";
  }
  // libsvm's own model text (svm_save_model's layout, full precision), on
  // scaled features: the lines up to [end] load with svm_load_model.
  out << "[libsvm]\n"
      << "svm_type c_svc\n"
      << "kernel_type rbf\n"
      << "gamma " << num(f.gamma) << "\n"
      << "nr_class 2\n"
      << "total_sv " << f.size() << "\n"
      << "rho " << num(f.rho) << "\n"
      << "label " << f.labels[0] << " " << f.labels[1] << "\n"
      << "nr_sv " << f.classSupportVectors[0] << " " << f.classSupportVectors[1] << "\n"
      << "SV\n";
  const std::size_t n = this->featureCount();
  for (std::size_t sv = 0; sv < f.size(); ++sv)
  {
    out << num(f.coefficients[sv]) << " ";
    for (std::size_t i = 0; i < n; ++i)
    {
      const double v = f.supportVectors[sv * n + i];
      if (v != 0.0) // libsvm's sparse format leaves zeros out
      {
        out << (i + 1) << ":" << num(v) << " ";
      }
    }
    out << "\n";
  }
  out << "[end]\n";
}

bool SvmModel::read(
  std::istream& in, const std::string& sourceName, SvmModel& model, std::string& error)
{
  LineReader reader(in, sourceName);
  Header header;
  int featureVersion = 0;
  SvmTrainingParameters parameters;
  SvmTrainingSummary summary;
  ParsedHeader parsed;
  std::vector<std::string> names;
  FeatureScaling scaling;
  SvmDecisionFunction function;
  std::size_t total = 0;
  if (!readHeader(reader, header, error) ||
      !interpretHeader(header, sourceName, featureVersion, parameters, summary, parsed, error) ||
      !readScaling(reader, parsed.featureCount, names, scaling, error) ||
      !readLibsvmHeader(reader, function, total, error) ||
      !readSupportVectors(reader, parsed.featureCount, function, error))
  {
    return false;
  }
  if (total != parsed.supportVectors)
  {
    error = "model file '" + sourceName +
            "': support_vectors = " + std::to_string(parsed.supportVectors) +
            " but libsvm's total_sv is " + std::to_string(total);
    return false;
  }
  if (function.gamma != summary.gamma)
  {
    error = "model file '" + sourceName + "': gamma = " + num(summary.gamma) +
            " in the header but " + num(function.gamma) + " in the libsvm section";
    return false;
  }
  SvmModel result(
    std::move(names), featureVersion, std::move(scaling), std::move(function), parameters, summary);
  std::string invalid;
  if (!result.validate(invalid))
  {
    error = "model file '" + sourceName + "': " + invalid;
    return false;
  }
  model = std::move(result);
  return true;
}

bool SvmModel::save(const std::string& path, std::string& error) const
{
  std::string invalid;
  if (!this->validate(invalid))
  {
    error = "cannot save an invalid SVM model: " + invalid;
    return false;
  }
  // Written beside the target and renamed, so that a failed write never
  // leaves a truncated model where a good one was.
  const std::string temporary = path + ".part";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out)
    {
      error = "cannot write the model file '" + path + "'";
      return false;
    }
    this->write(out);
    out.flush();
    if (!out)
    {
      error = "error while writing the model file '" + path + "'";
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    error = "cannot replace the model file '" + path + "'";
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

bool SvmModel::load(const std::string& path, SvmModel& model, std::string& error)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    error = "model file '" + path + "' does not exist (or is not a file)";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open the model file '" + path + "'";
    return false;
  }
  return read(in, path, model, error);
}

// ---------------------------------------------------------------------------
// Default model lookup.

const char* defaultSvmModelFileName()
{
  return "featurelines-default.model";
}

namespace
{
/// Directory of the shared library holding this code.
std::filesystem::path libraryDirectory()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&defaultSvmModelFileName), &info) == 0 ||
      info.dli_fname == nullptr)
  {
    return std::filesystem::path();
  }
  std::error_code ec;
  const std::filesystem::path library = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::filesystem::path() : library.parent_path();
}
} // namespace

std::vector<std::string> defaultSvmModelCandidates()
{
  const char* env = std::getenv("FEATURELINES_MODEL");
  if (env != nullptr && *env != '\0')
  {
    return { env };
  }
  std::vector<std::string> candidates;
  // Installed: DATADIR/featurelines beside the library's LIBDIR; the library
  // is in LIBDIR itself or in LIBDIR/paraview-5.11/plugins/FeatureLines, so
  // look in share/featurelines of the library's directory and its ancestors.
  std::filesystem::path dir = libraryDirectory();
  for (int up = 0; up < 5 && !dir.empty(); ++up)
  {
    candidates.push_back((dir / "share" / "featurelines" / defaultSvmModelFileName()).string());
    if (dir == dir.parent_path())
    {
      break;
    }
    dir = dir.parent_path();
  }
  const std::string source = FEATURELINES_SOURCE_DATA_DIR;
  if (!source.empty())
  {
    candidates.push_back((std::filesystem::path(source) / defaultSvmModelFileName()).string());
  }
  return candidates;
}

bool findDefaultSvmModel(std::string& path, std::string& error)
{
  const std::vector<std::string> candidates = defaultSvmModelCandidates();
  for (const std::string& candidate : candidates)
  {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec))
    {
      path = candidate;
      return true;
    }
  }
  const char* env = std::getenv("FEATURELINES_MODEL");
  if (env != nullptr && *env != '\0')
  {
    error = std::string("the SVM model named by FEATURELINES_MODEL, '") + env + "', does not exist";
    return false;
  }
  error = std::string("the default SVM model '") + defaultSvmModelFileName() +
          "' was not found (looked in:";
  for (const std::string& candidate : candidates)
  {
    error += " " + candidate;
  }
  error += "); give a model file, or set FEATURELINES_MODEL (docs/svm.md)";
  return false;
}

} // namespace fl
