// SPDX-License-Identifier: BSD-3-Clause
// Graph-cut labelling (paper section 5): exactness against enumeration,
// energy bookkeeping, parameter checks, sweeps, and what the regulariser
// does on a noisy crease, plus the vtkGraphCutEdgeLabeler filter.
#include "flGraphCut.h"
#include "flGraphCutSweep.h"
#include "flMath.h"
#include "flParallel.h"
#include "flTestMeshes.h"
#include "flTestMeshesGraphCut.h"
#include "flThreshold.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkGraphCutEdgeLabeler.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace fl;

namespace
{
using fl::Pi;

/// Equation 1 written out independently of the library (1 - cos T directly,
/// every term spelled out), to check the library's energy.
double referenceEnergy(
  const GraphCutInput& in, const GraphCutParameters& p, const std::vector<std::uint8_t>& x)
{
  double energy = 0.0;
  for (std::size_t e = 0; e < in.size(); ++e)
  {
    if (p.dataTerm == GraphCutDataTerm::SVM)
    {
      const double d = in.svmDecision[e] + p.bias;
      energy += x[e] ? std::exp(-d) : std::exp(d);
    }
    else
    {
      const double theta = std::abs(in.dihedralAngles[e]);
      energy += x[e] ? std::pow(2.0 * p.thetaTrue - theta, 2) : theta * theta;
    }
  }
  const double c = p.orderedPairs ? 2.0 : 1.0;
  for (std::size_t k = 0; k < in.adjacency.pairs.size(); ++k)
  {
    const auto [a, b] = in.adjacency.pairs[k];
    if (x[a] != x[b])
    {
      continue;
    }
    if (x[a] == 0)
    {
      energy -= p.mu * c * p.beta;
      continue;
    }
    const double alpha = std::exp(
      -p.lambda *
      (std::abs(std::cos(in.dihedralAngles[a]) - std::cos(in.dihedralAngles[b])) / p.sigma + 1.0 -
        std::cos(in.adjacency.turningAngle[k])));
    energy -= p.mu * c * alpha;
  }
  return energy;
}

bool fixedEdge(const GraphCutInput& in, const GraphCutParameters& p, std::size_t e)
{
  return p.fixBorderEdges && in.types[e] != InteriorEdge;
}

/// Minimum of equation 1 over every labelling (fixed edges at 1), by a Gray
/// code walk that updates the energy by the change of one label at a time.
double bruteForceMinimum(const GraphCutInput& in, const GraphCutParameters& p)
{
  const std::size_t n = in.size();
  std::vector<std::size_t> free;
  std::vector<std::uint8_t> x(n, 0);
  for (std::size_t e = 0; e < n; ++e)
  {
    if (fixedEdge(in, p, e))
    {
      x[e] = 1;
    }
    else
    {
      free.push_back(e);
    }
  }
  std::vector<std::vector<std::size_t>> pairsOf(n);
  for (std::size_t k = 0; k < in.adjacency.pairs.size(); ++k)
  {
    pairsOf[in.adjacency.pairs[k][0]].push_back(k);
    pairsOf[in.adjacency.pairs[k][1]].push_back(k);
  }
  // Energy of the terms that involve edge e, for its current label.
  auto local = [&](std::size_t e)
  {
    double sum = 0.0;
    const UnaryEnergy u = dataEnergy(p, in.dihedralAngles[e], in.svmDecision[e]);
    sum += x[e] ? u.label1 : u.label0;
    const double c = p.orderedPairs ? 2.0 : 1.0;
    for (std::size_t k : pairsOf[e])
    {
      const auto [a, b] = in.adjacency.pairs[k];
      if (x[a] == x[b])
      {
        sum -= p.mu * c *
               (x[a] ? alignmentWeight(p.lambda, p.sigma, in.dihedralAngles[a],
                         in.dihedralAngles[b], in.adjacency.turningAngle[k])
                     : p.beta);
      }
    }
    return sum;
  };
  double energy = referenceEnergy(in, p, x);
  double best = energy;
  std::vector<std::uint8_t> bestLabels = x;
  const std::uint64_t count = std::uint64_t(1) << free.size();
  for (std::uint64_t step = 1; step < count; ++step)
  {
    // Gray code: flip the lowest set bit of step.
    int bit = 0;
    while (((step >> bit) & 1) == 0)
    {
      ++bit;
    }
    const std::size_t e = free[bit];
    const double before = local(e);
    x[e] ^= 1;
    energy += local(e) - before;
    if (energy < best)
    {
      best = energy;
      bestLabels = x;
    }
  }
  // The walk accumulates rounding: return the best labelling's exact energy.
  return referenceEnergy(in, p, bestLabels);
}

/// Scale of the energy's terms, for tolerances.
double energyScale(const GraphCutInput& in, const GraphCutParameters& p)
{
  double scale = 1.0;
  for (std::size_t e = 0; e < in.size(); ++e)
  {
    const UnaryEnergy u = dataEnergy(p, in.dihedralAngles[e], in.svmDecision[e]);
    scale += u.label0 + u.label1;
  }
  return scale + p.mu * 2.0 * (1.0 + p.beta) * in.adjacency.pairs.size();
}

void expectExact(const GraphCutInput& in, const GraphCutParameters& p, const std::string& what)
{
  const GraphCutResult result = solveGraphCut(in, p);
  ASSERT_TRUE(result.error.empty()) << what << ": " << result.error;
  const double tolerance = 1e-10 * energyScale(in, p);
  const double minimum = bruteForceMinimum(in, p);
  EXPECT_NEAR(result.energy, minimum, tolerance) << what;
  EXPECT_NEAR(result.energy, referenceEnergy(in, p, result.labels), tolerance) << what;
  EXPECT_NEAR(result.energy, graphCutEnergy(in, p, result.labels), tolerance) << what;
  EXPECT_NEAR(result.flowEnergy, result.energy, tolerance) << what;
  for (std::size_t e = 0; e < in.size(); ++e)
  {
    if (fixedEdge(in, p, e))
    {
      EXPECT_EQ(result.labels[e], 1) << what << ": fixed edge " << e;
    }
  }
}

/// Edges the single-label flips of which would lower the energy (none at a
/// global minimum). The change of a flip is computed from the terms that
/// involve the edge, checked against the full energy on a few edges.
std::size_t improvingFlips(
  const GraphCutInput& in, const GraphCutParameters& p, std::vector<std::uint8_t> labels)
{
  std::vector<std::vector<std::size_t>> pairsOf(in.size());
  for (std::size_t k = 0; k < in.adjacency.pairs.size(); ++k)
  {
    pairsOf[in.adjacency.pairs[k][0]].push_back(k);
    pairsOf[in.adjacency.pairs[k][1]].push_back(k);
  }
  const double c = p.orderedPairs ? 2.0 : 1.0;
  auto local = [&](std::size_t e)
  {
    const UnaryEnergy u =
      dataEnergy(p, in.dihedralAngles[e], in.svmDecision.empty() ? 0.0 : in.svmDecision[e]);
    double sum = labels[e] ? u.label1 : u.label0;
    for (std::size_t k : pairsOf[e])
    {
      const auto [a, b] = in.adjacency.pairs[k];
      if (labels[a] == labels[b])
      {
        sum -= p.mu * c *
               (labels[a] ? alignmentWeight(p.lambda, p.sigma, in.dihedralAngles[a],
                              in.dihedralAngles[b], in.adjacency.turningAngle[k])
                          : p.beta);
      }
    }
    return sum;
  };
  const double energy = graphCutEnergy(in, p, labels);
  const double tolerance = 1e-9 * std::max(1.0, std::abs(energy));
  std::size_t improving = 0;
  for (std::size_t e = 0; e < in.size(); ++e)
  {
    if (fixedEdge(in, p, e))
    {
      continue;
    }
    const double before = local(e);
    labels[e] ^= 1;
    const double change = local(e) - before;
    if (e % 97 == 0)
    {
      EXPECT_NEAR(graphCutEnergy(in, p, labels) - energy, change, tolerance);
    }
    improving += change < -tolerance;
    labels[e] ^= 1;
  }
  return improving;
}

struct CreaseCounts
{
  int gaps = 0;           ///< crease edges labelled 0
  int falsePositives = 0; ///< interior non-crease edges labelled 1
  int isolated = 0;       ///< false positives with no labelled interior neighbour
};

CreaseCounts countCrease(const test::NoisyCrease& crease, const std::vector<std::uint8_t>& labels)
{
  CreaseCounts counts;
  const MeshEdges& edges = crease.edges;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (edges.types[e] != InteriorEdge)
    {
      continue;
    }
    counts.gaps += crease.crease[e] && !labels[e];
    if (crease.crease[e] || !labels[e])
    {
      continue;
    }
    ++counts.falsePositives;
    bool alone = true;
    for (const std::int32_t v : edges.vertices[e])
    {
      for (std::int32_t i = edges.vertexOffsets[v]; i < edges.vertexOffsets[v + 1]; ++i)
      {
        const std::int32_t f = edges.vertexEdges[i];
        alone &= f == static_cast<std::int32_t>(e) || !labels[f] || edges.types[f] != InteriorEdge;
      }
    }
    counts.isolated += alone;
  }
  return counts;
}

