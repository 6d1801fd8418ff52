// SPDX-License-Identifier: BSD-3-Clause
// featurelines: the command-line tool (see docs/cli.md).
#include "flCommandLine.h"

#include "flAtomicFile.h"

#include <cstdio>
#include <map>
#include <new>
#include <string>
#include <vector>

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
