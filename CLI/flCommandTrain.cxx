// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandLine.h"
#include "flEdgeFeatures.h"
#include "flParallel.h"
#include "flSvmTraining.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace fl::cli
{
namespace
{
namespace fs = std::filesystem;

const char* const TrainUsage = R"(usage: featurelines train --out MODEL MESH... [options]

Trains the SVM edge classifier (docs/svm.md) and writes its model file.
Each MESH needs its ground truth beside it (NAME.edges for NAME.off), or is
a list file (.txt or .list) with one training mesh a line:
  MESH [TRUTH [GROUP]]     '#' starts a comment, '-' = the default truth,
                           relative paths are relative to the list file
A MESH that already has an EdgeFeatures cell array (the edge lines of
'featurelines features' or of --cache) is used as it is; otherwise its
features are computed with the default parameters of the Edge Feature
Vector (the invariant set), or as --features, --angles, --no-mesh-context
and --parallel-crease say.

options:
  --out MODEL               the model file to write (required)
  --folds K                 cross-validation folds of the grid search (5)
  --group-folds             folds of whole groups (meshes, or the list's GROUP)
  --samples-per-mesh N      at most N samples per mesh, class ratio kept (5000)
  --creased-share S         draw that share of each mesh's samples from its edges
                            of dihedral angle >= 10 degrees (default 0: one draw)
  --search-samples N        grid-search subsample of the training set (8000, 0 = all)
  --training-samples N      final-model subsample (20000, 0 = all)
  --max-support-vectors N   retrain on fewer samples above N SVs (3000, 0 = none)
  --feature-weight W        class weight of feature edges, normal edges 1 (9)
  --log2c MIN:MAX:STEP      grid of log2 C (-1:11:2)
  --log2g MIN:MAX:STEP      grid of log2 gamma (-11:1:2)
  --auc-tolerance T         near-best points compete on model size (0.002)
  --no-calibration          keep libsvm's constant term (default: shift it by the
                            bias of best F1 on the CV decision values, docs/svm.md)
  --no-context-calibration  one bias for every mesh (default: one per bin of the
                            mesh-context feature, when the features have it)
  --seed N                  seed of subsampling and folds (1)
  --features SET            invariant (default), degrees (the version-1 default
                            model's) or paper (the paper's 43; docs/features.md)
  --angles cosine|degrees   encoding of the angle features (default: the set's,
                            degrees except for paper; docs/features.md)
  --curvatures signed|absolute  principal curvatures signed (convex > 0) or
                            as |Kmin| <= |Kmax| (default: the set's; docs/features.md)
  --no-mesh-context         leave out the mesh-context feature (with --features paper:
                            the paper's 43 features)
  --global-context          the mesh context as one median for the whole mesh,
                            mesh_median_dihedral_deg (default with --features invariant:
                            local_median_dihedral_deg, around each edge; docs/features.md)
  --context-quantile Q      the quantile of the dihedral angles around each edge that the
                            local context takes: 0.5 (default, local_median_dihedral_deg)
                            or a whole percentage from 0.01 to 0.99 (local_qNN_dihedral_deg)
  --parallel-crease         add the feature parallel_crease_deg (docs/features.md)
  --mean-normal-angle       add the mean-normal angles mna_RR_deg (docs/features.md)
  --exact-features          tangent-plane angles over every triangle of the spheres
                            (default: the set's sample budget; docs/tangent-plane-angle.md)
  --cache DIR               keep each mesh's features in DIR and reuse them
  --grid-csv FILE           write the grid search (AUC, SVs per point) as CSV
  --threads N               worker threads (0 or absent: all cores)
)";

struct TrainingItem
{
  std::string mesh;
  std::string truth;
  std::string group;
};

bool hasListExtension(const std::string& path)
{
  const std::string ext = fs::path(path).extension().string();
  return ext == ".txt" || ext == ".list";
}

std::string besideTruth(const std::string& mesh)
{
  return fs::path(mesh).replace_extension(".edges").string();
}

void requireFile(const std::string& path, const std::string& what)
{
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
  {
    throw UsageError(what + " '" + path + "' does not exist");
  }
}

void readList(const std::string& listFile, std::vector<TrainingItem>& items)
{
  std::ifstream in(listFile);
  if (!in)
  {
    throw UsageError("cannot read the list file '" + listFile + "'");
  }
  const fs::path base = fs::path(listFile).parent_path();
  auto resolve = [&](const std::string& p)
  { return fs::path(p).is_absolute() ? p : (base / p).lexically_normal().string(); };
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream tokens(line);
    std::vector<std::string> t;
    for (std::string s; tokens >> s;)
    {
      t.push_back(s);
    }
    if (t.empty())
    {
      continue;
    }
    if (t.size() > 3)
    {
      throw UsageError(listFile + ": line " + std::to_string(number) +
                       ": expected 'MESH [TRUTH [GROUP]]', got " + std::to_string(t.size()) +
                       " fields");
    }
    TrainingItem item;
    item.mesh = resolve(t[0]);
    item.truth = t.size() > 1 && t[1] != "-" ? resolve(t[1]) : besideTruth(item.mesh);
    item.group = t.size() > 2 ? t[2] : item.mesh;
    items.push_back(item);
  }
}

std::array<double, 3> gridOption(const Arguments& args, const char* name, std::array<double, 3> v)
{
  if (!args.has(name))
  {
    return v;
  }
  const std::string text = args.text(name, "");
  std::array<double, 3> out{};
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k)
  {
    const std::size_t colon = k < 2 ? text.find(':', start) : text.size();
    if (colon == std::string::npos)
    {
      throw UsageError(std::string("option ") + name + " needs MIN:MAX:STEP, got '" + text + "'");
    }
    const std::string part = text.substr(start, colon - start);
    char* end = nullptr;
    out[k] = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0')
    {
      throw UsageError(std::string("option ") + name + " needs MIN:MAX:STEP, got '" + text + "'");
    }
    start = colon + 1;
  }
  if (gridValues(out).empty())
  {
    throw UsageError(std::string("option ") + name + ": needs STEP > 0 and MAX >= MIN");
  }
  return out;
}

std::size_t countOption(const Arguments& args, const char* name, std::size_t fallback)
{
  const long long v = args.integer(name, static_cast<long long>(fallback));
  if (v < 0 || v > 100000000LL)
  {
    throw UsageError(std::string("option ") + name + " must lie in [0, 100000000]");
  }
  return static_cast<std::size_t>(v);
}

/// Updates an algorithm with its progress mapped to a callback; its first
/// error is thrown as UsageError prefixed with what, warnings are printed.
void updateQuietly(
  vtkAlgorithm* algorithm, const std::string& what, const std::function<void(double)>& progress)
{
  updateAlgorithm(algorithm, progress, what + ": ");
}

/// How the features of a training mesh are computed.
struct FeatureOptions
{
  int set = vtkEdgeFeatureVector::FEATURES_INVARIANT;
  /// The set's own encoding and context unless --angles / --no-mesh-context.
  int angleEncoding = vtkEdgeFeatureVector::ANGLES_DEGREES;
  bool meshContext = true;
  /// The set's own (local in the invariant set) unless --global-context.
  bool localContext = false;
  /// --context-quantile, default the filter's.
  double localContextQuantile = 0.5;
  /// Off unless --parallel-crease (in no set).
  bool parallelCrease = false;
  /// The set's own, or on with --mean-normal-angle.
  bool meanNormalAngle = false;
  /// The set's own unless --curvatures.
  bool absoluteCurvatures = false;
  /// The set's own; 0 with --exact-features.
  int sampleBudget = 0;

  FeatureOptions() = default;
  FeatureOptions(int featureSet, const std::string& angles, bool noMeshContext, bool globalContext,
    bool parallel, bool meanNormal, const std::string& curvatures, bool exactFeatures)
    : set(featureSet)
  {
    vtkNew<vtkEdgeFeatureVector> features;
    features->SetFeatureSet(featureSet);
    this->angleEncoding = angles.empty()        ? features->GetAngleEncoding()
                          : angles == "degrees" ? vtkEdgeFeatureVector::ANGLES_DEGREES
                                                : vtkEdgeFeatureVector::ANGLES_COSINE;
    this->meshContext = features->GetMeshContext() && !noMeshContext;
    this->localContext = features->GetLocalContext() && !globalContext;
    this->parallelCrease = parallel;
    this->meanNormalAngle = features->GetMeanNormalAngle() || meanNormal;
    this->absoluteCurvatures =
      curvatures.empty() ? features->GetAbsoluteCurvatures() != 0 : curvatures == "absolute";
    this->sampleBudget = exactFeatures ? 0 : features->GetTangentPlaneSampleBudget();
  }

  void apply(vtkEdgeFeatureVector* features) const
  {
    features->SetFeatureSet(this->set);
    features->SetAngleEncoding(this->angleEncoding);
    features->SetMeshContext(this->meshContext);
    features->SetLocalContext(this->localContext);
    features->SetLocalContextQuantile(this->localContextQuantile);
    features->SetParallelCrease(this->parallelCrease);
    features->SetMeanNormalAngle(this->meanNormalAngle);
    features->SetAbsoluteCurvatures(this->absoluteCurvatures);
    features->SetTangentPlaneSampleBudget(this->sampleBudget);
  }
};

/// Cache file of a mesh's features: its name, and a hash of its absolute
/// path, size, modification time and the feature version (and names).
std::string cacheFile(
  const std::string& cacheDir, const std::string& mesh, const FeatureOptions& options)
{
  const int angleEncoding = options.angleEncoding;
  const bool meshContext = options.meshContext;
  std::error_code ec;
  const fs::path absolute = fs::absolute(mesh, ec);
  const auto size = fs::file_size(mesh, ec);
  const auto time = fs::last_write_time(mesh, ec).time_since_epoch().count();
  std::ostringstream key;
  key << absolute.string() << '\n'
      << size << '\n'
      << time << '\n'
      << fl::EdgeFeatureVersion << '\n'
      << fl::edgeFeatureNames().size();
  if (angleEncoding != vtkEdgeFeatureVector::ANGLES_COSINE)
  {
    key << '\n' << "angles " << angleEncoding; // cosine keys stay those of older caches
  }
  if (meshContext)
  {
    key << '\n' << "mesh context";
  }
  if (options.set == vtkEdgeFeatureVector::FEATURES_INVARIANT)
  {
    // Other scales and names than the older sets with the same flags.
    vtkNew<vtkEdgeFeatureVector> features;
    options.apply(features);
    fl::EdgeFeatureParameters parameters;
    std::string error;
    features->GetParameters(parameters, error);
    for (const std::string& name : fl::edgeFeatureNames(parameters))
    {
      key << '\n' << name;
    }
  }
  if (options.sampleBudget != 0)
  {
    key << '\n' << "sample budget " << options.sampleBudget; // exact keys stay the older ones
    // The approximations that come with a budget (docs/features.md,
    // "Approximate neighbourhoods"): features cached without them differ.
    vtkNew<vtkEdgeFeatureVector> features;
    options.apply(features);
    fl::EdgeFeatureParameters parameters;
    std::string error;
    features->GetParameters(parameters, error);
    if (parameters.tangentPlane.flatTolerance > 0.0 || parameters.curvature.skipTolerance > 0.0)
    {
      key << '\n'
          << "flat tolerance " << parameters.tangentPlane.flatTolerance << " curvature skip "
          << parameters.curvature.skipTolerance;
    }
  }
  std::uint64_t h = 1469598103934665603ULL; // FNV-1a
  for (unsigned char c : key.str())
  {
    h = (h ^ c) * 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return (fs::path(cacheDir) / (fs::path(mesh).stem().string() + "." + hex + ".features.vtp"))
    .string();
}

bool hasFeatures(vtkPolyData* data)
{
  return data->GetCellData()->GetArray("EdgeFeatures") != nullptr;
}

/// The edge lines with EdgeFeatures of one training mesh.
vtkSmartPointer<vtkPolyData> featureLines(const TrainingItem& item, const std::string& cacheDir,
  const FeatureOptions& options, const std::function<void(double)>& progress, bool& cached)
{
  cached = false;
  std::string cachePath;
  if (!cacheDir.empty())
  {
    cachePath = cacheFile(cacheDir, item.mesh, options);
    std::error_code ec;
    if (fs::is_regular_file(cachePath, ec))
    {
      vtkSmartPointer<vtkPolyData> lines = readMesh(cachePath);
      if (hasFeatures(lines))
      {
        cached = true;
        return lines;
      }
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = readMesh(item.mesh);
  if (hasFeatures(mesh))
  {
    return mesh;
  }
  vtkNew<vtkEdgeFeatureVector> features;
  options.apply(features);
  features->SetInputData(mesh);
  updateQuietly(features, item.mesh + ": features", progress);
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  lines->ShallowCopy(features->GetOutput());
  if (!cachePath.empty())
  {
    writePolyData(lines, cachePath);
  }
  return lines;
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void writeGridCsv(const std::string& path, const SvmTrainingResult& result)
{
  writeTextFile(path,
    [&](std::ostream& out)
    {
      out.precision(10);
      out << "log2c,log2gamma,auc,support_vectors,seconds,chosen\n";
      for (std::size_t i = 0; i < result.grid.size(); ++i)
      {
        const SvmGridPoint& p = result.grid[i];
        out << p.log2C << ',' << p.log2Gamma << ',' << p.auc << ',' << p.supportVectors << ','
            << p.seconds << ',' << (i == result.chosen ? 1 : 0) << '\n';
      }
    });
}
} // namespace

int trainCommand(const std::vector<std::string>& argv)
{
  const Arguments args(argv,
    { "--out", "-o", "--folds", "--samples-per-mesh", "--search-samples", "--training-samples",
      "--max-support-vectors", "--feature-weight", "--log2c", "--log2g", "--auc-tolerance",
      "--seed", "--cache", "--grid-csv", "--threads", "--angles", "--features", "--curvatures",
      "--creased-share", "--context-quantile" },
    { "--group-folds", "--no-mesh-context", "--global-context", "--parallel-crease",
      "--mean-normal-angle", "--no-calibration", "--no-context-calibration", "--exact-features" });
  if (args.help())
  {
    std::fputs(TrainUsage, stdout);
    return 0;
  }
  const std::string out = args.text("--out", args.text("-o", ""));
  if (out.empty())
  {
    throw UsageError("missing --out MODEL");
  }
  if (args.positional().empty())
  {
    throw UsageError("no training mesh given (see --help)");
  }
  refuseToOverwriteInputs(out, args.positional());
  SvmTrainingParameters params;
  const long long folds = args.integer("--folds", params.folds);
  if (folds < 2 || folds > 100)
  {
    throw UsageError("--folds must lie in [2, 100]");
  }
  params.folds = static_cast<int>(folds);
  params.groupFolds = args.has("--group-folds");
  params.calibrateBias = !args.has("--no-calibration");
  if (args.has("--no-context-calibration"))
  {
    params.contextFeature.clear();
  }
  params.samplesPerMesh = countOption(args, "--samples-per-mesh", params.samplesPerMesh);
  params.creasedShare = args.number("--creased-share", params.creasedShare);
  if (!(params.creasedShare >= 0.0 && params.creasedShare <= 1.0))
  {
    throw UsageError("--creased-share must lie in [0, 1]");
  }
  params.searchSamples = countOption(args, "--search-samples", params.searchSamples);
  params.trainingSamples = countOption(args, "--training-samples", params.trainingSamples);
  params.maxSupportVectors = countOption(args, "--max-support-vectors", params.maxSupportVectors);
  params.featureWeight = args.number("--feature-weight", params.featureWeight);
  if (!(params.featureWeight > 0.0 && params.featureWeight < 1e6))
  {
    throw UsageError("--feature-weight must lie in (0, 1e6)");
  }
  params.log2C = gridOption(args, "--log2c", params.log2C);
  params.log2Gamma = gridOption(args, "--log2g", params.log2Gamma);
  params.aucTolerance = args.number("--auc-tolerance", params.aucTolerance);
  if (!(params.aucTolerance >= 0.0 && params.aucTolerance <= 1.0))
  {
    throw UsageError("--auc-tolerance must lie in [0, 1]");
  }
  const long long seed = args.integer("--seed", params.seed);
  if (seed < 0 || seed > 4294967295LL)
  {
    throw UsageError("--seed must lie in [0, 4294967295]");
  }
  params.seed = static_cast<std::uint32_t>(seed);
  setThreads(args);
  params.threads = fl::parallelThreads();
  const std::string angles = args.text("--angles", "");
  if (!angles.empty() && angles != "cosine" && angles != "degrees")
  {
    throw UsageError("--angles must be 'cosine' or 'degrees', got '" + angles + "'");
  }
  const std::string curvatures = args.text("--curvatures", "");
  if (!curvatures.empty() && curvatures != "signed" && curvatures != "absolute")
  {
    throw UsageError("--curvatures must be 'signed' or 'absolute', got '" + curvatures + "'");
  }
  FeatureOptions featureOptions(featureSetOption(args), angles, args.has("--no-mesh-context"),
    args.has("--global-context"), args.has("--parallel-crease"), args.has("--mean-normal-angle"),
    curvatures, args.has("--exact-features"));
  featureOptions.localContextQuantile =
    args.number("--context-quantile", featureOptions.localContextQuantile);
  if (args.has("--context-quantile") && !featureOptions.localContext)
  {
    throw UsageError("--context-quantile needs the local context (not --global-context, and "
                     "the invariant feature set)");
  }
  {
    vtkNew<vtkEdgeFeatureVector> features;
    featureOptions.apply(features);
    fl::EdgeFeatureParameters parameters;
    std::string problem;
    if (!features->GetParameters(parameters, problem))
    {
      throw UsageError("--context-quantile: " + problem);
    }
  }
  const std::string cacheDir = args.text("--cache", "");
  if (!cacheDir.empty())
  {
    std::error_code ec;
    fs::create_directories(cacheDir, ec);
    if (!fs::is_directory(cacheDir, ec))
    {
      throw UsageError("cannot create the cache directory '" + cacheDir + "'");
    }
  }

  std::vector<TrainingItem> items;
  for (const std::string& p : args.positional())
  {
    if (hasListExtension(p))
    {
      readList(p, items);
    }
    else
    {
      items.push_back({ p, besideTruth(p), p });
    }
  }
  if (items.empty())
  {
    throw UsageError("the list files name no training mesh");
  }
  for (const TrainingItem& item : items)
  {
    requireFile(item.mesh, "training mesh");
    requireFile(item.truth, "ground truth of '" + item.mesh + "':");
  }

  // Features and ground truth of every mesh, into the sample set.
  const auto start = std::chrono::steady_clock::now();
  SvmSampleAssembler assembler(params);
  std::map<std::string, std::int32_t> groups;
  std::size_t cachedMeshes = 0;
  {
    ProgressBar bar("features of " + std::to_string(items.size()) + " meshes");
    for (std::size_t m = 0; m < items.size(); ++m)
    {
      const TrainingItem& item = items[m];
      const double n = static_cast<double>(items.size());
      bool cached = false;
      vtkSmartPointer<vtkPolyData> lines = featureLines(
        item, cacheDir, featureOptions, [&](double f) { bar.update((m + 0.95 * f) / n); }, cached);
      cachedMeshes += cached;
      vtkNew<vtkEdgeGroundTruth> truth;
      truth->SetInputData(lines);
      truth->SetFileName(item.truth.c_str());
      updateQuietly(truth, item.mesh + ": ground truth", {});
      std::vector<double> values, truthValues, dihedral;
      std::vector<std::string> meshNames;
      int meshVersion = 0;
      std::string error;
      if (!vtkSVMEdgeClassifier::ReadEdgeFeatures(
            truth->GetOutput(), values, meshNames, meshVersion, error))
      {
        throw UsageError(item.mesh + ": " + error);
      }
      vtkEdgeLinesAlgorithm::GetEdgeArray(truth->GetOutput(), "GroundTruth", truthValues);
      vtkEdgeLinesAlgorithm::GetEdgeArray(truth->GetOutput(), "DihedralAngle", dihedral);
      const auto group =
        groups.emplace(item.group, static_cast<std::int32_t>(groups.size())).first->second;
      switch (assembler.add(values, meshNames, meshVersion, truthValues, dihedral, group, error))
      {
        case SvmSampleAssembler::Problem::None:
          break;
        case SvmSampleAssembler::Problem::OtherFeatures:
          throw UsageError(item.mesh + ": its features (names or version " +
                           std::to_string(meshVersion) + ") differ from those of " + items[0].mesh);
        case SvmSampleAssembler::Problem::NoDihedralAngles:
          throw UsageError(item.mesh + ": no DihedralAngle cell array for --creased-share");
        case SvmSampleAssembler::Problem::Samples:
          throw UsageError(item.mesh + ": " + error);
      }
      bar.update((m + 1.0) / n);
    }
    bar.finish();
  }
  const double featureSeconds = secondsSince(start);
  const SvmSampleSet& set = assembler.samples();
  std::printf("training set    %zu meshes (%zu groups), %zu edges (%zu feature edges)%s\n",
    set.meshes, groups.size(), set.edgesSeen, assembler.positiveEdges(),
    cacheDir.empty() ? "" : (", " + std::to_string(cachedMeshes) + " from the cache").c_str());
  std::printf("samples         %zu (%zu feature, %zu creased), %zu duplicates and %zu non-finite "
              "removed, %zu beyond %zu per mesh\n",
    set.size(), set.positives(), set.creasedSamples, set.duplicatesRemoved, set.nonFiniteRemoved,
    set.subsampledAway, params.samplesPerMesh);
  std::fflush(stdout);

  SvmTrainingResult result;
  std::string error;
  bool trained = false;
  {
    ProgressBar bar("training");
    trained = trainSvm(set, assembler.featureNames(), assembler.featureVersion(), params, result,
      error, [&](double fraction, const std::string&) { bar.update(fraction); });
    if (trained)
    {
      bar.finish();
    }
  }
  if (!trained)
  {
    throw UsageError(error);
  }
  if (!result.model.save(out, error))
  {
    throw UsageError(error);
  }
  if (args.has("--grid-csv"))
  {
    writeGridCsv(args.text("--grid-csv", ""), result);
  }
  const SvmTrainingSummary& s = result.model.summary();
  std::printf("grid search     %zu points x %d folds on %zu samples, %.1f s\n", result.grid.size(),
    params.folds, s.searchSamples, result.searchSeconds);
  std::printf("  %7s %10s %9s %9s\n", "log2 C", "log2 gamma", "CV AUC", "SVs");
  for (std::size_t i = 0; i < result.grid.size(); ++i)
  {
    const SvmGridPoint& p = result.grid[i];
    std::printf("  %7g %10g %9.6f %9.1f%s\n", p.log2C, p.log2Gamma, p.auc, p.supportVectors,
      i == result.chosen ? "  <- chosen" : "");
  }
  std::printf("model           C = %g, gamma = %g, %zu support vectors from %zu samples "
              "(%d training run(s), %.1f s)\n",
    s.C, s.gamma, result.model.supportVectorCount(), s.finalSamples, result.finalAttempts,
    result.finalSeconds);
  std::printf("CV AUC          %.6f\n", s.crossValidatedAuc);
  std::printf("calibrated bias %+.4f%s\n", s.calibratedBias,
    params.calibrateBias ? " (best F1 of the CV decision values, in the model)" : " (off)");
  if (!s.contextFeature.empty())
  {
    std::printf("context bias   ");
    for (std::size_t k = 0; k < s.contextKnots.size(); ++k)
    {
      std::printf(
        " %+.3f at %s %.3g", s.contextBiases[k], s.contextFeature.c_str(), s.contextKnots[k]);
    }
    std::printf("\n");
  }
  std::printf(
    "time            %.1f s features, %.1f s total\n", featureSeconds, secondsSince(start));
  std::printf("model file      %s\n", out.c_str());
  return 0;
}

} // namespace fl::cli
