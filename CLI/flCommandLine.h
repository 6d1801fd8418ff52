// SPDX-License-Identifier: BSD-3-Clause
// The commands of the CLI and what they share: argument parsing, error
// reporting, the progress bar, mesh I/O and the --method options.
#ifndef flCommandLine_h
#define flCommandLine_h

#include "vtkFeatureLines.h"

#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace fl::cli
{

/// Thrown for any user error: main prints "featurelines: error: what()" and exits 1.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Positional arguments and --options of one command. Options are declared
/// first (flags take no value), so a typo is an error, not ignored.
class Arguments
{
public:
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
    const std::set<std::string>& flagOptions);

  const std::vector<std::string>& positional() const { return Positional; }
  bool has(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  std::vector<std::string> all(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  long long integer(const std::string& name, long long fallback) const;
  bool help() const { return Help; }

private:
  std::vector<std::string> Positional;
  std::multimap<std::string, std::string> Values;
  std::set<std::string> Flags;
  bool Help = false;
};

/// Updates an algorithm, reporting its progress (0..1) to progress (may be
/// empty); its warnings are printed as "featurelines: warning:" lines and its
/// first error is thrown as UsageError, prefixed with errorPrefix.
void updateAlgorithm(vtkAlgorithm* algorithm, const std::function<void(double)>& progress,
  const std::string& errorPrefix = std::string());

/// Runs an algorithm: a progress bar on stderr while it runs, its warnings
/// as "featurelines: warning:" lines, its first error thrown as UsageError.
void runAlgorithm(vtkAlgorithm* algorithm, const std::string& label);

/// Reads a mesh (any supported format) or throws UsageError.
vtkSmartPointer<vtkPolyData> readMesh(const std::string& path);

/// text with its control characters (bytes below 0x20, and 0x7f) written
/// as \xNN, so that a file name cannot move the cursor or recolour the
/// terminal when an error line prints it.
std::string escapeControl(const std::string& text);

/// Prints "featurelines: KIND: message" on stderr, control characters escaped.
void printDiagnostic(const char* kind, const std::string& message);

/// Memory the pipeline of a command needs for a mesh, from the peak resident
/// memory measured per triangle (docs/reliability.md): what is the largest
/// for method (threshold, hysteresis, dihedral-graphcut, svm, svm-graphcut;
/// "features" for the features command).
std::uint64_t estimatePipelineBytes(std::uint64_t triangles, const std::string& method);

/// Memory this process can still obtain: the smaller of the system's
/// MemAvailable and what its address-space limit (ulimit -v) leaves.
std::uint64_t availableMemoryBytes();

/// Meshes from this many triangles get the memory note before the pipeline.
constexpr std::uint64_t LargeMeshTriangles = 500000;

/// Before the expensive stages: prints the estimate on stderr for a large
/// mesh, and throws UsageError naming the mesh's size when the estimate
/// exceeds the available memory.
void checkPipelineMemory(vtkPolyData* mesh, const std::string& path, const std::string& method);

/// Writes polydata by extension (.vtp inline binary, ...) or throws UsageError.
void writePolyData(vtkPolyData* data, const std::string& path);

/// Writes a text file through fl::writeStreamAtomically (a failure leaves the
/// previous file or none) or throws UsageError.
void writeTextFile(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Throws UsageError when output names the same file as one of inputs (an
/// existing file reached by any path: links, "./", ...), so that a command
/// never overwrites what it reads.
void refuseToOverwriteInputs(const std::string& output, const std::vector<std::string>& inputs);

/// The single positional argument, or UsageError naming what was expected.
std::string requireOne(const Arguments& args, const char* what);

/// The -o (or --output) file: UsageError "missing -o placeholder" without
/// it, and refuseToOverwriteInputs against input.
std::string requireOutput(const Arguments& args, const char* placeholder, const std::string& input);

/// Applies --threads N (0 or absent: all cores) to vtkSMPTools.
void setThreads(const Arguments& args);

/// The feature set named by --features (paper, degrees, invariant; default
/// invariant) as a vtkEdgeFeatureVector FEATURES_* value; UsageError for an
/// unknown name.
int featureSetOption(const Arguments& args);

/// The methods' part of the --help of detect and evaluate.
extern const char* const MethodOptionsHelp;

/// The value options of every command that runs a method (--method, its
/// parameters, --threads).
std::set<std::string> methodValueOptions();

/// The --method name; default vtkFeatureLines::DefaultMethod()'s.
std::string methodOption(const Arguments& args);

/// Sets a Feature Lines filter to --method and its options (every method's,
/// the chosen one's apply); UsageError for an unknown method.
void configureMethod(vtkFeatureLines* filter, const Arguments& args);

/// Runs a configured Feature Lines filter on mesh with a progress bar
/// labelled label; UsageError with the filter's error on failure.
void runMethod(vtkFeatureLines* filter, vtkPolyData* mesh, const std::string& label);

/// Runs --method with its options on a mesh (or on edge lines that carry
/// EdgeFeatures already) and returns every edge with the method's arrays;
/// stages, when given, gets the stage timings. UsageError on failure.
vtkSmartPointer<vtkPolyData> runMethod(vtkPolyData* mesh, const Arguments& args,
  std::vector<vtkFeatureLines::StageTiming>* stages = nullptr);

/// The commands, one flCommand<Name>.cxx each (see their --help and
/// docs/cli.md); main (featurelines.cxx) maps their names to them.
/// featurelines detect IN -o OUT.vtp [--method NAME] ...
int detectCommand(const std::vector<std::string>& args);
/// featurelines evaluate IN --truth IN.edges [--method NAME] [--json] ...
int evaluateCommand(const std::vector<std::string>& args);
/// featurelines features IN -o OUT.vtp [--scales LIST] [--reference NAME] ...
int featuresCommand(const std::vector<std::string>& args);
/// featurelines fscore MESH... [--truth T]... [--noise PCT] (docs/features.md)
int fscoreCommand(const std::vector<std::string>& args);
/// featurelines noise IN -o OUT --sigma PCT ...
int noiseCommand(const std::vector<std::string>& args);
/// featurelines train --out MODEL MESH... (docs/svm.md)
int trainCommand(const std::vector<std::string>& args);

/// A command: its arguments after the command name; returns the exit code.
using Command = int (*)(const std::vector<std::string>& args);

/// A text progress bar on stderr (redrawn in place on a terminal, a few
/// lines in a log otherwise).
class ProgressBar
{
public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(double fraction);
  void finish();

private:
  std::string Label;
  int Shown = -1;
  bool Terminal;
  bool Done = false;
};

} // namespace fl::cli

#endif
