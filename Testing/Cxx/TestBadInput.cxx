// SPDX-License-Identifier: BSD-3-Clause
// Bad input: a correct result or a clear error, never a crash or garbage.
#include "flMeshIO.h"
#include "flTestMeshes.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkDihedralHysteresis.h"
#include "vtkEdgeLinesAlgorithm.h"
#include "vtkFeatureLines.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <fstream>

using namespace fl;

namespace
{
std::string thresholdError(vtkPolyData* input)
{
  vtkNew<vtkDihedralAngleThreshold> filter;
  filter->SetInputData(input);
  return test::updateAndCaptureError(filter);
}

vtkSmartPointer<vtkPolyData> runThreshold(vtkPolyData* input, std::string& error)
{
  vtkNew<vtkDihedralAngleThreshold> filter;
  filter->SetInputData(input);
  error = test::updateAndCaptureError(filter);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

std::size_t countFeatures(vtkPolyData* edges)
{
  vtkDataArray* f = edges->GetCellData()->GetArray("FeatureEdge");
  std::size_t n = 0;
  for (vtkIdType c = 0; f && c < f->GetNumberOfTuples(); ++c)
  {
    n += f->GetComponent(c, 0) != 0.0;
  }
  return n;
}
} // namespace

TEST(BadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  EXPECT_NE(thresholdError(empty).find("empty"), std::string::npos);
  // Points but no polygon.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  cloud->SetPoints(points);
  EXPECT_NE(thresholdError(cloud).find("no polygons"), std::string::npos);
}

TEST(BadInput, NaNAndInfiniteCoordinates)
{
  auto mesh = test::toPolyData(test::box(2));
  mesh->GetPoints()->SetPoint(4, std::nan(""), 0, 0);
  EXPECT_NE(thresholdError(mesh).find("NaN or infinite"), std::string::npos);
  mesh->GetPoints()->SetPoint(4, INFINITY, 0, 0);
  EXPECT_NE(thresholdError(mesh).find("point 4"), std::string::npos);
}

TEST(BadInput, NaNOnAnIsolatedPointIsHarmless)
{
  TriangleMesh box = test::box(2);
  box.points.emplace_back(std::nan(""), 0.0, 0.0);
  std::string error;
  auto out = runThreshold(test::toPolyData(box), error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(box.points.size()));
  EXPECT_EQ(countFeatures(out), 24u);
}

TEST(BadInput, DegenerateTriangles)
{
  // A zero-area sliver glued into a flat square (collinear vertices 1, 4, 2)
  // and a triangle that repeats a vertex id.
  TriangleMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(1, 0.5, 0) };
  mesh.triangles = { { 0, 1, 3 }, { 1, 2, 3 }, { 1, 4, 2 }, { 0, 0, 3 } };
  std::string error;
  auto out = runThreshold(test::toPolyData(mesh), error);
  EXPECT_TRUE(error.empty()) << error;
  // Edges: 6 of the square split, plus (1,4) and (2,4) of the sliver.
  EXPECT_EQ(out->GetNumberOfLines(), 7);
  vtkDataArray* angle = out->GetCellData()->GetArray("DihedralAngle");
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_TRUE(std::isfinite(angle->GetComponent(c, 0)));
  }
}

TEST(BadInput, RepeatedTrianglesAreRemovedNotNonManifold)
{
  TriangleMesh box = test::box(2);
  box.triangles.push_back(box.triangles[3]);
  box.triangles.push_back({ box.triangles[5][2], box.triangles[5][1], box.triangles[5][0] });
  std::string error;
  auto out = runThreshold(test::toPolyData(box), error);
  EXPECT_TRUE(error.empty()) << error;
  vtkDataArray* type = out->GetCellData()->GetArray("EdgeType");
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(type->GetComponent(c, 0), 0.0);
  }
  EXPECT_EQ(countFeatures(out), 24u);
}

TEST(BadInput, NonManifoldEdgesAreReportedAsFeatures)
{
  // Two boxes glued along one edge: 4 triangles meet there.
  TriangleMesh a;
  a.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0), Vec3(0.5, 0, 1),
    Vec3(0.5, 0, -1) };
  a.triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 }, { 1, 0, 5 } };
  std::string error;
  auto out = runThreshold(test::toPolyData(a), error);
  EXPECT_TRUE(error.empty()) << error;
  vtkDataArray* type = out->GetCellData()->GetArray("EdgeType");
  vtkDataArray* feature = out->GetCellData()->GetArray("FeatureEdge");
  int nonManifold = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (type->GetComponent(c, 0) == 2.0)
    {
      ++nonManifold;
      EXPECT_EQ(feature->GetComponent(c, 0), 1.0);
    }
  }
  EXPECT_EQ(nonManifold, 1);
}

