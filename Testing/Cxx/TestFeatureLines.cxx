// SPDX-License-Identifier: BSD-3-Clause
// Feature-line polylines (fl::chainFeatureLines) and the one-shot Feature
// Lines filter: output modes, the same output as the CLI, errors.
#include "flFeatureLineChains.h"
#include "flMath.h"
#include "flMeshEdges.h"
#include "flROC.h"
#include "flTestMeshes.h"
#include "flThreshold.h"
#include "vtkEdgeClassificationROC.h"
#include "vtkEdgeGroundTruth.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLines.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkMeshNoise.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <string>

using namespace fl;

namespace
{
using fl::Pi;

struct Graph
{
  std::vector<Vec3> points;
  std::vector<std::array<std::int32_t, 2>> edges;
  std::vector<std::uint8_t> feature;

  void add(std::int32_t a, std::int32_t b, bool isFeature = true)
  {
    edges.push_back({ a, b });
    feature.push_back(isFeature ? 1 : 0);
  }
};

std::vector<FeatureLineChain> chain(const Graph& g, double cornerDegrees)
{
  std::vector<FeatureLineChain> chains;
  const std::string error =
    chainFeatureLines(g.points, g.edges, g.feature, cornerDegrees * Pi / 180.0, chains);
  EXPECT_EQ(error, "");
  return chains;
}

/// Every feature edge in exactly one chain, no other edge in any, and each
/// chain a connected walk whose vertices match its edges.
void expectPartition(const Graph& g, const std::vector<FeatureLineChain>& chains)
{
  std::vector<int> seen(g.edges.size(), 0);
  for (const FeatureLineChain& c : chains)
  {
    ASSERT_EQ(c.vertices.size(), c.edges.size() + 1);
    double length = 0.0;
    for (std::size_t i = 0; i < c.edges.size(); ++i)
    {
      const auto [a, b] = g.edges[c.edges[i]];
      const std::int32_t u = c.vertices[i], v = c.vertices[i + 1];
      EXPECT_TRUE((a == u && b == v) || (a == v && b == u));
      ++seen[c.edges[i]];
      length += (g.points[u] - g.points[v]).norm();
    }
    EXPECT_NEAR(c.length, length, 1e-12);
    if (c.closed)
    {
      EXPECT_EQ(c.vertices.front(), c.vertices.back());
    }
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e)
  {
    EXPECT_EQ(seen[e], g.feature[e] ? 1 : 0) << "edge " << e;
  }
}

/// Regular n-gon of radius 1 in the plane z = 0.
Graph polygon(int n)
{
  Graph g;
  for (int i = 0; i < n; ++i)
  {
    g.points.emplace_back(std::cos(2 * Pi * i / n), std::sin(2 * Pi * i / n), 0.0);
  }
  for (int i = 0; i < n; ++i)
  {
    g.add(i, (i + 1) % n);
  }
  return g;
}

std::vector<std::uint8_t> boxCreases(const TriangleMesh& mesh, const MeshEdges& edges)
{
  return thresholdEdges(
    computeDihedralAngles(edges, computeTriangleGeometry(mesh)), edges.types, 45.0);
}

Graph meshGraph(const TriangleMesh& mesh, const MeshEdges& edges, std::vector<std::uint8_t> labels)
{
  Graph g;
  g.points = mesh.points;
  g.edges = edges.vertices;
  g.feature = std::move(labels);
  return g;
}

std::string fieldText(vtkPolyData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetValue(0) : std::string();
}

/// Cells as point-id lists.
std::vector<std::vector<vtkIdType>> cellsOf(vtkPolyData* data)
{
  std::vector<std::vector<vtkIdType>> cells;
  vtkCellArray* lines = data->GetLines();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    cells.emplace_back(ids, ids + count);
  }
  return cells;
}

/// The same points, cells, cell arrays (names, components, values) and
/// field-data names.
void expectSamePolyData(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); i += 97)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_DOUBLE_EQ(p[k], q[k]) << what;
    }
  }
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << what;
  EXPECT_EQ(cellsOf(a), cellsOf(b)) << what;
  vtkCellData* ca = a->GetCellData();
  vtkCellData* cb = b->GetCellData();
  ASSERT_EQ(ca->GetNumberOfArrays(), cb->GetNumberOfArrays()) << what;
  for (int k = 0; k < ca->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = ca->GetArray(k);
    ASSERT_NE(x, nullptr);
    vtkDataArray* y = cb->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << what << ": no " << x->GetName();
    ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents()) << x->GetName();
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples()) << x->GetName();
    std::size_t differ = 0;
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        differ += x->GetComponent(t, c) != y->GetComponent(t, c);
      }
    }
    EXPECT_EQ(differ, 0u) << what << ": " << x->GetName();
  }
  for (int k = 0; k < a->GetFieldData()->GetNumberOfArrays(); ++k)
  {
    const char* name = a->GetFieldData()->GetAbstractArray(k)->GetName();
    EXPECT_NE(b->GetFieldData()->GetAbstractArray(name), nullptr) << what << ": " << name;
  }
}

