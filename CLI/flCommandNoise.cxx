// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandLine.h"
#include "vtkMeshNoise.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstdio>

namespace fl::cli
{

int noiseCommand(const std::vector<std::string>& argv)
{
  const Arguments args(argv, { "-o", "--output", "--sigma", "--seed" }, { "--normalize" });
  if (args.help())
  {
    std::printf("usage: featurelines noise IN -o OUT --sigma PCT [--seed N] [--normalize]\n\n"
                "Adds Gaussian noise to every vertex: standard deviation PCT %% of the largest\n"
                "bounding-box side, per coordinate (the paper uses 0.5). --normalize first\n"
                "scales the mesh to a largest side of 1, centred at the origin. Same seed\n"
                "(default 1), same result. OUT keeps IN's cells and vertex order.\n");
    return 0;
  }
  const std::string in = requireOne(args, "input mesh");
  const std::string out = args.text("-o", args.text("--output", ""));
  if (out.empty() || !args.has("--sigma"))
  {
    throw UsageError("noise needs -o OUT and --sigma PCT");
  }
  refuseToOverwriteInputs(out, { in });
  const double sigma = args.number("--sigma", 0.0);
  if (!(sigma >= 0.0 && sigma <= 100.0))
  {
    throw UsageError("--sigma must lie in [0, 100]");
  }
  const long long seed = args.integer("--seed", 1);
  if (seed < 0 || seed > 2147483647LL)
  {
    throw UsageError("--seed must lie in [0, 2147483647]");
  }
  vtkNew<vtkMeshNoise> filter;
  filter->SetInputData(readMesh(in));
  filter->SetSigma(sigma);
  filter->SetSeed(static_cast<int>(seed));
  filter->SetNormalize(args.has("--normalize"));
  runAlgorithm(filter, "noise");
  writePolyData(filter->GetOutput(), out);
  return 0;
}

} // namespace fl::cli
