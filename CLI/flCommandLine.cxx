// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandLine.h"

#include "flAtomicFile.h"
#include "flEdgeFeatures.h"
#include "flParallel.h"
#include "vtkFeatureLines.h"
#include "vtkFeatureLinesIO.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sys/resource.h>
#include <unistd.h>

namespace fl::cli
{

Arguments::Arguments(const std::vector<std::string>& args,
  const std::set<std::string>& valueOptions, const std::set<std::string>& flagOptions)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help")
    {
      Help = true;
      continue;
    }
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.')))
    {
      std::string name = a;
      std::string value;
      bool hasValue = false;
      const std::size_t eq = a.find('=');
      if (eq != std::string::npos)
      {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
        hasValue = true;
      }
      if (flagOptions.count(name))
      {
        if (hasValue)
        {
          throw UsageError("option " + name + " takes no value");
        }
        Flags.insert(name);
        continue;
      }
      if (!valueOptions.count(name))
      {
        throw UsageError("unknown option '" + name + "' (see --help)");
      }
      if (!hasValue)
      {
        if (i + 1 >= args.size())
        {
          throw UsageError("option " + name + " needs a value");
        }
        value = args[++i];
      }
      Values.emplace(name, value);
      continue;
    }
    Positional.push_back(a);
  }
}

bool Arguments::has(const std::string& name) const
{
  return Flags.count(name) > 0 || Values.count(name) > 0;
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const
{
  auto range = Values.equal_range(name);
  return range.first == range.second ? fallback : std::prev(range.second)->second;
}

std::vector<std::string> Arguments::all(const std::string& name) const
{
  std::vector<std::string> out;
  auto range = Values.equal_range(name);
  for (auto it = range.first; it != range.second; ++it)
  {
    out.push_back(it->second);
  }
  return out;
}

double Arguments::number(const std::string& name, double fallback) const
{
  if (!Values.count(name))
  {
    return fallback;
  }
  const std::string s = text(name, "");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0')
  {
    throw UsageError("option " + name + " needs a number, got '" + s + "'");
  }
  return v;
}

long long Arguments::integer(const std::string& name, long long fallback) const
{
  if (!Values.count(name))
  {
    return fallback;
  }
  const std::string s = text(name, "");
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0')
  {
    throw UsageError("option " + name + " needs an integer, got '" + s + "'");
  }
  return v;
}

std::string escapeControl(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (const char c : text)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f)
    {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    }
    else
    {
      out += c;
    }
  }
  return out;
}

void printDiagnostic(const char* kind, const std::string& message)
{
  std::fprintf(stderr, "featurelines: %s: %s\n", kind, escapeControl(message).c_str());
}

namespace
{
std::string megabytes(std::uint64_t bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MB", static_cast<double>(bytes) / 1e6);
  return text;
}
} // namespace

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh;
  try
  {
    mesh = vtkFeatureLinesIO::ReadMesh(path, error);
  }
  catch (const std::bad_alloc&)
  {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    throw UsageError(path + ": not enough memory to read this mesh (a " +
                     (ec ? std::string("file of unknown size") : megabytes(size) + " file") + ", " +
                     megabytes(availableMemoryBytes()) + " available)");
  }
  if (!mesh)
  {
    throw UsageError(error);
  }
  return mesh;
}

std::uint64_t estimatePipelineBytes(std::uint64_t triangles, const std::string& method)
{
  // Peak resident memory per triangle, rounded up, of detect --timings runs
  // (docs/benchmarks.md): svm-graphcut 1.78 GB at 1.15M triangles, the
  // graph cut 778 MB at 1M, the edge topology 207 MB at 1M.
  std::uint64_t perTriangle = 300; // threshold, hysteresis
  if (method == "svm" || method == "svm-graphcut" || method == "features")
  {
    perTriangle = 1600;
  }
  else if (method == "dihedral-graphcut")
  {
    perTriangle = 800;
  }
  return triangles * perTriangle;
}