vtkSmartPointer<vtkPolyData> readVtp(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(reader->GetOutput());
  return result;
}

double sumOf(vtkPolyData* data, const char* name)
{
  std::vector<double> values;
  EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(data, name, values)) << name;
  return std::accumulate(values.begin(), values.end(), 0.0);
}
/// The Feature Lines filter's default method (all edges) on a Data mesh,
/// with the GroundTruth array of its NAME.edges; null after a failure.
vtkSmartPointer<vtkPolyData> defaultLinesWithTruth(const std::string& name, bool planarCreases,
  bool cleanPartCreases = true, double noisePercent = 0.0, double bias = 0.0,
  bool fragmentRemoval = true)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> input =
    vtkFeatureLinesIO::ReadMesh(test::dataFile(name + ".off"), error);
  if (!input)
  {
    ADD_FAILURE() << error;
    return nullptr;
  }
  if (noisePercent > 0.0)
  {
    vtkNew<vtkMeshNoise> noise;
    noise->SetInputData(input);
    noise->SetSigma(noisePercent);
    noise->SetSeed(1);
    noise->Update();
    input = noise->GetOutput();
  }
  vtkNew<vtkFeatureLines> filter;
  filter->SetInputData(input);
  filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
  filter->SetPlanarCreases(planarCreases);
  filter->SetCleanPartCreases(cleanPartCreases);
  filter->SetBias(bias);
  filter->SetFragmentRemoval(fragmentRemoval);
  vtkNew<vtkEdgeGroundTruth> groundTruth;
  groundTruth->SetInputConnection(filter->GetOutputPort());
  groundTruth->SetFileName(test::dataFile(name + ".edges").c_str());
  error = test::updateAndCaptureError(groundTruth);
  if (!error.empty())
  {
    ADD_FAILURE() << error;
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(groundTruth->GetOutput());
  return out;
}

/// Scores of 0/1 labels against 0/1 ground truth (edge arrays as doubles).
BinaryScores scoresOf(const std::vector<double>& labels, const std::vector<double>& truth)
{
  std::vector<std::uint8_t> predicted(labels.size()), expected(truth.size());
  std::transform(
    labels.begin(), labels.end(), predicted.begin(), [](double v) { return v != 0.0; });
  std::transform(truth.begin(), truth.end(), expected.begin(), [](double v) { return v != 0.0; });
  return scoreLabels(predicted, expected);
}

double f1Of(const std::vector<double>& labels, const std::vector<double>& truth)
{
  return scoresOf(labels, truth).f1;
}

/// The FeatureEdge, GroundTruth and DihedralAngle arrays of edge lines
/// (defaultLinesWithTruth's output); a test failure when one is missing.
struct LabelledEdges
{
  std::vector<double> label, truth, dihedral;
  explicit LabelledEdges(vtkPolyData* out)
  {
    EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureEdge", label));
    EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "GroundTruth", truth));
    EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", dihedral));
  }
  BinaryScores scores() const { return scoresOf(label, truth); }
};
} // namespace

TEST(FeatureLineChains, BoxGivesTwelveLines)
{
  const int n = 5;
  const TriangleMesh mesh = test::box(n, 3.0, 2.0, 1.0);
  const MeshEdges edges = buildMeshEdges(mesh);
  const Graph g = meshGraph(mesh, edges, boxCreases(mesh, edges));
  ASSERT_EQ(std::count(g.feature.begin(), g.feature.end(), 1), 12 * n);
  for (double corner : { 60.0, 180.0 })
  {
    const auto chains = chain(g, corner);
    expectPartition(g, chains);
    ASSERT_EQ(chains.size(), 12u) << corner;
    std::map<long, int> byLength; // lengths in thousandths
    for (const auto& c : chains)
    {
      EXPECT_EQ(c.edges.size(), static_cast<std::size_t>(n));
      EXPECT_FALSE(c.closed);
      EXPECT_NE(c.vertices.front(), c.vertices.back());
      ++byLength[std::lround(1000 * c.length)];
    }
    // 4 edges each of length 3, 2 and 1.
    EXPECT_EQ(byLength, (std::map<long, int>{ { 1000, 4 }, { 2000, 4 }, { 3000, 4 } }));
  }
}

TEST(FeatureLineChains, ClosedLoopAndItsCorners)
{
  const Graph g = polygon(24); // turning angle 15 degrees at every vertex
  auto chains = chain(g, 60.0);
  expectPartition(g, chains);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  EXPECT_EQ(chains[0].edges.size(), 24u);
  EXPECT_EQ(chains[0].vertices.front(), 0);
  EXPECT_NEAR(chains[0].length, 24 * 2 * std::sin(Pi / 24), 1e-12);
  // Below the turning angle every vertex is a corner: one line per edge.
  chains = chain(g, 10.0);
  expectPartition(g, chains);
  EXPECT_EQ(chains.size(), 24u);
  for (const auto& c : chains)
  {
    EXPECT_FALSE(c.closed);
  }
}

