// SPDX-License-Identifier: BSD-3-Clause
// Test helpers that check as they go (GoogleTest assertions): prepared
// meshes for the fl algorithms and small VTK pipelines. Only for the test
// executable; the benchmarks use flTestMeshes.h alone.
#ifndef flTestPipelines_h
#define flTestPipelines_h

#include "flEdgeFeatures.h"
#include "flMeshEdges.h"
#include "flTestMeshes.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkTable;

namespace fl::test
{

/// A mesh cleaned by prepareMesh (a test failure when it reports an
/// error), with its edges and triangle geometry: what the fl algorithms
/// take. With asFilters, prepared as the filters prepare every mesh (to
/// compare with a filter's output): moved into its own frame (frame) and
/// oriented by orientOutward; without, in the coordinates it was given.
struct PreparedMesh
{
  TriangleMesh mesh;
  MeshEdges edges;
  TriangleGeometry geometry;
  CoordinateFrame frame;

  explicit PreparedMesh(TriangleMesh m, bool asFilters = false);

  /// computeEdgeFeatures on this mesh, its curvatures per unit length of
  /// the mesh as given (EdgeFeatureParameters::frameScale), as the filter.
  EdgeFeatures features(EdgeFeatureParameters parameters = {}) const;
};

/// A mesh of Data/ (any format the filters read) as the filters see it
/// before cleaning (a test failure when it cannot be read).
TriangleMesh dataMesh(const std::string& name);

/// dataMesh with withNoise's Gaussian vertex noise of sigmaPercent (the
/// mesh as read when 0).
TriangleMesh dataMeshWithNoise(const std::string& name, double sigmaPercent);

/// The edge lines of mesh (Dihedral Angle Threshold's output) with an
/// SVMDecision array made from the dihedral angle, d = (angle - offset) /
/// scale (degrees): the SVM data term without a trained model.
vtkSmartPointer<vtkPolyData> dihedralDecisionLines(vtkPolyData* mesh, double offset, double scale);

/// Output of Graph Cut ROC (vtkGraphCutSweepROC) on labelled edge lines,
/// copied with its field data; expects no error.
vtkSmartPointer<vtkTable> sweepROC(vtkPolyData* labelled, int values, bool extended = false);

/// A table column as numbers (empty, with a test failure, when missing) and
/// the first value of a field-data array (NaN when missing).
std::vector<double> tableColumn(vtkTable* table, const char* name);
double tableField(vtkTable* table, const char* name);

/// A model trained by `featurelines train` on Data/roof_box with a one-point
/// grid (a fraction of a second), the degrees feature set and the given
/// feature options; its file belongs to the running test (CTest runs the
/// tests in parallel processes).
std::string trainedModel(const std::string& name, const std::string& options);

/// trainedModel with the set's own options, and with cosines and no mesh
/// context (the paper's encoding); trained once per test process.
const std::string& degreesModel();
const std::string& cosineModel();

/// The value printed after a label at the start of a line of CLI output
/// (NaN when no line starts with it), and the number right after the first
/// occurrence of text (NaN when there is none).
double printedValue(const std::string& output, const std::string& label);
double numberAfter(const std::string& output, const std::string& text);

/// Lines of text (its newlines).
std::size_t lineCount(const std::string& text);

/// What an update aborted by updateAborting reported.
struct AbortedUpdate
{
  double at = 0.0;      ///< abort at the first progress report >= at
  bool aborted = false; ///< it was reached
  /// Largest progress reported below 1, and the reports below 1 after the
  /// abort (the pipeline reports 1 once the algorithm returns, aborted or
  /// not).
  double largest = 0.0;
  int reportsAfter = 0;
  bool finished = false; ///< 1 was reported
  std::string error;     ///< first error the algorithm reported
};

/// Updates algorithm and aborts it (SetAbortExecute(1), as ParaView's abort
/// does) at its first progress report >= at; clears the flag afterwards.
AbortedUpdate updateAborting(vtkAlgorithm* algorithm, double at);

} // namespace fl::test

#endif