TEST(BadInput, IsolatedVerticesKeepTheirIds)
{
  TriangleMesh box = test::box(2);
  box.points.insert(box.points.begin(), Vec3(5, 5, 5)); // id 0 unused
  for (Triangle& t : box.triangles)
  {
    for (auto& v : t)
    {
      ++v;
    }
  }
  std::string error;
  auto out = runThreshold(test::toPolyData(box), error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(box.points.size()));
  EXPECT_EQ(countFeatures(out), 24u);
}

TEST(BadInput, QuadMeshIsTriangulated)
{
  // The box's faces as quads: 12 feature edges of 2 segments each, plus
  // flat diagonals.
  TriangleMesh box = test::box(2);
  vtkNew<vtkPolyData> quads;
  auto tri = test::toPolyData(box);
  quads->SetPoints(tri->GetPoints());
  vtkNew<vtkCellArray> cells;
  for (std::size_t t = 0; t + 1 < box.triangles.size(); t += 2)
  {
    const auto& a = box.triangles[t];
    const auto& b = box.triangles[t + 1];
    const vtkIdType quad[4] = { a[0], a[1], a[2], b[2] };
    cells->InsertNextCell(4, quad);
  }
  quads->SetPolys(cells);
  std::string error;
  auto out = runThreshold(quads, error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(out->GetNumberOfLines(), static_cast<vtkIdType>(3 * box.triangles.size() / 2));
  EXPECT_EQ(countFeatures(out), 24u);
}

TEST(BadInput, DuplicatePointsAreMergedForTopology)
{
  // Every triangle with its own three points, as STL stores them.
  TriangleMesh box = test::box(2);
  TriangleMesh soup;
  for (const Triangle& t : box.triangles)
  {
    const auto base = static_cast<std::int32_t>(soup.points.size());
    for (auto v : t)
    {
      soup.points.push_back(box.points[v]);
    }
    soup.triangles.push_back({ base, base + 1, base + 2 });
  }
  std::string error;
  auto out = runThreshold(test::toPolyData(soup), error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(soup.points.size()));
  EXPECT_EQ(out->GetNumberOfLines(), static_cast<vtkIdType>(3 * box.triangles.size() / 2));
  EXPECT_EQ(countFeatures(out), 24u);
}

TEST(BadInput, FrameOfExtremeBoxesIsFiniteAndOfUnitSize)
{
  for (double size : { DBL_MAX, 1e300, 1.0, 1e-300, 1e-310 })
  {
    std::vector<Vec3> points = { Vec3::Constant(-size), Vec3::Constant(size),
      Vec3(size, -size, 0.5 * size) };
    const CoordinateFrame frame = frameOf(finiteBoundingBox(points));
    moveToFrame(points, frame);
    EXPECT_TRUE(std::isfinite(frame.scale) && frame.scale > 0.0) << size;
    EXPECT_EQ(std::log2(frame.scale), std::round(std::log2(frame.scale))) << "a power of two";
    double halfExtent = 0.0;
    for (const Vec3& p : points)
    {
      ASSERT_TRUE(p.allFinite()) << size;
      halfExtent = std::max(halfExtent, p.cwiseAbs().maxCoeff());
    }
    // [0.5, 1) up to the one rounding of the subnormal 1e-310.
    EXPECT_GE(halfExtent, size < DBL_MIN ? 1e-13 : 0.5) << size;
    EXPECT_LT(halfExtent, 1.0) << size;
    EXPECT_DOUBLE_EQ(frame.toInputLength(2.0 * halfExtent), 2.0 * size) << size;
  }
}

namespace
{
/// The default method's output on mesh; error gets its error.
vtkSmartPointer<vtkPolyData> runDefault(vtkPolyData* mesh, std::string& error)
{
  vtkNew<vtkFeatureLines> filter;
  filter->SetOutputMode(vtkFeatureLines::ALL_EDGES);
  filter->SetInputData(mesh);
  error = test::updateAndCaptureError(filter);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

bool allFinite(vtkPolyData* edges, const char* name)
{
  vtkDataArray* a = edges->GetCellData()->GetArray(name);
  for (vtkIdType c = 0; a && c < a->GetNumberOfTuples(); ++c)
  {
    if (!std::isfinite(a->GetComponent(c, 0)))
    {
      return false;
    }
  }
  return a != nullptr && a->GetNumberOfTuples() > 0;
}
} // namespace

TEST(BadInput, CoordinatesNearTheLargestDoubleGiveTheUnitResult)
{
  const TriangleMesh unit = test::box(3);
  std::string error;
  auto reference = runDefault(test::toPolyData(unit), error);
  ASSERT_TRUE(error.empty()) << error;
  TriangleMesh huge = unit;
  for (Vec3& p : huge.points)
  {
    p = 1.7e308 * (2.0 * p - Vec3::Ones()); // from -1.7e308 to 1.7e308
  }
  auto out = runDefault(test::toPolyData(huge), error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_TRUE(allFinite(out, "DihedralAngle"));
  EXPECT_TRUE(allFinite(out, "FeatureScore"));
  EXPECT_EQ(countFeatures(out), countFeatures(reference));
  EXPECT_EQ(countFeatures(out), 36u);
}

TEST(BadInput, OneVertexAt1e308IsAGeometryNotAnOverflow)
{
  // Was: "1 edges have a NaN or infinite dihedral angle" from the graph cut.
  auto mesh = test::toPolyData(test::box(2));
  mesh->GetPoints()->SetPoint(0, 1e308, 0, 0);
  std::string error;
  auto out = runDefault(mesh, error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_TRUE(allFinite(out, "DihedralAngle"));
  EXPECT_TRUE(allFinite(out, "FeatureScore"));
  auto threshold = runThreshold(mesh, error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_TRUE(allFinite(threshold, "DihedralAngle"));
}

TEST(BadInput, EdgeLinesWithoutArrays)
{
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  lines->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  const vtkIdType seg[2] = { 0, 1 };
  cells->InsertNextCell(2, seg);
  lines->SetLines(cells);
  EXPECT_NE(thresholdError(lines).find("no polygons"), std::string::npos);
}

TEST(BadInput, CommandLineErrorsAreOneLine)
{
  std::string out;
  EXPECT_NE(test::runCli("detect " + test::tempFile("missing.off") + " -o x.vtp", out), 0);
  EXPECT_NE(out.find("featurelines: error: cannot open"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;

  const std::string garbage = test::tempFile("garbage.off");
  std::ofstream(garbage) << "OFF\n2 1 0\n0 0 0\n";
  EXPECT_NE(test::runCli("detect " + garbage + " -o x.vtp", out), 0);
  EXPECT_NE(out.find("featurelines: error:"), std::string::npos) << out;

  const std::string garbageVtp = test::tempFile("garbage.vtp");
  std::ofstream(garbageVtp) << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=";
  EXPECT_NE(test::runCli("detect " + garbageVtp + " -o x.vtp", out), 0);
  EXPECT_NE(out.find("featurelines: error:"), std::string::npos) << out;

  EXPECT_NE(test::runCli("detect --bogus", out), 0);
  EXPECT_NE(out.find("unknown option '--bogus'"), std::string::npos) << out;
  EXPECT_NE(test::runCli("frobnicate", out), 0);
  EXPECT_EQ(test::runCli("detect --help", out), 0);
  EXPECT_NE(out.find("usage: featurelines detect"), std::string::npos);
  EXPECT_NE(test::runCli("detect x.off -o y.vtp --method hysteresis --high 10 --low 50", out), 0);
}

TEST(BadInput, CommandLineEscapesControlCharactersInFileNames)
{
  // A file name holding terminal escape sequences (clear screen, red, a
  // carriage return that would hide the start of the line) is printed with
  // them escaped.
  const std::string dir = test::tempFile("");
  std::string out;
  EXPECT_NE(
    test::runCli("detect \"$(printf '" + dir + "evil\\033[2J\\033[31m\\r.off')\" -o x.vtp", out),
    0);
  EXPECT_NE(out.find("featurelines: error: cannot open '"), std::string::npos) << out;
  EXPECT_NE(out.find("evil\\x1b[2J\\x1b[31m\\x0d.off'"), std::string::npos) << out;
  EXPECT_EQ(out.find('\033'), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  // The same for a file that exists but does not parse, and for the
  // summary line of a run that succeeds.
  const std::string bad = dir + "bad\tname\x7f.off";
  std::ofstream(bad) << "OFF\n2 1 0\n0 0 0\n";
  EXPECT_NE(test::runCli("detect '" + bad + "' -o x.vtp", out), 0);
  EXPECT_NE(out.find("bad\\x09name\\x7f.off"), std::string::npos) << out;
  const std::string good = dir + "good\x1b.off";
  std::string error;
  ASSERT_TRUE(writeOFF(good, test::box(2), error)) << error;
  EXPECT_EQ(
    test::runCli("detect '" + good + "' -o '" + dir + "good.vtp' --method threshold", out), 0)
    << out;
  EXPECT_NE(out.find("good\\x1b.off: 72 edges"), std::string::npos) << out;
}

TEST(BadInput, CommandLineRefusesCountsTheFileCannotHold)
{
  // It used to print "featurelines: error: std::bad_alloc".
  const std::string huge = test::tempFile("huge-header.off");
  std::ofstream(huge) << "OFF\n2000000000 1 0\n0 0 0\n";
  std::string out;
  EXPECT_EQ(test::runCli("detect " + huge + " -o x.vtp", out), 1);
  EXPECT_NE(out.find("featurelines: error: " + huge +
                     ":2: the header's 2000000000 vertices and 1 faces need at least"),
    std::string::npos)
    << out;
  EXPECT_EQ(out.find("bad_alloc"), std::string::npos) << out;
}

TEST(BadInput, CommandLineStatesTheMemoryOfLargeMeshes)
{
  // 12 x 205^2 = 504,300 triangles: above the 500,000 of the note.
  const std::string path = test::tempFile("large-box.off");
  std::string error;
  ASSERT_TRUE(writeOFF(path, test::box(205), error)) << error;
  std::string out;
  ASSERT_EQ(
    test::runCli(
      "detect " + path + " -o " + test::tempFile("large-box.vtp") + " --method threshold", out),
    0)
    << out;
  // 300 bytes a triangle for the threshold method.
  EXPECT_NE(out.find("featurelines: note: " + path +
                     ": 504300 polygons, 252152 points: threshold needs about 151 MB ("),
    std::string::npos)
    << out;
  // With an address-space limit of 900 MB, less than the 807 MB that
  // svm-graphcut needs (1600 bytes a triangle) is left once the program
  // and its libraries are loaded: a clear error before the features.
  // Not under AddressSanitizer (scripts/sanitize-asan.sh): it reserves
  // terabytes of address space for its shadow memory, which the limit forbids.
#ifndef __SANITIZE_ADDRESS__
  EXPECT_EQ(test::runCli("detect " + path + " -o " + test::tempFile("large-box-svm.vtp"), out,
              "ulimit -v 900000; "),
    1)
    << out;
  EXPECT_NE(out.find("featurelines: error: " + path +
                     ": the mesh (504300 polygons, 252152 points) needs about 807 MB for "
                     "svm-graphcut, more than the "),
    std::string::npos)
    << out;
  EXPECT_EQ(out.find("features"), std::string::npos) << out; // no stage started
#endif
  // Below 500,000 triangles, no note.
  const std::string small = test::tempFile("small-box.off");
  ASSERT_TRUE(writeOFF(small, test::box(4), error)) << error;
  ASSERT_EQ(
    test::runCli(
      "detect " + small + " -o " + test::tempFile("small-box.vtp") + " --method threshold", out),
    0)
    << out;
  EXPECT_EQ(out.find("note"), std::string::npos) << out;
}

TEST(BadInput, PolygonIdsOutOfRangeAreRefusedBeforeTriangulation)
{
  // Found by FuzzMeshReaders (a legacy VTK file): a quad or larger polygon
  // with an id past the points made the triangulation read outside them; an
  // id of 2^32 + 1 would have been narrowed to vertex 1.
  for (const vtkIdType bad : { vtkIdType(8), vtkIdType(-3), (vtkIdType(1) << 32) + 1 })
  {
    vtkSmartPointer<vtkPolyData> mesh = test::toPolyData(test::box(1));
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(mesh->GetPolys());
    const vtkIdType pentagon[5] = { 0, 1, 2, 3, bad };
    polys->InsertNextCell(5, pentagon);
    mesh->SetPolys(polys);
    const std::string error = thresholdError(mesh);
    EXPECT_NE(
      error.find("polygon 12 uses vertex " + std::to_string(bad) + ", but the mesh has 8 points"),
      std::string::npos)
      << error;
  }
}
