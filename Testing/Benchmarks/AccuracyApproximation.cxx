// SPDX-License-Identifier: BSD-3-Clause
// The default feature set with sampled tangent-plane spheres against the
// exact estimator (docs/tangent-plane-angle.md, "Sampled spheres"): time of
// each group both ways and the error of every feature group, on OFF files
// or generated boxes.
//
// Usage: AccuracyApproximation [--threads N] [--noise PCT] [--seed S]
//                              [--budget K] [--worst K] MESH...
//   MESH: an .off file, or box:N (closed 3 x 2 x 1 box, N subdivisions)
//   --noise PCT      Gaussian vertex noise of PCT % of the largest side first
//   --budget K       the sample budget of the sampled run (default: the
//                    feature set's); the other run is exact
//   --no-exact-tpa   both runs with the sampled tangent-plane spheres; the
//                    other run's curvature balls and saliency sums exact
//   --saliency-tolerance T  the saliency node tolerance of the approximate
//                    run (default: the feature set's)
//   --saliency-cut-tolerance T  the saliency cut tolerance of the
//                    approximate run (default: the feature set's)
//   --ring-thinning J  the tangent-plane ring thinning of the approximate
//                    run (default: the feature set's)
//   --approximate-only  the sampled features twice (their time only)
//   --worst K        print the K largest tangent-plane differences
// For each mesh: wall and CPU seconds of each group, exact and sampled, the
// candidate visits per edge, then per group the mean, 99th percentile and
// maximum of |sampled - exact| over every edge and feature of the group
// (degrees for the angles; also relative to the standard deviation of the
// exact feature over the edges).
#include "flBenchmark.h"
#include "flEdgeFeatures.h"
#include "flNoise.h"
#include "flParallel.h"
#include "flTestMeshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
fl::TriangleMesh load(const std::string& spec)
{
  if (spec.rfind("box:", 0) == 0)
  {
    return fl::test::box(std::atoi(spec.c_str() + 4), 3.0, 2.0, 1.0);
  }
  return fl::bench::readOffOrExit(spec);
}

struct Errors
{
  std::vector<double> absolute;
  std::vector<double> relative;
};

double quantile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double mean(const std::vector<double>& v)
{
  double sum = 0.0;
  for (double x : v)
  {
    sum += x;
  }
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}
} // namespace

