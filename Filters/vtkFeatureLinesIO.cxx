// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLinesIO.h"

#include "flAtomicFile.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCommand.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>

vtkStandardNewMacro(vtkFeatureLinesIO);

void vtkFeatureLinesIO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

std::string vtkFeatureLinesIO::Extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return {};
  }
  std::string ext = path.substr(dot + 1);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

vtkSmartPointer<vtkPolyData> vtkFeatureLinesIO::ToPolyData(const fl::PolygonSoup& soup)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(soup.points.size()));
  for (std::size_t i = 0; i < soup.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), soup.points[i].data());
  }
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(soup.offsets.size()));
  std::copy(soup.offsets.begin(), soup.offsets.end(), offsets->GetPointer(0));
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(soup.indices.size()));
  std::copy(soup.indices.begin(), soup.indices.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

namespace
{
/// Collects the error messages of a VTK reader or writer instead of letting
/// them go to the output window.
class ErrorCollector
{
public:
  explicit ErrorCollector(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* text)
      {
        auto* me = static_cast<ErrorCollector*>(self);
        if (me->Message.empty() && text != nullptr)
        {
          me->Message = static_cast<const char*>(text);
        }
      });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
  std::string Message;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

/// The first line of a VTK error text, without its "ERROR: In file, line N" prefix.
std::string shortMessage(const std::string& text)
{
  std::string m = text;
  const std::size_t nl = m.find('\n');
  if (nl != std::string::npos && nl + 1 < m.size() && m.rfind("ERROR", 0) == 0)
  {
    m = m.substr(nl + 1);
  }
  while (!m.empty() && (m.back() == '\n' || m.back() == '\r'))
  {
    m.pop_back();
  }
  return m;
}

template <typename Reader>
vtkSmartPointer<vtkPolyData> readWith(const std::string& path, std::string& error)
{
  vtkNew<Reader> reader;
  ErrorCollector errors(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (!errors.Message.empty() || reader->GetErrorCode() != 0)
  {
    error =
      path + ": " + (errors.Message.empty() ? "cannot be read" : shortMessage(errors.Message));
    return nullptr;
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(reader->GetOutput());
  return data;
}

bool writeOFFPolygons(vtkPolyData* data, const std::string& path, std::string& error)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  vtkCellArray* polys = data->GetPolys();
  std::fprintf(f, "OFF\n%lld %lld 0\n", static_cast<long long>(data->GetNumberOfPoints()),
    static_cast<long long>(polys->GetNumberOfCells()));
  double p[3];
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, p);
    std::fprintf(f, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
  }
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    iter->GetCurrentCell(n, ids);
    std::fprintf(f, "%lld", static_cast<long long>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      std::fprintf(f, " %lld", static_cast<long long>(ids[k]));
    }
    std::fprintf(f, "\n");
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
  {
    error = "error while writing '" + path + "'";
    return false;
  }
  return true;
}

template <typename Writer>
bool writeWith(Writer* writer, vtkPolyData* data, const std::string& path, std::string& error)
{
  ErrorCollector errors(writer);
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  if (writer->Write() == 0 || !errors.Message.empty())
  {
    error = "cannot write '" + path + "'" +
            (errors.Message.empty() ? std::string() : ": " + shortMessage(errors.Message));
    return false;
  }
  return true;
}
} // namespace

vtkSmartPointer<vtkPolyData> vtkFeatureLinesIO::ReadMesh(
  const std::string& path, std::string& error)
{
  if (!std::ifstream(path))
  {
    error = "cannot open '" + path + "'";
    return nullptr;
  }
  const std::string ext = Extension(path);
  if (ext == "off" || ext == "obj")
  {
    fl::PolygonSoup soup;
    const bool ok = ext == "off" ? fl::readOFF(path, soup, error) : fl::readOBJ(path, soup, error);
    return ok ? ToPolyData(soup) : nullptr;
  }
  vtkSmartPointer<vtkPolyData> data;
  if (ext == "vtp")
  {
    data = readWith<vtkXMLPolyDataReader>(path, error);
  }
  else if (ext == "vtk")
  {
    data = readWith<vtkPolyDataReader>(path, error);
  }
  else if (ext == "stl")
  {
    data = readWith<vtkSTLReader>(path, error);
  }
  else if (ext == "ply")
  {
    data = readWith<vtkPLYReader>(path, error);
  }
  else
  {
    error = "'" + path + "': unknown mesh format (use .vtp, .vtk, .stl, .ply, .obj or .off)";
    return nullptr;
  }
  if (data && data->GetNumberOfPoints() == 0 && data->GetNumberOfCells() == 0)
  {
    error = path + ": no points were read (empty or not a polydata file)";
    return nullptr;
  }
  return data;
}

namespace
{
bool writeByExtension(
  vtkPolyData* data, const std::string& path, const std::string& ext, std::string& error)
{
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetDataModeToBinary(); // inline: appended data does not read back here
    return writeWith(writer.Get(), data, path, error);
  }
  if (ext == "vtk")
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetFileTypeToBinary();
    return writeWith(writer.Get(), data, path, error);
  }
  if (ext == "off")
  {
    return writeOFFPolygons(data, path, error);
  }
  if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> writer;
    return writeWith(writer.Get(), data, path, error);
  }
  if (ext == "stl")
  {
    vtkNew<vtkSTLWriter> writer;
    return writeWith(writer.Get(), data, path, error);
  }
  return false;
}
} // namespace

bool vtkFeatureLinesIO::WritePolyData(
  vtkPolyData* data, const std::string& path, std::string& error)
{
  const std::string ext = Extension(path);
  if (ext != "vtp" && ext != "vtk" && ext != "off" && ext != "ply" && ext != "stl")
  {
    error = "'" + path + "': unknown output format (use .vtp, .vtk, .off, .ply or .stl)";
    return false;
  }
  // Never a half-written file where the previous result was.
  return fl::writeAtomically(
    path,
    [&](const std::string& temporary, std::string& message)
    { return writeByExtension(data, temporary, ext, message); },
    error);
}
