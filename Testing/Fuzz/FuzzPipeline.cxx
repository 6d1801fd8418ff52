// SPDX-License-Identifier: BSD-3-Clause
// The whole pipeline on small meshes decoded from the fuzz input: mesh
// checks and cleaning, edge topology, the edge features, the SVM and the
// graph cut, as the CLI's detect runs them (the same filters), and the
// polylines of the result.
//
// Input layout: byte 0 picks the method and options, byte 1 the number of
// points (1..32); then 3 coordinates per point, each a selector byte: a
// special value (0, +-1, huge, tiny, denormal, NaN, +-inf, a repeat of the
// previous coordinate...), a small integer, or the next 8 bytes as a raw
// double; the rest are triangles, 3 id bytes each (ids beyond the point
// count, and negative ones, are decoded too).
#include "flFuzzInput.h"
#include "flParallel.h"
#include "vtkEdgeFeatureVector.h"
#include "vtkFeatureLines.h"
#include "vtkGraphCutEdgeLabeler.h"
#include "vtkSVMEdgeClassifier.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstring>
#include <limits>

namespace
{

class Decoder
{
public:
  Decoder(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  bool more() const { return this->At < this->Size; }
  std::uint8_t byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }

  double coordinate()
  {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const std::uint8_t s = this->byte();
    double v = 0.0;
    switch (s)
    {
      case 0:
        v = 0.0;
        break;
      case 1:
        v = 1.0;
        break;
      case 2:
        v = -1.0;
        break;
      case 3:
        v = 1e308;
        break;
      case 4:
        v = -1e308;
        break;
      case 5:
        v = 1e-308;
        break;
      case 6:
        v = 5e-324;
        break;
      case 7:
        v = std::numeric_limits<double>::quiet_NaN();
        break;
      case 8:
        v = inf;
        break;
      case 9:
        v = -inf;
        break;
      case 10:
        v = 1e-12;
        break;
      case 11:
        v = 1e12;
        break;
      case 12:
        v = this->Previous;
        break;
      case 13:
        v = this->Previous + 1e-15;
        break;
      case 14:
        v = 1e154;
        break; // its square overflows
      case 15:
      {
        std::uint8_t raw[8];
        for (std::uint8_t& b : raw)
        {
          b = this->byte();
        }
        std::memcpy(&v, raw, sizeof v);
        break;
      }
      default:
        v = static_cast<double>(s - 16) * 0.25 - 10.0;
        break;
    }
    this->Previous = v;
    return v;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
  double Previous = 0.0;
};

vtkSmartPointer<vtkPolyData> decodeMesh(Decoder& in)
{
  const int n = 1 + in.byte() % 32;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    double p[3];
    for (double& c : p)
    {
      c = in.coordinate();
    }
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  while (in.more() && polys->GetNumberOfCells() < 64)
  {
    vtkIdType ids[3];
    for (vtkIdType& id : ids)
    {
      const std::uint8_t b = in.byte();
      // Mostly valid ids, some out of range at either end.
      id = b == 255 ? -1 : b == 254 ? std::numeric_limits<vtkIdType>::max() : b % (n + 1);
    }
    polys->InsertNextCell(3, ids);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// The SVM path's filters live across runs, as the shipped model is large:
/// vtkSVMEdgeClassifier loads it once.
struct SvmPipeline
{
  vtkNew<vtkEdgeFeatureVector> Features;
  vtkNew<vtkSVMEdgeClassifier> Svm;
  vtkNew<vtkGraphCutEdgeLabeler> GraphCut;
  int Budget = 0; // the model's tangent-plane sample budget
  SvmPipeline()
  {
    this->Features->MatchModel(nullptr);
    this->Budget = this->Features->GetTangentPlaneSampleBudget();
    this->GraphCut->SetDataTermToSVM();
  }

  void run(vtkPolyData* mesh, bool exact, bool graphCut, bool planarCreases)
  {
    this->Features->SetTangentPlaneSampleBudget(exact ? 0 : this->Budget);
    this->Features->SetInputData(mesh);
    this->Features->Update();
    vtkNew<vtkPolyData> lines;
    lines->ShallowCopy(this->Features->GetOutput());
    this->Svm->SetInputData(lines);
    this->Svm->Update();
    if (graphCut && this->Svm->GetOutput()->GetNumberOfCells() > 0)
    {
      vtkNew<vtkPolyData> scored;
      scored->ShallowCopy(this->Svm->GetOutput());
      this->GraphCut->SetPlanarCreases(planarCreases);
      this->GraphCut->SetInputData(scored);
      this->GraphCut->Update();
      polylines(this->GraphCut->GetOutput());
    }
  }

  static void polylines(vtkPolyData* edges)
  {
    if (edges->GetNumberOfCells() == 0)
    {
      return;
    }
    vtkNew<vtkPolyData> result;
    std::string error;
    vtkFeatureLines::MakePolylines(edges, 60.0, result, error);
  }
};

SvmPipeline* svm = nullptr;

} // namespace

/// Loads the shipped model once, before the runs (and their 1 s limit).
extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  fl::fuzz::silenceVtk();
  fl::initializeParallel(1);
  static SvmPipeline pipeline;
  svm = &pipeline;
  // One run on an octahedron reads the model into the classifier.
  const std::uint8_t octahedron[] = { 4, 5, 80, 56, 56, 32, 56, 56, 56, 80, 56, 56, 32, 56, 56, 56,
    80, 56, 56, 32, 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
  Decoder in(octahedron + 1, sizeof octahedron - 1);
  pipeline.run(decodeMesh(in), false, true, true);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Decoder in(data, size);
  const std::uint8_t options = in.byte();
  vtkSmartPointer<vtkPolyData> mesh = decodeMesh(in);
  const int method = options % 8;
  if (method < 3)
  {
    // threshold, hysteresis and the dihedral graph cut through the one-shot filter
    vtkNew<vtkFeatureLines> f;
    f->SetMethod(method == 0   ? vtkFeatureLines::THRESHOLD
                 : method == 1 ? vtkFeatureLines::HYSTERESIS
                               : vtkFeatureLines::DIHEDRAL_GRAPHCUT);
    f->SetOutputMode(vtkFeatureLines::ALL_EDGES);
    f->SetInputData(mesh);
    f->Update();
    SvmPipeline::polylines(f->GetOutput());
    return 0;
  }
  svm->run(mesh, (options & 8) != 0, method != 3, (options & 16) == 0);
  return 0;
}
