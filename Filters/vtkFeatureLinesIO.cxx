// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLinesIO.h"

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
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  /// With warnings, a warning counts as an error too (the readers warn when
  /// the data ends early or does not match its declaration).
  explicit ErrorCollector(vtkObject* object, bool warnings = false)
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
    if (warnings)
    {
      object->AddObserver(vtkCommand::WarningEvent, this->Callback);
    }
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
  ErrorCollector errors(reader, true);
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

/// The first size bytes of a file (all of it when it is shorter).
std::string head(const std::string& path, std::size_t size)
{
  std::ifstream in(path, std::ios::binary);
  std::string text(size, '\0');
  in.read(&text[0], static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::string countError(
  const std::string& path, const std::string& what, long double needed, std::uintmax_t fileSize)
{
  return path + ": " + what + " need at least " +
         std::to_string(static_cast<unsigned long long>(std::min<long double>(needed, 1e19L))) +
         " bytes; the file has " + std::to_string(fileSize);
}

/// Binary STL: 84 bytes of header and count, 50 bytes a triangle. A file
/// that starts like ASCII STL ("solid" then "facet" or "endsolid") is left
/// to the reader.
bool checkSTL(const std::string& path, std::uintmax_t size, std::string& error)
{
  const std::string start = head(path, 512);
  if (start.rfind("solid", 0) == 0 &&
      (start.find("facet") != std::string::npos || start.find("endsolid") != std::string::npos))
  {
    return true;
  }
  if (size < 84)
  {
    error = path + ": not an STL file (binary STL has at least 84 bytes, this one " +
            std::to_string(size) + ")";
    return false;
  }
  const auto* b = reinterpret_cast<const unsigned char*>(start.data()) + 80;
  const std::uint32_t triangles = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint32_t(b[3]) << 24);
  const long double needed = 84.0L + 50.0L * triangles;
  if (needed > size)
  {
    error =
      countError(path, "the header's " + std::to_string(triangles) + " triangles", needed, size);
    return false;
  }
  return true;
}

/// PLY: the elements the header declares need at least one line each in
/// ASCII, and their fixed-size properties (a list at least its count) in
/// binary. VTK's PLY reader aborts the process on an ASCII file that ends
/// early, so this is checked here first.
bool checkPLY(const std::string& path, std::uintmax_t size, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool ascii = false;
  long double elements = 0.0L, minimumBytes = 0.0L, elementBytes = 0.0L, count = 0.0L;
  std::string declared;
  auto typeSize = [](const std::string& t) -> int
  {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
      return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
      return 2;
    if (t == "double" || t == "float64")
      return 8;
    return 4;
  };
  bool ended = false;
  for (int lineNo = 0; lineNo < 10000 && std::getline(in, line); ++lineNo)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format")
    {
      std::string f;
      words >> f;
      ascii = f == "ascii";
    }
    else if (keyword == "element" || keyword == "end_header")
    {
      minimumBytes += count * elementBytes;
      elements += count;
      count = 0.0L;
      elementBytes = 0.0L;
      if (keyword == "end_header")
      {
        ended = true;
        break;
      }
      std::string name;
      long long n = 0;
      if (words >> name >> n && n > 0)
      {
        count = static_cast<long double>(n);
        declared += (declared.empty() ? "" : ", ") + std::to_string(n) + " " + name;
      }
    }
    else if (keyword == "property")
    {
      std::string type, countType;
      words >> type;
      elementBytes += type == "list" ? ((words >> countType), typeSize(countType)) : typeSize(type);
    }
  }
  if (!ended)
  {
    return true; // the reader says what is wrong with the header
  }
  const std::streamoff bodyStart = in.tellg();
  const std::uintmax_t body = bodyStart > 0 ? size - static_cast<std::uintmax_t>(bodyStart) : 0;
  if (!ascii)
  {
    if (minimumBytes > body)
    {
      error = countError(path, "the header's " + declared, minimumBytes + bodyStart, size);
      return false;
    }
    return true;
  }
  // ASCII: one element a line; count the lines that hold something.
  long double lines = 0.0L;
  while (std::getline(in, line) && lines < elements)
  {
    lines += line.find_first_not_of(" \t\r") != std::string::npos;
  }
  if (lines < elements)
  {
    error = path + ": the header's " + declared + " need " +
            std::to_string(static_cast<unsigned long long>(elements)) +
            " lines of data; the file has " +
            std::to_string(static_cast<unsigned long long>(lines));
    return false;
  }
  return true;
}