TEST(FeatureLineChains, SquareSplitsAtCornersOnly)
{
  // A square of side 2 with 4 edges per side: corners of 90 degrees.
  Graph g;
  for (int i = 0; i < 16; ++i)
  {
    const int side = i / 4, k = i % 4;
    const double t = -1.0 + 0.5 * k;
    const Vec3 p = side == 0   ? Vec3(t, -1, 0)
                   : side == 1 ? Vec3(1, t, 0)
                   : side == 2 ? Vec3(-t, 1, 0)
                               : Vec3(-1, -t, 0);
    g.points.push_back(p);
  }
  for (int i = 0; i < 16; ++i)
  {
    g.add(i, (i + 1) % 16);
  }
  g.points.emplace_back(0, 0, 0); // an unused point
  g.add(0, 16, false);            // and a normal edge
  auto chains = chain(g, 60.0);
  expectPartition(g, chains);
  ASSERT_EQ(chains.size(), 4u);
  for (const auto& c : chains)
  {
    EXPECT_EQ(c.edges.size(), 4u);
    EXPECT_NEAR(c.length, 2.0, 1e-12);
    EXPECT_FALSE(c.closed);
  }
  chains = chain(g, 90.0); // exactly 90: not above, no corner
  expectPartition(g, chains);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  EXPECT_NEAR(chains[0].length, 8.0, 1e-12);
}

TEST(FeatureLineChains, JunctionsAndEnds)
{
  // A star of 3 arms of 2 edges around vertex 0, plus a loop hanging from
  // the end of one arm (a lollipop) and an isolated single edge.
  Graph g;
  g.points.emplace_back(0, 0, 0);
  for (int arm = 0; arm < 3; ++arm)
  {
    const double a = 2 * Pi * arm / 3;
    g.points.emplace_back(std::cos(a), std::sin(a), 0);
    g.points.emplace_back(2 * std::cos(a), 2 * std::sin(a), 0);
    g.add(0, 1 + 2 * arm);
    g.add(1 + 2 * arm, 2 + 2 * arm);
  }
  // Loop through vertex 2 (end of arm 0, at (2, 0, 0)): 2 -> 7 -> 8 -> 2.
  g.points.emplace_back(3, 0.5, 0);
  g.points.emplace_back(3, -0.5, 0);
  g.add(2, 7);
  g.add(7, 8);
  g.add(8, 2);
  g.points.emplace_back(5, 5, 5);
  g.points.emplace_back(6, 5, 5);
  g.add(9, 10);
  const auto chains = chain(g, 180.0);
  expectPartition(g, chains);
  ASSERT_EQ(chains.size(), 5u); // 3 arms, the loop, the single edge
  int loops = 0, arms = 0;
  for (const auto& c : chains)
  {
    EXPECT_FALSE(c.closed); // the loop has a junction on it
    if (c.vertices.front() == c.vertices.back())
    {
      ++loops;
      EXPECT_EQ(c.vertices.front(), 2);
      EXPECT_EQ(c.edges.size(), 3u);
    }
    else if (c.edges.size() == 2)
    {
      ++arms;
    }
  }
  EXPECT_EQ(loops, 1);
  EXPECT_EQ(arms, 3);
  // Deterministic order: by the first edge id met; chain 0 holds edge 0.
  EXPECT_EQ(chains[0].edges[0] == 0 || chains[0].edges.back() == 0, true);
}

TEST(FeatureLineChains, BadInput)
{
  Graph g = polygon(5);
  std::vector<FeatureLineChain> chains;
  g.feature.pop_back();
  EXPECT_NE(chainFeatureLines(g.points, g.edges, g.feature, 1.0, chains).find("4 values for 5"),
    std::string::npos);
  g.feature.push_back(1);
  g.edges[2][1] = 99;
  EXPECT_NE(chainFeatureLines(g.points, g.edges, g.feature, 1.0, chains).find("out of range"),
    std::string::npos);
  g.edges[2][1] = 3;
  EXPECT_NE(chainFeatureLines(g.points, g.edges, g.feature, 4.0, chains).find("corner angle"),
    std::string::npos);
  EXPECT_EQ(chainFeatureLines(g.points, g.edges, g.feature, 2.0, chains), "");
  EXPECT_EQ(chains.size(), 1u);
}