GraphCutInput creaseInput(const test::NoisyCrease& crease, std::vector<double> decision = {})
{
  return makeGraphCutInput(crease.mesh, crease.edges, crease.dihedralDegrees, std::move(decision));
}

std::vector<std::uint8_t> signOf(
  const std::vector<double>& d, const std::vector<std::uint8_t>& types)
{
  std::vector<std::uint8_t> labels(d.size());
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    labels[e] = d[e] > 0.0 || types[e] != InteriorEdge;
  }
  return labels;
}

double fieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}

std::string fieldText(vtkPolyData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetValue(0) : std::string();
}

std::vector<std::uint8_t> cellLabels(vtkPolyData* data)
{
  std::vector<double> values;
  EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(data, "FeatureEdge", values));
  return std::vector<std::uint8_t>(values.begin(), values.end());
}

/// Edge lines of a mesh (vtkDihedralAngleThreshold's output) with an extra
/// SVMDecision cell array.
vtkSmartPointer<vtkPolyData> edgeLinesWithDecision(
  const TriangleMesh& mesh, const std::vector<double>* decision)
{
  vtkNew<vtkDihedralAngleThreshold> lines;
  lines->SetInputData(test::toPolyData(mesh));
  lines->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(lines->GetOutput());
  if (decision)
  {
    vtkEdgeLinesAlgorithm::AddEdgeArray(result, "SVMDecision", *decision);
  }
  return result;
}
} // namespace

TEST(GraphCut, MatchesEnumerationOnRandomGraphs)
{
  std::mt19937 rng(2011);
  int instances = 0;
  for (int seed = 0; seed < 150; ++seed)
  {
    const GraphCutInput in = test::randomGraphCutInput(rng, 16);
    ASSERT_LE(in.size(), 16u);
    for (GraphCutDataTerm term : { GraphCutDataTerm::SVM, GraphCutDataTerm::Dihedral })
    {
      const GraphCutParameters p = test::randomGraphCutParameters(rng, term);
      expectExact(in, p, "seed " + std::to_string(seed) + " " + dataTermName(term));
      ++instances;
    }
  }
  EXPECT_EQ(instances, 300);
}

TEST(GraphCut, MatchesEnumerationWithPaperParameters)
{
  std::mt19937 rng(5);
  for (int seed = 0; seed < 40; ++seed)
  {
    const GraphCutInput in = test::randomGraphCutInput(rng, 16);
    for (GraphCutDataTerm term : { GraphCutDataTerm::SVM, GraphCutDataTerm::Dihedral })
    {
      GraphCutParameters p = GraphCutParameters::paperDefaults(term);
      p.orderedPairs = seed % 2 == 0;
      expectExact(in, p, "paper parameters, seed " + std::to_string(seed));
    }
  }
}

TEST(GraphCut, EnumerationCatchesAWrongLabelling)
{
  // The exactness check has teeth: on an instance whose minimum is not the
  // all-normal labelling, that labelling's energy is measurably larger.
  std::mt19937 rng(11);
  int distinct = 0;
  for (int seed = 0; seed < 20; ++seed)
  {
    const GraphCutInput in = test::randomGraphCutInput(rng, 16);
    GraphCutParameters p = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
    p.fixBorderEdges = false;
    const GraphCutResult result = solveGraphCut(in, p);
    const std::vector<std::uint8_t> zeros(in.size(), 0);
    if (result.labels != zeros)
    {
      ++distinct;
      EXPECT_LT(result.energy, referenceEnergy(in, p, zeros) - 1e-6);
    }
  }
  EXPECT_GT(distinct, 5);
}

TEST(GraphCut, FlowEnergyEqualsDefinitionOnMeshes)
{
  const test::NoisyCrease crease = test::noisyCrease(12, 50.0, 0.5, 4);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> decision(crease.edges.size());
  for (std::size_t e = 0; e < decision.size(); ++e)
  {
    decision[e] = (crease.crease[e] ? 1.0 : -1.0) + noise(rng);
  }
  const GraphCutInput in = creaseInput(crease, decision);
  for (GraphCutDataTerm term : { GraphCutDataTerm::SVM, GraphCutDataTerm::Dihedral })
  {
    for (bool ordered : { true, false })
    {
      for (bool fixBorder : { true, false })
      {
        GraphCutParameters p = GraphCutParameters::paperDefaults(term);
        p.orderedPairs = ordered;
        p.fixBorderEdges = fixBorder;
        const GraphCutResult r = solveGraphCut(in, p);
        ASSERT_TRUE(r.error.empty()) << r.error;
        const double scale = energyScale(in, p);
        EXPECT_NEAR(r.flowEnergy, r.energy, 1e-10 * scale);
        EXPECT_NEAR(referenceEnergy(in, p, r.labels), r.energy, 1e-10 * scale);
        // No single flip improves a global minimum, nor does thresholding.
        EXPECT_EQ(improvingFlips(in, p, r.labels), 0u) << dataTermName(term);
        const auto local = term == GraphCutDataTerm::SVM
                             ? signOf(decision, crease.edges.types)
                             : thresholdEdges(crease.dihedralDegrees, crease.edges.types, 65.0);
        EXPECT_LE(r.energy, graphCutEnergy(in, p, local));
        EXPECT_EQ(r.fixedEdges, fixBorder ? 4u * 24u : 0u);
        EXPECT_EQ(r.freeEdges + r.fixedEdges, in.size());
      }
    }
  }
}