int main(int argc, char* argv[])
{
  int threads = 2;
  double noise = 0.0;
  int seed = 1;
  int worst = 0;
  int budget = -1;
  bool exactTpa = true;
  double saliencyTolerance = -1.0;
  double cutTolerance = -1.0;
  int ringThinning = -1;
  bool approximateOnly = false;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--noise") && i + 1 < argc)
    {
      noise = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--approximate-only"))
    {
      approximateOnly = true;
    }
    else if (!std::strcmp(argv[i], "--saliency-tolerance") && i + 1 < argc)
    {
      saliencyTolerance = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--saliency-cut-tolerance") && i + 1 < argc)
    {
      cutTolerance = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--ring-thinning") && i + 1 < argc)
    {
      ringThinning = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--no-exact-tpa"))
    {
      exactTpa = false;
    }
    else if (!std::strcmp(argv[i], "--budget") && i + 1 < argc)
    {
      budget = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--worst") && i + 1 < argc)
    {
      worst = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
    {
      seed = std::atoi(argv[++i]);
    }
    else
    {
      meshes.emplace_back(argv[i]);
    }
  }
  if (meshes.empty())
  {
    std::fprintf(stderr,
      "usage: AccuracyApproximation [--threads N] [--noise PCT] [--seed S] MESH.off|box:N...\n");
    return 2;
  }
  fl::initializeParallel(threads);
  for (const std::string& spec : meshes)
  {
    fl::TriangleMesh mesh = load(spec);
    if (noise > 0.0)
    {
      fl::NoiseParameters p;
      p.sigmaPercent = noise;
      p.seed = static_cast<std::uint32_t>(seed);
      mesh.points = fl::addGaussianNoise(mesh.points, p);
    }
    const fl::bench::PreparedMesh p = fl::bench::prepareOrExit(std::move(mesh));
    fl::EdgeFeatureParameters approximateParameters =
      fl::edgeFeatureSetParameters(fl::EdgeFeatureSet::Invariant);
    if (budget >= 0)
    {
      approximateParameters.tangentPlane.sampleBudget = static_cast<std::size_t>(budget);
    }
    if (saliencyTolerance >= 0.0)
    {
      approximateParameters.saliency.nodeTolerance = saliencyTolerance;
    }
    if (ringThinning >= 0)
    {
      approximateParameters.tangentPlane.ringThinning = ringThinning;
    }
    if (cutTolerance >= 0.0)
    {
      approximateParameters.saliency.cutTolerance = cutTolerance;
    }
    fl::EdgeFeatureParameters exactParameters = approximateParameters;
    if (exactTpa)
    {
      exactParameters.tangentPlane.sampleBudget = 0; // every approximation off
    }
    else
    {
      // The same sampled spheres, the curvature balls and saliency exact.
      exactParameters.curvature.skipTolerance = 0.0;
      exactParameters.saliency.nodeTolerance = 0.0;
      exactParameters.saliency.cutTolerance = 0.0;
    }
    const fl::EdgeFeatures exact = fl::computeEdgeFeatures(
      p.mesh, p.edges, p.geometry, approximateOnly ? approximateParameters : exactParameters);
    const fl::EdgeFeatures approximate =
      fl::computeEdgeFeatures(p.mesh, p.edges, p.geometry, approximateParameters);

    std::printf("%s%s: %zu triangles, %zu edges, %d threads\n", spec.c_str(),
      noise > 0.0 ? (" + " + std::to_string(noise) + " % noise").c_str() : "",
      p.mesh.triangles.size(), p.edges.size(), fl::parallelThreads());
    std::printf("  %-16s %21s %21s\n", "group", "exact wall / CPU s", "approx. wall / CPU s");
    const auto row = [](const char* name, double ew, double ec, double aw, double ac)
    { std::printf("  %-16s %10.3f / %8.3f %10.3f / %8.3f\n", name, ew, ec, aw, ac); };
    row("tangent plane", exact.timings.tangentPlane, exact.cpuTimings.tangentPlane,
      approximate.timings.tangentPlane, approximate.cpuTimings.tangentPlane);
    row("curvature", exact.timings.curvature, exact.cpuTimings.curvature,
      approximate.timings.curvature, approximate.cpuTimings.curvature);
    row("saliency", exact.timings.saliency, exact.cpuTimings.saliency, approximate.timings.saliency,
      approximate.cpuTimings.saliency);
    std::printf("  tangent-plane visits per edge: exact %.0f, approximate %.0f\n",
      static_cast<double>(exact.tangentPlaneAngles.candidatesVisited) /
        static_cast<double>(p.edges.size()),
      static_cast<double>(approximate.tangentPlaneAngles.candidatesVisited) /
        static_cast<double>(p.edges.size()));

    const std::vector<fl::EdgeFeatureGroup> groups = fl::edgeFeatureGroups(exactParameters);
    const std::size_t nf = exact.numberOfFeatures;
    const std::size_t ne = p.edges.size();
    std::printf("  %-16s %10s %10s %10s %12s %12s %12s\n", "|error|", "mean", "99 %", "max",
      "mean/sd", "99 %/sd", "max/sd");
    for (fl::EdgeFeatureGroup g : { fl::EdgeFeatureGroup::TangentPlane,
           fl::EdgeFeatureGroup::Curvature, fl::EdgeFeatureGroup::Saliency })
    {
      Errors errors;
      for (std::size_t i = 0; i < nf; ++i)
      {
        if (groups[i] != g)
        {
          continue;
        }
        double sum = 0.0, squares = 0.0;
        for (std::size_t e = 0; e < ne; ++e)
        {
          sum += exact.at(e, i);
        }
        const double m = sum / static_cast<double>(ne);
        for (std::size_t e = 0; e < ne; ++e)
        {
          squares += (exact.at(e, i) - m) * (exact.at(e, i) - m);
        }
        const double sd = std::sqrt(squares / static_cast<double>(ne));
        for (std::size_t e = 0; e < ne; ++e)
        {
          const double d = std::abs(approximate.at(e, i) - exact.at(e, i));
          errors.absolute.push_back(d);
          errors.relative.push_back(sd > 0.0 ? d / sd : 0.0);
        }
      }
      std::printf("  %-16s %10.4g %10.4g %10.4g %12.4g %12.4g %12.4g\n",
        fl::edgeFeatureGroupName(g), mean(errors.absolute), quantile(errors.absolute, 0.99),
        quantile(errors.absolute, 1.0), mean(errors.relative), quantile(errors.relative, 0.99),
        quantile(errors.relative, 1.0));
    }
    // The largest differences (edge, feature, exact, approximate).
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t k = 0; k < ne * nf; ++k)
    {
      if (groups[k % nf] == fl::EdgeFeatureGroup::TangentPlane)
      {
        ranked.emplace_back(std::abs(approximate.values[k] - exact.values[k]), k);
      }
    }
    std::sort(ranked.rbegin(), ranked.rend());
    for (int k = 0; k < worst && k < static_cast<int>(ranked.size()); ++k)
    {
      const std::size_t e = ranked[k].second / nf, i = ranked[k].second % nf;
      std::printf("  edge %zu %s: exact %.4f approximate %.4f\n", e, exact.names[i].c_str(),
        exact.values[ranked[k].second], approximate.values[ranked[k].second]);
    }
  }
  return 0;
}
