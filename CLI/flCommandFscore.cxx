// SPDX-License-Identifier: BSD-3-Clause
#include "flCommandFscore.h"

#include "flCommandLine.h"
#include "flEdgeFeatures.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkMeshNoise.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>

namespace fl::cli
{
namespace
{
const char* const FscoreUsage = R"(usage: featurelines fscore MESH... [--truth T.edges]... [options]

Ranks the 43 edge features (docs/features.md) by their F-score (Chen and Lin
2006): F = ((m+ - m)^2 + (m- - m)^2) / (s+^2 + s-^2), the larger the more
discriminative. As in the paper's Table 1, the F-score of every feature is
computed on each mesh, then averaged over the meshes; meshes with fewer than
two feature (or normal) edges are left out, as the paper leaves out its
sphere and torus. Then min, max, mean and sdev over each group of features.

Each MESH needs its ground truth: NAME.edges beside NAME.off, or one --truth
per mesh, in the same order.

options:
  --truth T.edges     ground truth of the next mesh (give all or none)
  --noise PCT         also score noisy copies: Gaussian noise of PCT % of the
                      largest side (the paper: 0.5), the clean ground truth
  --seed N            seed of the noise (1)
  --no-normalize      keep the meshes' size (default: scaled to a largest
                      side of 1, as the paper's meshes)
  --pooled            one F-score over the edges of all meshes together
                      instead of the mean of the per-mesh F-scores
  --median            the median of the per-mesh F-scores instead of their
                      mean (a mesh whose classes a feature separates almost
                      perfectly gives it a huge F-score that dominates a mean)
  --csv FILE          also write the table as CSV (feature,group,clean[,noisy])
  --threads N         worker threads (0 or absent: all cores)
)";

/// Ground truth beside a mesh: NAME.edges for NAME.ext.
std::string defaultTruth(const std::string& mesh)
{
  std::filesystem::path path(mesh);
  path.replace_extension(".edges");
  return path.string();
}

struct MeshScores
{
  std::string name;
  std::size_t edges = 0;
  std::size_t positives = 0;
  std::vector<double> scores; ///< one per feature, NaN when the mesh is left out
};

/// Features and ground truth of one (possibly noisy) copy of a mesh.
void scoreMesh(vtkPolyData* mesh, const std::string& truthFile, double sigma, int seed,
  bool normalize, std::vector<double>& features, std::vector<std::uint8_t>& labels,
  std::vector<std::string>& names)
{
  vtkNew<vtkMeshNoise> prepared;
  prepared->SetInputData(mesh);
  prepared->SetSigma(sigma);
  prepared->SetSeed(seed);
  prepared->SetNormalize(normalize);
  runAlgorithm(prepared, sigma > 0.0 ? "noise" : "normalize");
  vtkNew<vtkEdgeFeatureVector> filter;
  // The paper's 43 features (cosines, no mesh context), as its Table 1 ranks
  // them, whatever the filter's defaults.
  filter->SetAngleEncoding(vtkEdgeFeatureVector::ANGLES_COSINE);
  filter->SetMeshContext(0);
  filter->SetInputConnection(prepared->GetOutputPort());
  runAlgorithm(filter, sigma > 0.0 ? "features (noisy)" : "features");
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputConnection(filter->GetOutputPort());
  truth->SetFileName(truthFile.c_str());
  runAlgorithm(truth, "ground truth");
  int version = 0;
  std::string error;
  if (!vtkSVMEdgeClassifier::ReadEdgeFeatures(filter->GetOutput(), features, names, version, error))
  {
    throw UsageError(error);
  }
  std::vector<double> gt;
  if (!vtkEdgeLinesAlgorithm::GetEdgeArray(truth->GetOutput(), "GroundTruth", gt) ||
      gt.size() * names.size() != features.size())
  {
    throw UsageError("ground truth '" + truthFile + "' does not fit the edges of the mesh");
  }
  labels.assign(gt.begin(), gt.end());
}

std::string formatScore(double f)
{
  char buffer[32];
  if (std::isnan(f))
  {
    return "-";
  }
  if (std::isinf(f))
  {
    return "inf";
  }
  std::snprintf(buffer, sizeof buffer, f >= 1e6 ? "%.3e" : (f >= 1000.0 ? "%.1f" : "%.4f"), f);
  return buffer;
}

/// Mean (or median) over meshes of each feature's score (NaN = left out).
std::vector<double> overMeshes(
  const std::vector<MeshScores>& meshes, std::size_t count, bool median)
{
  std::vector<double> result(count, std::nan(""));
  for (std::size_t i = 0; i < count; ++i)
  {
    std::vector<double> values;
    for (const MeshScores& m : meshes)
    {
      if (!std::isnan(m.scores[i]))
      {
        values.push_back(m.scores[i]);
      }
    }
    if (values.empty())
    {
      continue;
    }
    if (median)
    {
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size();
      result[i] = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    }
    else
    {
      result[i] =
        std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    }
  }
  return result;
}

/// Rank of every feature (1 = highest score; NaN last).
std::vector<std::size_t> ranks(const std::vector<double>& scores)
{
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b)
    {
      const double x = std::isnan(scores[a]) ? -1.0 : scores[a];
      const double y = std::isnan(scores[b]) ? -1.0 : scores[b];
      return x > y;
    });
  std::vector<std::size_t> rank(scores.size());
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    rank[order[r]] = r + 1;
  }
  return rank;
}
} // namespace