std::uint64_t availableMemoryBytes()
{
  std::uint64_t available = UINT64_MAX;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kilobytes = 0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit)
  {
    if (key == "MemAvailable:")
    {
      available = kilobytes * 1024;
      break;
    }
  }
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
  {
    // What the address-space limit leaves beyond the process's current size.
    std::ifstream statm("/proc/self/statm");
    std::uint64_t pages = 0;
    statm >> pages;
    const std::uint64_t used = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
    const std::uint64_t left = limit.rlim_cur > used ? limit.rlim_cur - used : 0;
    available = std::min(available, left);
  }
  return available;
}

void checkPipelineMemory(vtkPolyData* mesh, const std::string& path, const std::string& method)
{
  const auto triangles = static_cast<std::uint64_t>(mesh->GetNumberOfPolys());
  const std::uint64_t needed = estimatePipelineBytes(triangles, method);
  const std::uint64_t available = availableMemoryBytes();
  const std::string size = std::to_string(triangles) + " polygons, " +
                           std::to_string(mesh->GetNumberOfPoints()) + " points";
  if (needed > available)
  {
    throw UsageError(path + ": the mesh (" + size + ") needs about " + megabytes(needed) + " for " +
                     method + ", more than the " + megabytes(available) + " available");
  }
  if (triangles >= LargeMeshTriangles)
  {
    printDiagnostic("note", path + ": " + size + ": " + method + " needs about " +
                              megabytes(needed) + " (" + megabytes(available) + " available)");
  }
}

void writePolyData(vtkPolyData* data, const std::string& path)
{
  std::string error;
  if (!vtkFeatureLinesIO::WritePolyData(data, path, error))
  {
    throw UsageError(error);
  }
}

void writeTextFile(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  std::string error;
  if (!fl::writeStreamAtomically(path, write, error))
  {
    throw UsageError(error);
  }
}

void refuseToOverwriteInputs(const std::string& output, const std::vector<std::string>& inputs)
{
  for (const std::string& input : inputs)
  {
    std::error_code ec;
    if (std::filesystem::equivalent(output, input, ec) && !ec)
    {
      throw UsageError("the output '" + output + "' is the input '" + input +
                       "': write the result to another file");
    }
  }
}

std::string requireOne(const Arguments& args, const char* what)
{
  if (args.positional().size() != 1)
  {
    throw UsageError(std::string("expected one ") + what + " (see --help)");
  }
  return args.positional()[0];
}

std::string requireOutput(const Arguments& args, const char* placeholder, const std::string& input)
{
  const std::string out = args.text("-o", args.text("--output", ""));
  if (out.empty())
  {
    throw UsageError(std::string("missing -o ") + placeholder);
  }
  refuseToOverwriteInputs(out, { input });
  return out;
}

int featureSetOption(const Arguments& args)
{
  const std::string name = args.text("--features", "invariant");
  fl::EdgeFeatureSet set;
  if (!fl::parseEdgeFeatureSet(name, set))
  {
    throw UsageError("unknown --features '" + name + "' (paper, degrees, invariant)");
  }
  return static_cast<int>(set); // vtkEdgeFeatureVector's FEATURES_* follow fl::EdgeFeatureSet
}

void setThreads(const Arguments& args)
{
  const long long threads = args.integer("--threads", 0);
  if (threads < 0)
  {
    throw UsageError("--threads must be positive");
  }
  fl::initializeParallel(static_cast<int>(threads));
}

ProgressBar::ProgressBar(std::string label)
  : Label(std::move(label))
  , Terminal(isatty(STDERR_FILENO) != 0)
{
}

ProgressBar::~ProgressBar()
{
  if (Shown >= 0 && !Done && Terminal)
  {
    std::fputc('\n', stderr);
  }
}