TEST(GraphCut, OrderedPairsDoubleMu)
{
  const test::NoisyCrease crease = test::noisyCrease(8, 40.0, 0.5, 9);
  const GraphCutInput in = creaseInput(crease);
  GraphCutParameters ordered = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  GraphCutParameters unordered = ordered;
  unordered.orderedPairs = false;
  unordered.mu = 2.0 * ordered.mu;
  const GraphCutResult a = solveGraphCut(in, ordered);
  const GraphCutResult b = solveGraphCut(in, unordered);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_NEAR(a.energy, b.energy, 1e-9 * std::abs(a.energy));
  // And the pairwise part of the energy is really counted twice.
  const std::vector<std::uint8_t> ones(in.size(), 1);
  unordered.mu = ordered.mu;
  GraphCutParameters dataOnly = ordered;
  dataOnly.mu = 0.0;
  const double dataOnes = graphCutEnergy(in, dataOnly, ones);
  EXPECT_NEAR(graphCutEnergy(in, ordered, ones) - dataOnes,
    2.0 * (graphCutEnergy(in, unordered, ones) - dataOnes), 1e-9 * std::abs(dataOnes));
}

TEST(GraphCut, SameResultWithOneAndTwoThreads)
{
  const test::NoisyCrease crease = test::noisyCrease(16, 50.0, 0.5, 2);
  const GraphCutInput in = creaseInput(crease);
  const GraphCutParameters p = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  initializeParallel(1);
  const GraphCutResult one = solveGraphCut(in, p);
  initializeParallel(test::parallelThreads());
  const GraphCutResult two = solveGraphCut(in, p);
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(one.energy, two.energy); // bit for bit
  EXPECT_EQ(one.flowEnergy, two.flowEnergy);
  // The adjacency (built in parallel) is the same too, in the documented
  // order: shared vertices increasing, then the vertex's edge pairs (i < j).
  const TriangleMesh mesh = test::box(6);
  const MeshEdges edges = buildMeshEdges(mesh);
  initializeParallel(1);
  const EdgeAdjacency a1 = computeEdgeAdjacency(mesh, edges);
  initializeParallel(test::parallelThreads());
  const EdgeAdjacency a2 = computeEdgeAdjacency(mesh, edges);
  EXPECT_EQ(a1.pairs, a2.pairs);
  EXPECT_EQ(a1.sharedVertex, a2.sharedVertex);
  EXPECT_EQ(a1.turningAngle, a2.turningAngle);
  std::size_t k = 0, expectedPairs = 0;
  for (std::size_t v = 0; v + 1 < edges.vertexOffsets.size(); ++v)
  {
    for (int i = edges.vertexOffsets[v]; i < edges.vertexOffsets[v + 1]; ++i)
    {
      for (int j = i + 1; j < edges.vertexOffsets[v + 1]; ++j, ++k)
      {
        ++expectedPairs;
        ASSERT_LT(k, a2.pairs.size());
        EXPECT_EQ(a2.pairs[k][0], edges.vertexEdges[i]);
        EXPECT_EQ(a2.pairs[k][1], edges.vertexEdges[j]);
        EXPECT_EQ(a2.sharedVertex[k], static_cast<std::int32_t>(v));
      }
    }
  }
  EXPECT_EQ(a2.pairs.size(), expectedPairs);
}

TEST(GraphCut, ParameterChecks)
{
  for (GraphCutDataTerm term : { GraphCutDataTerm::SVM, GraphCutDataTerm::Dihedral })
  {
    EXPECT_EQ(checkGraphCutParameters(GraphCutParameters::paperDefaults(term)), "");
  }
  const auto svm = GraphCutParameters::paperDefaults(GraphCutDataTerm::SVM);
  EXPECT_EQ(svm.mu, 0.1);
  EXPECT_EQ(svm.beta, 0.0);
  EXPECT_EQ(svm.lambda, 15.0);
  EXPECT_EQ(svm.sigma, 10.0);
  const auto dihedral = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  EXPECT_EQ(dihedral.mu, 2.0);
  EXPECT_EQ(dihedral.beta, 1e-3);
  EXPECT_EQ(dihedral.lambda, 15.0);
  EXPECT_EQ(dihedral.sigma, 10.0);
  EXPECT_NEAR(dihedral.thetaTrue, DefaultThetaTrueDegrees * Pi / 180.0, 1e-15);

  struct Case
  {
    const char* expected;
    void (*spoil)(GraphCutParameters&);
  };
  const Case cases[] = {
    { "mu must be >= 0", [](GraphCutParameters& p) { p.mu = -0.1; } },
    { "submodular", [](GraphCutParameters& p) { p.mu = -1.0; } },
    { "beta must be >= 0", [](GraphCutParameters& p) { p.beta = -1e-3; } },
    { "lambda must be >= 0", [](GraphCutParameters& p) { p.lambda = -1.0; } },
    { "sigma must be > 0", [](GraphCutParameters& p) { p.sigma = 0.0; } },
    { "sigma must be > 0", [](GraphCutParameters& p) { p.sigma = -2.0; } },
    { "mu must be a finite number",
      [](GraphCutParameters& p) { p.mu = std::numeric_limits<double>::quiet_NaN(); } },
    { "sigma must be a finite number",
      [](GraphCutParameters& p) { p.sigma = std::numeric_limits<double>::infinity(); } },
    { "bias must be a finite number",
      [](GraphCutParameters& p) { p.bias = std::numeric_limits<double>::quiet_NaN(); } },
    { "theta_true must be in [0, pi]", [](GraphCutParameters& p) { p.thetaTrue = 4.0; } },
    { "theta_true must be in [0, pi]", [](GraphCutParameters& p) { p.thetaTrue = -0.1; } },
  };
  const test::NoisyCrease crease = test::noisyCrease(3, 50.0, 0.0, 1);
  const GraphCutInput in = creaseInput(crease);
  for (const Case& c : cases)
  {
    GraphCutParameters p = dihedral;
    c.spoil(p);
    const std::string error = checkGraphCutParameters(p);
    EXPECT_NE(error.find(c.expected), std::string::npos) << error;
    // The solver refuses them the same way.
    EXPECT_EQ(solveGraphCut(in, p).error, error);
  }
  EXPECT_TRUE(isSubmodular(-1.0, 0.0, 0.0, -2.0));
  EXPECT_FALSE(isSubmodular(1.0, 0.0, 0.0, 0.5));
}

