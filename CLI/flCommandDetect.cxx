// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandLine.h"
#include "flStopwatch.h"
#include "vtkFeatureLines.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <sys/resource.h>

namespace fl::cli
{
namespace
{
/// Wall and process CPU time of the steps of detect (--timings).
class StageClock
{
public:
  void lap(const char* name)
  {
    this->Laps.push_back({ name, this->Watch.wallSeconds(), this->Watch.cpuSeconds() });
    this->Watch.restart();
  }

  /// One line per step, the method's stages (graph-cut methods) under it,
  /// then the total and the peak resident memory of the process.
  void print(const std::vector<vtkFeatureLines::StageTiming>& stages) const
  {
    std::printf("%-20s %9s %9s\n", "step", "wall s", "CPU s");
    double wall = 0.0, cpu = 0.0;
    for (const vtkFeatureLines::StageTiming& lap : this->Laps)
    {
      std::printf("%-20s %9.3f %9.3f\n", lap.Name.c_str(), lap.WallSeconds, lap.CpuSeconds);
      wall += lap.WallSeconds;
      cpu += lap.CpuSeconds;
      if (lap.Name == "method")
      {
        for (const vtkFeatureLines::StageTiming& stage : stages)
        {
          if (stage.CpuSeconds > 0.0)
          {
            std::printf(
              "  %-18s %9.3f %9.3f\n", stage.Name.c_str(), stage.WallSeconds, stage.CpuSeconds);
          }
          else
          {
            std::printf("  %-18s %9.3f\n", stage.Name.c_str(), stage.WallSeconds);
          }
        }
      }
    }
    std::printf("%-20s %9.3f %9.3f\n", "total", wall, cpu);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("peak RSS %.1f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  }

private:
  std::vector<vtkFeatureLines::StageTiming> Laps;
  fl::Stopwatch Watch;
};

} // namespace

int detectCommand(const std::vector<std::string>& argv)
{
  std::set<std::string> values = methodValueOptions();
  values.insert({ "-o", "--output" });
  const Arguments args(argv, values,
    { "--all-edges", "--polylines", "--no-planar-creases", "--no-clean-part-creases",
      "--no-fragment-removal", "--exact-features", "--timings" });
  if (args.help())
  {
    std::printf(
      "usage: featurelines detect IN -o OUT.vtp [--method NAME] [--all-edges | --polylines]\n"
      "                           [method options] [--threads N] [--timings]\n\n"
      "Writes the feature edges of mesh IN as edge lines (docs/edge-lines-schema.md):\n"
      "the mesh's points and one line per feature edge (every edge with --all-edges)\n"
      "with DihedralAngle, EdgeType, FeatureScore and FeatureEdge cell arrays.\n"
      "--polylines writes the feature lines as polylines instead: chains of feature\n"
      "edges split at ends, junctions and corners (turning angle > --corner-angle DEG,\n"
      "default 60), with FeatureLineId and FeatureLineLength.\n"
      "--timings prints the wall and CPU seconds of each step (read, the method and,\n"
      "for the graph-cut methods, its stages and feature groups, write) and the\n"
      "peak memory of the process.\n\n%s",
      MethodOptionsHelp);
    return 0;
  }
  const std::string in = requireOne(args, "input mesh");
  const std::string out = requireOutput(args, "OUT", in);
  setThreads(args);
  if (args.has("--all-edges") && args.has("--polylines"))
  {
    throw UsageError("--all-edges and --polylines exclude each other");
  }
  StageClock clock;
  vtkSmartPointer<vtkPolyData> mesh = readMesh(in);
  checkPipelineMemory(mesh, in, methodOption(args));
  clock.lap("read");
  std::vector<vtkFeatureLines::StageTiming> stages;
  vtkNew<vtkFeatureLines> filter;
  configureMethod(filter, args);
  if (args.has("--polylines"))
  {
    const double corner = args.number("--corner-angle", fl::DefaultCornerAngleDegrees);
    if (!(corner >= 0.0 && corner <= 180.0))
    {
      throw UsageError("the corner angle must lie in [0, 180] degrees");
    }
    filter->SetOutputMode(vtkFeatureLines::POLYLINES);
    filter->SetCornerAngle(corner);
  }
  else
  {
    filter->SetOutputMode(
      args.has("--all-edges") ? vtkFeatureLines::ALL_EDGES : vtkFeatureLines::FEATURE_EDGES);
  }
  runMethod(filter, mesh, methodOption(args));
  stages = filter->GetStageTimings();
  clock.lap("method");
  writePolyData(filter->GetOutput(), out);
  clock.lap("write");
  std::printf("%s: %lld edges, %lld feature edges -> %s\n", escapeControl(in).c_str(),
    static_cast<long long>(filter->GetNumberOfEdges()),
    static_cast<long long>(filter->GetNumberOfFeatureEdges()), escapeControl(out).c_str());
  if (args.has("--timings"))
  {
    clock.print(stages);
  }
  return 0;
}

} // namespace fl::cli