int fscoreCommand(const std::vector<std::string>& argv)
{
  const Arguments args(argv, { "--truth", "--noise", "--seed", "--csv", "--threads" },
    { "--no-normalize", "--pooled", "--median" });
  if (args.help())
  {
    std::fputs(FscoreUsage, stdout);
    return 0;
  }
  const std::vector<std::string>& meshes = args.positional();
  if (meshes.empty())
  {
    throw UsageError("expected at least one mesh (see --help)");
  }
  std::vector<std::string> truths = args.all("--truth");
  if (!truths.empty() && truths.size() != meshes.size())
  {
    throw UsageError("give one --truth per mesh or none (" + std::to_string(truths.size()) +
                     " for " + std::to_string(meshes.size()) + " meshes)");
  }
  if (truths.empty())
  {
    for (const std::string& m : meshes)
    {
      truths.push_back(defaultTruth(m));
    }
  }
  for (const std::string& t : truths)
  {
    if (!std::filesystem::exists(t))
    {
      throw UsageError("no ground truth '" + t + "' (give --truth)");
    }
  }
  const bool noisy = args.has("--noise");
  const double sigma = args.number("--noise", 0.0);
  if (noisy && !(sigma > 0.0 && sigma <= 100.0))
  {
    throw UsageError("--noise must lie in (0, 100]");
  }
  const long long seed = args.integer("--seed", 1);
  if (seed < 0 || seed > 2147483647LL)
  {
    throw UsageError("--seed must lie in [0, 2147483647]");
  }
  const bool normalize = !args.has("--no-normalize");
  const bool pooled = args.has("--pooled");
  const bool median = args.has("--median");
  if (pooled && median)
  {
    throw UsageError("--pooled and --median exclude each other");
  }
  setThreads(args);

  const std::vector<fl::EdgeFeatureGroup> groups = fl::edgeFeatureGroups();
  std::vector<std::string> names;
  const int variants = noisy ? 2 : 1;
  std::vector<std::vector<MeshScores>> perMesh(variants);
  std::vector<std::vector<double>> pooledFeatures(variants);
  std::vector<std::vector<std::uint8_t>> pooledLabels(variants);
  for (std::size_t m = 0; m < meshes.size(); ++m)
  {
    vtkSmartPointer<vtkPolyData> mesh = readMesh(meshes[m]);
    for (int v = 0; v < variants; ++v)
    {
      std::vector<double> features;
      std::vector<std::uint8_t> labels;
      std::vector<std::string> meshNames;
      scoreMesh(mesh, truths[m], v == 0 ? 0.0 : sigma, static_cast<int>(seed), normalize, features,
        labels, meshNames);
      if (names.empty())
      {
        names = meshNames;
      }
      MeshScores scores;
      scores.name = meshes[m];
      scores.edges = labels.size();
      scores.positives = static_cast<std::size_t>(std::count(labels.begin(), labels.end(), 1));
      scores.scores = fl::fScores(features, names.size(), labels);
      perMesh[v].push_back(scores);
      if (pooled)
      {
        pooledFeatures[v].insert(pooledFeatures[v].end(), features.begin(), features.end());
        pooledLabels[v].insert(pooledLabels[v].end(), labels.begin(), labels.end());
      }
    }
  }

  std::vector<std::vector<double>> table(variants);
  for (int v = 0; v < variants; ++v)
  {
    table[v] = pooled ? fl::fScores(pooledFeatures[v], names.size(), pooledLabels[v])
                      : overMeshes(perMesh[v], names.size(), median);
  }

  std::size_t used = 0, edges = 0, positives = 0;
  std::string leftOut;
  for (const MeshScores& m : perMesh[0])
  {
    edges += m.edges;
    positives += m.positives;
    if (std::isnan(m.scores[0]))
    {
      leftOut += (leftOut.empty() ? "" : ", ") + m.name;
    }
    else
    {
      ++used;
    }
  }
  std::printf("meshes          %zu (%zu edges, %zu feature edges)%s\n", meshes.size(), edges,
    positives, normalize ? ", scaled to a largest side of 1" : "");
  if (!pooled)
  {
    std::printf("scored          %zu%s%s%s\n", used,
      leftOut.empty() ? "" : " (left out, fewer than two feature edges: ", leftOut.c_str(),
      leftOut.empty() ? "" : ")");
  }
  std::printf("F-score         %s\n",
    pooled ? "over the edges of all meshes together"
           : (median ? "median over the scored meshes of the per-mesh F-scores"
                     : "mean over the scored meshes of the per-mesh F-scores"));
  if (noisy)
  {
    std::printf("noise           %g %% of the largest side, seed %lld\n", sigma, seed);
  }
  std::printf("\n");

  const std::vector<std::size_t> rankClean = ranks(table[0]);
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return rankClean[a] < rankClean[b]; });
  std::vector<std::size_t> rankNoisy;
  if (noisy)
  {
    rankNoisy = ranks(table[1]);
    std::printf(
      "%4s  %-30s %-14s %12s %12s %5s\n", "rank", "feature", "group", "clean", "noisy", "rank");
  }
  else
  {
    std::printf("%4s  %-30s %-14s %12s\n", "rank", "feature", "group", "F-score");
  }
  for (std::size_t i : order)
  {
    std::printf("%4zu  %-30s %-14s %12s", rankClean[i], names[i].c_str(),
      i < groups.size() ? fl::edgeFeatureGroupName(groups[i]) : "?",
      formatScore(table[0][i]).c_str());
    if (noisy)
    {
      std::printf(" %12s %5zu", formatScore(table[1][i]).c_str(), rankNoisy[i]);
    }
    std::printf("\n");
  }

  std::printf("\nper group (as the paper's Table 1): statistics of the F-scores above\n");
  std::printf("%-14s %-9s %10s %10s %10s %10s\n", "group", "meshes", "min", "max", "mean", "sdev");
  const fl::EdgeFeatureGroup groupOrder[] = { fl::EdgeFeatureGroup::TangentPlane,
    fl::EdgeFeatureGroup::Curvature, fl::EdgeFeatureGroup::Saliency,
    fl::EdgeFeatureGroup::FirstFour };
  for (fl::EdgeFeatureGroup g : groupOrder)
  {
    for (int v = 0; v < variants; ++v)
    {
      std::vector<double> values;
      for (std::size_t i = 0; i < names.size() && i < groups.size(); ++i)
      {
        if (groups[i] == g)
        {
          values.push_back(table[v][i]);
        }
      }
      const fl::SummaryStatistics s = fl::summarize(values);
      std::printf("%-14s %-9s %10s %10s %10s %10s\n", fl::edgeFeatureGroupName(g),
        v == 0 ? "clean" : "noisy", formatScore(s.minimum).c_str(), formatScore(s.maximum).c_str(),
        formatScore(s.mean).c_str(), formatScore(s.sdev).c_str());
    }
  }

  if (args.has("--csv"))
  {
    writeTextFile(args.text("--csv", ""),
      [&](std::ostream& out)
      {
        out.precision(10);
        out << "feature,group,clean" << (noisy ? ",noisy" : "") << "\n";
        for (std::size_t i = 0; i < names.size(); ++i)
        {
          out << names[i] << ',' << (i < groups.size() ? fl::edgeFeatureGroupName(groups[i]) : "?")
              << ',' << table[0][i];
          if (noisy)
          {
            out << ',' << table[1][i];
          }
          out << '\n';
        }
      });
  }
  return 0;
}

} // namespace fl::cli
