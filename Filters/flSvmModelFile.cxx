// SPDX-License-Identifier: BSD-3-Clause
// The model file of fl::SvmModel (docs/svm.md): write, read, save, load.
#include "flSvmModel.h"

#include "flAtomicFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace fl
{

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
  // A failed write never leaves a truncated model where a good one was.
  return writeStreamAtomically(
    path, [&](std::ostream& out) { this->write(out); }, error);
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

} // namespace fl