void ProgressBar::update(double fraction)
{
  const int percent = static_cast<int>(std::max(0.0, std::min(1.0, fraction)) * 100.0 + 0.5);
  // On a terminal redraw every percent; in a log write 0, 50 and 100 only.
  const int step = Terminal ? 1 : 50;
  if (percent / step == Shown / step && Shown >= 0)
  {
    return;
  }
  Shown = percent;
  constexpr int width = 30;
  const int filled = percent * width / 100;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "%s%-24s [%s] %3d%%%s", Terminal ? "\r" : "", Label.c_str(), bar.c_str(),
    percent, Terminal ? "" : "\n");
  std::fflush(stderr);
}

void ProgressBar::finish()
{
  update(1.0);
  if (Terminal && !Done)
  {
    std::fputc('\n', stderr);
  }
  Done = true;
}

namespace
{
struct RunState
{
  const std::function<void(double)>* Progress;
  std::string Error;
};
} // namespace

void updateAlgorithm(vtkAlgorithm* algorithm, const std::function<void(double)>& progress,
  const std::string& errorPrefix)
{
  RunState state{ &progress, {} };
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&state);
  onProgress->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* data)
    {
      auto* s = static_cast<RunState*>(client);
      if (*s->Progress)
      {
        (*s->Progress)(*static_cast<double*>(data));
      }
    });
  vtkNew<vtkCallbackCommand> onMessage;
  onMessage->SetClientData(&state);
  onMessage->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* data)
    {
      auto* s = static_cast<RunState*>(client);
      const std::string text =
        data ? vtkFeatureLines::GetMessageText(static_cast<const char*>(data)) : "unknown error";
      if (event == vtkCommand::ErrorEvent)
      {
        if (s->Error.empty())
        {
          s->Error = text;
        }
      }
      else
      {
        printDiagnostic("warning", text);
      }
    });
  // The executive's "returned failure" (a multi-line dump of the request)
  // repeats the algorithm's error: drop it, the error line says it.
  vtkNew<vtkCallbackCommand> ignore;
  algorithm->AddObserver(vtkCommand::ProgressEvent, onProgress);
  algorithm->AddObserver(vtkCommand::ErrorEvent, onMessage);
  algorithm->AddObserver(vtkCommand::WarningEvent, onMessage);
  const unsigned long executiveTag =
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
  algorithm->Update();
  algorithm->RemoveObserver(onProgress);
  algorithm->RemoveObserver(onMessage);
  algorithm->GetExecutive()->RemoveObserver(executiveTag);
  if (!state.Error.empty())
  {
    throw UsageError(errorPrefix + state.Error);
  }
}

void runAlgorithm(vtkAlgorithm* algorithm, const std::string& label)
{
  ProgressBar bar(label);
  updateAlgorithm(algorithm, [&bar](double fraction) { bar.update(fraction); });
  bar.finish();
}

const char* const MethodOptionsHelp = R"(methods (--method NAME):
  threshold    dihedral angle >= --angle DEG (default 30), like vtkFeatureEdges
  hysteresis   seeds at >= --high DEG (default 40), grown along >= --low DEG (default 20)
  svm          the paper's SVM on the edge features (the model's: the shipped one has
               the 43 in degrees + mesh context): d(e) > --bias B (default 0),
               model --model FILE (default: the shipped featurelines-default.model)
  dihedral-graphcut  graph cut of the paper's energy with the dihedral data term
               ("dih+G"): --theta-true DEG (default 65) and --mu, --beta, --lambda,
               --sigma (default 2, 1e-3, 15, 10)
  svm-graphcut the svm method's d(e), then the graph cut with the SVM data term
               ("SVM+G"): --bias B added to d(e), --model FILE, and --mu, --beta,
               --lambda, --sigma (default 0.1, 0, 15, 10); creases of >= 30 degrees
               between planar regions at every tangent-plane scale, and isolated
               ones of >= 10 degrees, are feature edges (--no-planar-creases: the
               energy alone; docs/graph-cut.md); on clean parts, creases of >= 30
               degrees with d(e) + B > -0.75, and isolated ones at any d(e), too
               (--no-clean-part-creases: not); then groups of fewer than 3 feature
               edges lose those with d(e) + B <= 0 (--no-fragment-removal: not)
  svm, svm-graphcut: --exact-features computes the tangent-plane angles over every
               triangle of their spheres (default: a fixed sample of the large ones,
               docs/tangent-plane-angle.md)
