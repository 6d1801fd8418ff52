// SPDX-License-Identifier: BSD-3-Clause
#include "flMeshIO.h"
#include "flTestMeshes.h"
#include "vtkDihedralAngleThreshold.h"
#include "vtkFeatureLinesIO.h"
#include "vtkOFFReader.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

using namespace fl;

namespace
{
std::string writeText(const std::string& name, const std::string& text)
{
  const std::string path = test::tempFile(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// ReadMesh on text written to a temporary file of this name.
vtkSmartPointer<vtkPolyData> readText(
  const std::string& name, const std::string& text, std::string& error)
{
  return vtkFeatureLinesIO::ReadMesh(writeText(name, text), error);
}

} // namespace

TEST(MeshIO, OFFKeepsVertexOrderAndPolygons)
{
  const std::string path =
    writeText("square.off", "OFF # a comment\n# another\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 2\n"
                            "4 0 1 2 3\n3 1 4 2 255 0 0\n");
  PolygonSoup soup;
  std::string error;
  ASSERT_TRUE(readOFF(path, soup, error)) << error;
  ASSERT_EQ(soup.points.size(), 5u);
  EXPECT_EQ(soup.points[4], Vec3(2, 2, 2));
  EXPECT_EQ(soup.offsets, (std::vector<std::int64_t>{ 0, 4, 7 }));
  EXPECT_EQ(soup.indices, (std::vector<std::int64_t>{ 0, 1, 2, 3, 1, 4, 2 }));

  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 5);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 2);
  EXPECT_EQ(vtkOFFReader::CanReadFile(path.c_str()), 1);
}

