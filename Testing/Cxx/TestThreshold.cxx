// SPDX-License-Identifier: BSD-3-Clause
#include "flTestMeshes.h"
#include "flThreshold.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkDihedralHysteresis.h"
#include "vtkFeatureLinesIO.h"

#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkDataArray.h>
#include <vtkFeatureEdges.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

using namespace fl;

namespace
{
using EdgeSet = std::set<std::pair<vtkIdType, vtkIdType>>;

/// Point id of each coordinate triple of mesh (the meshes have no duplicates).
std::map<std::array<double, 3>, vtkIdType> pointIndex(vtkPolyData* mesh)
{
  std::map<std::array<double, 3>, vtkIdType> index;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    mesh->GetPoint(i, p.data());
    index.emplace(p, i);
  }
  return index;
}

EdgeSet linesOf(vtkPolyData* lines, const std::map<std::array<double, 3>, vtkIdType>& index,
  const char* onlyWhere = nullptr)
{
  EdgeSet set;
  vtkDataArray* flag = onlyWhere ? lines->GetCellData()->GetArray(onlyWhere) : nullptr;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    if (flag && flag->GetComponent(c, 0) == 0.0)
    {
      continue;
    }
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    lines->GetCellPoints(c, n, ids);
    std::array<double, 3> p, q;
    lines->GetPoint(ids[0], p.data());
    lines->GetPoint(ids[1], q.data());
    const vtkIdType a = index.at(p), b = index.at(q);
    set.emplace(std::min(a, b), std::max(a, b));
  }
  return set;
}

/// Returns the number of vtkFeatureEdges edges (0 is right on a smooth mesh).
std::size_t expectSameAsVtkFeatureEdges(vtkPolyData* mesh, const std::string& what)
{
  vtkNew<vtkFeatureEdges> reference;
  reference->SetInputData(mesh);
  reference->BoundaryEdgesOn();
  reference->FeatureEdgesOn();
  reference->NonManifoldEdgesOn();
  reference->ManifoldEdgesOff();
  reference->SetFeatureAngle(30.0);
  reference->Update();

  vtkNew<vtkDihedralAngleThreshold> threshold;
  threshold->SetInputData(mesh);
  threshold->SetFeatureAngle(30.0);
  threshold->Update();

  const auto index = pointIndex(mesh);
  const EdgeSet expected = linesOf(reference->GetOutput(), index);
  const EdgeSet actual = linesOf(threshold->GetOutput(), index, "FeatureEdge");
  EXPECT_EQ(actual, expected) << what << ": " << actual.size() << " vs " << expected.size();
  return expected.size();
}
} // namespace

TEST(Threshold, ReproducesVtkFeatureEdgesOnDataMeshes)
{
  std::size_t meshes = 0, withFeatures = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FEATURELINES_DATA_DIR))
  {
    if (entry.path().extension() != ".off")
    {
      continue;
    }
    std::string error;
    auto mesh = vtkFeatureLinesIO::ReadMesh(entry.path().string(), error);
    ASSERT_TRUE(mesh) << error;
    withFeatures += expectSameAsVtkFeatureEdges(mesh, entry.path().filename().string()) > 0;
    ++meshes;
  }
  EXPECT_GE(meshes, 3u) << "Data/ should hold the example meshes";
  EXPECT_GE(withFeatures, 3u) << "Data/ should hold meshes with creases";
}

TEST(Threshold, ReproducesVtkFeatureEdgesOnVtkSources)
{
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(24);
  cylinder->CappingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  triangles->Update();
  EXPECT_GT(expectSameAsVtkFeatureEdges(triangles->GetOutput(), "cylinder"), 0u);

  // An open hemisphere: border edges and smooth edges, no crease.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(10);
  sphere->SetEndPhi(90);
  sphere->Update();
  EXPECT_GT(expectSameAsVtkFeatureEdges(sphere->GetOutput(), "hemisphere"), 0u);
}

TEST(Threshold, ThresholdFilterArraysAndParameters)
{
  auto mesh = test::toPolyData(test::box(3));
  vtkNew<vtkDihedralAngleThreshold> threshold;
  threshold->SetInputData(mesh);
  threshold->SetFeatureAngle(60.0);
  threshold->Update();
  vtkPolyData* out = threshold->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(out->GetNumberOfLines(), 3 * mesh->GetNumberOfPolys() / 2);
  vtkDataArray* score = out->GetCellData()->GetArray("FeatureScore");
  vtkDataArray* label = out->GetCellData()->GetArray("FeatureEdge");
  ASSERT_TRUE(score && label);
  EXPECT_EQ(label->GetDataType(), VTK_UNSIGNED_CHAR);
  std::size_t features = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    features += label->GetComponent(c, 0) != 0.0;
    EXPECT_EQ(label->GetComponent(c, 0) != 0.0, score->GetComponent(c, 0) >= 60.0);
  }
  EXPECT_EQ(features, 12u * 3u);
  EXPECT_EQ(out->GetFieldData()->GetArray("FeatureAngle")->GetComponent(0, 0), 60.0);
}

TEST(Threshold, HysteresisGrowsAlongWeakCreaseOnly)
{
  // A crease of 25 degrees: no edge passes high = 40, so nothing is seeded
  // except the border, from which the crease (>= low = 20) grows.
  TriangleMesh mesh = test::creasedPlane(6, 25.0);
  prepareMesh(mesh);
  const MeshEdges edges = buildMeshEdges(mesh);
  const auto angles = computeDihedralAngles(edges, computeTriangleGeometry(mesh));
  const auto plain = thresholdEdges(angles, edges.types, 40.0);
  const auto grown = hysteresisEdges(edges, angles, 40.0, 20.0);
  std::size_t crease = 0, plainCount = 0, grownCount = 0, borders = 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    const bool onCrease = edges.types[e] == InteriorEdge && angles[e] > 1.0;
    crease += onCrease;
    borders += edges.types[e] == BorderEdge;
    plainCount += plain[e];
    grownCount += grown[e];
    if (onCrease)
    {
      EXPECT_TRUE(grown[e]);
    }
  }
  EXPECT_EQ(crease, 12u);
  EXPECT_EQ(plainCount, borders);
  EXPECT_EQ(grownCount, borders + crease);

  // With low above the crease angle nothing grows.
  const auto none = hysteresisEdges(edges, angles, 40.0, 30.0);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), static_cast<long>(borders));
  EXPECT_FALSE(checkHysteresis(20.0, 30.0).empty());
  EXPECT_TRUE(checkHysteresis(30.0, 20.0).empty());
}

TEST(Threshold, HysteresisFilterRefusesLowAboveHigh)
{
  vtkNew<vtkDihedralHysteresis> filter;
  filter->SetInputData(test::toPolyData(test::box(2)));
  filter->SetHighAngle(10.0);
  filter->SetLowAngle(50.0);
  const std::string error = test::updateAndCaptureError(filter);
  EXPECT_NE(error.find("low hysteresis threshold"), std::string::npos) << error;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}