TEST(FeatureLines, OutputModesOnABox)
{
  const int n = 4;
  const TriangleMesh mesh = test::box(n, 3.0, 2.0, 1.0);
  vtkNew<vtkFeatureLines> filter;
  EXPECT_EQ(filter->GetMethod(), vtkFeatureLines::DefaultMethod());
  EXPECT_EQ(filter->GetOutputMode(), vtkFeatureLines::FEATURE_EDGES);
  filter->SetInputData(test::toPolyData(mesh));
  for (int method :
    { vtkFeatureLines::THRESHOLD, vtkFeatureLines::HYSTERESIS, vtkFeatureLines::DIHEDRAL_GRAPHCUT })
  {
    const std::string name = vtkFeatureLines::GetMethodName(method);
    EXPECT_EQ(vtkFeatureLines::GetMethodFromName(name), method);
    filter->SetMethod(method);
    filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
    ASSERT_EQ(test::updateAndCaptureError(filter), "") << name;
    vtkPolyData* all = filter->GetOutput();
    EXPECT_EQ(all->GetNumberOfCells(), static_cast<vtkIdType>(buildMeshEdges(mesh).size()));
    EXPECT_EQ(sumOf(all, "FeatureEdge"), 12.0 * n) << name;
    EXPECT_EQ(fieldText(all, "Method"), name);
    EXPECT_EQ(all->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.points.size()));

    filter->SetOutputMode(vtkFeatureLines::FEATURE_EDGES);
    ASSERT_EQ(test::updateAndCaptureError(filter), "");
    EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 12 * n) << name;
    EXPECT_EQ(sumOf(filter->GetOutput(), "FeatureEdge"), 12.0 * n);

    filter->SetOutputMode(vtkFeatureLines::POLYLINES);
    ASSERT_EQ(test::updateAndCaptureError(filter), "");
    vtkPolyData* lines = filter->GetOutput();
    ASSERT_EQ(lines->GetNumberOfCells(), 12) << name;
    EXPECT_EQ(lines->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.points.size()));
    EXPECT_NEAR(sumOf(lines, "FeatureLineLength"), 4.0 * (3.0 + 2.0 + 1.0), 1e-12);
    EXPECT_EQ(sumOf(lines, "FeatureLineEdges"), 12.0 * n);
    EXPECT_EQ(sumOf(lines, "FeatureLineId"), 66.0); // 0 + 1 + ... + 11
    EXPECT_EQ(sumOf(lines, "FeatureLineClosed"), 0.0);
    EXPECT_EQ(cellsOf(lines)[0].size(), static_cast<std::size_t>(n + 1));
    EXPECT_EQ(fieldText(lines, "Method"), name);
  }
}

TEST(FeatureLines, SameOutputAsTheCli)
{
  // fandisk: curved patches, creases of many angles; and the default mesh.
  for (const char* meshName : { "fandisk.off", "bracket.off" })
  {
    const std::string mesh = test::dataFile(meshName);
    std::string error;
    vtkSmartPointer<vtkPolyData> input = vtkFeatureLinesIO::ReadMesh(mesh, error);
    ASSERT_TRUE(input) << error;
    struct Case
    {
      const char* options;
      int method;
      int mode;
      void (*configure)(vtkFeatureLines*);
    };
    const Case cases[] = {
      { "--method dihedral-graphcut", vtkFeatureLines::DIHEDRAL_GRAPHCUT,
        vtkFeatureLines::FEATURE_EDGES, [](vtkFeatureLines*) {} },
      { "--method dihedral-graphcut --theta-true 40 --mu 1 --all-edges",
        vtkFeatureLines::DIHEDRAL_GRAPHCUT, vtkFeatureLines::ALL_EDGES,
        [](vtkFeatureLines* f)
        {
          f->SetThetaTrue(40.0);
          f->SetDihedralMu(1.0);
        } },
      { "--method hysteresis --high 50 --low 25 --polylines", vtkFeatureLines::HYSTERESIS,
        vtkFeatureLines::POLYLINES,
        [](vtkFeatureLines* f)
        {
          f->SetHighAngle(50.0);
          f->SetLowAngle(25.0);
        } },
      { "--method threshold --angle 35 --polylines --corner-angle 45", vtkFeatureLines::THRESHOLD,
        vtkFeatureLines::POLYLINES,
        [](vtkFeatureLines* f)
        {
          f->SetFeatureAngle(35.0);
          f->SetCornerAngle(45.0);
        } },
      { "--method dihedral-graphcut --lambda 5 --sigma 2 --beta 0.01 --polylines",
        vtkFeatureLines::DIHEDRAL_GRAPHCUT, vtkFeatureLines::POLYLINES,
        [](vtkFeatureLines* f)
        {
          f->SetDihedralLambda(5.0);
          f->SetDihedralSigma(2.0);
          f->SetDihedralBeta(0.01);
        } },
    };
    for (const Case& c : cases)
    {
      const std::string out = test::tempFile(std::string("cli-") + meshName + ".vtp");
      std::string log;
      ASSERT_EQ(test::runCli("detect " + mesh + " -o " + out + " " + c.options, log), 0) << log;
      vtkNew<vtkFeatureLines> filter;
      filter->SetInputData(input);
      filter->SetMethod(c.method);
      filter->SetOutputMode(c.mode);
      c.configure(filter);
      ASSERT_EQ(test::updateAndCaptureError(filter), "") << c.options;
      ASSERT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
      expectSamePolyData(
        filter->GetOutput(), readVtp(out), std::string(meshName) + " " + c.options);
    }
  }
}

