// SPDX-License-Identifier: BSD-3-Clause
// featurelines: the command-line tool (see docs/cli.md).
#include "flCommandLine.h"

#include "flAtomicFile.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <string>
#include <vector>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

using namespace fl::cli;

namespace
{

const char* const MainUsage = R"(usage: featurelines COMMAND [ARGS] [--help]

Feature lines (creases, sharp edges) of CAD triangle meshes.

commands:
  detect    IN -o OUT.vtp   write the feature edges of a mesh
  evaluate  IN --truth T    score a method against a ground truth (.edges)
  features  IN -o OUT.vtp   every edge with its per-edge arrays (DihedralAngle, TangentPlaneAngle)
  fscore    MESH...         rank the 43 edge features by F-score (docs/features.md)
  noise     IN -o OUT       add the paper's Gaussian vertex noise
  train     --out MODEL MESH...  train the SVM edge classifier (docs/svm.md)

Meshes: .vtp .vtk .stl .ply .obj .off. Run 'featurelines COMMAND --help'.
)";

/// Runs the tool again, once, with glibc's malloc backing its large blocks
/// by transparent huge pages (the tunable glibc.malloc.hugetlb=1, read
/// only when a process starts). The arrays of a large mesh are touched for
/// the first time in every stage, and on virtual machines a page fault can
/// cost about 9 us per 4 KiB page: at 1M triangles this saves about 5 s of
/// 60 (docs/benchmarks.md). Nothing changes when FEATURELINES_HUGE_PAGES is
/// 0, when the environment already sets the tunable, or when the exec
/// fails; on a kernel whose huge pages are off, or an older glibc, the
/// tunable does nothing.
void restartWithHugePages(char* argv[])
{
#if defined(__linux__) && defined(__GLIBC__)
  const char* choice = std::getenv("FEATURELINES_HUGE_PAGES");
  if (choice != nullptr && std::strcmp(choice, "0") == 0)
  {
    return;
  }
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  std::string value = tunables != nullptr ? tunables : "";
  if (value.find("glibc.malloc.hugetlb") != std::string::npos)
  {
    return;
  }
  value += std::string(value.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) == 0)
  {
    execv("/proc/self/exe", argv);
  }
  // Still here: the exec failed; run as started.
#else
  (void)argv;
#endif
}

} // namespace

int main(int argc, char* argv[])
{
  const std::map<std::string, Command> commands = {
    { "detect", fl::cli::detectCommand },
    { "evaluate", fl::cli::evaluateCommand },
    { "features", fl::cli::featuresCommand },
    { "fscore", fl::cli::fscoreCommand },
    { "noise", fl::cli::noiseCommand },
    { "train", fl::cli::trainCommand },
  };
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::fputs(MainUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const auto command = commands.find(argv[1]);
  if (command == commands.end())
  {
    printDiagnostic("error", std::string("unknown command '") + argv[1] + "' (see --help)");
    return 2;
  }
  restartWithHugePages(argv);
  // An interrupted command leaves no temporary file behind.
  fl::removeTemporaryFilesOnSignals();
  try
  {
    return command->second(std::vector<std::string>(argv + 2, argv + argc));
  }
  catch (const std::bad_alloc&)
  {
    printDiagnostic("error",
      "out of memory (" + std::to_string(availableMemoryBytes() / 1000000) + " MB available)");
  }
  catch (const std::exception& e)
  {
    printDiagnostic("error", e.what());
  }
  return 1;
}