TEST(GraphCut, InputChecks)
{
  const test::NoisyCrease crease = test::noisyCrease(3, 50.0, 0.0, 1);
  GraphCutInput in = creaseInput(crease);
  const auto svm = GraphCutParameters::paperDefaults(GraphCutDataTerm::SVM);
  EXPECT_NE(solveGraphCut(in, svm).error.find("decision value per edge"), std::string::npos);
  in.svmDecision.assign(in.size(), 0.5);
  EXPECT_EQ(solveGraphCut(in, svm).error, "");
  in.svmDecision[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(solveGraphCut(in, svm).error.find("NaN or infinite SVM"), std::string::npos);
  in.svmDecision[3] = 800.0; // exp overflows
  EXPECT_NE(solveGraphCut(in, svm).error.find("too large"), std::string::npos);
  in.svmDecision[3] = 0.5;
  // The bound holds for d + bias, on interior and fixed border edges alike.
  for (const std::uint8_t type : { InteriorEdge, BorderEdge })
  {
    const std::size_t e = static_cast<std::size_t>(
      std::find(in.types.begin(), in.types.end(), type) - in.types.begin());
    ASSERT_LT(e, in.size());
    for (const double sign : { 1.0, -1.0 })
    {
      auto p = svm;
      in.svmDecision[e] = sign * (MaxAbsDecision - 1.0);
      const GraphCutResult ok = solveGraphCut(in, p);
      EXPECT_EQ(ok.error, "");
      EXPECT_TRUE(std::isfinite(ok.energy));
      EXPECT_EQ(ok.labels[e], sign > 0.0 ? 1 : (type == BorderEdge ? 1 : 0));
      p.bias = 2.0 * sign;
      const std::string error = solveGraphCut(in, p).error;
      EXPECT_NE(
        error.find("1 edges have an SVM decision value + bias too large"), std::string::npos)
        << error;
    }
    in.svmDecision[e] = 0.5;
  }
  in.dihedralAngles[2] = std::numeric_limits<double>::infinity();
  EXPECT_NE(
    checkGraphCutInput(in, GraphCutDataTerm::Dihedral).find("dihedral angle"), std::string::npos);
  in.dihedralAngles[2] = 0.0;
  in.adjacency.pairs[0][1] = static_cast<std::int32_t>(in.size());
  EXPECT_NE(
    checkGraphCutInput(in, GraphCutDataTerm::Dihedral).find("out of range"), std::string::npos);
}

TEST(GraphCut, SweepsReuseTheNetwork)
{
  const test::NoisyCrease crease = test::noisyCrease(10, 50.0, 0.5, 6);
  std::mt19937 rng(8);
  std::normal_distribution<double> noise(0.0, 0.7);
  std::vector<double> decision(crease.edges.size());
  for (std::size_t e = 0; e < decision.size(); ++e)
  {
    decision[e] = (crease.crease[e] ? 0.8 : -0.8) + noise(rng);
  }
  const GraphCutInput in = creaseInput(crease, decision);
  GraphCutSolver solver(in);

  const std::vector<double> biases = linearSweep(-2.0, 1.0, 7);
  std::size_t visits = 0, previousFeatures = 0;
  const auto svm = GraphCutParameters::paperDefaults(GraphCutDataTerm::SVM);
  const std::string error = solver.sweepBias(svm, biases,
    [&](std::size_t i, double bias, const GraphCutResult& r)
    {
      EXPECT_EQ(i, visits++);
      GraphCutParameters p = svm;
      p.bias = bias;
      const GraphCutResult fresh = solveGraphCut(in, p);
      EXPECT_EQ(r.labels, fresh.labels) << "bias " << bias;
      EXPECT_NEAR(r.energy, fresh.energy, 1e-12 * energyScale(in, p));
      if (i > 0)
      {
        EXPECT_EQ(r.timings.weights, 0.0); // alpha and arcs kept
        EXPECT_EQ(r.timings.construction, 0.0);
      }
      // A larger bias only adds feature edges (the cut is monotone in it).
      std::size_t features = 0;
      for (auto l : r.labels)
      {
        features += l;
      }
      EXPECT_GE(features, previousFeatures);
      previousFeatures = features;
    });
  EXPECT_EQ(error, "");
  EXPECT_EQ(visits, biases.size());

  visits = 0;
  const auto dihedral = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  EXPECT_EQ(solver.sweepThetaTrue(dihedral, linearSweep(0.5, 2.5, 5),
              [&](std::size_t, double theta, const GraphCutResult& r)
              {
                ++visits;
                GraphCutParameters p = dihedral;
                p.thetaTrue = theta;
                EXPECT_EQ(r.labels, solveGraphCut(in, p).labels);
              }),
    "");
  EXPECT_EQ(visits, 5u);
  // A bad value stops the sweep with the check's message.
  EXPECT_NE(solver
              .sweepThetaTrue(
                dihedral, { 1.0, 4.0, 1.0 }, [&](std::size_t, double, const GraphCutResult&) {})
              .find("theta_true"),
    std::string::npos);

  const auto paperBiases = paperBiasSweep();
  ASSERT_EQ(paperBiases.size(), 200u);
  EXPECT_EQ(paperBiases.front(), -2.0);
  EXPECT_EQ(paperBiases.back(), 1.0);
  const auto paperThetas = paperThetaTrueSweep();
  ASSERT_EQ(paperThetas.size(), 200u);
  EXPECT_EQ(paperThetas.front(), 0.0);
  EXPECT_NEAR(paperThetas.back(), Pi, 1e-15);
}

TEST(GraphCut, DihedralTermFillsGapsAndDropsIsolatedFalsePositives)
{
  // A 50-degree crease under the paper's 0.5 % noise: thresholding the
  // dihedral angle either leaves gaps in the crease (high threshold) or
  // scatters false positives (low threshold). The graph cut with the paper's
  // parameters fills the gaps of the same threshold, and for as few gaps as
  // it leaves, thresholding has several times more (isolated) false positives.
  CreaseCounts cut, sameAngle, sameGaps;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
  {
    const test::NoisyCrease crease = test::noisyCrease(10, 50.0, 0.5, seed);
    const auto p = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
    const GraphCutResult r = solveGraphCut(creaseInput(crease), p);
    ASSERT_TRUE(r.error.empty());
    const CreaseCounts c = countCrease(crease, r.labels);
    const CreaseCounts t = countCrease(
      crease, thresholdEdges(crease.dihedralDegrees, crease.edges.types, DefaultThetaTrueDegrees));
    // The largest threshold angle that leaves no more gaps than the cut.
    CreaseCounts matched;
    for (double angle = 180.0; angle >= 0.0; angle -= 0.5)
    {
      matched =
        countCrease(crease, thresholdEdges(crease.dihedralDegrees, crease.edges.types, angle));
      if (matched.gaps <= c.gaps)
      {
        break;
      }
    }
    cut.gaps += c.gaps;
    cut.falsePositives += c.falsePositives;
    cut.isolated += c.isolated;
    sameAngle.gaps += t.gaps;
    sameGaps.falsePositives += matched.falsePositives;
    sameGaps.isolated += matched.isolated;
    sameGaps.gaps += matched.gaps;
  }
  std::printf("dihedral term, 6 noisy creases (120 crease edges): graph cut %d gaps, %d false "
              "positives, %d isolated; threshold at theta_true %d gaps; threshold with no more "
              "gaps (%d) %d false positives, %d isolated\n",
    cut.gaps, cut.falsePositives, cut.isolated, sameAngle.gaps, sameGaps.gaps,
    sameGaps.falsePositives, sameGaps.isolated);
  EXPECT_LT(2 * cut.gaps, sameAngle.gaps);
  EXPECT_LE(sameGaps.gaps, cut.gaps);
  EXPECT_LT(2 * cut.falsePositives, sameGaps.falsePositives);
  EXPECT_LT(2 * cut.isolated, sameGaps.isolated);
}

TEST(GraphCut, SvmTermFillsGapsAndRemovesSpikes)
{
  // Synthetic decision values on a clean 50-degree crease: +1 along the
  // crease with every 4th edge flipped to -0.3, negative elsewhere with 8
  // isolated +0.3 spikes. The local decision (sign of d) has both defects.
  const test::NoisyCrease crease = test::noisyCrease(10, 50.0, 0.0, 3);
  std::vector<std::int32_t> gaps, spikes;
  const std::vector<double> d = test::syntheticDecision(crease, 4, 8, 17, gaps, spikes);
  ASSERT_EQ(gaps.size(), 5u);
  ASSERT_EQ(spikes.size(), 8u);
  const GraphCutInput in = creaseInput(crease, d);
  const CreaseCounts local = countCrease(crease, signOf(d, crease.edges.types));
  EXPECT_EQ(local.gaps, 5);
  EXPECT_EQ(local.falsePositives, 8);
  EXPECT_EQ(local.isolated, 8);

  // With beta = 0 the pairwise term only rewards feature pairs: the paper's
  // parameters keep every local feature edge, spikes included, and a reward
  // of mu * 2 = 0.2 per aligned neighbour cannot outweigh |d| = 0.3.
  auto p = GraphCutParameters::paperDefaults(GraphCutDataTerm::SVM);
  GraphCutResult r = solveGraphCut(in, p);
  const CreaseCounts paper = countCrease(crease, r.labels);
  EXPECT_EQ(paper.falsePositives, 8);
  EXPECT_EQ(paper.gaps, 5);
  // ... but it bridges gaps of small margin: 2 sinh(|d|) < 2 * 0.2.
  std::vector<double> shallow = d;
  for (std::int32_t e : gaps)
  {
    shallow[e] = -0.15;
  }
  const GraphCutInput shallowIn = creaseInput(crease, shallow);
  EXPECT_EQ(countCrease(crease, solveGraphCut(shallowIn, p).labels).gaps, 0);

  // A negative bias removes the spikes locally; a stronger mu (1) lets the
  // aligned crease neighbours carry the gaps: both defects disappear.
  p.mu = 1.0;
  p.bias = -0.5;
  r = solveGraphCut(in, p);
  const CreaseCounts global = countCrease(crease, r.labels);
  std::printf("SVM term: local decision %d gaps, %d isolated spikes; graph cut (mu 1, bias -0.5) "
              "%d gaps, %d false positives\n",
    local.gaps, local.isolated, global.gaps, global.falsePositives);
  EXPECT_EQ(global.gaps, 0);
  EXPECT_EQ(global.falsePositives, 0);
  // The local decision at the same bias still has the gaps.
  std::vector<double> shifted = d;
  for (double& v : shifted)
  {
    v += p.bias;
  }
  EXPECT_EQ(countCrease(crease, signOf(shifted, crease.edges.types)).gaps, 5);
}

TEST(GraphCutEdgeLabeler, DefaultsFollowTheDataTerm)
{
  vtkNew<vtkGraphCutEdgeLabeler> filter;
  EXPECT_EQ(filter->GetDataTerm(), vtkGraphCutEdgeLabeler::SVM_DATA_TERM);
  fl::GraphCutParameters p = filter->GetGraphCutParameters();
  EXPECT_EQ(p.dataTerm, GraphCutDataTerm::SVM);
  EXPECT_EQ(p.mu, 0.1);
  EXPECT_EQ(p.beta, 0.0);
  filter->SetSVMMu(0.5);
  filter->SetDataTermToDihedral();
  p = filter->GetGraphCutParameters();
  EXPECT_EQ(p.dataTerm, GraphCutDataTerm::Dihedral);
  EXPECT_EQ(p.mu, 2.0); // the SVM value does not leak
  EXPECT_EQ(p.beta, 1e-3);
  EXPECT_EQ(filter->GetThetaTrue(), DefaultThetaTrueDegrees);
  EXPECT_STREQ(filter->GetMethodName(), "dihedral-graphcut");
  filter->SetDataTermToSVM();
  EXPECT_EQ(filter->GetGraphCutParameters().mu, 0.5);
  EXPECT_STREQ(filter->GetMethodName(), "svm-graphcut");
}

TEST(GraphCutEdgeLabeler, DihedralTermOnMeshAndEdgeLines)
{
  const test::NoisyCrease crease = test::noisyCrease(8, 50.0, 0.5, 5);
  const GraphCutResult expected = solveGraphCut(
    creaseInput(crease), GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral));

  vtkNew<vtkGraphCutEdgeLabeler> filter;
  filter->SetDataTermToDihedral();
  filter->SetInputData(test::toPolyData(crease.mesh));
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), static_cast<vtkIdType>(crease.edges.size()));
  EXPECT_EQ(cellLabels(out), expected.labels);
  EXPECT_NE(
    vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("FeatureEdge")), nullptr);
  std::vector<double> score, dihedral;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureScore", score));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", dihedral));
  for (std::size_t e = 0; e < score.size(); ++e)
  {
    EXPECT_EQ(score[e], dihedral[e]); // the DihedralAngle array itself
    // Computed in the mesh's own frame: equal up to rounding.
    EXPECT_NEAR(dihedral[e], crease.dihedralDegrees[e], 1e-9);
  }
  EXPECT_NEAR(fieldValue(out, "GraphCutEnergy"), expected.energy, 1e-9 * std::abs(expected.energy));
  EXPECT_EQ(fieldText(out, "Method"), "dihedral-graphcut");
  EXPECT_EQ(fieldText(out, "DataTerm"), "dihedral");
  EXPECT_EQ(fieldValue(out, "Mu"), 2.0);
  EXPECT_EQ(fieldValue(out, "ThetaTrue"), DefaultThetaTrueDegrees);

  // The same result from edge lines (another filter's output).
  filter->SetInputData(edgeLinesWithDecision(crease.mesh, nullptr));
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  EXPECT_EQ(cellLabels(filter->GetOutput()), expected.labels);
}