/// Legacy VTK: the POINTS count of the header against the file size (3
/// coordinates a point: at least 6 bytes in ASCII, 3 values of the type in
/// binary).
bool checkLegacyVTK(const std::string& path, std::uintmax_t size, std::string& error)
{
  std::istringstream in(head(path, 4096));
  std::string line;
  bool binary = false;
  for (int lineNo = 0; lineNo < 8 && std::getline(in, line); ++lineNo)
  {
    binary = binary || line.rfind("BINARY", 0) == 0;
    if (line.rfind("POINTS", 0) == 0)
    {
      std::istringstream words(line.substr(6));
      long long n = 0;
      std::string type;
      if (!(words >> n >> type) || n < 0)
      {
        return true; // the reader reports it
      }
      const int bytes =
        !binary ? 2 : (type == "double" ? 8 : (type.find("char") != std::string::npos ? 1 : 4));
      const long double needed = 3.0L * bytes * n;
      if (needed > size)
      {
        error = countError(path, "the header's " + std::to_string(n) + " points", needed, size);
        return false;
      }
      return true;
    }
  }
  return true;
}

/// VTP (inline data): the piece's NumberOfPoints and cell counts against the
/// file size: at least 4 bytes a point (3 one-byte values in base64) and 1
/// a cell, times 1032 when the data is compressed (zlib's best ratio).
bool checkVTP(const std::string& path, std::uintmax_t size, std::string& error)
{
  const std::string text = head(path, 1 << 16);
  const std::size_t piece = text.find("<Piece");
  if (piece == std::string::npos)
  {
    return true;
  }
  const std::size_t end = text.find('>', piece);
  const std::string tag =
    text.substr(piece, end == std::string::npos ? std::string::npos : end - piece);
  const long double ratio = text.find("compressor=") != std::string::npos ? 1032.0L : 1.0L;
  long double needed = 0.0L;
  std::string declared;
  for (const char* name :
    { "NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys" })
  {
    const std::size_t at = tag.find(std::string(name) + "=\"");
    if (at == std::string::npos)
    {
      continue;
    }
    const long double n = std::strtold(tag.c_str() + at + std::strlen(name) + 2, nullptr);
    if (n > 0.0L)
    {
      needed += (std::strcmp(name, "NumberOfPoints") == 0 ? 4.0L : 1.0L) * n;
      declared += (declared.empty() ? "" : ", ") + std::string(name) + " " +
                  std::to_string(static_cast<unsigned long long>(std::min(n, 1e19L)));
    }
  }
  if (needed > ratio * size)
  {
    error = countError(path, "the piece's " + declared, needed / ratio, size);
    return false;
  }
  return true;
}

/// Counts that the file's size cannot hold are refused before a VTK reader
/// allocates what they say.
bool checkDeclaredCounts(const std::string& path, const std::string& ext, std::string& error)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec)
  {
    return true; // the reader reports what is wrong
  }
  if (ext == "stl")
    return checkSTL(path, size, error);
  if (ext == "ply")
    return checkPLY(path, size, error);
  if (ext == "vtk")
    return checkLegacyVTK(path, size, error);
  if (ext == "vtp")
    return checkVTP(path, size, error);
  return true;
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
  if (!checkDeclaredCounts(path, ext, error))
  {
    return nullptr;
  }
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

bool vtkFeatureLinesIO::WritePolyData(
  vtkPolyData* data, const std::string& path, std::string& error)
{
  const std::string ext = Extension(path);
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
  error = "'" + path + "': unknown output format (use .vtp, .vtk, .off, .ply or .stl)";
  return false;
}
