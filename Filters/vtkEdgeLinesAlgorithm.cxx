// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEdgeLinesAlgorithm.h"

#include "flBatchedFor.h"

#include <vtkArrayDispatch.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <exception>
#include <limits>

namespace
{
using fl::Triangle;

Triangle makeTriangle(vtkIdType a, vtkIdType b, vtkIdType c)
{
  return { static_cast<std::int32_t>(a), static_cast<std::int32_t>(b),
    static_cast<std::int32_t>(c) };
}

/// Splits one polygon into triangles: quads along their shorter diagonal,
/// larger polygons by vtkPolygon's ear cutting (handles non-convex ones).
void triangulatePolygon(vtkPolyData* input, vtkIdType n, const vtkIdType* ids,
  std::vector<Triangle>& out, vtkPolygon* polygon, vtkIdList* triIds)
{
  if (n == 3)
  {
    out.push_back(makeTriangle(ids[0], ids[1], ids[2]));
    return;
  }
  if (n == 4)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      input->GetPoint(ids[k], p[k]);
    }
    if (vtkMath::Distance2BetweenPoints(p[0], p[2]) <= vtkMath::Distance2BetweenPoints(p[1], p[3]))
    {
      out.push_back(makeTriangle(ids[0], ids[1], ids[2]));
      out.push_back(makeTriangle(ids[0], ids[2], ids[3]));
    }
    else
    {
      out.push_back(makeTriangle(ids[0], ids[1], ids[3]));
      out.push_back(makeTriangle(ids[1], ids[2], ids[3]));
    }
    return;
  }
  polygon->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), input->GetPoints());
  triIds->Reset();
  if (polygon->Triangulate(triIds) && triIds->GetNumberOfIds() == 3 * (n - 2))
  {
    // Triangulate returns local indices into the polygon.
    for (vtkIdType k = 0; k < triIds->GetNumberOfIds(); k += 3)
    {
      out.push_back(
        makeTriangle(ids[triIds->GetId(k)], ids[triIds->GetId(k + 1)], ids[triIds->GetId(k + 2)]));
    }
    return;
  }
  // Degenerate polygon that ear cutting refuses: a fan keeps the topology.
  for (vtkIdType k = 1; k + 1 < n; ++k)
  {
    out.push_back(makeTriangle(ids[0], ids[k], ids[k + 1]));
  }
}

void triangulateStrip(vtkIdType n, const vtkIdType* ids, std::vector<Triangle>& out)
{
  for (vtkIdType k = 0; k + 2 < n; ++k)
  {
    // Every other triangle of a strip is flipped to keep one orientation.
    if (k % 2 == 0)
    {
      out.push_back(makeTriangle(ids[k], ids[k + 1], ids[k + 2]));
    }
    else
    {
      out.push_back(makeTriangle(ids[k + 1], ids[k], ids[k + 2]));
    }
  }
}

vtkSmartPointer<vtkUnsignedCharArray> makeByteArray(
  const char* name, const std::vector<std::uint8_t>& values)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

vtkSmartPointer<vtkDoubleArray> makeDoubleArray(const char* name, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}
} // namespace

vtkEdgeLinesAlgorithm::vtkEdgeLinesAlgorithm() = default;
vtkEdgeLinesAlgorithm::~vtkEdgeLinesAlgorithm() = default;

void vtkEdgeLinesAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