TEST(GraphCutEdgeLabeler, SvmTermFromEdgeLines)
{
  const test::NoisyCrease crease = test::noisyCrease(10, 50.0, 0.0, 3);
  std::vector<std::int32_t> gaps, spikes;
  const std::vector<double> d = test::syntheticDecision(crease, 4, 8, 17, gaps, spikes);
  vtkNew<vtkGraphCutEdgeLabeler> filter;
  filter->SetInputData(edgeLinesWithDecision(crease.mesh, &d));
  filter->SetSVMMu(1.0);
  filter->SetBias(-0.5);
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  vtkPolyData* out = filter->GetOutput();
  const CreaseCounts counts = countCrease(crease, cellLabels(out));
  EXPECT_EQ(counts.gaps, 0);
  EXPECT_EQ(counts.falsePositives, 0);
  std::vector<double> score;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureScore", score));
  EXPECT_EQ(score, d); // the SVM decision, without the bias
  EXPECT_EQ(fieldText(out, "Method"), "svm-graphcut");
  EXPECT_EQ(fieldValue(out, "Bias"), -0.5);
  EXPECT_EQ(fieldValue(out, "Mu"), 1.0);
  EXPECT_NE(out->GetCellData()->GetArray("SVMDecision"), nullptr); // input arrays kept
}