TEST(FeatureLines, GraphCutMatchesTheLabeler)
{
  const TriangleMesh mesh = test::creasedPlane(8, 40.0, 0.3, 3);
  vtkNew<vtkGraphCutEdgeLabeler> labeler;
  labeler->SetDataTermToDihedral();
  labeler->SetThetaTrue(30.0);
  labeler->SetInputData(test::toPolyData(mesh));
  ASSERT_EQ(test::updateAndCaptureError(labeler), "");
  vtkNew<vtkFeatureLines> filter;
  filter->SetMethod(vtkFeatureLines::DIHEDRAL_GRAPHCUT);
  filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
  filter->SetThetaTrue(30.0);
  filter->SetInputData(test::toPolyData(mesh));
  ASSERT_EQ(test::updateAndCaptureError(filter), "");
  expectSamePolyData(filter->GetOutput(), labeler->GetOutput(), "labeler");
  // A 40-degree crease of 16 edges with theta_true 30: the crease is found.
  EXPECT_GE(sumOf(filter->GetOutput(), "FeatureEdge"), 16.0 + 4 * 16.0);
}

TEST(FeatureLines, ClearErrors)
{
  vtkNew<vtkFeatureLines> filter;
  // No polygons.
  filter->SetInputData(vtkNew<vtkPolyData>());
  EXPECT_NE(test::updateAndCaptureError(filter).find("needs a triangle mesh"), std::string::npos);
  const TriangleMesh mesh = test::box(2);
  filter->SetInputData(test::toPolyData(mesh));
  filter->SetMethod(vtkFeatureLines::DIHEDRAL_GRAPHCUT);
  filter->SetDihedralMu(-1.0);
  std::string error = test::updateAndCaptureError(filter);
  EXPECT_NE(error.find("graph cut: "), std::string::npos) << error;
  EXPECT_NE(error.find("mu must be >= 0"), std::string::npos) << error;
  filter->SetDihedralMu(2.0);
  filter->SetOutputMode(vtkFeatureLines::POLYLINES);
  filter->SetCornerAngle(200.0);
  EXPECT_NE(test::updateAndCaptureError(filter).find("CornerAngle"), std::string::npos);
  filter->SetCornerAngle(60.0);
  EXPECT_EQ(test::updateAndCaptureError(filter), "");
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 12);
  // The SVM methods with a model file that does not exist.
  filter->SetMethod(vtkFeatureLines::SVM_GRAPHCUT);
  filter->SetModelFileName(test::tempFile("no-such.model").c_str());
  error = test::updateAndCaptureError(filter);
  EXPECT_NE(error.find("SVM: "), std::string::npos) << error;
  EXPECT_NE(error.find("no-such.model"), std::string::npos) << error;
  // The CLI refuses the same parameters with a one-line message.
  std::string log;
  EXPECT_NE(test::runCli("detect " + test::dataFile("bracket.off") + " -o " +
                           test::tempFile("x.vtp") + " --method dihedral-graphcut --sigma 0",
              log),
    0);
  EXPECT_NE(log.find("featurelines: error:"), std::string::npos) << log;
  EXPECT_NE(log.find("sigma must be > 0"), std::string::npos) << log;
  EXPECT_NE(test::runCli("detect " + test::dataFile("bracket.off") + " -o " +
                           test::tempFile("x.vtp") + " --method graphcut",
              log),
    0);
  EXPECT_NE(log.find("dihedral-graphcut, svm-graphcut"), std::string::npos) << log;
}

