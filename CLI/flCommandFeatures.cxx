// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandLine.h"
#include "flTangentPlaneAngle.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkTangentPlaneAngle.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fl::cli
{
namespace
{
const char* const FeaturesUsage = R"(usage: featurelines features IN -o OUT.vtp [options]

Writes every edge of mesh IN as edge lines (docs/edge-lines-schema.md) with
every per-edge array the pipeline computes: EdgeType, DihedralAngle (degrees),
TangentPlaneAngle (degrees, one component per scale, named "4%", or "4x"
for multiples of the mean edge length; 180 on border edges; method and
choices: docs/tangent-plane-angle.md) and EdgeFeatures (the edge feature
vector of --features, named components, raw values: docs/features.md; its
curvature balls use the same --reference).

options:
  --features SET          invariant (default: the shipped model's; scales
                          2,4,...,18 % of the radius of gyration, curvature
                          balls 1,3,6,9,12 %, dimensionless curvatures),
                          degrees, or paper (the paper's 43 features)
  --scales LIST           sphere radii, comma-separated, strictly increasing
                          (default: the set's; the paper's 4,7,10,...,28)
  --reference NAME        what the scales refer to: gyration (radius of
                          gyration of the surface, in %, the invariant
                          set's), smallest (smallest bounding-box side, in %,
                          the paper's), diagonal (bounding-box diagonal, in
                          %), mean-edge (multiples of the mean edge length)
  --acceptance DEG        acceptance angle of the region growing (23)
  --min-radius-factor F   radius at least F x the shortest edge of the edge's
                          two triangles (2; 0: no minimum)
  --no-retest             do not test rejected triangles again at the end
  --sample-budget K       spheres holding more than about K triangles grow over
                          a fixed sample of them (default: the set's, 512 for
                          invariant, 0 for the others; 0: every triangle)
  --exact-features        the same as --sample-budget 0
  --mean-normal-angle     add the mean-normal angles mna_RR_deg to EdgeFeatures,
                          at the 3 smallest tangent-plane scales (docs/features.md)
  --threads N             worker threads (0 or absent: all cores)
)";

std::vector<double> parseScales(const std::string& text)
{
  std::vector<double> scales;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    std::size_t used = 0;
    double value = 0.0;
    try
    {
      value = std::stod(item, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || used != item.size())
    {
      throw UsageError("--scales: '" + item + "' is not a number (expected e.g. 4,7,10)");
    }
    scales.push_back(value);
  }
  if (scales.empty())
  {
    throw UsageError("--scales needs at least one value");
  }
  return scales;
}

vtkSmartPointer<vtkTangentPlaneAngle> tangentPlaneFilter(const Arguments& args)
{
  auto filter = vtkSmartPointer<vtkTangentPlaneAngle>::New();
  if (args.has("--scales"))
  {
    filter->SetScales(parseScales(args.text("--scales", "")));
  }
  if (args.has("--reference"))
  {
    const std::string name = args.text("--reference", "");
    fl::ScaleReference reference;
    if (!fl::parseScaleReference(name, reference))
    {
      throw UsageError(
        "unknown --reference '" + name + "' (smallest, diagonal, mean-edge, gyration)");
    }
    switch (reference)
    {
      case fl::ScaleReference::SmallestSide:
        filter->SetScaleReferenceToSmallestSide();
        break;
      case fl::ScaleReference::Diagonal:
        filter->SetScaleReferenceToDiagonal();
        break;
      case fl::ScaleReference::MeanEdgeLength:
        filter->SetScaleReferenceToMeanEdgeLength();
        break;
      case fl::ScaleReference::GyrationRadius:
        filter->SetScaleReferenceToGyrationRadius();
        break;
    }
  }
  filter->SetAcceptanceAngle(args.number("--acceptance", filter->GetAcceptanceAngle()));
  filter->SetMinimumRadiusFactor(
    args.number("--min-radius-factor", filter->GetMinimumRadiusFactor()));
  filter->SetRetestRejected(!args.has("--no-retest"));
  // Checked here so that a bad option is one line, before the mesh is read.
  fl::TangentPlaneAngleParameters parameters;
  parameters.scales = filter->GetScales();
  parameters.acceptanceAngle = filter->GetAcceptanceAngle();
  parameters.minimumRadiusFactor = filter->GetMinimumRadiusFactor();
  const std::string problem = fl::checkTangentPlaneAngleParameters(parameters);
  if (!problem.empty())
  {
    throw UsageError(problem);
  }
  return filter;
}

/// The edge feature vector (docs/features.md) with the tangent-plane options
/// above. It writes TangentPlaneAngle and its field data too, so the
/// estimator runs once.
vtkSmartPointer<vtkEdgeFeatureVector> featureVectorFilter(const Arguments& args)
{
  const vtkSmartPointer<vtkTangentPlaneAngle> options = tangentPlaneFilter(args);
  auto filter = vtkSmartPointer<vtkEdgeFeatureVector>::New();
  filter->SetFeatureSet(featureSetOption(args));
  // The set's scales and reference unless given (the enumerations agree).
  if (args.has("--scales"))
  {
    filter->SetTangentPlaneScales(options->GetScales());
  }
  if (args.has("--reference"))
  {
    filter->SetScaleReference(options->GetScaleReference());
  }
  filter->SetAcceptanceAngle(options->GetAcceptanceAngle());
  filter->SetTangentPlaneMinimumRadiusFactor(options->GetMinimumRadiusFactor());
  filter->SetRetestRejected(options->GetRetestRejected());
  if (args.has("--exact-features"))
  {
    filter->SetTangentPlaneSampleBudget(0);
  }
  else if (args.has("--sample-budget"))
  {
    const long long budget = args.integer("--sample-budget", 0);
    if (budget < 0 || budget > VTK_INT_MAX)
    {
      throw UsageError("--sample-budget must be a whole number >= 0");
    }
    filter->SetTangentPlaneSampleBudget(static_cast<int>(budget));
  }
  if (args.has("--mean-normal-angle"))
  {
    filter->SetMeanNormalAngle(1);
  }
  return filter;
}

} // namespace

int featuresCommand(const std::vector<std::string>& argv)
{
  const Arguments args(argv,
    { "-o", "--output", "--scales", "--reference", "--acceptance", "--min-radius-factor",
      "--threads", "--features", "--sample-budget" },
    { "--no-retest", "--exact-features", "--mean-normal-angle" });
  if (args.help())
  {
    std::fputs(FeaturesUsage, stdout);
    return 0;
  }
  const std::string in = requireOne(args, "input mesh");
  const std::string out = requireOutput(args, "OUT.vtp", in);
  setThreads(args);
  // Options checked before reading. The feature vector writes
  // TangentPlaneAngle too, so the angles are computed once.
  const vtkSmartPointer<vtkEdgeFeatureVector> filter = featureVectorFilter(args);
  vtkSmartPointer<vtkPolyData> mesh = readMesh(in);
  checkPipelineMemory(mesh, in, "features");

  const auto start = std::chrono::steady_clock::now();
  filter->SetInputData(mesh);
  runAlgorithm(filter, "features");
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(filter->GetOutput());
  for (const char* name : { "TangentPlaneAngle", "EdgeFeatures" })
  {
    if (result->GetCellData()->GetArray(name) == nullptr)
    {
      throw UsageError(std::string("features wrote no ") + name + " array");
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writePolyData(result, out);

  std::string arrays;
  for (int i = 0; i < result->GetCellData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = result->GetCellData()->GetArray(i);
    arrays += std::string(i ? ", " : "") + array->GetName();
    if (array->GetNumberOfComponents() > 1)
    {
      arrays += "[" + std::to_string(array->GetNumberOfComponents()) + "]";
    }
  }
  std::printf("%s: %lld edges (%s) in %.2f s -> %s\n", escapeControl(in).c_str(),
    static_cast<long long>(result->GetNumberOfCells()), arrays.c_str(), seconds,
    escapeControl(out).c_str());
  return 0;
}

} // namespace fl::cli