TEST(GraphCutEdgeLabeler, ClearErrors)
{
  const test::NoisyCrease crease = test::noisyCrease(4, 50.0, 0.0, 1);
  vtkNew<vtkGraphCutEdgeLabeler> filter;
  // SVM term on a mesh, and on edge lines without SVMDecision.
  filter->SetInputData(test::toPolyData(crease.mesh));
  EXPECT_NE(test::updateAndCaptureError(filter).find("'SVMDecision'"), std::string::npos);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  filter->SetInputData(edgeLinesWithDecision(crease.mesh, nullptr));
  EXPECT_NE(test::updateAndCaptureError(filter).find("'SVMDecision'"), std::string::npos);
  // Edge lines without DihedralAngle.
  auto noAngle = edgeLinesWithDecision(crease.mesh, nullptr);
  noAngle->GetCellData()->RemoveArray("DihedralAngle");
  filter->SetDataTermToDihedral();
  filter->SetInputData(noAngle);
  EXPECT_NE(test::updateAndCaptureError(filter).find("'DihedralAngle'"), std::string::npos);
  // Bad parameters.
  filter->SetInputData(test::toPolyData(crease.mesh));
  filter->SetDihedralMu(-1.0);
  std::string error = test::updateAndCaptureError(filter);
  EXPECT_NE(error.find("mu must be >= 0"), std::string::npos) << error;
  EXPECT_NE(error.find("submodular"), std::string::npos) << error;
  filter->SetDihedralMu(2.0);
  filter->SetDihedralSigma(0.0);
  EXPECT_NE(test::updateAndCaptureError(filter).find("sigma must be > 0"), std::string::npos);
  filter->SetDihedralSigma(10.0);
  filter->SetThetaTrue(200.0);
  EXPECT_NE(test::updateAndCaptureError(filter).find("[0, 180] degrees"), std::string::npos);
  filter->SetThetaTrue(65.0);
  EXPECT_EQ(test::updateAndCaptureError(filter), "");
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
  filter->SetInputData(vtkNew<vtkPolyData>());
  EXPECT_NE(test::updateAndCaptureError(filter), "");
}

TEST(GraphCut, PlanarCreasesByHand)
{
  // Three scales per edge. 0: a 45-degree crease, planar at every scale;
  // 1: 29 degrees (below 30); 2: the angles spread by 3 degrees (a curved
  // region); 3: the first scale 2 degrees off the dihedral angle; 4: 30
  // degrees less a rounding error; 5: flat.
  const std::vector<double> dihedral = { 45.0, 29.0, 45.0, 45.0, 30.0 - 1e-9, 0.0 };
  const std::vector<double> tpa = { 45.2, 44.9, 45.5, 29.0, 29.0, 29.0, 45.0, 46.0, 48.0, 43.0,
    43.0, 43.0, 30.0, 30.0, 30.0, 0.0, 0.0, 0.0 };
  EXPECT_EQ(planarCreases(dihedral, tpa, 3), (std::vector<std::uint8_t>{ 1, 0, 0, 0, 1, 0 }));
  // A looser tolerance takes the spread and the offset ones; a lower angle
  // the 29-degree one.
  EXPECT_EQ(
    planarCreases(dihedral, tpa, 3, 30.0, 3.0), (std::vector<std::uint8_t>{ 1, 0, 1, 1, 1, 0 }));
  EXPECT_EQ(planarCreases(dihedral, tpa, 3, 20.0), (std::vector<std::uint8_t>{ 1, 1, 0, 0, 1, 0 }));
  // Shallow: a 12-degree crease planar at every scale counts when each of
  // its two balls bends as the crease alone (2 beta / pi = 0.1333), within
  // 10 %; one that bends more in the larger ball (a curved surface) and
  // one below 10 degrees do not.
  const std::vector<double> shallow = { 12.0, 12.0, 8.0 };
  const std::vector<double> shallowTpa = { 12.0, 12.2, 12.0, 12.0, 8.0, 8.0 };
  const std::vector<double> bending = { 0.134, 0.128, 0.134, 0.2, 0.089, 0.089 };
  EXPECT_EQ(planarCreases(shallow, shallowTpa, 2, 30.0, 1.0, bending, 2),
    (std::vector<std::uint8_t>{ 1, 0, 0 }));
  EXPECT_EQ(planarCreases(shallow, shallowTpa, 2), std::vector<std::uint8_t>(3, 0));
  // The same 12-degree crease with the next facet edge of a strip-
  // tessellated cylinder beside it (a parallel crease of 12 degrees) is not
  // isolated; just below IsolatedCreaseParallelShare of its angle it is.
  // The veto is for the shallow ones only.
  const double justBelow = IsolatedCreaseParallelShare * 12.0 - 1e-9;
  EXPECT_EQ(planarCreases(shallow, shallowTpa, 2, 30.0, 1.0, bending, 2, { 12.0, 0.0, 0.0 }),
    (std::vector<std::uint8_t>{ 0, 0, 0 }));
  EXPECT_EQ(planarCreases(shallow, shallowTpa, 2, 30.0, 1.0, bending, 2, { justBelow, 0.0, 0.0 }),
    (std::vector<std::uint8_t>{ 1, 0, 0 }));
  EXPECT_EQ(planarCreases(dihedral, tpa, 3, 30.0, 1.0, {}, 0, std::vector<double>(6, 90.0)),
    (std::vector<std::uint8_t>{ 1, 0, 0, 0, 1, 0 }));
  // No scales, or sizes that do not match: no edge.
  EXPECT_EQ(planarCreases(dihedral, {}, 0), std::vector<std::uint8_t>(6, 0));
  EXPECT_EQ(planarCreases(dihedral, tpa, 2), std::vector<std::uint8_t>(6, 0));
}