TEST(FeatureLines, SvmMethodsSameAsTheCli)
{
  // A small model trained by the CLI on two Data meshes, then svm and
  // svm-graphcut on a third one through the CLI and through the filter.
  const std::string model = test::tempFile("feature-lines-test.model");
  std::string log;
  ASSERT_EQ(
    test::runCli("train --out " + model + " " + test::dataFile("chamfer_box.off") + " " +
                   test::dataFile("roof_box.off") + " --folds 3 --log2c 1:5:4 --log2g -5:-3:2",
      log),
    0)
    << log;
  const std::string mesh = test::dataFile("fandisk.off");
  std::string error;
  vtkSmartPointer<vtkPolyData> input = vtkFeatureLinesIO::ReadMesh(mesh, error);
  ASSERT_TRUE(input) << error;
  struct Case
  {
    std::string options;
    int method;
    void (*configure)(vtkFeatureLines*);
  };
  const Case cases[] = {
    { "--method svm --bias -0.25 --all-edges", vtkFeatureLines::SVM,
      [](vtkFeatureLines* f) { f->SetBias(-0.25); } },
    { "--method svm-graphcut --all-edges", vtkFeatureLines::SVM_GRAPHCUT, [](vtkFeatureLines*) {} },
    { "--method svm-graphcut --bias -0.5 --mu 0.5 --beta 0.01 --all-edges",
      vtkFeatureLines::SVM_GRAPHCUT,
      [](vtkFeatureLines* f)
      {
        f->SetBias(-0.5);
        f->SetSVMMu(0.5);
        f->SetSVMBeta(0.01);
      } },
  };
  std::vector<vtkSmartPointer<vtkPolyData>> outputs;
  for (const Case& c : cases)
  {
    const std::string out = test::tempFile("cli-svm.vtp");
    ASSERT_EQ(
      test::runCli("detect " + mesh + " -o " + out + " --model " + model + " " + c.options, log), 0)
      << log;
    vtkNew<vtkFeatureLines> filter;
    filter->SetInputData(input);
    filter->SetMethod(c.method);
    filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
    filter->SetModelFileName(model.c_str());
    c.configure(filter);
    ASSERT_EQ(test::updateAndCaptureError(filter), "") << c.options;
    expectSamePolyData(filter->GetOutput(), readVtp(out), c.options);
    outputs.emplace_back(filter->GetOutput());
  }
  // The graph cut keeps the SVM's score and, with beta = 0 and bias 0, every
  // edge the SVM itself (bias 0) calls a feature.
  std::vector<double> d, graphCut, score;
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(outputs[1], "SVMDecision", d));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(outputs[1], "FeatureEdge", graphCut));
  ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(outputs[1], "FeatureScore", score));
  EXPECT_EQ(score, d);
  std::size_t local = 0, kept = 0, added = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
  {
    local += d[e] > 0.0;
    kept += d[e] > 0.0 && graphCut[e] != 0.0;
    added += d[e] <= 0.0 && graphCut[e] != 0.0;
  }
  EXPECT_GT(local, 100u);
  EXPECT_EQ(kept, local);
  std::printf("fandisk, svm-graphcut (paper parameters): %zu local feature edges kept, %zu added "
              "(borders included)\n",
    kept, added);
}

TEST(FeatureLines, PlanarCreasesAreFeatureEdges)
{
  // The fandisk with the shipped model: its creases between planar faces
  // are labelled, the rest of the labelling is the energy's. The shipped
  // model's energy finds most of them itself (F1 0.929 alone, 0.925 with
  // the rule when measured; 0.882 -> 0.923 with the model of the mesh-wide
  // context), so the rule may cost a little here but not more than 0.01.
  std::map<bool, std::vector<double>> labels, truth;
  std::map<bool, double> forced;
  for (bool planar : { true, false })
  {
    vtkSmartPointer<vtkPolyData> out = defaultLinesWithTruth("fandisk", planar, false);
    ASSERT_TRUE(out);
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureEdge", labels[planar]));
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "GroundTruth", truth[planar]));
    forced[planar] = out->GetFieldData()->GetArray("PlanarCreaseEdges")->GetComponent(0, 0);
    // The rule's edges by hand: dihedral >= 30, tangent-plane angles within
    // 1 degree of it at every scale; each is labelled.
    std::vector<double> dihedral;
    ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", dihedral));
    vtkDataArray* tpa = out->GetCellData()->GetArray("TangentPlaneAngle");
    ASSERT_NE(tpa, nullptr);
    // The shallow ones: >= 10 degrees and every curvature ball bending as
    // the crease alone, max(|kmin r|, |kmax r|) within 10 % of 2 beta / pi.
    vtkDataArray* features = out->GetCellData()->GetArray("EdgeFeatures");
    ASSERT_NE(features, nullptr);
    std::vector<std::array<int, 2>> balls;
    for (const char* scale : { "01", "03", "06", "09", "12" })
    {
      std::array<int, 2> ball{ -1, -1 };
      for (int c = 0; c < features->GetNumberOfComponents(); ++c)
      {
        const std::string name = features->GetComponentName(c);
        for (int m = 0; m < 2; ++m)
        {
          if (name == std::string(m ? "kmax_" : "kmin_") + scale + "_rg_abs_kr")
          {
            ball[m] = c;
          }
        }
      }
      ASSERT_GE(ball[0], 0);
      ASSERT_GE(ball[1], 0);
      balls.push_back(ball);
    }
    int rule = 0, shallow = 0;
    for (vtkIdType e = 0; e < tpa->GetNumberOfTuples(); ++e)
    {
      bool flat = true;
      for (int k = 0; k < tpa->GetNumberOfComponents(); ++k)
      {
        flat = flat && std::abs(tpa->GetComponent(e, k) - dihedral[e]) <= 1.0 &&
               std::abs(tpa->GetComponent(e, k) - tpa->GetComponent(e, 0)) <= 1.0;
      }
      bool alone = dihedral[e] >= 10.0;
      const double crease = 2.0 * dihedral[e] / 180.0;
      for (const auto& ball : balls)
      {
        const double bending = std::max(std::abs(features->GetComponent(e, ball[0])),
          std::abs(features->GetComponent(e, ball[1])));
        alone = alone && std::abs(bending - crease) <= 0.1 * crease;
      }
      const bool planarCrease = flat && (dihedral[e] >= 30.0 || alone);
      shallow += flat && dihedral[e] < 30.0 && alone;
      rule += planarCrease;
      if (planar && planarCrease)
      {
        EXPECT_NE(labels[planar][e], 0.0) << "edge " << e;
      }
    }
    if (planar)
    {
      EXPECT_EQ(forced[planar], rule);
      EXPECT_GT(shallow, 0);
    }
  }
  EXPECT_GT(forced[true], 100.0);
  EXPECT_EQ(forced[false], 0.0);
  for (std::size_t e = 0; e < labels[false].size(); ++e)
  {
    // Only additions: the energy's feature edges stay.
    EXPECT_TRUE(labels[false][e] == 0.0 || labels[true][e] != 0.0) << "edge " << e;
  }
  EXPECT_GT(f1Of(labels[true], truth[true]), 0.92);
  EXPECT_GT(f1Of(labels[true], truth[true]), f1Of(labels[false], truth[false]) - 0.01);
}