TEST(MeshIO, OFFHeaderVariants)
{
  PolygonSoup soup;
  std::string error;
  // Counts on their own line, COFF vertex colours.
  const std::string path =
    writeText("coff.off", "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n3 0 1 2\n");
  ASSERT_TRUE(readOFF(path, soup, error)) << error;
  EXPECT_EQ(soup.points[1], Vec3(1, 0, 0));
  const std::string split = writeText("split.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_TRUE(readOFF(split, soup, error)) << error;
}

TEST(MeshIO, OFFErrorsNameFileAndLine)
{
  PolygonSoup soup;
  std::string error;
  EXPECT_FALSE(readOFF(test::tempFile("nope.off"), soup, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  EXPECT_FALSE(readOFF(writeText("bad1.off", "PLY\n"), soup, error));
  EXPECT_NE(error.find("not an OFF file"), std::string::npos) << error;
  EXPECT_FALSE(readOFF(writeText("bad2.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), soup, error));
  // Two vertex lines cannot hold the header's three and a face.
  EXPECT_NE(error.find("bad2.off:2: the header's 3 vertices and 1 faces need at least 25 bytes; "
                       "the file has 22"),
    std::string::npos)
    << error;
  EXPECT_FALSE(
    readOFF(writeText("bad3.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"), soup, error));
  EXPECT_NE(error.find("bad3.off:6"), std::string::npos) << error;
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  EXPECT_FALSE(
    readOFF(writeText("bad4.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), soup, error));
  EXPECT_FALSE(
    readOFF(writeText("bad5.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"), soup, error));
  EXPECT_NE(error.find("bad coordinate"), std::string::npos) << error;
  EXPECT_FALSE(readOFF(writeText("bad6.off", ""), soup, error));
}

TEST(MeshIO, OFFCountsAreCheckedAgainstTheFileSize)
{
  // The header claims 2e9 vertices: refused from the file size, before the
  // reader allocates 48 GB (it used to end in std::bad_alloc).
  PolygonSoup soup;
  std::string error;
  EXPECT_FALSE(
    readOFF(writeText("huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n"), soup, error));
  EXPECT_NE(error.find("huge.off:2: the header's 2000000000 vertices and 2000000000 faces need at "
                       "least 26000000000 bytes; the file has 34"),
    std::string::npos)
    << error;
  EXPECT_TRUE(soup.points.empty());
  // Within the bound but one vertex short: the truncation error.
  EXPECT_FALSE(readOFF(writeText("tight.off", "OFF\n3 0 0\n0 0 0\n0 0 0\n"), soup, error));
  EXPECT_NE(error.find("tight.off: file ends after 2 of 3 vertices"), std::string::npos) << error;
  // The smallest lines still fit: "0 0 0" vertices, "3 0 1 2" faces, no
  // final line break.
  ASSERT_TRUE(
    readOFF(writeText("small.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2"), soup, error))
    << error;
  EXPECT_EQ(soup.indices.size(), 3u);
}

TEST(MeshIO, VTKFormatCountsAreCheckedAgainstTheFileSize)
{
  // Headers that claim 2e9 points or triangles in files of a few bytes: VTK's
  // readers would allocate 24-48 GB first (binary STL then aborted the
  // process); a truncated ASCII PLY made VTK's PLY reader abort on an
  // assertion. Each is now one error naming the file, before any reader runs.
  const auto expectError =
    [](const std::string& name, const std::string& text, const std::string& expected)
  {
    std::string error;
    EXPECT_EQ(readText(name, text, error), nullptr) << name;
    EXPECT_NE(error.find(test::tempFile(name) + ": " + expected), std::string::npos) << error;
  };
  std::string stl(80, ' ');
  stl += std::string("\x00\x94\x35\x77", 4) + std::string(50, '\0'); // 2e9 triangles, 1 given
  expectError(
    "huge.stl", stl, "the header's 2000000000 triangles need at least 100000000084 bytes");
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n0 0 0\n";
  expectError("huge.ply", ply, "the header's 2000000000 vertex need at least 12000000000 bytes");
  const std::string shortPly = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 1\n"
                               "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n";
  expectError("short.ply", shortPly, "vertex 3 of the header's 3: the file ends before it");
  // VTK's reader reads each line with getline into 4096 bytes and gets
  // nothing from a last line without its newline, or from a longer line:
  // it then aborted on an assertion (found by FuzzMeshReaders).
  const std::string unended = shortPly + "0 1 0\n3 0 1 2";
  expectError(
    "unended.ply", unended, "face 1 of the header's 1: its line is not ended by a newline");
  const std::string longLine = shortPly + "0 1 0" + std::string(4100, ' ') + "\n3 0 1 2\n";
  expectError(
    "long-line.ply", longLine, "vertex 3 of the header's 3: its line is longer than 4095 bytes");
  // Repeated element or property names: VTK's reader finds the first and
  // read the second's data with its layout, then faces with ids beyond the
  // points (found by FuzzMeshReaders: two face elements).
  const std::string twoFaces = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 1\n"
                               "property list uchar int vertex_indices\nelement face 1\n"
                               "property list uchar int vertex_indices\nend_header\n0 0 0\n"
                               "1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n";
  expectError("two-faces.ply", twoFaces, "the PLY header declares the element 'face' twice");
  std::string twoX = shortPly;
  twoX.replace(twoX.find("property float y"), 16, "property float x");
  expectError("two-x.ply", twoX + "0 1 0\n3 0 1 2\n",
    "the PLY element 'vertex' declares the property 'x' twice");
  // An element before the vertex and face elements: VTK's reader does not
  // skip its data and read it as theirs (found by FuzzMeshReaders). After
  // them, an element is harmless.
  const std::string extraFirst = "ply\nformat ascii 1.0\nelement extra 1\nproperty float a\n"
                                 "element vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n7\n0 0 0\n"
                                 "1 0 0\n0 1 0\n3 0 1 2\n";
  expectError("extra-first.ply", extraFirst,
    "the PLY element 'extra' comes before the vertex and face elements");
  const std::string extraLast = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 1\n"
                                "property list uchar int vertex_indices\nelement extra 1\n"
                                "property float a\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n7\n";
  std::string extraLastError;
  vtkSmartPointer<vtkPolyData> extraLastMesh =
    readText("extra-last.ply", extraLast, extraLastError);
  ASSERT_NE(extraLastMesh, nullptr) << extraLastError;
  EXPECT_EQ(extraLastMesh->GetNumberOfPolys(), 1);
  // An ASCII list the reader does not ask for, in the vertex or face
  // element: it reads its item size from memory never written (found by
  // FuzzMeshReaders: a face list 'verteface'). Texture coordinates of faces
  // are asked for, and read (two per corner).
  const std::string flags = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int flags\n"
                            "property list uchar int vertex_indices\nend_header\n0 0 0\n"
                            "1 0 0\n0 1 0\n1 7 3 0 1 2\n";
  expectError("face-flags.ply", flags,
    "the ASCII PLY face element has the list property 'flags', which VTK's reader cannot skip");
  // An empty header line (here NUL bytes, which end the reader's C
  // string): the reader reads a first word that is not there (found by
  // FuzzMeshReaders).
  std::string emptyLine = flags;
  emptyLine.replace(emptyLine.find("end_header"), 10, std::string("\0\0\0\nend_header", 14));
  expectError("empty-header-line.ply", emptyLine,
    "the PLY header has an empty line (line 10), which VTK's reader cannot read");
  std::string blankLine = flags;
  blankLine.replace(blankLine.find("element face"), 12, "  \nelement face");
  expectError("blank-header-line.ply", blankLine,
    "the PLY header has an empty line (line 7), which VTK's reader cannot read");
  std::string vertexList = flags;
  vertexList.replace(vertexList.find("property list uchar int flags\n"), 30, "");
  vertexList.replace(
    vertexList.find("property float z\n"), 17, "property float z\nproperty list uchar float w\n");
  vertexList.replace(
    vertexList.find("0 0 0\n1 0 0\n0 1 0\n1 7 "), 24, "0 0 0 0\n1 0 0 0\n0 1 0 0\n");
  expectError("vertex-list.ply", vertexList,
    "the ASCII PLY vertex element has the list property 'w', which VTK's reader cannot skip");
  std::string texcoord = flags;
  texcoord.replace(
    texcoord.find("property list uchar int flags"), 29, "property list uchar float texcoord");
  texcoord.replace(texcoord.find("1 7 3 0 1 2"), 11, "6 0 0 1 0 0 1 3 0 1 2");
  std::string texcoordError;
  vtkSmartPointer<vtkPolyData> texcoordMesh =
    readText("face-texcoord.ply", texcoord, texcoordError);
  ASSERT_NE(texcoordMesh, nullptr) << texcoordError;
  EXPECT_EQ(texcoordMesh->GetNumberOfPolys(), 1);
  // Floating-point list counts and vertex ids: the reader converts them to
  // integers, the check would read their bits: refused.
  std::string floatIds = shortPly + "0 1 0\n3 0 1 2\n";
  floatIds.replace(floatIds.find("uchar int vertex"), 16, "uchar float vertex");
  expectError(
    "float-ids.ply", floatIds, "PLY list 'vertex_indices' with vertex ids of type 'float'");
  std::string floatCount = shortPly + "0 1 0\n3 0 1 2\n";
  floatCount.replace(floatCount.find("uchar int vertex"), 16, "float int vertex");
  expectError(
    "float-count.ply", floatCount, "PLY list 'vertex_indices' with a count of type 'float'");
  // A signed binary count below zero (char 0xff: -1 to the reader, 255 to
  // a check that reads it unsigned).
  std::string negative = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                         "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                         "property list char int vertex_indices\nend_header\n";
  negative += std::string(36, '\0') + "\xff" + std::string(12, '\0');
  expectError(
    "negative-count.ply", negative, "face 1 of the header's 1: a list with a negative count");
  const std::string ended = shortPly + "0 1 0\n3 0 1 2\n";
  std::string endedError;
  EXPECT_NE(readText("ended.ply", ended, endedError), nullptr) << endedError;
  std::string binaryPly = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                          "property float x\nproperty float y\nproperty float z\nelement face 0\n"
                          "property list uchar int vertex_indices\nend_header\n";
  binaryPly += std::string(4, '\0');
  expectError("short-binary.ply", binaryPly, "vertex 1 of the header's 3: the file ends before it");
  expectError("huge.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 2000000000 float\n0 0 0\n",
    "the header's 2000000000 points need at least 12000000000 bytes");
  expectError("huge.vtp",
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><PolyData><Piece "
    "NumberOfPoints=\"2000000000\" NumberOfPolys=\"1\"></Piece></PolyData></VTKFile>\n",
    "the piece's NumberOfPoints 2000000000, NumberOfPolys 1 need at least 8000000001 bytes");
  // A line with fewer values than its element has: VTK's reader read a null
  // pointer (found by FuzzMeshReaders).
  const std::string fewValues = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n1 0\n"
                                "1 0 0\n0 1 0\n3 0 1 2\n";
  expectError(
    "few-values.ply", fewValues, "vertex 1 of the header's 3: fewer values than its properties");
  // VTK's reader renames "vertex_index" to "vertex_indices" in every line,
  // cutting the line there: this face then has 2 of its 3 ids, and the
  // reader read past its list of words (the input FuzzMeshReaders found).
  const std::string renamed = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\nelement face 1\n"
                              "property list uchar int vertex_indices\nend_header\n0 0 0\n"
                              "1 0 0\n0 1 0\n3 2 0vertex_index 4\n";
  expectError("renamed.ply", renamed, "face 1 of the header's 1: fewer list values than its count");
  std::string hugeList = "ply\nformat binary_little_endian 1.0\nelement vertex 0\n"
                         "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                         "property list int int vertex_indices\nend_header\n";
  hugeList += std::string("\xff\xff\xff\x7f", 4) + std::string(12, '\0');
  expectError("huge-list.ply", hugeList,
    "face 1 of the header's 1: a list of 2147483647 items, longer than the file");
  // Face vertex ids past the vertices: VTK's reader used them unchecked and
  // read outside its points (FuzzMeshReaders found a binary file whose
  // face 1 read id 196608 of 6 vertices).
  std::string badIds = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                       "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n";
  badIds += std::string(36, '\0') + std::string("\x03\x00\x00\x00\x00\x00\x00\x03\x00", 9) +
            std::string("\x02\x00\x00\x00", 4);
  expectError("bad-ids.ply", badIds, "face 1 of the header's 1: vertex id 196608 out of range");
  expectError("bad-ids-ascii.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 -2\n",
    "face 1 of the header's 1: vertex id '-2' out of range");
  // A property line cut by a NUL byte has no type for VTK's reader, which
  // then aborts on an assertion (found by FuzzMeshReaders); so does a type
  // it does not know.
  expectError("nul-type.ply",
    std::string("ply\nformat ascii 1.0\nelement vertex 1\nproperty ") + std::string(3, '\0') +
      "float x\nend_header\n0\n",
    "malformed PLY header line 'property'");
  // An element line without its count: the reader read a word past the
  // line's and crashed looking the elements up (found by FuzzMeshReaders).
  expectError("no-count.ply",
    "ply\nformat ascii 1.0\nelement vertex\nproperty float x\nend_header\n0\n",
    "malformed PLY header line 'element vertex'");
  // A header without end_header: the reader crashed (found by FuzzMeshReaders).
  expectError("no-end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
    "the PLY header has no end_header line");
  // No face element (here renamed away: the reader turns "vertex_index" into
  // "vertex_indices" and cuts the line): the reader crashed looking it up
  // (found by FuzzMeshReaders).
  expectError("no-face.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
    "property float z\nproperty float vertex_indexce 8\nend_header\n0 0 0\n",
    "the PLY header declares no 'face' element");
  // A face element without vertex_indices: the reader read its faces from
  // an uninitialised pointer (found by FuzzMeshReaders).
  expectError("no-indices.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indic\xe5s\nend_header\n"
    "0 0 0\n1 0\n",
    "the PLY face element has no 'vertex_indices' list");
  // An element without properties: the reader freed an invalid pointer
  // (found by FuzzMeshReaders).
  expectError("no-properties.ply",
    "ply\nformat ascii 1.0\nelement extra 1\nelement vertex 1\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n\n0 0 0\n",
    "the PLY element 'extra' has no properties");
  expectError("unknown-type.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float16 x\nend_header\n0\n",
    "PLY property type 'float16' is not one VTK's reader reads");
  // A binary legacy file whose polygon cell count overruns its section (here
  // "Data" read as a count): VTK's reader imported it unchecked and read
  // past the array (found by FuzzMeshReaders).
  std::string overrun = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n";
  overrun += std::string(36, '\0') + "\nPOLYGONS 1 4\nData" + std::string(12, '\0') + "\n";
  expectError("overrun.vtk", overrun, "POLYGONS cell 0 of 1 runs past the section's 4 values");
  expectError("overrun-ascii.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
    "POLYGONS 2 8\n3 0 1 2\n4 0 1 2 0\n",
    "POLYGONS cell 1 of 2 runs past the section's 8 values");
  // A section whose values outnumber its declared cells ("POLYGONS 1 8":
  // one triangle, then four values of text): VTK imports values, not the
  // declared cells, and read past the array on the next count (found by
  // FuzzMeshReaders in a CI smoke run).
  std::string extra = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n";
  extra += std::string(36, '\0') + "\nPOLYGONS 1 8\n";
  extra += std::string("\0\0\0\x03\0\0\0\0\0\0\0\x01\0\0\0\x02", 16) + "0.-1.0 0.0 0.0\n";
  expectError("extra-values.vtk", extra, "POLYGONS cell 1 of 1 runs past the section's 8 values");
  std::string counted = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n";
  counted += "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 8\n3 0 1 2\n3 0 2 1\n";
  expectError("more-cells.vtk", counted, "POLYGONS declares 1 cells but its 8 values hold 2");
  // VTK reads keywords in any case and by their first letters: so does the
  // check (found by FuzzMeshReaders: "POLYGONS" followed by 0xff bytes).
  std::string lower = counted;
  lower.replace(lower.find("POLYGONS"), 8, "polygons\xff\xff");
  expectError("lower-case.vtk", lower, "POLYGONS declares 1 cells but its 8 values hold 2");
  // A points type VTK does not know: its reader gave up on the points and
  // read on from the type, so that a binary file's coordinates were read as
  // the next sections and an overrunning POLYGONS section crashed it (found
  // by FuzzMeshReaders: "POINTS 6 f" followed by the floats). Refused.
  std::string untyped = "# vtk DataFile Version 3.0\nfuzz\nBINARY\nDATASET POLYDATA\nPOINTS 6 f";
  untyped += std::string("?\x80\0\0", 4) + std::string(40, '\0');
  untyped += "\nPOLYGONS 8 32\n" + std::string("\0\0\0\x03\0\0\0\0\x04\0\0\0", 12) + "\n";
  expectError("unknown-points-type.vtk", untyped, "POINTS of type 'f?\\x80\\x00\\x00");
  // The file type in any case: "BINaRY" is binary to VTK's reader, and the
  // check read the file as text (found by FuzzMeshReaders).
  std::string mixedCase = overrun;
  mixedCase.replace(mixedCase.find("BINARY"), 6, "BINaRY");
  expectError(
    "mixed-case-binary.vtk", mixedCase, "POLYGONS cell 0 of 1 runs past the section's 4 values");
  // Counts that are not whole numbers ("6abc": VTK's reader takes 6 and
  // reads "abc" as the type) are refused rather than guessed.
  expectError("glued-count.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3float float\n0 0 0 1 0 0 0 1 "
    "0\n",
    "POINTS count '3float' is not a number");
  expectError("glued-cells.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
    "POLYGONS 1 4x\n3 0 1 2\n",
    "POLYGONS '1 4x': its counts are not numbers");
  // A dataset FIELD section VTK's reader cannot read: it then deleted the
  // null field data it got back (found by FuzzMeshReaders). Well-formed
  // field data is read.
  std::string badField =
    "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n";
  badField += std::string(36, '\0') + "\nFIELD 8 32\n" + std::string(8, '\0') + "\n";
  expectError("bad-field.vtk", badField, "malformed header of FIELD array 1");
  const std::string goodField =
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nFIELD FieldData 1\nT 1 1 double\n"
    "0.5\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n";
  std::string goodFieldError;
  EXPECT_NE(readText("good-field.vtk", goodField, goodFieldError), nullptr) << goodFieldError;
  expectError("string-points-type.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 string\na b c\n",
    "POINTS of type 'string', not a numeric type");
  // A binary PLY that ends inside its data: the reader's warnings are an error.
  std::string truncated = "ply\nformat binary_little_endian 1.0\nelement vertex 1\n"
                          "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n";
  truncated += std::string(12, '\0') + std::string("\x03", 1);
  std::string error;
  EXPECT_EQ(readText("truncated.ply", truncated, error), nullptr);
  EXPECT_NE(error.find(test::tempFile("truncated.ply") + ": "), std::string::npos) << error;
}

TEST(MeshIO, OBJKeepsVertexOrder)
{
  const std::string path =
    writeText("quad.obj", "# obj\nv 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\nv 1 1 0\nv 0 1 0\n"
                          "f 1/1/1 2/1/1 3/1/1\nf -4 -2 -1\ng group\n");
  PolygonSoup soup;
  std::string error;
  ASSERT_TRUE(readOBJ(path, soup, error)) << error;
  EXPECT_EQ(soup.points.size(), 4u);
  EXPECT_EQ(soup.indices, (std::vector<std::int64_t>{ 0, 1, 2, 0, 2, 3 }));
  EXPECT_FALSE(readOBJ(writeText("bad.obj", "v 0 0 0\nf 1 2 3\n"), soup, error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
}

TEST(MeshIO, VtpIsInlineAndRoundTripsOnALargeMesh)
{
  // More than 20k edges, with every array the threshold writes.
  auto mesh = test::toPolyData(test::box(34));
  vtkNew<vtkDihedralAngleThreshold> threshold;
  threshold->SetInputData(mesh);
  threshold->Update();
  vtkPolyData* edges = threshold->GetOutput();
  ASSERT_GT(edges->GetNumberOfLines(), 20000);
  const std::string path = test::tempFile("roundtrip.vtp");
  std::string error;
  ASSERT_TRUE(vtkFeatureLinesIO::WritePolyData(edges, path, error)) << error;
  const std::string text = test::fileText(path);
  EXPECT_EQ(text.find("AppendedData"), std::string::npos);
  EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);

  auto back = vtkFeatureLinesIO::ReadMesh(path, error);
  ASSERT_TRUE(back) << error;
  ASSERT_EQ(back->GetNumberOfLines(), edges->GetNumberOfLines());
  ASSERT_EQ(back->GetNumberOfPoints(), edges->GetNumberOfPoints());
  for (const char* name : { "FeatureEdge", "DihedralAngle", "EdgeType", "FeatureScore" })
  {
    vtkDataArray* a = edges->GetCellData()->GetArray(name);
    vtkDataArray* b = back->GetCellData()->GetArray(name);
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->GetDataType(), b->GetDataType()) << name;
    for (vtkIdType c = 0; c < a->GetNumberOfTuples(); c += 97)
    {
      ASSERT_EQ(a->GetComponent(c, 0), b->GetComponent(c, 0)) << name;
    }
  }
}

TEST(MeshIO, VtpCellOffsetsAreCheckedBeforeTheConnectivityIsAllocated)
{
  // VTK's reader allocates as many connectivity values as the last offset
  // says and the process aborted when that failed (a 700-byte file claiming
  // 1e12 values; found by FuzzMeshReaders as a 3 GB allocation).
  const auto vtp = [](const std::string& offsets)
  {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n<PolyData>\n<Piece "
           "NumberOfPoints=\"4\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
           "NumberOfPolys=\"2\">\n<Points>\n<DataArray type=\"Float32\" Name=\"Points\" "
           "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray>\n"
           "</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
           "format=\"ascii\">0 1 2 0 1 3</DataArray>\n<DataArray type=\"Int64\" "
           "Name=\"offsets\" format=\"ascii\">" +
           offsets + "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  };
  std::string error;
  EXPECT_EQ(readText("huge-offsets.vtp", vtp("3 1000000000000"), error), nullptr);
  EXPECT_NE(error.find("the Polys offsets claim 1000000000000 connectivity values, more than "
                       "the file or the memory can hold"),
    std::string::npos)
    << error;
  EXPECT_EQ(readText("decreasing-offsets.vtp", vtp("6 3"), error), nullptr);
  EXPECT_NE(error.find("the Polys offsets decrease"), std::string::npos) << error;
  vtkSmartPointer<vtkPolyData> good = readText("good-offsets.vtp", vtp("3 6"), error);
  ASSERT_NE(good, nullptr) << error;
  EXPECT_EQ(good->GetNumberOfPolys(), 2);
  // VTK's own default layout (appended, zlib-compressed) still reads.
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(test::toPolyData(test::box(6)));
  writer->SetCompressorTypeToZLib();
  writer->SetDataModeToAppended();
  const std::string appended = test::tempFile("appended-zlib.vtp");
  writer->SetFileName(appended.c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkSmartPointer<vtkPolyData> back = vtkFeatureLinesIO::ReadMesh(appended, error);
  ASSERT_NE(back, nullptr) << error;
  EXPECT_EQ(back->GetNumberOfPolys(), test::toPolyData(test::box(6))->GetNumberOfPolys());
}

TEST(MeshIO, ReadMeshByExtensionAndWriteOFF)
{
  TriangleMesh box = test::box(2);
  auto poly = test::toPolyData(box);
  std::string error;
  for (const char* ext : { "vtp", "vtk", "off", "ply", "stl" })
  {
    const std::string path = test::tempFile(std::string("box.") + ext);
    ASSERT_TRUE(vtkFeatureLinesIO::WritePolyData(poly, path, error)) << ext << ": " << error;
    auto back = vtkFeatureLinesIO::ReadMesh(path, error);
    ASSERT_TRUE(back) << ext << ": " << error;
    EXPECT_EQ(back->GetNumberOfPolys(), poly->GetNumberOfPolys()) << ext;
    if (std::string(ext) != "stl") // STL stores corners, not indexed vertices
    {
      ASSERT_EQ(back->GetNumberOfPoints(), poly->GetNumberOfPoints()) << ext;
      double p[3];
      back->GetPoint(7, p);
      EXPECT_NEAR(p[0], box.points[7].x(), 1e-6) << ext;
    }
  }
  EXPECT_FALSE(vtkFeatureLinesIO::ReadMesh(test::tempFile("box.xyz"), error));
  EXPECT_FALSE(vtkFeatureLinesIO::WritePolyData(poly, test::tempFile("box.xyz"), error));
  EXPECT_NE(error.find("unknown output format"), std::string::npos);
}