TEST(GraphCut, ForcedFeaturesOverrideTheSvmTermOnly)
{
  // A clean crease whose decision values all say "normal": the energy
  // labels nothing, the forced edges are labelled, and the energy reported
  // is that of the returned labels.
  const test::NoisyCrease crease = test::noisyCrease(10, 50.0, 0.0, 3);
  std::vector<double> d(crease.edges.size(), -2.0);
  GraphCutInput in = creaseInput(crease, d);
  const auto p = GraphCutParameters::paperDefaults(GraphCutDataTerm::SVM);
  const GraphCutResult plain = solveGraphCut(in, p);
  in.forcedFeatures.assign(in.size(), 0);
  std::size_t forced = 0;
  for (std::size_t e = 0; e < in.size(); ++e)
  {
    if (crease.crease[e] && e % 2 == 0)
    {
      in.forcedFeatures[e] = 1;
      ++forced;
    }
  }
  ASSERT_GT(forced, 3u);
  const GraphCutResult r = solveGraphCut(in, p);
  ASSERT_EQ(r.error, "");
  for (std::size_t e = 0; e < in.size(); ++e)
  {
    const bool border = crease.edges.types[e] != InteriorEdge;
    EXPECT_EQ(r.labels[e], in.forcedFeatures[e] || plain.labels[e] ? 1 : 0) << "edge " << e;
    if (!border && !in.forcedFeatures[e])
    {
      EXPECT_EQ(r.labels[e], 0) << "edge " << e;
    }
  }
  EXPECT_NEAR(r.energy, graphCutEnergy(in, p, r.labels), 1e-9 * std::abs(r.energy) + 1e-12);
  // The dihedral term ignores them.
  const auto q = GraphCutParameters::paperDefaults(GraphCutDataTerm::Dihedral);
  EXPECT_EQ(solveGraphCut(in, q).labels, solveGraphCut(creaseInput(crease, d), q).labels);
}

TEST(GraphCut, ExactlyFlatEdgesMakeACurvedPartClean)
{
  // One part of 200 edges (a chain), edge 0 a 40-degree crease with steady
  // tangent-plane angles, the others facet edges of 5 degrees (a curved
  // surface) but for 11 flat ones of 0.1 degree (5.5 % < 10 %) and, in
  // turn, 1 or 2 exactly flat ones of 0.001 degree (0.5 % and 1 %): a
  // clean part from 1 % exactly flat edges on, as a shaft with planar ends.
  for (int exact : { 1, 2 })
  {
    std::vector<std::array<std::int32_t, 2>> vertices;
    std::vector<double> dihedral, tpa;
    for (std::int32_t e = 0; e < 200; ++e)
    {
      vertices.push_back({ e, e + 1 });
      double angle = e == 0 ? 40.0 : 5.0;
      if (e >= 100 && e < 111)
      {
        angle = 0.1;
      }
      else if (e >= 150 && e < 150 + exact)
      {
        angle = 0.001;
      }
      dihedral.push_back(angle);
      const std::vector<double> scales =
        e == 0 ? std::vector<double>{ 38, 40, 44, 48 } : std::vector<double>(4, angle);
      tpa.insert(tpa.end(), scales.begin(), scales.end());
    }
    const std::vector<std::uint8_t> out = fl::cleanPartCreases(dihedral, tpa, 4, vertices);
    EXPECT_EQ(out[0], exact == 2 ? fl::CleanCreaseCandidate : 0) << exact << " exactly flat";
    EXPECT_EQ(std::count(out.begin(), out.end(), 0), exact == 2 ? 199 : 200);
  }
}

TEST(GraphCut, CleanPartCreasesNeedFlatEdgesOnTheirOwnPart)
{
  // Two parts of 10 edges: part A (vertices 0-10) has 3 flat edges (30 %),
  // part B (vertices 20-30) none. Edge 0 of each is a 40-degree crease with
  // tangent-plane angles 38-48 (spread 10 <= 0.3 x 40), edge 1 of each a
  // 40-degree crease spread over 38-54 (16 > 12), edge 2 of A a 29-degree
  // one (below the angle).
  std::vector<std::array<std::int32_t, 2>> vertices;
  std::vector<double> dihedral, tpa;
  const std::vector<double> tight = { 38, 40, 44, 48 }, loose = { 38, 40, 44, 54 };
  for (std::int32_t part : { 0, 20 })
  {
    for (std::int32_t e = 0; e < 10; ++e)
    {
      vertices.push_back({ part + e, part + e + 1 });
      double angle = part == 0 && e >= 7 ? 0.1 : 5.0;
      const std::vector<double>* scales = &tight;
      if (e <= 1)
      {
        angle = 40.0;
        scales = e == 0 ? &tight : &loose;
      }
      else if (e == 2 && part == 0)
      {
        angle = 29.0;
      }
      dihedral.push_back(angle);
      tpa.insert(tpa.end(), scales->begin(), scales->end());
    }
  }
  const std::vector<std::uint8_t> out = fl::cleanPartCreases(dihedral, tpa, 4, vertices);
  ASSERT_EQ(out.size(), 20u);
  for (std::size_t e = 0; e < out.size(); ++e)
  {
    EXPECT_EQ(out[e], e == 0 ? 1 : 0) << "edge " << e;
  }
  // 1 flat edge in 10 is still a clean part; none is not.
  for (std::size_t e = 7; e < 9; ++e)
  {
    dihedral[e] = 5.0;
  }
  EXPECT_EQ(fl::cleanPartCreases(dihedral, tpa, 4, vertices)[0], 1);
  dihedral[9] = 5.0;
  EXPECT_EQ(fl::cleanPartCreases(dihedral, tpa, 4, vertices)[0], 0);
  // Sizes that do not match give no edge.
  EXPECT_EQ(fl::cleanPartCreases(dihedral, tpa, 3, vertices), std::vector<std::uint8_t>(20, 0));
  // Isolated (the parallel crease below 0.75 of its 40 degrees) and a
  // crease of 30 degrees at every scale (38 to 48): at any decision. The
  // next facet edge of 30 degrees beside it, or a tangent-plane angle
  // below 30 at one scale, leave it a candidate.
  dihedral[9] = 0.1;
  std::vector<double> parallel(20, 0.0);
  EXPECT_EQ(
    fl::cleanPartCreases(dihedral, tpa, 4, vertices, 30.0, parallel)[0], fl::IsolatedCleanCrease);
  parallel[0] = 0.75 * 40.0;
  EXPECT_EQ(
    fl::cleanPartCreases(dihedral, tpa, 4, vertices, 30.0, parallel)[0], fl::CleanCreaseCandidate);
  parallel[0] = 0.75 * 40.0 - 1e-9;
  EXPECT_EQ(
    fl::cleanPartCreases(dihedral, tpa, 4, vertices, 30.0, parallel)[0], fl::IsolatedCleanCrease);
  const std::vector<double> belowAtOneScale = { 29, 35, 36, 38 }; // spread 9 <= 12
  std::copy(belowAtOneScale.begin(), belowAtOneScale.end(), tpa.begin());
  EXPECT_EQ(
    fl::cleanPartCreases(dihedral, tpa, 4, vertices, 30.0, parallel)[0], fl::CleanCreaseCandidate);

  // In the solver: a candidate is a feature edge when d + bias > -margin.
  fl::GraphCutInput in;
  in.types.assign(3, 0);
  in.dihedralAngles.assign(3, fl::toRadians(40.0));
  in.svmDecision = { -0.5, -1.0, -2.0 };
  in.cleanCreases = { 1, 1, 0 };
  in.cleanCreaseMargin = fl::DefaultCleanCreaseMargin;
  fl::GraphCutParameters p = fl::GraphCutParameters::paperDefaults(fl::GraphCutDataTerm::SVM);
  fl::GraphCutResult r = fl::solveGraphCut(in, p);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.labels, (std::vector<std::uint8_t>{ 1, 0, 0 }));
  p.bias = 0.5;
  r = fl::solveGraphCut(in, p);
  EXPECT_EQ(r.labels, (std::vector<std::uint8_t>{ 1, 1, 0 }));
  // An isolated clean crease is a feature edge at any decision and bias.
  in.cleanCreases = { 1, 1, fl::IsolatedCleanCrease };
  p.bias = -5.0;
  r = fl::solveGraphCut(in, p);
  EXPECT_EQ(r.labels, (std::vector<std::uint8_t>{ 0, 0, 1 }));
}