TEST(FeatureLines, CleanPartCreasesAreFeatureEdges)
{
  // The chamfer box with the shipped model: on the clean mesh the rule
  // labels its creases whose decision is just below the cut (F1 0.985 ->
  // 1.000 when measured) and only adds edges; on a noisy copy it has no
  // flat edges left and changes nothing.
  for (double noise : { 0.0, 0.5 })
  {
    std::map<bool, std::vector<double>> labels;
    std::vector<double> truth, dihedral, decision;
    for (bool clean : { true, false })
    {
      vtkSmartPointer<vtkPolyData> out = defaultLinesWithTruth("chamfer_box", true, clean, noise);
      ASSERT_TRUE(out);
      ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "FeatureEdge", labels[clean]));
      ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "GroundTruth", truth));
      ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "DihedralAngle", dihedral));
      ASSERT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(out, "SVMDecision", decision));
      ASSERT_EQ(
        out->GetFieldData()->GetArray("CleanPartCreases")->GetComponent(0, 0), clean ? 1.0 : 0.0);
      if (!clean)
      {
        continue;
      }
      // The rule's edges by hand: a part with >= 10 % flat edges, dihedral
      // >= 30, tangent-plane spread <= 0.3 x dihedral, d > -0.75.
      const std::size_t flat = static_cast<std::size_t>(
        std::count_if(dihedral.begin(), dihedral.end(), [](double a) { return a < 0.5; }));
      vtkDataArray* tpa = out->GetCellData()->GetArray("TangentPlaneAngle");
      ASSERT_NE(tpa, nullptr);
      std::size_t rule = 0;
      for (vtkIdType e = 0; e < tpa->GetNumberOfTuples(); ++e)
      {
        double low = tpa->GetComponent(e, 0), high = low;
        for (int k = 1; k < tpa->GetNumberOfComponents(); ++k)
        {
          low = std::min(low, tpa->GetComponent(e, k));
          high = std::max(high, tpa->GetComponent(e, k));
        }
        const bool crease = 10 * flat >= dihedral.size() && dihedral[e] >= 30.0 &&
                            high - low <= 0.3 * dihedral[e] && decision[e] > -0.75;
        rule += crease;
        if (crease)
        {
          EXPECT_NE(labels[clean][e], 0.0) << "edge " << e;
        }
      }
      EXPECT_EQ(rule > 0, noise == 0.0) << "noise " << noise;
    }
    for (std::size_t e = 0; e < labels[false].size(); ++e)
    {
      EXPECT_TRUE(labels[false][e] == 0.0 || labels[true][e] != 0.0) << "edge " << e;
    }
    const double on = f1Of(labels[true], truth), off = f1Of(labels[false], truth);
    std::printf("chamfer_box, noise %.1f %%: F1 %.4f with the clean-part creases, %.4f without\n",
      noise, on, off);
    if (noise == 0.0)
    {
      EXPECT_GT(on, off + 0.01);
      EXPECT_GT(on, 0.995);
    }
    else
    {
      EXPECT_EQ(labels[true], labels[false]);
    }
  }
}