border and non-manifold edges are always feature edges.
)";

std::string methodOption(const Arguments& args)
{
  // One default for the CLI and the Feature Lines filter.
  return args.text("--method", vtkFeatureLines::GetMethodName(vtkFeatureLines::DefaultMethod()));
}

// Options every method-running command accepts.
std::set<std::string> methodValueOptions()
{
  return { "--method", "--angle", "--high", "--low", "--threads", "--theta-true", "--mu", "--beta",
    "--lambda", "--sigma", "--corner-angle", "--model", "--bias" };
}

void configureMethod(vtkFeatureLines* filter, const Arguments& args)
{
  const std::string method = methodOption(args);
  const int id = vtkFeatureLines::GetMethodFromName(method);
  if (id < 0)
  {
    throw UsageError("unknown method '" + method +
                     "' (threshold, hysteresis, svm, dihedral-graphcut, svm-graphcut)");
  }
  vtkFeatureLines* f = filter;
  f->SetMethod(id);
  f->SetFeatureAngle(args.number("--angle", f->GetFeatureAngle()));
  f->SetHighAngle(args.number("--high", f->GetHighAngle()));
  f->SetLowAngle(args.number("--low", f->GetLowAngle()));
  if (args.has("--model"))
  {
    f->SetModelFileName(args.text("--model", "").c_str());
  }
  f->SetBias(args.number("--bias", f->GetBias()));
  f->SetThetaTrue(args.number("--theta-true", f->GetThetaTrue()));
  // --mu, --beta, --lambda and --sigma are the chosen graph cut's.
  f->SetSVMMu(args.number("--mu", f->GetSVMMu()));
  f->SetSVMBeta(args.number("--beta", f->GetSVMBeta()));
  f->SetSVMLambda(args.number("--lambda", f->GetSVMLambda()));
  f->SetSVMSigma(args.number("--sigma", f->GetSVMSigma()));
  f->SetDihedralMu(args.number("--mu", f->GetDihedralMu()));
  f->SetDihedralBeta(args.number("--beta", f->GetDihedralBeta()));
  f->SetDihedralLambda(args.number("--lambda", f->GetDihedralLambda()));
  f->SetDihedralSigma(args.number("--sigma", f->GetDihedralSigma()));
  f->SetPlanarCreases(!args.has("--no-planar-creases"));
  f->SetCleanPartCreases(!args.has("--no-clean-part-creases"));
  f->SetFragmentRemoval(!args.has("--no-fragment-removal"));
  f->SetExactFeatures(args.has("--exact-features"));
}

void runMethod(vtkFeatureLines* filter, vtkPolyData* mesh, const std::string& label)
{
  filter->SetInputData(mesh);
  try
  {
    runAlgorithm(filter, label);
  }
  catch (const UsageError&)
  {
    // The methods of one filter (and the SVM) word their errors as that
    // filter does, the graph cuts with the name of the stage that failed.
    const int method = filter->GetMethod();
    if (method == vtkFeatureLines::DIHEDRAL_GRAPHCUT || method == vtkFeatureLines::SVM_GRAPHCUT ||
        filter->GetStageError().empty())
    {
      throw;
    }
    throw UsageError(filter->GetStageError());
  }
}

vtkSmartPointer<vtkPolyData> runMethod(
  vtkPolyData* mesh, const Arguments& args, std::vector<vtkFeatureLines::StageTiming>* stages)
{
  vtkNew<vtkFeatureLines> filter;
  configureMethod(filter, args);
  filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
  runMethod(filter, mesh, methodOption(args));
  if (stages)
  {
    *stages = filter->GetStageTimings();
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(filter->GetOutput());
  return result;
}

} // namespace fl::cli
