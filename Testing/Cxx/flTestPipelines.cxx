// SPDX-License-Identifier: BSD-3-Clause
#include "flTestPipelines.h"

#include "flTestMeshesTPA.h"

#include "vtkDihedralAngleThreshold.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLinesIO.h"
#include "vtkGraphCutSweepROC.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fl::test
{

PreparedMesh::PreparedMesh(TriangleMesh m, bool asFilters)
  : mesh(std::move(m))
{
  const MeshDiagnostics d = prepareMesh(mesh, asFilters);
  EXPECT_TRUE(d.error.empty()) << d.error;
  frame = d.frame;
  edges = buildMeshEdges(mesh);
  if (asFilters)
  {
    orientOutward(mesh, edges);
  }
  geometry = computeTriangleGeometry(mesh);
}

EdgeFeatures PreparedMesh::features(EdgeFeatureParameters parameters) const
{
  parameters.frameScale = frame.scale;
  return computeEdgeFeatures(mesh, edges, geometry, parameters);
}

TriangleMesh dataMesh(const std::string& name)
{
  std::string error, warning;
  vtkSmartPointer<vtkPolyData> data = vtkFeatureLinesIO::ReadMesh(dataFile(name), error);
  EXPECT_NE(data, nullptr) << error;
  TriangleMesh mesh;
  if (data)
  {
    EXPECT_TRUE(vtkEdgeLinesAlgorithm::ConvertToTriangleMesh(data, mesh, error, warning)) << error;
  }
  return mesh;
}

TriangleMesh dataMeshWithNoise(const std::string& name, double sigmaPercent)
{
  TriangleMesh mesh = dataMesh(name);
  return sigmaPercent > 0.0 ? withNoise(std::move(mesh), sigmaPercent) : mesh;
}

vtkSmartPointer<vtkPolyData> dihedralDecisionLines(vtkPolyData* mesh, double offset, double scale)
{
  vtkNew<vtkDihedralAngleThreshold> lines;
  lines->SetInputData(mesh);
  EXPECT_EQ(updateAndCaptureError(lines), "");
  auto edges = vtkSmartPointer<vtkPolyData>::New();
  edges->ShallowCopy(lines->GetOutput());
  std::vector<double> angle;
  EXPECT_TRUE(vtkEdgeLinesAlgorithm::GetEdgeArray(edges, "DihedralAngle", angle));
  std::vector<double> decision(angle.size());
  for (std::size_t e = 0; e < angle.size(); ++e)
  {
    decision[e] = (angle[e] - offset) / scale;
  }
  vtkEdgeLinesAlgorithm::AddEdgeArray(edges, "SVMDecision", decision);
  return edges;
}

vtkSmartPointer<vtkTable> sweepROC(vtkPolyData* labelled, int values, bool extended)
{
  vtkNew<vtkGraphCutSweepROC> roc;
  roc->SetInputData(labelled);
  roc->SetNumberOfValues(values);
  roc->SetExtendBiasSweep(extended);
  EXPECT_EQ(updateAndCaptureError(roc), "");
  auto table = vtkSmartPointer<vtkTable>::New();
  table->ShallowCopy(roc->GetOutput());
  table->GetFieldData()->ShallowCopy(roc->GetOutput()->GetFieldData());
  return table;
}

std::vector<double> tableColumn(vtkTable* table, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  EXPECT_NE(array, nullptr) << name;
  std::vector<double> values;
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    values.push_back(array->GetComponent(i, 0));
  }
  return values;
}

double tableField(vtkTable* table, const char* name)
{
  vtkDataArray* array = table->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetComponent(0, 0) : std::nan("");
}

AbortedUpdate updateAborting(vtkAlgorithm* algorithm, double at)
{
  AbortedUpdate run;
  run.at = at;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&run);
  onProgress->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      auto* r = static_cast<AbortedUpdate*>(client);
      const double progress = *static_cast<double*>(data);
      if (progress >= 1.0)
      {
        r->finished = true;
        return;
      }
      r->largest = std::max(r->largest, progress);
      if (r->aborted)
      {
        ++r->reportsAfter;
      }
      else if (progress >= r->at)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        r->aborted = true;
      }
    });
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, onProgress);
  run.error = updateAndCaptureError(algorithm);
  algorithm->RemoveObserver(tag);
  algorithm->SetAbortExecute(0);
  return run;
}

std::string trainedModel(const std::string& name, const std::string& options)
{
  const std::string path =
    tempFile("angle-encoding-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
             name + ".model");
  std::remove(path.c_str());
  std::string output;
  EXPECT_EQ(
    runCli("train --out " + path + " " + dataFile("roof_box.off") +
             " --folds 2 --log2c 1:1:1 --log2g -3:-3:1 --threads 2 --features degrees " + options,
      output),
    0)
    << output;
  return path;
}

const std::string& degreesModel()
{
  static const std::string path = trainedModel("degrees", "");
  return path;
}

const std::string& cosineModel()
{
  static const std::string path = trainedModel("cosine", "--angles cosine --no-mesh-context");
  return path;
}

double printedValue(const std::string& output, const std::string& label)
{
  const std::size_t at = output.find("\n" + label);
  if (at == std::string::npos)
  {
    return NAN;
  }
  return std::strtod(output.c_str() + at + 1 + label.size(), nullptr);
}

double numberAfter(const std::string& output, const std::string& text)
{
  const std::size_t at = output.find(text);
  return at == std::string::npos ? NAN : std::strtod(output.c_str() + at + text.size(), nullptr);
}

std::size_t lineCount(const std::string& text)
{
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

} // namespace fl::test
