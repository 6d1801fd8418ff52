// SPDX-License-Identifier: BSD-3-Clause
// The ground-truth reader (fl::readGroundTruth: parsing a .edges file and
// labelling the edges of a mesh) on arbitrary bytes, against a small closed
// mesh (an octahedron: 6 vertices, 12 edges).
#include "flFuzzInput.h"
#include "flGroundTruth.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const fl::MeshEdges edges = []
  {
    fl::TriangleMesh mesh;
    mesh.points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
      { 0, 0, -1 } };
    mesh.triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
      { 3, 1, 5 }, { 0, 3, 5 } };
    return fl::buildMeshEdges(mesh);
  }();
  const std::string path = fl::fuzz::writeInput(data, size, "edges");
  std::vector<std::uint8_t> labels;
  std::string error;
  if (!fl::readGroundTruth(path, edges, labels, error))
  {
    if (error.empty())
    {
      std::abort();
    }
    return 0;
  }
  if (labels.size() != edges.size())
  {
    std::abort();
  }
  return 0;
}