bool vtkEdgeLinesAlgorithm::ConvertToTriangleMesh(vtkPolyData* input, fl::TriangleMesh& mesh,
  std::string& error, std::string& warning, fl::CoordinateFrame* frame)
{
  mesh = fl::TriangleMesh();
  if (input == nullptr || input->GetNumberOfPoints() == 0)
  {
    error = "the input mesh is empty";
    return false;
  }
  if (input->GetNumberOfPoints() >= std::numeric_limits<std::int32_t>::max())
  {
    error = "the input mesh has more than 2^31 points";
    return false;
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  mesh.points.resize(static_cast<std::size_t>(nPoints));
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    input->GetPoint(i, mesh.points[i].data());
  }

  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> triIds;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  std::size_t shortCells = 0;
  // A cell's ids are checked before its points are looked up (a polygon's
  // triangulation reads them) and before they are narrowed to 32 bits.
  const auto inRange = [&](const char* kind, vtkIdType cell)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= nPoints)
      {
        error = std::string(kind) + " " + std::to_string(cell) + " uses vertex " +
                std::to_string(ids[k]) + ", but the mesh has " + std::to_string(nPoints) +
                " points";
        return false;
      }
    }
    return true;
  };
  if (vtkCellArray* polys = input->GetPolys())
  {
    auto iter = vtk::TakeSmartPointer(polys->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      iter->GetCurrentCell(n, ids);
      if (n < 3)
      {
        ++shortCells;
        continue;
      }
      if (!inRange("polygon", iter->GetCurrentCellId()))
      {
        return false;
      }
      triangulatePolygon(input, n, ids, mesh.triangles, polygon, triIds);
    }
  }
  if (vtkCellArray* strips = input->GetStrips())
  {
    auto iter = vtk::TakeSmartPointer(strips->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      iter->GetCurrentCell(n, ids);
      if (!inRange("triangle strip", iter->GetCurrentCellId()))
      {
        return false;
      }
      triangulateStrip(n, ids, mesh.triangles);
    }
  }
  if (mesh.triangles.empty())
  {
    error = "the input has no polygons or triangle strips (a triangle mesh is needed)";
    return false;
  }
  const fl::MeshDiagnostics diagnostics = fl::prepareMesh(mesh, frame != nullptr);
  if (!diagnostics.error.empty())
  {
    error = diagnostics.error;
    return false;
  }
  if (frame != nullptr)
  {
    *frame = diagnostics.frame;
  }
  warning = fl::describeCleaning(diagnostics);
  if (shortCells > 0)
  {
    warning += (warning.empty() ? "" : ", ") + std::to_string(shortCells) +
               " polygons with fewer than 3 points ignored";
  }
  return true;
}