TEST(FeatureLines, IsolatedCleanCreasesHoldAtAnyDecision)
{
  // Every decision 5 below the cut (a model that says "no" everywhere):
  // the graph cut labels nothing by itself, the planar creases stay, and on
  // these clean parts the isolated creases of 30 degrees at every
  // tangent-plane scale stay too (measured: bracket recall 0.986 with them,
  // 0.750 without; chamfer box 1.000 and 0.817), none of them wrong.
  const std::vector<std::pair<std::string, double>> parts = { { "bracket", 0.98 },
    { "chamfer_box", 0.99 } };
  for (const auto& [name, recall] : parts)
  {
    double with = 0.0;
    for (const bool clean : { true, false })
    {
      vtkSmartPointer<vtkPolyData> out = defaultLinesWithTruth(name, true, clean, 0.0, -5.0);
      ASSERT_TRUE(out);
      const BinaryScores scores = LabelledEdges(out).scores();
      EXPECT_EQ(scores.precision, 1.0) << name << (clean ? "" : " without the rule");
      if (clean)
      {
        with = scores.recall;
        EXPECT_GE(scores.recall, recall) << name;
      }
      else
      {
        EXPECT_LT(scores.recall, with - 0.15) << name;
      }
    }
  }
}

TEST(FeatureLines, FragmentRemovalDropsUnsupportedFragmentsUnderNoise)
{
  // Data meshes at 0.5 % noise: the rules and the pairwise term leave
  // feature edges alone or in pairs that the SVM's decision does not
  // support; removing them raises precision, not recall (measured: bracket
  // F1 0.714 -> 0.731, fandisk 0.815 -> 0.849). On the clean meshes nothing
  // changes.
  for (const std::string name : { "bracket", "fandisk" })
  {
    for (const double noise : { 0.5, 0.0 })
    {
      std::array<BinaryScores, 2> scores;
      std::array<double, 2> removed{};
      for (const bool removal : { true, false })
      {
        vtkSmartPointer<vtkPolyData> out =
          defaultLinesWithTruth(name, true, true, noise, 0.0, removal);
        ASSERT_TRUE(out);
        scores[removal ? 0 : 1] = LabelledEdges(out).scores();
        vtkDataArray* count = out->GetFieldData()->GetArray("RemovedFragmentEdges");
        ASSERT_NE(count, nullptr);
        removed[removal ? 0 : 1] = count->GetComponent(0, 0);
      }
      EXPECT_EQ(removed[1], 0.0) << name;
      if (noise > 0.0)
      {
        EXPECT_GT(removed[0], 10.0) << name;
        EXPECT_GT(scores[0].precision, scores[1].precision + 0.02) << name;
        EXPECT_GT(scores[0].f1, scores[1].f1 + 0.01) << name;
      }
      else
      {
        EXPECT_EQ(scores[0].f1, scores[1].f1) << name;
      }
    }
  }
}

TEST(FeatureLines, TheFacetEdgesOfACadExportCylinderAreNotCreases)
{
  // A cylinder of CAD-export-like tessellation (Data/cylinder_cadlike):
  // its side is strips of long triangles whose facet edges are 12-16
  // degree creases planar at every tangent-plane scale and bending as one
  // crease in every curvature ball. Each has the next facet edge beside it
  // one triangle away, so none is an isolated shallow crease: the default
  // finds the 356 edges of the two circles and nothing else (13 facet
  // edges without the isolation, F1 0.982).
  vtkSmartPointer<vtkPolyData> out = defaultLinesWithTruth("cylinder_cadlike", true);
  ASSERT_TRUE(out);
  const LabelledEdges edges(out);
  const auto& [label, truth, dihedral] = edges;
  int facets = 0, falsePositives = 0;
  for (std::size_t e = 0; e < label.size(); ++e)
  {
    facets += truth[e] == 0.0 && dihedral[e] >= 10.0 ? 1 : 0;
    falsePositives += truth[e] == 0.0 && label[e] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(facets, 100);
  EXPECT_EQ(falsePositives, 0);
  EXPECT_EQ(f1Of(label, truth), 1.0);
}

TEST(FeatureLines, TheBracketKeepsItsShallowCrease)
{
  // The main job's mesh: its 12-degree crease across the base plate is
  // a shallow planar crease; with it the default's F1 is 0.993 (0.961
  // without, every crease of 30 degrees or more found either way).
  vtkSmartPointer<vtkPolyData> out = defaultLinesWithTruth("bracket", true);
  ASSERT_TRUE(out);
  const LabelledEdges edges(out);
  const auto& [label, truth, dihedral] = edges;
  int shallowTruth = 0, shallowFound = 0;
  for (std::size_t e = 0; e < label.size(); ++e)
  {
    if (truth[e] != 0.0 && dihedral[e] < 20.0)
    {
      ++shallowTruth;
      shallowFound += label[e] != 0.0;
    }
  }
  EXPECT_GT(shallowTruth, 20);
  EXPECT_GE(shallowFound, shallowTruth * 4 / 5); // 18 of 21 when measured
  EXPECT_GT(f1Of(label, truth), 0.985);
}
