// SPDX-License-Identifier: BSD-3-Clause
// Readers for the indexed text formats that VTK does not read the way this
// project needs: OFF (no VTK reader) and OBJ (vtkOBJReader may duplicate
// vertices; here point i is always the file's vertex i).
#ifndef flMeshIO_h
#define flMeshIO_h

#include "flTriangleMesh.h"

#include <string>
#include <vector>

namespace fl
{

/// Points and polygons as read from a file, polygons in compressed rows.
struct FEATURELINESFILTERS_EXPORT PolygonSoup
{
  std::vector<Vec3> points;
  std::vector<std::int64_t> offsets{ 0 }; ///< polygon k: indices[offsets[k] .. offsets[k+1])
  std::vector<std::int64_t> indices;
};

/// Fewest bytes an OFF vertex line ("0 0 0" and a line break) and face line
/// ("3 0 1 2") take: header counts that the file's size cannot hold are
/// refused before anything is allocated.
constexpr int MinOFFVertexBytes = 6;
constexpr int MinOFFFaceBytes = 7;

/// OFF, COFF, NOFF, CNOFF (extra per-vertex and per-face values ignored).
/// Errors name the file and line: bad header, counts that do not match or
/// that the file is too small to hold, vertex ids out of range, fewer than
/// 3 ids in a face.
FEATURELINESFILTERS_EXPORT bool readOFF(
  const std::string& path, PolygonSoup& soup, std::string& error);

/// Wavefront OBJ: "v x y z" and "f a b c ..." (a may be "a/t/n", negative ids
/// count from the end); every other statement is ignored.
FEATURELINESFILTERS_EXPORT bool readOBJ(
  const std::string& path, PolygonSoup& soup, std::string& error);

/// ASCII OFF with full double precision.
FEATURELINESFILTERS_EXPORT bool writeOFF(
  const std::string& path, const TriangleMesh& mesh, std::string& error);

} // namespace fl

#endif
