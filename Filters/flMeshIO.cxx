// SPDX-License-Identifier: BSD-3-Clause
#include "flMeshIO.h"

#include "flAtomicFile.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fl
{

namespace
{
/// Reads the next line that holds something other than a comment.
bool nextDataLine(std::istream& in, std::string& line, std::size_t& lineNo)
{
  while (std::getline(in, line))
  {
    ++lineNo;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

std::string where(const std::string& path, std::size_t lineNo)
{
  return path + ":" + std::to_string(lineNo) + ": ";
}

/// Size of an open file in bytes (the stream is left at its start).
std::uintmax_t streamSize(std::istream& in)
{
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  return size > 0 ? static_cast<std::uintmax_t>(size) : 0;
}

bool checkIndex(std::int64_t id, std::size_t nPoints, const std::string& at, std::string& error)
{
  if (id < 0 || static_cast<std::size_t>(id) >= nPoints)
  {
    error = at + "vertex id " + std::to_string(id) + " out of range (the file has " +
            std::to_string(nPoints) + " vertices)";
    return false;
  }
  return true;
}
} // namespace

bool readOFF(const std::string& path, PolygonSoup& soup, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open '" + path + "'";
    return false;
  }
  soup = PolygonSoup();
  const std::uintmax_t fileSize = streamSize(in);
  std::string line;
  std::size_t lineNo = 0;
  if (!nextDataLine(in, line, lineNo))
  {
    error = path + ": empty file";
    return false;
  }
  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  const std::size_t off = keyword.rfind("OFF");
  if (off == std::string::npos || off + 3 != keyword.size())
  {
    error = where(path, lineNo) + "not an OFF file (first word '" + keyword + "')";
    return false;
  }
  long long nv = -1, nf = -1;
  if (!(header >> nv))
  {
    if (!nextDataLine(in, line, lineNo))
    {
      error = path + ": missing vertex and face counts";
      return false;
    }
    header.clear();
    header.str(line);
    header >> nv;
  }
  if (!(header >> nf) || nv < 0 || nf < 0)
  {
    error = where(path, lineNo) + "bad vertex and face counts";
    return false;
  }
  // Before allocating anything: every vertex takes at least MinVertexBytes
  // of the file ("0 0 0" and a line break) and every face MinFaceBytes
  // ("3 0 1 2"), so counts the file cannot hold are refused here, not
  // answered with a huge allocation.
  const long double needed = static_cast<long double>(nv) * MinOFFVertexBytes +
                             static_cast<long double>(nf) * MinOFFFaceBytes;
  if (needed > static_cast<long double>(fileSize))
  {
    error = where(path, lineNo) + "the header's " + std::to_string(nv) + " vertices and " +
            std::to_string(nf) + " faces need at least " +
            std::to_string(static_cast<unsigned long long>(std::min(needed, 1e19L))) +
            " bytes; the file has " + std::to_string(fileSize);
    return false;
  }
  soup.points.resize(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i)
  {
    if (!nextDataLine(in, line, lineNo))
    {
      error =
        path + ": file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices";
      return false;
    }
    std::istringstream fields(line);
    Vec3& p = soup.points[i];
    if (!(fields >> p.x() >> p.y() >> p.z()))
    {
      // istream refuses "nan" and "inf": read them with strtod instead.
      std::istringstream again(line);
      std::string token[3];
      if (!(again >> token[0] >> token[1] >> token[2]))
      {
        error = where(path, lineNo) + "expected three coordinates";
        return false;
      }
      for (int c = 0; c < 3; ++c)
      {
        char* end = nullptr;
        p[c] = std::strtod(token[c].c_str(), &end);
        if (end == token[c].c_str() || *end != '\0')
        {
          error = where(path, lineNo) + "bad coordinate '" + token[c] + "'";
          return false;
        }
      }
    }
  }
  for (long long f = 0; f < nf; ++f)
  {
    if (!nextDataLine(in, line, lineNo))
    {
      error =
        path + ": file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces";
      return false;
    }
    std::istringstream fields(line);
    long long n = 0;
    if (!(fields >> n) || n < 3)
    {
      error = where(path, lineNo) + "a face needs a vertex count of at least 3";
      return false;
    }
    for (long long k = 0; k < n; ++k)
    {
      std::int64_t id = -1;
      if (!(fields >> id))
      {
        error = where(path, lineNo) + "face has fewer vertex ids than its count";
        return false;
      }
      if (!checkIndex(id, soup.points.size(), where(path, lineNo), error))
      {
        return false;
      }
      soup.indices.push_back(id);
    }
    soup.offsets.push_back(static_cast<std::int64_t>(soup.indices.size()));
  }
  return true;
}

bool readOBJ(const std::string& path, PolygonSoup& soup, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open '" + path + "'";
    return false;
  }
  soup = PolygonSoup();
  std::vector<std::pair<std::int64_t, std::size_t>> pending; // raw id, line
  std::string line;
  std::size_t lineNo = 0;
  while (nextDataLine(in, line, lineNo))
  {
    std::istringstream fields(line);
    std::string keyword;
    fields >> keyword;
    if (keyword == "v")
    {
      Vec3 p;
      if (!(fields >> p.x() >> p.y() >> p.z()))
      {
        error = where(path, lineNo) + "expected three coordinates after 'v'";
        return false;
      }
      soup.points.push_back(p);
    }
    else if (keyword == "f")
    {
      std::string token;
      std::size_t count = 0;
      while (fields >> token)
      {
        char* end = nullptr;
        const long long id = std::strtoll(token.c_str(), &end, 10);
        if (end == token.c_str() || id == 0)
        {
          error = where(path, lineNo) + "bad vertex reference '" + token + "'";
          return false;
        }
        // Negative ids refer to the vertices read so far.
        const std::int64_t zeroBased =
          id > 0 ? id - 1 : static_cast<std::int64_t>(soup.points.size()) + id;
        soup.indices.push_back(zeroBased);
        pending.emplace_back(zeroBased, lineNo);
        ++count;
      }
      if (count < 3)
      {
        error = where(path, lineNo) + "a face needs at least 3 vertices";
        return false;
      }
      soup.offsets.push_back(static_cast<std::int64_t>(soup.indices.size()));
    }
  }
  // Faces may come before the vertices they use: check ids at the end.
  for (const auto& [id, at] : pending)
  {
    if (!checkIndex(id, soup.points.size(), where(path, at), error))
    {
      return false;
    }
  }
  return true;
}

namespace
{
bool writeOFFNow(const std::string& path, const TriangleMesh& mesh, std::string& error)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  std::fprintf(f, "OFF\n%zu %zu 0\n", mesh.points.size(), mesh.triangles.size());
  for (const Vec3& p : mesh.points)
  {
    std::fprintf(f, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  }
  for (const Triangle& t : mesh.triangles)
  {
    std::fprintf(f, "3 %d %d %d\n", t[0], t[1], t[2]);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
  {
    error = "error while writing '" + path + "'";
    return false;
  }
  return true;
}
} // namespace

bool writeOFF(const std::string& path, const TriangleMesh& mesh, std::string& error)
{
  return writeAtomically(
    path,
    [&](const std::string& temporary, std::string& message)
    { return writeOFFNow(temporary, mesh, message); },
    error);
}

} // namespace fl