std::vector<fl::Vec3> vtkEdgeLinesAlgorithm::ReadPointsInOwnFrame(
  vtkPolyData* polyData, fl::CoordinateFrame* frame)
{
  std::vector<fl::Vec3> points(static_cast<std::size_t>(polyData->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < polyData->GetNumberOfPoints(); ++i)
  {
    polyData->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  const fl::CoordinateFrame own = fl::frameOf(fl::finiteBoundingBox(points));
  fl::moveToFrame(points, own);
  if (frame != nullptr)
  {
    *frame = own;
  }
  return points;
}

bool vtkEdgeLinesAlgorithm::IsEdgeLines(vtkPolyData* polyData)
{
  if (polyData == nullptr || polyData->GetNumberOfLines() == 0 ||
      polyData->GetNumberOfPolys() != 0 || polyData->GetNumberOfStrips() != 0)
  {
    return false;
  }
  vtkCellData* cd = polyData->GetCellData();
  return cd->GetArray("EdgeType") != nullptr && cd->GetArray("DihedralAngle") != nullptr;
}

bool vtkEdgeLinesAlgorithm::GetEdgeArray(
  vtkPolyData* edgeLines, const char* name, std::vector<double>& values)
{
  vtkDataArray* array = edgeLines->GetCellData()->GetArray(name);
  if (array == nullptr || array->GetNumberOfTuples() != edgeLines->GetNumberOfCells() ||
      array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  ReadValues(array, values);
  return true;
}

void vtkEdgeLinesAlgorithm::ReadValues(vtkDataArray* array, std::vector<double>& values)
{
  values.resize(static_cast<std::size_t>(array->GetNumberOfValues()));
  auto copy = [&](auto* typed)
  {
    const auto range = vtk::DataArrayValueRange(typed);
    std::copy(range.cbegin(), range.cend(), values.begin());
  };
  if (!vtkArrayDispatch::Dispatch::Execute(array, copy))
  {
    copy(array);
  }
}

const double* vtkEdgeLinesAlgorithm::ViewValues(vtkDataArray* array, std::vector<double>& copy)
{
  if (auto* doubles = vtkDoubleArray::FastDownCast(array))
  {
    copy.clear();
    return doubles->GetPointer(0);
  }
  ReadValues(array, copy);
  return copy.data();
}

namespace
{
bool readEdgeLines(vtkPolyData* input, vtkEdgeLinesInput& data, std::string& error)
{
  std::vector<double> types;
  if (input->GetNumberOfVerts() != 0 ||
      !vtkEdgeLinesAlgorithm::GetEdgeArray(input, "EdgeType", types) ||
      !vtkEdgeLinesAlgorithm::GetEdgeArray(input, "DihedralAngle", data.DihedralAngles))
  {
    error = "the edge-lines input lacks one-component cell arrays 'EdgeType' and 'DihedralAngle'";
    return false;
  }
  std::vector<std::array<std::int32_t, 2>> segments;
  segments.reserve(static_cast<std::size_t>(input->GetNumberOfLines()));
  auto iter = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    iter->GetCurrentCell(n, ids);
    if (n != 2)
    {
      error =
        "the edge-lines input has a line cell with " + std::to_string(n) + " points (2 expected)";
      return false;
    }
    segments.push_back({ static_cast<std::int32_t>(ids[0]), static_cast<std::int32_t>(ids[1]) });
  }
  std::vector<std::uint8_t> typeBytes(types.begin(), types.end());
  data.Edges = fl::buildEdgesFromSegments(static_cast<std::size_t>(input->GetNumberOfPoints()),
    std::move(segments), std::move(typeBytes));
  // The points, for the stages that measure angles between edges.
  data.Mesh.points = vtkEdgeLinesAlgorithm::ReadPointsInOwnFrame(input, &data.Frame);
  data.HasMesh = false;
  return true;
}
} // namespace

bool vtkEdgeLinesAlgorithm::ReadInput(vtkPolyData* input, bool requireMesh, vtkEdgeLinesInput& data,
  std::string& error, std::string& warning)
{
  data = vtkEdgeLinesInput();
  if (input == nullptr)
  {
    error = "no input";
    return false;
  }
  const bool hasSurface = input->GetNumberOfPolys() > 0 || input->GetNumberOfStrips() > 0;
  if (!hasSurface && IsEdgeLines(input))
  {
    if (requireMesh)
    {
      error = "this filter needs the triangle mesh, not edge lines: connect it to the mesh";
      return false;
    }
    return readEdgeLines(input, data, error);
  }
  if (!ConvertToTriangleMesh(input, data.Mesh, error, warning, &data.Frame))
  {
    return false;
  }
  data.HasMesh = true;
  data.Edges = fl::buildMeshEdges(data.Mesh);
  // Every stage sees outward-oriented parts, so that signed measures do not
  // depend on how the input was wound (docs/features.md, "Invariance").
  fl::orientOutward(data.Mesh, data.Edges);
  data.Geometry = fl::computeTriangleGeometry(data.Mesh);
  data.DihedralAngles = fl::computeDihedralAngles(data.Edges, data.Geometry);
  return true;
}

void vtkEdgeLinesAlgorithm::WriteEdgeLines(
  vtkPolyData* input, const vtkEdgeLinesInput& data, vtkPolyData* output)
{
  if (!data.HasMesh)
  {
    output->ShallowCopy(input);
    return;
  }
  output->Initialize();
  output->SetPoints(input->GetPoints());
  const fl::MeshEdges& edges = data.Edges;
  const auto nEdges = static_cast<vtkIdType>(edges.size());
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(nEdges + 1);
  connectivity->SetNumberOfTuples(2 * nEdges);
  for (vtkIdType e = 0; e <= nEdges; ++e)
  {
    offsets->SetValue(e, 2 * e);
  }
  for (vtkIdType e = 0; e < nEdges; ++e)
  {
    connectivity->SetValue(2 * e, edges.vertices[e][0]);
    connectivity->SetValue(2 * e + 1, edges.vertices[e][1]);
  }
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetLines(lines);
  AddEdgeArray(output, "EdgeType", edges.types);
  AddEdgeArray(output, "DihedralAngle", data.DihedralAngles);
  output->GetCellData()->SetActiveScalars("DihedralAngle");
}

void vtkEdgeLinesAlgorithm::AddEdgeArray(
  vtkPolyData* output, const char* name, const std::vector<double>& values)
{
  output->GetCellData()->AddArray(makeDoubleArray(name, values));
}

void vtkEdgeLinesAlgorithm::AddEdgeArray(
  vtkPolyData* output, const char* name, const std::vector<std::uint8_t>& values)
{
  output->GetCellData()->AddArray(makeByteArray(name, values));
}

void vtkEdgeLinesAlgorithm::AddParameter(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  output->GetFieldData()->AddArray(array);
}

void vtkEdgeLinesAlgorithm::AddParameter(
  vtkPolyData* output, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  output->GetFieldData()->AddArray(array);
}

void vtkEdgeLinesAlgorithm::AddParameter(
  vtkPolyData* output, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  for (double v : values)
  {
    array->InsertNextValue(v);
  }
  output->GetFieldData()->AddArray(array);
}

vtkSmartPointer<vtkPolyData> vtkEdgeLinesAlgorithm::ExtractFeatureEdges(vtkPolyData* edgeLines)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkDataArray* labels = edgeLines->GetCellData()->GetArray("FeatureEdge");
  if (labels == nullptr)
  {
    result->ShallowCopy(edgeLines);
    return result;
  }
  vtkNew<vtkIdList> keep;
  for (vtkIdType c = 0; c < edgeLines->GetNumberOfCells(); ++c)
  {
    if (labels->GetComponent(c, 0) != 0.0)
    {
      keep->InsertNextId(c);
    }
  }
  result->SetPoints(edgeLines->GetPoints());
  result->GetPointData()->PassData(edgeLines->GetPointData());
  result->GetFieldData()->PassData(edgeLines->GetFieldData());
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(keep->GetNumberOfIds(), 2 * keep->GetNumberOfIds());
  result->GetCellData()->CopyAllocate(edgeLines->GetCellData(), keep->GetNumberOfIds());
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType k = 0; k < keep->GetNumberOfIds(); ++k)
  {
    edgeLines->GetCellPoints(keep->GetId(k), cellPoints);
    lines->InsertNextCell(cellPoints);
    result->GetCellData()->CopyData(edgeLines->GetCellData(), keep->GetId(k), k);
  }
  result->SetLines(lines);
  return result;
}

