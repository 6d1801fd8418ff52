// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLinesIO.h"

#include "flAtomicFile.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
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
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <type_traits>
#include <vector>

#include <unistd.h>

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

std::string head(const std::string& path, std::size_t size);

/// How many bytes of data a byte of a VTP file can stand for: 1032, zlib's
/// best ratio, when its header names a compressor, else 1.
long double vtpExpansion(const std::string& header)
{
  return header.find("compressor=") != std::string::npos ? 1032.0L : 1.0L;
}

/// VTK's VTP reader with the cell offsets checked before it allocates the
/// connectivity: it allocates as many values as the last offset says, and
/// the process aborts when that allocation fails (a 700-byte file claiming
/// 1e12 values: found by FuzzMeshReaders). The offsets of the Verts, Lines,
/// Strips and Polys sections must not decrease and must end within what
/// the file can hold (a byte a value, times vtpExpansion) and what the machine's memory can hold.
class CheckedXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static CheckedXMLPolyDataReader* New();
  vtkTypeMacro(CheckedXMLPolyDataReader, vtkXMLPolyDataReader);

  /// The most connectivity values the file may declare.
  long double MostValues = 0.0L;

protected:
  int ReadArrayValues(vtkXMLDataElement* da, vtkIdType arrayIndex, vtkAbstractArray* array,
    vtkIdType startIndex, vtkIdType numValues, FieldType type) override
  {
    if (!this->Superclass::ReadArrayValues(da, arrayIndex, array, startIndex, numValues, type))
    {
      return 0;
    }
    const char* name = da->GetAttribute("Name");
    vtkXMLDataElement* section = da->GetParent();
    vtkDataArray* values = vtkDataArray::SafeDownCast(array);
    if (!name || std::strcmp(name, "offsets") != 0 || !section || !section->GetName() || !values)
    {
      return 1;
    }
    const std::string kind = section->GetName();
    if (kind != "Verts" && kind != "Lines" && kind != "Strips" && kind != "Polys")
    {
      return 1;
    }
    double previous = 0.0;
    for (vtkIdType i = arrayIndex; i < arrayIndex + numValues; ++i)
    {
      const double offset = values->GetComponent(i, 0);
      if (!(offset >= previous))
      {
        vtkErrorMacro(<< "the " << kind << " offsets decrease (value " << i << ")");
        return 0;
      }
      if (static_cast<long double>(offset) > this->MostValues)
      {
        vtkErrorMacro(<< "the " << kind << " offsets claim "
                      << std::to_string(static_cast<unsigned long long>(std::min(offset, 1e19)))
                      << " connectivity values, more than the file or the memory can hold");
        return 0;
      }
      previous = offset;
    }
    return 1;
  }
};
vtkStandardNewMacro(CheckedXMLPolyDataReader);

/// The most connectivity values a VTP file of this size can hold, and the
/// machine's memory too (8 bytes each).
long double mostConnectivityValues(const std::string& path)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const long double ratio = vtpExpansion(head(path, 1 << 16));
  long double most = ec ? 0.0L : ratio * static_cast<long double>(size);
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && pageSize > 0)
  {
    most = std::min(most, static_cast<long double>(pages) * pageSize / 8.0L);
  }
  return most;
}