TEST(GraphCut, RemoveFragmentsByHand)
{
  // Nine edges, adjacent pairs as a graph: 0-1-2 a group of three, 3 alone,
  // 4-5 a pair, 6 alone on a border, 7 alone, 8 unlabelled.
  fl::GraphCutInput in;
  in.types = { 0, 0, 0, 0, 0, 0, fl::BorderEdge, 0, 0 };
  in.dihedralAngles.assign(9, 0.5);
  in.svmDecision = { -1.0, -1.0, -1.0, -0.5, 0.3, -1.0, -1.0, 0.2, -1.0 };
  in.adjacency.pairs = { { 0, 1 }, { 1, 2 }, { 4, 5 }, { 2, 8 }, { 7, 8 } };
  in.adjacency.sharedVertex.assign(in.adjacency.pairs.size(), 0);
  in.adjacency.turningAngle.assign(in.adjacency.pairs.size(), 0.0);
  const std::vector<std::uint8_t> all = { 1, 1, 1, 1, 1, 1, 1, 1, 0 };
  // The group of three stays whatever its decisions; in the fragments only
  // the edges the SVM alone labels (d > 0) and the border edge stay. Edge 8
  // is unlabelled, so it joins neither 2 nor 7.
  std::vector<std::uint8_t> labels = all;
  EXPECT_EQ(fl::removeFragments(in, 0.0, labels), 2u);
  EXPECT_EQ(labels, (std::vector<std::uint8_t>{ 1, 1, 1, 0, 1, 0, 1, 1, 0 }));
  // The bias moves the cut: at +0.6 edge 3 (d = -0.5) is the SVM's own.
  labels = all;
  EXPECT_EQ(fl::removeFragments(in, 0.6, labels), 1u);
  EXPECT_EQ(labels, (std::vector<std::uint8_t>{ 1, 1, 1, 1, 1, 0, 1, 1, 0 }));
  // At -0.25 edge 7 (d = 0.2) is not: d + bias <= 0.
  labels = all;
  EXPECT_EQ(fl::removeFragments(in, -0.25, labels), 3u);
  EXPECT_EQ(labels, (std::vector<std::uint8_t>{ 1, 1, 1, 0, 1, 0, 1, 0, 0 }));
  // Labelled edge 8 joins 2 and 7 into the group: a group of five.
  labels = { 1, 1, 1, 1, 1, 1, 1, 1, 1 };
  EXPECT_EQ(fl::removeFragments(in, 0.0, labels), 2u);
  EXPECT_EQ(labels, (std::vector<std::uint8_t>{ 1, 1, 1, 0, 1, 0, 1, 1, 1 }));

  // In the solver, after the rules: a forced edge alone with a negative
  // decision is removed when the input asks for it, on a part that is not
  // clean (no flat edge); on a clean part the rules are trusted alone.
  fl::GraphCutInput one;
  one.types.assign(3, 0);
  one.dihedralAngles.assign(3, fl::toRadians(40.0));
  one.svmDecision = { -2.0, -2.0, -2.0 };
  one.forcedFeatures = { 0, 1, 0 };
  one.adjacency.pairs = { { 0, 1 }, { 1, 2 } };
  one.adjacency.sharedVertex = { 1, 2 };
  one.adjacency.turningAngle = { 0.0, 0.0 };
  const fl::GraphCutParameters p = fl::GraphCutParameters::paperDefaults(fl::GraphCutDataTerm::SVM);
  EXPECT_EQ(fl::solveGraphCut(one, p).labels, (std::vector<std::uint8_t>{ 0, 1, 0 }));
  one.removeFragments = true;
  const fl::GraphCutResult r = fl::solveGraphCut(one, p);
  EXPECT_EQ(r.labels, (std::vector<std::uint8_t>{ 0, 0, 0 }));
  EXPECT_EQ(r.removedFragmentEdges, 1u);
  one.dihedralAngles[0] = 0.0; // 1 flat edge in 3: a clean part
  EXPECT_EQ(fl::solveGraphCut(one, p).labels, (std::vector<std::uint8_t>{ 0, 1, 0 }));
  one.forcedFeatures = { 0, 0, 0 };
  one.cleanCreases = { 0, fl::IsolatedCleanCrease, 0 };
  EXPECT_EQ(fl::solveGraphCut(one, p).labels, (std::vector<std::uint8_t>{ 0, 1, 0 }));
  one.cleanCreases = { 0, fl::CleanCreaseCandidate, 0 };
  one.cleanCreaseMargin = 3.0; // a candidate within the margin: kept too
  EXPECT_EQ(fl::solveGraphCut(one, p).labels, (std::vector<std::uint8_t>{ 0, 1, 0 }));
  one.cleanCreaseMargin = 1.0; // outside it: not labelled at all
  EXPECT_EQ(fl::solveGraphCut(one, p).labels, (std::vector<std::uint8_t>{ 0, 0, 0 }));
}
