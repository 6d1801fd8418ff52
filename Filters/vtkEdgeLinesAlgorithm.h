// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEdgeLinesAlgorithm
 * @brief   Base class of the FeatureLines filters that write edge lines.
 *
 * Every FeatureLines filter writes the edge-lines schema
 * (docs/edge-lines-schema.md): the input's points, unchanged in number and
 * order, one 2-point line cell per mesh edge in fl::MeshEdges order, and cell
 * arrays `EdgeType` and `DihedralAngle` plus whatever the stage adds.
 *
 * The input is either a surface mesh (polygons and strips, triangulated;
 * vertices and lines ignored) or, for stages that only need per-edge arrays,
 * the edge lines written by an earlier FeatureLines filter.
 */
#ifndef vtkEdgeLinesAlgorithm_h
#define vtkEdgeLinesAlgorithm_h

#include "FeatureLinesFiltersModule.h"
#include "flMeshEdges.h"
#include "flTangentPlaneAngle.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

/// What a filter gets from its input: the mesh (when it had triangles), its
/// edges and their dihedral angles.
struct FEATURELINESFILTERS_EXPORT vtkEdgeLinesInput
{
  bool HasMesh = false; ///< false when the input was edge lines
  fl::TriangleMesh Mesh;
  fl::TriangleGeometry Geometry;
  fl::MeshEdges Edges;
  std::vector<double> DihedralAngles; ///< degrees
  /// Where Mesh.points are (fl::CoordinateFrame): the points of both a mesh
  /// and edge lines are in the input's own frame; lengths written back to
  /// the user go through Frame.toInputLength.
  fl::CoordinateFrame Frame;
};

class FEATURELINESFILTERS_EXPORT vtkEdgeLinesAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkEdgeLinesAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Triangulates the polygons and strips of input into a cleaned mesh
  /// (fl::prepareMesh). With frame, the points are moved into the input's
  /// own frame (fl::CoordinateFrame, returned there), as every filter
  /// computes; without, they keep the input's coordinates. On failure returns
  /// false and sets error; warning gets a summary of what cleaning did (empty
  /// if nothing).
  static bool ConvertToTriangleMesh(vtkPolyData* input, fl::TriangleMesh& mesh, std::string& error,
    std::string& warning, fl::CoordinateFrame* frame = nullptr);

  /// The points of polyData moved into their own frame (fl::moveToFrame of
  /// the finite points' bounding box), for computations on edge lines.
  static std::vector<fl::Vec3> ReadPointsInOwnFrame(
    vtkPolyData* polyData, fl::CoordinateFrame* frame = nullptr);

  /// Reads the whole input: mesh, edges, geometry and dihedral angles, or
  /// edge lines when the input has no polygon and requireMesh is false.
  static bool ReadInput(vtkPolyData* input, bool requireMesh, vtkEdgeLinesInput& data,
    std::string& error, std::string& warning);

  /// True when polyData looks like FeatureLines edge lines: line cells only,
  /// with `EdgeType` and `DihedralAngle` cell arrays.
  static bool IsEdgeLines(vtkPolyData* polyData);

  /// Writes the edge-lines skeleton into output: input's points, one line
  /// per edge, `EdgeType` and `DihedralAngle`.
  static void WriteEdgeLines(
    vtkPolyData* input, const vtkEdgeLinesInput& data, vtkPolyData* output);

  /// Keeps only the line cells whose `FeatureEdge` is 1 (points unchanged).
  static vtkSmartPointer<vtkPolyData> ExtractFeatureEdges(vtkPolyData* edgeLines);

  /// Records a parameter in the output's field data (one-tuple array).
  static void AddParameter(vtkPolyData* output, const char* name, double value);
  static void AddParameter(vtkPolyData* output, const char* name, const std::string& value);
  /// Records a list parameter in the output's field data (one value a tuple).
  static void AddParameter(
    vtkPolyData* output, const char* name, const std::vector<double>& values);

  /// Adds (or replaces) a cell array of one value per edge.
  static void AddEdgeArray(
    vtkPolyData* output, const char* name, const std::vector<double>& values);
  static void AddEdgeArray(
    vtkPolyData* output, const char* name, const std::vector<std::uint8_t>& values);

  /// Reads a one-component cell array of edge lines as doubles; false when
  /// it is missing or its size is not the number of edges.
  static bool GetEdgeArray(vtkPolyData* edgeLines, const char* name, std::vector<double>& values);

  /// Every value of array as doubles, tuple by tuple (tuples x components),
  /// read through its own value type rather than one virtual call each.
  static void ReadValues(vtkDataArray* array, std::vector<double>& values);

  /// The values of array in the same order without a copy where it can: a
  /// pointer into a vtkDoubleArray, else into copy, filled by ReadValues.
  static const double* ViewValues(vtkDataArray* array, std::vector<double>& copy);

protected:
  vtkEdgeLinesAlgorithm();
  ~vtkEdgeLinesAlgorithm() override;

  /// ReadInput + WriteEdgeLines with errors reported by vtkErrorMacro and
  /// cleaning by vtkWarningMacro. Returns false on error (the output is then
  /// left empty).
  bool PrepareOutput(
    vtkPolyData* input, vtkPolyData* output, bool requireMesh, vtkEdgeLinesInput& data);

  /// The length the scales of the tangent-plane angle (and the curvature
  /// balls) refer to; warns when it is 0 (a flat mesh has no smallest side),
  /// since every radius then falls back to its minimum.
  double ScaleReferenceLength(const vtkEdgeLinesInput& data, fl::ScaleReference reference);

  /// Runs compute; a std::exception it throws is reported with
  /// vtkErrorMacro and empties output. False then.
  bool RunReportingErrors(vtkPolyData* output, const std::function<void()>& compute);

  /// Fetches input and output of a one-port RequestData.
  static void GetPolyData(vtkInformationVector** inputVector, vtkInformationVector* outputVector,
    vtkPolyData*& input, vtkPolyData*& output);

private:
  vtkEdgeLinesAlgorithm(const vtkEdgeLinesAlgorithm&) = delete;
  void operator=(const vtkEdgeLinesAlgorithm&) = delete;
};

#endif