double vtkEdgeLinesAlgorithm::ScaleReferenceLength(
  const vtkEdgeLinesInput& data, fl::ScaleReference reference)
{
  const double length = fl::scaleReferenceLength(data.Mesh, data.Edges, reference);
  if (!(length > 0.0))
  {
    vtkWarningMacro(<< "the scale reference length is 0 (a flat mesh has no smallest side): every "
                       "radius falls back to its minimum; use the diagonal or mean edge length "
                       "reference");
  }
  return length;
}

bool vtkEdgeLinesAlgorithm::RunReportingErrors(
  vtkPolyData* output, const std::function<void()>& compute)
{
  try
  {
    compute();
    return true;
  }
  catch (const fl::Cancelled&)
  {
    output->Initialize(); // aborted: no output, no error
    return false;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return false;
  }
}

bool vtkEdgeLinesAlgorithm::PrepareOutput(
  vtkPolyData* input, vtkPolyData* output, bool requireMesh, vtkEdgeLinesInput& data)
{
  std::string error, warning;
  if (!ReadInput(input, requireMesh, data, error, warning))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< "input mesh: " << warning);
  }
  WriteEdgeLines(input, data, output);
  return true;
}

void vtkEdgeLinesAlgorithm::GetPolyData(vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, vtkPolyData*& input, vtkPolyData*& output)
{
  input = vtkPolyData::GetData(inputVector[0], 0);
  output = vtkPolyData::GetData(outputVector, 0);
}