template <typename Reader>
vtkSmartPointer<vtkPolyData> readWith(const std::string& path, std::string& error)
{
  vtkNew<Reader> reader;
  ErrorCollector errors(reader, true);
  if constexpr (std::is_same_v<Reader, CheckedXMLPolyDataReader>)
  {
    reader->MostValues = mostConnectivityValues(path);
  }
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
/// that VTK's reader takes for text (vtksys::SystemTools::DetectFileType,
/// as vtkSTLReader decides) is left to it.
bool checkSTL(const std::string& path, std::uintmax_t size, std::string& error)
{
  if (vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
  {
    return true;
  }
  const std::string start = head(path, 84);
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

/// PLY, walked through before VTK's reader sees it: that reader aborts the
/// process on an ASCII file that ends early, dereferences a null pointer on
/// a line with fewer values than its element has, and allocates whatever a
/// list count says. Here every element instance must be in the file: in
/// ASCII one line with all its values (a list's count, then that many), in
/// binary its bytes (a list's count, then that many items).
struct PlyProperty
{
  int size = 4;             ///< bytes of a scalar, or of a list's items
  int countSize = 0;        ///< bytes of a list's count; 0 for a scalar
  bool vertexIds = false;   ///< a face's vertex_indices: ids VTK's reader uses unchecked
  bool isSigned = true;     ///< of the list's items
  bool countSigned = false; ///< of the list's count
  std::string name;
};

struct PlyElement
{
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

int plyTypeSize(const std::string& t)
{
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
    return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
    return 2;
  if (t == "double" || t == "float64")
    return 8;
  return 4;
}

/// One line as VTK's PLY reader splits it (vtkPLY::get_words): read with
/// istream::getline into 4096 bytes, so that the reader gets nothing (and
/// then aborts on an assertion) from a line that is not ended by a newline
/// (the last line of a file without one: found by FuzzMeshReaders) or holds
/// more than 4095 bytes; words separated by spaces, tabs and carriage
/// returns, and "vertex_index" replaced by "vertex_indices", which cuts the
/// line there. false, with why, when the reader would get nothing.
bool plyAsciiLine(std::istream& in, std::vector<std::string>& words, std::string& why)
{
  std::string line;
  int c = 0;
  bool ended = false;
  while ((c = in.get()) != EOF)
  {
    if (c == '\n')
    {
      ended = true;
      break;
    }
    if (line.size() == 4095)
    {
      why = "its line is longer than 4095 bytes";
      return false;
    }
    line += static_cast<char>(c);
  }
  if (!ended)
  {
    why = line.empty() ? "the file ends before it" : "its line is not ended by a newline";
    return false;
  }
  const std::size_t nul = line.find('\0');
  if (nul != std::string::npos)
  {
    line.resize(nul); // the reader's C strings end there
  }
  const std::size_t renamed = line.find("vertex_index");
  if (renamed != std::string::npos)
  {
    line = line.substr(0, renamed) + "vertex_indices";
  }
  words.clear();
  std::string word;
  for (const char ch : line)
  {
    if (ch == ' ' || ch == '\t' || ch == '\r')
    {
      if (!word.empty())
      {
        words.push_back(word);
      }
      word.clear();
    }
    else
    {
      word += ch;
    }
  }
  if (!word.empty())
  {
    words.push_back(word);
  }
  return true;
}

bool checkPLY(const std::string& path, std::uintmax_t size, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  // The header as the reader splits it; it reads the words an element or
  // property line should have without checking that they are there.
  std::vector<std::string> words;
  const auto malformed = [&](const std::string& what)
  {
    error = path + ": malformed PLY header line '" + what + "'";
    return false;
  };
  std::string why;
  for (int lineNo = 0; lineNo < 10000 && plyAsciiLine(in, words, why); ++lineNo)
  {
    if (words.empty())
    {
      // The reader compares the first word of every header line without
      // checking that there is one: it read a stale pointer, and took it
      // for a property (found by FuzzMeshReaders: a line of NUL bytes).
      error = path + ": the PLY header has an empty line (line " + std::to_string(lineNo + 1) +
              "), which VTK's reader cannot read";
      return false;
    }
    const std::string keyword = words[0];
    std::string joined;
    for (const std::string& w : words)
    {
      joined += (joined.empty() ? "" : " ") + w;
    }
    if (keyword == "format")
    {
      if (words.size() < 3)
      {
        return malformed(joined);
      }
      format = words[1];
    }
    else if (keyword == "element")
    {
      if (words.size() < 3)
      {
        return malformed(joined);
      }
      PlyElement e;
      e.name = words[1];
      e.count = std::strtoll(words[2].c_str(), nullptr, 10);
      elements.push_back(e);
    }
    else if (keyword == "property")
    {
      if (elements.empty() || words.size() < 3 || (words[1] == "list" && words.size() < 5))
      {
        return malformed(joined);
      }
      const std::string type = words[1];
      PlyProperty p;
      // The types VTK's reader knows; any other makes it abort on an assertion.
      static const std::set<std::string> known = { "char", "uchar", "uint8", "short", "ushort",
        "int", "int32", "uint", "float", "float32", "double" };
      const auto unknown = [&](const std::string& t)
      {
        error = path + ": PLY property type '" + t + "' is not one VTK's reader reads";
        return false;
      };
      if (type == "list")
      {
        const std::string& countType = words[2];
        const std::string& itemType = words[3];
        const std::string& name = words[4];
        p.name = name;
        p.countSize = plyTypeSize(countType);
        p.size = plyTypeSize(itemType);
        p.vertexIds =
          elements.back().name == "face" && (name == "vertex_indices" || name == "vertex_index");
        p.isSigned = itemType[0] != 'u';
        if (!known.count(countType) || !known.count(itemType))
        {
          return unknown(known.count(countType) ? itemType : countType);
        }
        // The reader converts a floating-point count or id to an integer
        // where the check reads its bits or digits: refused rather than
        // guessed (no exporter writes them).
        const auto floating = [](const std::string& t) { return t[0] == 'f' || t[0] == 'd'; };
        if (floating(countType) || (p.vertexIds && floating(itemType)))
        {
          error = path + ": PLY list '" + name + "' with " +
                  (floating(countType) ? "a count" : "vertex ids") + " of type '" +
                  (floating(countType) ? countType : itemType) + "'";
          return false;
        }
        p.countSigned = countType[0] != 'u';
      }
      else
      {
        p.size = plyTypeSize(type);
        p.name = words[2];
        if (!known.count(type))
        {
          return unknown(type);
        }
      }
      elements.back().properties.push_back(p);
    }
    else if (keyword != "end_header" && keyword != "ply" && keyword != "comment" &&
             keyword != "obj_info")
    {
      return malformed(joined); // not a header line: the header's end is missing
    }
    else if (keyword == "end_header")
    {
      ended = true;
      break;
    }
  }
  if (!ended)
  {
    // The reader crashes on a header that ends with the file.
    error = path + ": the PLY header has no end_header line";
    return false;
  }
  // An element without properties: the reader frees memory it never
  // allocated for it when it closes the file. A repeated element or
  // property name: the reader looks names up and finds the first, then
  // reads the second's data with the first's layout (found by
  // FuzzMeshReaders: two face elements).
  std::set<std::string> elementNames;
  for (const PlyElement& e : elements)
  {
    if (e.properties.empty())
    {
      error = path + ": the PLY element '" + e.name + "' has no properties";
      return false;
    }
    if (!elementNames.insert(e.name).second)
    {
      error = path + ": the PLY header declares the element '" + e.name + "' twice";
      return false;
    }
    std::set<std::string> propertyNames;
    for (const PlyProperty& p : e.properties)
    {
      if (!propertyNames.insert(p.name).second)
      {
        error =
          path + ": the PLY element '" + e.name + "' declares the property '" + p.name + "' twice";
        return false;
      }
    }
  }
  // The reader reads the vertex and face elements in the file's order and
  // skips no other: one before them has its data read as theirs (a crash,
  // found by FuzzMeshReaders). Other elements may follow them.
  std::size_t lastNeeded = 0;
  for (std::size_t i = 0; i < elements.size(); ++i)
  {
    lastNeeded = elements[i].name == "vertex" || elements[i].name == "face" ? i : lastNeeded;
  }
  for (std::size_t i = 0; i < lastNeeded; ++i)
  {
    if (elements[i].name != "vertex" && elements[i].name != "face")
    {
      error = path + ": the PLY element '" + elements[i].name +
              "' comes before the vertex and face elements (VTK's reader cannot skip it)";
      return false;
    }
  }
  // The reader looks these up and crashes when one is missing: the vertex
  // element with x, y and z, the face element with its vertex_indices list.
  for (const char* needed : { "vertex", "face" })
  {
    const auto e = std::find_if(elements.begin(), elements.end(),
      [&](const PlyElement& element) { return element.name == needed; });
    if (e == elements.end())
    {
      error = path + ": the PLY header declares no '" + needed + "' element";
      return false;
    }
    const bool face = std::strcmp(needed, "face") == 0;
    for (const char* property : { "x", "y", "z", "vertex_indices" })
    {
      if ((std::strcmp(property, "vertex_indices") == 0) != face)
      {
        continue;
      }
      if (std::none_of(e->properties.begin(), e->properties.end(),
            [&](const PlyProperty& p) { return p.name == property && (p.countSize > 0) == face; }))
      {
        error = path + ": the PLY " + needed + " element has no '" + property + "' " +
                (face ? "list" : "property");
        return false;
      }
    }
  }
  const bool ascii = format == "ascii";
  const bool bigEndian = format == "binary_big_endian";
  // In ASCII the reader takes the item size of every list of the vertex and
  // face elements from the type it was asked for, and it asks only for the
  // faces' vertex_indices and texcoord: any other list has its size read
  // from memory never written (a crash under ASan, garbage otherwise; found
  // by FuzzMeshReaders). The binary reader does not.
  for (const PlyElement& e : elements)
  {
    for (const PlyProperty& p : e.properties)
    {
      const bool face = e.name == "face";
      if (ascii && p.countSize > 0 && (face || e.name == "vertex") &&
          !(face && (p.name == "vertex_indices" || p.name == "texcoord")))
      {
        error = path + ": the ASCII PLY " + e.name + " element has the list property '" + p.name +
                "', which VTK's reader cannot skip";
        return false;
      }
    }
  }
  const std::streamoff bodyStart = in.tellg();
  std::uintmax_t at = bodyStart > 0 ? static_cast<std::uintmax_t>(bodyStart) : size;
  long long vertices = 0;
  for (const PlyElement& e : elements)
  {
    vertices = e.name == "vertex" ? e.count : vertices;
  }
  const auto badId = [&](long long id) { return id < 0 || id >= vertices; };
  auto missing = [&](const PlyElement& e, long long k, const std::string& why)
  {
    error = path + ": " + e.name + " " + std::to_string(k) + " of the header's " +
            std::to_string(e.count) + ": " + why;
    return false;
  };
  for (const PlyElement& e : elements)
  {
    if (e.count < 0)
    {
      return true; // the reader reports it
    }
    // Before walking: the fewest bytes these instances take.
    long double fixed = 0.0L;
    for (const PlyProperty& p : e.properties)
    {
      fixed += ascii ? 2 : (p.countSize ? p.countSize : p.size);
    }
    if (fixed * e.count > static_cast<long double>(size))
    {
      error = countError(
        path, "the header's " + std::to_string(e.count) + " " + e.name, fixed * e.count, size);
      return false;
    }
    if (!ascii && e.properties.empty())
    {
      continue; // takes no bytes
    }
    for (long long k = 0; k < e.count; ++k)
    {
      if (ascii)
      {
        std::vector<std::string> words;
        if (!plyAsciiLine(in, words, why))
        {
          return missing(e, k + 1, why);
        }
        std::size_t w = 0;
        for (const PlyProperty& p : e.properties)
        {
          if (w >= words.size())
          {
            return missing(e, k + 1, "fewer values than its properties");
          }
          if (p.countSize)
          {
            const long long n = std::strtoll(words[w].c_str(), nullptr, 10);
            if (n < 0 || static_cast<std::size_t>(n) > words.size() - w - 1)
            {
              return missing(e, k + 1, "fewer list values than its count");
            }
            for (long long i = 1; p.vertexIds && i <= n; ++i)
            {
              if (badId(std::strtoll(words[w + i].c_str(), nullptr, 10)))
              {
                return missing(e, k + 1, "vertex id '" + words[w + i] + "' out of range");
              }
            }
            w += static_cast<std::size_t>(n);
          }
          ++w;
        }
        continue;
      }
      for (const PlyProperty& p : e.properties)
      {
        if (!p.countSize)
        {
          at += p.size;
          continue;
        }
        unsigned char raw[8] = {};
        in.seekg(static_cast<std::streamoff>(at));
        if (at + p.countSize > size || !in.read(reinterpret_cast<char*>(raw), p.countSize))
        {
          return missing(e, k + 1, "the file ends before it");
        }
        at += p.countSize;
        std::uint64_t n = 0;
        for (int i = 0; i < p.countSize; ++i)
        {
          n |= std::uint64_t(raw[bigEndian ? i : p.countSize - 1 - i])
               << (8 * (p.countSize - 1 - i));
        }
        if (p.countSigned && (n >> (8 * p.countSize - 1)) != 0)
        {
          return missing(e, k + 1, "a list with a negative count");
        }
        if (static_cast<long double>(n) * p.size > static_cast<long double>(size - at))
        {
          return missing(
            e, k + 1, "a list of " + std::to_string(n) + " items, longer than the file");
        }
        for (std::uint64_t i = 0; p.vertexIds && i < n; ++i)
        {
          in.read(reinterpret_cast<char*>(raw), p.size);
          std::uint64_t v = 0;
          for (int b = 0; b < p.size; ++b)
          {
            v |= std::uint64_t(raw[bigEndian ? b : p.size - 1 - b]) << (8 * (p.size - 1 - b));
          }
          const int bits = 8 * p.size;
          long long id = static_cast<long long>(v);
          if (p.isSigned && bits < 64 && (v >> (bits - 1)) != 0)
          {
            id -= 1LL << bits; // negative
          }
          if (badId(id))
          {
            return missing(e, k + 1, "vertex id " + std::to_string(id) + " out of range");
          }
        }
        at += n * p.size;
      }
      if (at > size)
      {
        return missing(e, k + 1, "the file ends before it");
      }
    }
  }
  return true;
}

/// Legacy VTK, walked through before VTK's reader sees it: the POINTS count
/// against the file size (3 coordinates a point: at least 6 bytes in ASCII,
/// 3 values of the type in binary), and every cell of the VERTICES, LINES,
/// POLYGONS and TRIANGLE_STRIPS sections inside its section's size: VTK's
/// reader imports them unchecked and reads past the array on a cell count
/// that overruns it.
class LegacyCursor
{
public:
  explicit LegacyCursor(std::string text)
    : Text(std::move(text))
  {
  }
  bool token(std::string& word)
  {
    while (this->At < this->Text.size() &&
           std::isspace(static_cast<unsigned char>(this->Text[this->At])))
    {
      ++this->At;
    }
    const std::size_t start = this->At;
    while (this->At < this->Text.size() &&
           !std::isspace(static_cast<unsigned char>(this->Text[this->At])))
    {
      ++this->At;
    }
    word = this->Text.substr(start, this->At - start);
    return !word.empty();
  }
  /// Moves past the end of the current line (binary data starts there).
  void nextLine()
  {
    const std::size_t nl = this->Text.find('\n', this->At);
    this->At = nl == std::string::npos ? this->Text.size() : nl + 1;
  }
  bool skip(long double bytes)
  {
    if (bytes > static_cast<long double>(this->Text.size() - this->At))
    {
      return false;
    }
    this->At += static_cast<std::size_t>(bytes);
    return true;
  }
  /// A big-endian 32-bit integer (legacy binary cells).
  bool int32(long long& value)
  {
    if (this->At + 4 > this->Text.size())
    {
      return false;
    }
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
    {
      v = (v << 8) | static_cast<unsigned char>(this->Text[this->At + i]);
    }
    this->At += 4;
    value = static_cast<std::int32_t>(v);
    return true;
  }

private:
  std::string Text;
  std::size_t At = 0;
};

/// A token of a file as it can be printed: bytes outside printable ASCII
/// as \xNN.
std::string printableToken(const std::string& token)
{
  std::string out;
  for (const char c : token)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte > 0x20 && byte < 0x7f)
    {
      out += c;
    }
    else
    {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    }
  }
  return out;
}

/// The integer a whole token spells (sign and digits, nothing else).
bool wholeInteger(const std::string& token, long long& value)
{
  if (token.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end == token.c_str() + token.size();
}

/// Bytes a value of a legacy binary array takes, for the numeric types VTK's
/// reader knows, matched as it matches them (lower case, by the type's first
/// letters, in its order; vtkIdType is written as a 32-bit int); 0 for any
/// other type.
int legacyValueBytes(std::string type)
{
  std::transform(type.begin(), type.end(), type.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::pair<const char*, int> types[] = { { "char", 1 }, { "signed_char", 1 },
    { "unsigned_char", 1 }, { "short", 2 }, { "unsigned_short", 2 }, { "vtkidtype", 4 },
    { "int", 4 }, { "unsigned_int", 4 }, { "long", 8 }, { "unsigned_long", 8 },
    { "vtktypeint64", 8 }, { "vtktypeuint64", 8 }, { "float", 4 }, { "double", 8 } };
  for (const auto& [name, bytes] : types)
  {
    if (type.compare(0, std::strlen(name), name) == 0)
    {
      return bytes;
    }
  }
  return 0;
}

bool checkLegacyVTK(const std::string& path, std::uintmax_t size, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LegacyCursor cursor(std::move(text));
  cursor.nextLine(); // version
  cursor.nextLine(); // title, which may hold anything
  // The file type, read as VTK's reader reads it: the next word, in any
  // case, by its first letters ("BINaRY" is binary: found by
  // FuzzMeshReaders).
  std::string word;
  cursor.token(word);
  std::transform(word.begin(), word.end(), word.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool binary = word.compare(0, 6, "binary") == 0;
  // VTK's reader lowercases a keyword and compares its first letters only
  // ("polygons", "POLYGONS\xff..."): sections are recognised the same way.
  auto keyword = [](const std::string& token, const char* name)
  {
    const std::size_t n = std::strlen(name);
    if (token.size() < n)
    {
      return false;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      if (std::tolower(static_cast<unsigned char>(token[i])) != name[i])
      {
        return false;
      }
    }
    return true;
  };
  auto cellSection = [&](const std::string& token) -> std::string
  {
    for (const char* name : { "vertices", "lines", "polygons", "triangle_strips" })
    {
      if (keyword(token, name))
      {
        std::string upper = name;
        std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
        return upper;
      }
    }
    return {};
  };
  while (cursor.token(word))
  {
    if (keyword(word, "points"))
    {
      std::string count, type;
      cursor.token(count);
      cursor.token(type);
      long long n = 0;
      if (!wholeInteger(count, n))
      {
        // VTK's reader would take the leading digits and the rest for the
        // type: refused rather than guessed.
        error =
          path + ": POINTS count '" + printableToken(count.substr(0, 32)) + "' is not a number";
        return false;
      }
      if (n < 0)
      {
        return true; // the reader reports it
      }
      // VTK's reader gives up on a type it does not know and reads on from
      // the keyword after it, so that binary coordinates read as sections
      // (found by FuzzMeshReaders: "POINTS 6 f" followed by the floats).
      const int valueBytes = legacyValueBytes(type);
      if (valueBytes == 0)
      {
        error = path + ": POINTS of type '" + printableToken(type.substr(0, 32)) +
                "', not a numeric type of VTK's legacy format";
        return false;
      }
      const int bytes = binary ? valueBytes : 2;
      const long double needed = 3.0L * bytes * n;
      if (needed > size)
      {
        error = countError(path, "the header's " + std::to_string(n) + " points", needed, size);
        return false;
      }
      if (!binary)
      {
        for (long long k = 0; k < 3 * n && cursor.token(word); ++k)
        {
        }
        continue;
      }
      cursor.nextLine();
      if (!cursor.skip(needed))
      {
        return true; // the reader reports the short data
      }
    }
    else if (!cellSection(word).empty())
    {
      const std::string section = cellSection(word);
      std::string first, second;
      cursor.token(first);
      cursor.token(second);
      long long cells = 0;
      long long values = 0;
      if (!wholeInteger(first, cells) || !wholeInteger(second, values))
      {
        error = path + ": " + section + " '" + printableToken(first.substr(0, 32)) + " " +
                printableToken(second.substr(0, 32)) + "': its counts are not numbers";
        return false;
      }
      if (cells < 0 || values < 0 || static_cast<long double>(values) * (binary ? 4 : 2) > size)
      {
        error = path + ": " + section + " " + first + " " + second +
                ": more values than the file can hold";
        return false;
      }
      // A 5.1 file says OFFSETS next: the reader checks that layout.
      std::string peek;
      LegacyCursor probe = cursor;
      if (probe.token(peek) && peek == "OFFSETS")
      {
        return true;
      }
      if (binary)
      {
        cursor.nextLine();
      }
      // VTK imports the section's values as cells until they run out, not
      // the declared number of cells: walk them all the same way.
      long long used = 0;
      long long c = 0;
      for (; used < values; ++c)
      {
        long long n = 0;
        bool read = false;
        if (binary)
        {
          read = cursor.int32(n);
        }
        else if (cursor.token(word))
        {
          if (c == 0 && word == "OFFSETS")
          {
            return true; // a 5.1 file: offsets and connectivity, checked by the reader
          }
          n = std::strtoll(word.c_str(), nullptr, 10);
          read = true;
        }
        // used < values here: values - used - 1 cannot overflow, used + 1 + n can.
        if (!read || n < 0 || n > values - used - 1)
        {
          error = path + ": " + section + " cell " + std::to_string(c) + " of " +
                  std::to_string(cells) + " runs past the section's " + std::to_string(values) +
                  " values";
          return false;
        }
        used += 1 + n;
        for (long long k = 0; k < n; ++k)
        {
          long long id = 0;
          if (binary ? !cursor.int32(id) : !cursor.token(word))
          {
            return true; // the data ends: the reader reports it
          }
        }
      }
      if (c != cells)
      {
        error = path + ": " + section + " declares " + std::to_string(cells) + " cells but its " +
                std::to_string(values) + " values hold " + std::to_string(c);
        return false;
      }
    }
    else if (keyword(word, "field"))
    {
      // The dataset's field data. VTK's reader crashes on one it cannot
      // read (it deletes the null field data it got back; found by
      // FuzzMeshReaders): its header and its numeric arrays are walked as
      // the reader reads them, and any other array ends the walk.
      std::string name, count;
      long long arrays = 0;
      if (!cursor.token(name) || !cursor.token(count) || !wholeInteger(count, arrays) || arrays < 0)
      {
        error = path + ": malformed FIELD section header";
        return false;
      }
      for (long long a = 0; a < arrays; ++a)
      {
        std::string arrayName, components, tuples, type;
        if (!cursor.token(arrayName))
        {
          error = path + ": FIELD section ends before its array " + std::to_string(a + 1);
          return false;
        }
        if (arrayName == "NULL_ARRAY")
        {
          continue;
        }
        long long nc = 0, nt = 0;
        if (!cursor.token(components) || !cursor.token(tuples) || !cursor.token(type) ||
            !wholeInteger(components, nc) || !wholeInteger(tuples, nt) || nc < 0 || nt < 0)
        {
          error = path + ": malformed header of FIELD array " + std::to_string(a + 1);
          return false;
        }
        const int valueBytes = legacyValueBytes(type);
        if (valueBytes == 0)
        {
          return true; // strings and other arrays: not walked further
        }
        const long double values = static_cast<long double>(nc) * nt;
        if (values * (binary ? valueBytes : 2) > size)
        {
          error = path + ": FIELD array " + std::to_string(a + 1) +
                  ": more values than the file can hold";
          return false;
        }
        if (binary)
        {
          cursor.nextLine();
          if (!cursor.skip(values * valueBytes))
          {
            error = path + ": FIELD array " + std::to_string(a + 1) + ": the file ends before it";
            return false;
          }
        }
        else
        {
          for (long long k = 0; k < nc * nt; ++k)
          {
            if (!cursor.token(word))
            {
              error = path + ": FIELD array " + std::to_string(a + 1) + ": the file ends before it";
              return false;
            }
          }
        }
      }
    }
    else if (keyword(word, "point_data") || keyword(word, "cell_data"))
    {
      return true; // attributes: not used for the mesh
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
  const long double ratio = vtpExpansion(text);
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
    data = readWith<CheckedXMLPolyDataReader>(path, error);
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
bool writeVTP(vtkPolyData* data, const std::string& path, std::string& error)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetDataModeToBinary(); // inline: appended data does not read back here
  return writeWith(writer.Get(), data, path, error);
}

bool writeLegacyVTK(vtkPolyData* data, const std::string& path, std::string& error)
{
  vtkNew<vtkPolyDataWriter> writer;
  writer->SetFileTypeToBinary();
  return writeWith(writer.Get(), data, path, error);
}

bool writePLY(vtkPolyData* data, const std::string& path, std::string& error)
{
  vtkNew<vtkPLYWriter> writer;
  return writeWith(writer.Get(), data, path, error);
}

bool writeSTL(vtkPolyData* data, const std::string& path, std::string& error)
{
  vtkNew<vtkSTLWriter> writer;
  return writeWith(writer.Get(), data, path, error);
}

/// The output formats, by extension: the one list WritePolyData checks and
/// dispatches on.
struct OutputFormat
{
  const char* extension;
  bool (*write)(vtkPolyData*, const std::string&, std::string&);
};
const OutputFormat OutputFormats[] = { { "vtp", writeVTP }, { "vtk", writeLegacyVTK },
  { "off", writeOFFPolygons }, { "ply", writePLY }, { "stl", writeSTL } };
} // namespace

bool vtkFeatureLinesIO::WritePolyData(
  vtkPolyData* data, const std::string& path, std::string& error)
{
  const std::string ext = Extension(path);
  const OutputFormat* format = nullptr;
  std::string known;
  for (const OutputFormat& f : OutputFormats)
  {
    format = ext == f.extension ? &f : format;
    known += std::string(known.empty() ? "" : ", ") + "." + f.extension;
  }
  if (format == nullptr)
  {
    const std::size_t last = known.rfind(", ");
    error = "'" + path + "': unknown output format (use " + known.substr(0, last) + " or " +
            known.substr(last + 2) + ")";
    return false;
  }
  // Never a half-written file where the previous result was.
  return fl::writeAtomically(
    path,
    [&](const std::string& temporary, std::string& message)
    { return format->write(data, temporary, message); },
    error);
}
