// SPDX-License-Identifier: BSD-3-Clause
#include "flGroundTruth.h"
#include "flTestMeshes.h"
#include "vtkEdgeGroundTruth.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <fstream>

using namespace fl;

namespace
{
void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}
} // namespace

TEST(GroundTruth, WriteThenReadRoundTrip)
{
  TriangleMesh mesh = test::box(3);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const auto angles = computeDihedralAngles(edges, computeTriangleGeometry(mesh));
  std::vector<std::uint8_t> labels(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    labels[e] = angles[e] > 45.0;
  }
  const std::string path = test::tempFile("box.edges");
  std::string error;
  ASSERT_TRUE(writeGroundTruth(path, edges, labels, { "box 3x3x3", "crease edges" }, error))
    << error;
  std::vector<std::uint8_t> back;
  ASSERT_TRUE(readGroundTruth(path, edges, back, error)) << error;
  EXPECT_EQ(back, labels);
  EXPECT_EQ(std::count(back.begin(), back.end(), 1), 36);
}

TEST(GroundTruth, CommentsBlankLinesAndAnyOrder)
{
  TriangleMesh mesh = test::box(1);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const auto e = edges.vertices[3];
  const std::string path = test::tempFile("comments.edges");
  writeText(path, "# header\n\n  " + std::to_string(e[1]) + " " + std::to_string(e[0]) +
                    "   # reversed order, trailing comment\n");
  std::vector<std::uint8_t> labels;
  std::string error;
  ASSERT_TRUE(readGroundTruth(path, edges, labels, error)) << error;
  EXPECT_EQ(std::count(labels.begin(), labels.end(), 1), 1);
  EXPECT_EQ(labels[3], 1);
}

TEST(GroundTruth, ErrorsNameTheProblem)
{
  TriangleMesh mesh = test::box(1);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  std::vector<std::uint8_t> labels;
  std::string error;
  EXPECT_FALSE(readGroundTruth(test::tempFile("does-not-exist.edges"), edges, labels, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);

  const std::string bad = test::tempFile("bad.edges");
  writeText(bad, "0 1\n0 x\n");
  EXPECT_FALSE(readGroundTruth(bad, edges, labels, error));
  EXPECT_NE(error.find("bad.edges:2"), std::string::npos) << error;

  writeText(bad, "0 1 2\n");
  EXPECT_FALSE(readGroundTruth(bad, edges, labels, error));
  EXPECT_NE(error.find(":1"), std::string::npos) << error;

  // Two vertices of the mesh that no edge joins; a vertex id out of range.
  std::int32_t far = 1;
  while (edges.find(0, far) >= 0)
  {
    ++far;
  }
  writeText(bad, "0 " + std::to_string(far) + "\n");
  EXPECT_FALSE(readGroundTruth(bad, edges, labels, error));
  EXPECT_NE(error.find("not an edge of the mesh"), std::string::npos) << error;
  writeText(bad, "0 100000\n");
  EXPECT_FALSE(readGroundTruth(bad, edges, labels, error));
  writeText(bad, "-1 2\n");
  EXPECT_FALSE(readGroundTruth(bad, edges, labels, error));
}

TEST(GroundTruth, FilterAddsArrayAndReportsErrors)
{
  TriangleMesh mesh = test::box(2);
  auto poly = test::toPolyData(mesh);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const std::string path = test::tempFile("filter.edges");
  writeText(
    path, std::to_string(edges.vertices[5][0]) + " " + std::to_string(edges.vertices[5][1]) + "\n");
  vtkNew<vtkEdgeGroundTruth> truth;
  truth->SetInputData(poly);
  truth->SetFileName(path.c_str());
  truth->Update();
  vtkDataArray* gt = truth->GetOutput()->GetCellData()->GetArray("GroundTruth");
  ASSERT_NE(gt, nullptr);
  ASSERT_EQ(gt->GetNumberOfTuples(), static_cast<vtkIdType>(edges.size()));
  for (vtkIdType c = 0; c < gt->GetNumberOfTuples(); ++c)
  {
    EXPECT_EQ(gt->GetComponent(c, 0), c == 5 ? 1.0 : 0.0);
  }
  truth->SetFileName(test::tempFile("missing.edges").c_str());
  EXPECT_NE(test::updateAndCaptureError(truth).find("cannot open"), std::string::npos);
}
