// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFeatureLines
 * @brief   The one-shot filter: feature lines of a triangle mesh.
 *
 * Runs a whole detection method on a triangle mesh, the same pipeline as
 * `featurelines detect --method NAME` (docs/cli.md) with the same options:
 * - THRESHOLD: dihedral angle >= FeatureAngle (vtkDihedralAngleThreshold);
 * - HYSTERESIS: HighAngle / LowAngle (vtkDihedralHysteresis);
 * - SVM: the 43 edge features (vtkEdgeFeatureVector, tangent-plane angles
 *   included), then the SVM decision d(e) > Bias (vtkSVMEdgeClassifier)
 *   with ModelFileName (empty: the shipped default model);
 * - DIHEDRAL_GRAPHCUT: graph cut with the dihedral data term, ThetaTrue and
 *   the Dihedral* parameters (vtkGraphCutEdgeLabeler, the paper's "dih+G");
 * - SVM_GRAPHCUT: the SVM chain, then the graph cut with the SVM data term,
 *   Bias and the SVM* parameters ("SVM+G").
 *
 * Output (OutputMode):
 * - FEATURE_EDGES (default): the feature edges as 2-point lines with every
 *   array of the method (docs/edge-lines-schema.md);
 * - ALL_EDGES: every edge with every array;
 * - POLYLINES: the feature lines as polylines (fl::chainFeatureLines): chains
 *   of feature edges through vertices where exactly two of them meet, split
 *   at ends, junctions (three or more) and corners (turning angle above
 *   CornerAngle). Cell data: `FeatureLineId` (0, 1, ...), `FeatureLineLength`
 *   (sum of its edge lengths), `FeatureLineEdges` (number of edges) and
 *   `FeatureLineClosed` (1 for a cycle without end, corner or junction,
 *   drawn with its first point repeated at the end).
 * Points are always the input's points, unchanged; field data records the
 * method's parameters as its stages write them.
 *
 * The input is a triangle mesh, or edge lines (docs/edge-lines-schema.md);
 * the SVM methods use the EdgeFeatures array of edge lines that carry one
 * as it is instead of computing the features. This filter is the one
 * dispatcher of the methods: `featurelines detect` and `evaluate` run it.
 */
#ifndef vtkFeatureLines_h
#define vtkFeatureLines_h

#include "FeatureLinesFiltersModule.h"

#include "flFeatureLineChains.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkAlgorithm;

class FEATURELINESFILTERS_EXPORT vtkFeatureLines : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureLines* New();
  vtkTypeMacro(vtkFeatureLines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    THRESHOLD = 0,
    HYSTERESIS = 1,
    SVM = 2,
    DIHEDRAL_GRAPHCUT = 3,
    SVM_GRAPHCUT = 4
  };

  enum OutputModes
  {
    FEATURE_EDGES = 0,
    ALL_EDGES = 1,
    POLYLINES = 2
  };

  ///@{
  /// Detection method, default DefaultMethod() (the CLI's default too).
  vtkSetClampMacro(Method, int, THRESHOLD, SVM_GRAPHCUT);
  vtkGetMacro(Method, int);
  ///@}

  /// CLI name of a method ("threshold", "hysteresis", "svm",
  /// "dihedral-graphcut", "svm-graphcut"); nullptr when out of range.
  static const char* GetMethodName(int method);
  /// Method of a CLI name, or -1.
  static int GetMethodFromName(const std::string& name);
  /// The default method of this filter and of `featurelines detect`.
  static int DefaultMethod();

  ///@{
  /// What the output holds, default FEATURE_EDGES.
  vtkSetClampMacro(OutputMode, int, FEATURE_EDGES, POLYLINES);
  vtkGetMacro(OutputMode, int);
  ///@}

  ///@{
  /// THRESHOLD: feature edges have a dihedral angle >= FeatureAngle degrees.
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// HYSTERESIS: seeds at >= HighAngle, grown along >= LowAngle (degrees).
  vtkSetMacro(HighAngle, double);
  vtkGetMacro(HighAngle, double);
  vtkSetMacro(LowAngle, double);
  vtkGetMacro(LowAngle, double);
  ///@}

  ///@{
  /// SVM and SVM_GRAPHCUT: the model file, empty (default) for the shipped
  /// default model.
  vtkSetStringMacro(ModelFileName);
  vtkGetStringMacro(ModelFileName);
  ///@}

  ///@{
  /// SVM: d(e) > Bias is a feature edge. SVM_GRAPHCUT: added to every d(e)
  /// in the data term. Default 0.
  vtkSetMacro(Bias, double);
  vtkGetMacro(Bias, double);
  ///@}

  ///@{
  /// Graph-cut parameters, one set per data term, defaulting to the paper's
  /// (see vtkGraphCutEdgeLabeler): SVM mu 0.1, beta 0, lambda 15, sigma 10;
  /// dihedral mu 2, beta 1e-3, lambda 15, sigma 10, ThetaTrue in degrees.
  vtkSetMacro(SVMMu, double);
  vtkGetMacro(SVMMu, double);
  vtkSetMacro(SVMBeta, double);
  vtkGetMacro(SVMBeta, double);
  vtkSetMacro(SVMLambda, double);
  vtkGetMacro(SVMLambda, double);
  vtkSetMacro(SVMSigma, double);
  vtkGetMacro(SVMSigma, double);
  vtkSetMacro(DihedralMu, double);
  vtkGetMacro(DihedralMu, double);
  vtkSetMacro(DihedralBeta, double);
  vtkGetMacro(DihedralBeta, double);
  vtkSetMacro(DihedralLambda, double);
  vtkGetMacro(DihedralLambda, double);
  vtkSetMacro(DihedralSigma, double);
  vtkGetMacro(DihedralSigma, double);
  vtkSetMacro(ThetaTrue, double);
  vtkGetMacro(ThetaTrue, double);
  ///@}

  ///@{
  /// SVM_GRAPHCUT: creases of at least 30 degrees between planar regions at
  /// every tangent-plane scale, and isolated ones of at least 10 degrees,
  /// are feature edges whatever the energy says
  /// (vtkGraphCutEdgeLabeler::PlanarCreases; default on).
  vtkSetMacro(PlanarCreases, bool);
  vtkGetMacro(PlanarCreases, bool);
  vtkBooleanMacro(PlanarCreases, bool);
  ///@}

  ///@{
  /// SVM_GRAPHCUT: on clean parts (exactly flat edges left, no noise),
  /// creases of at least 30 degrees with consistent tangent-plane angles
  /// whose decision is within a margin of the cut are feature edges
  /// (vtkGraphCutEdgeLabeler::CleanPartCreases; default on).
  vtkSetMacro(CleanPartCreases, bool);
  vtkGetMacro(CleanPartCreases, bool);
  vtkBooleanMacro(CleanPartCreases, bool);
  ///@}

  ///@{
  /// SVM_GRAPHCUT: feature edges in groups of fewer than 3 that the SVM's
  /// decision alone does not label are normal edges
  /// (vtkGraphCutEdgeLabeler::FragmentRemoval; default on).
  vtkSetMacro(FragmentRemoval, bool);
  vtkGetMacro(FragmentRemoval, bool);
  vtkBooleanMacro(FragmentRemoval, bool);
  ///@}

  ///@{
  /// SVM, SVM_GRAPHCUT: the model's features computed exactly (tangent-plane
  /// spheres over every triangle, vtkEdgeFeatureVector::TangentPlaneSampleBudget
  /// 0) instead of with the feature set's sample budget. Default off.
  vtkSetMacro(ExactFeatures, bool);
  vtkGetMacro(ExactFeatures, bool);
  vtkBooleanMacro(ExactFeatures, bool);
  ///@}

  ///@{
  /// POLYLINES: a chain is split where it turns by more than CornerAngle
  /// degrees, [0, 180] (default fl::DefaultCornerAngleDegrees; 180 never).
  vtkSetMacro(CornerAngle, double);
  vtkGetMacro(CornerAngle, double);
  ///@}

#ifndef __VTK_WRAP__
  /// Wall and CPU seconds (process CPU time, all threads) of one stage of
  /// the last run, for benchmarks (`featurelines detect --timings`).
  struct StageTiming
  {
    std::string Name;
    double WallSeconds = 0.0;
    double CpuSeconds = 0.0;
  };
  /// The stages of the last run, in order ("edge features", "SVM", "graph
  /// cut", ...); with the edge features, also one entry per feature group
  /// ("  tangent plane", ...; wall seconds only, CPU 0).
  const std::vector<StageTiming>& GetStageTimings() const
  {
    return this->StageTimings;
  }
  /// When the last run failed in one of its stages, that stage's first error
  /// without the stage's name (this filter's error says "stage: error");
  /// empty otherwise.
  const std::string& GetStageError() const
  {
    return this->StageError;
  }
  /// Edges, and feature edges among them, of the last run, whatever the
  /// OutputMode (0 before a successful run).
  vtkIdType GetNumberOfEdges() const
  {
    return this->NumberOfEdges;
  }
  vtkIdType GetNumberOfFeatureEdges() const
  {
    return this->NumberOfFeatureEdges;
  }
#endif

  /// The text of a VTK error or warning event (its call data) without VTK's
  /// "In file, line N / class (address): " header and the trailing newlines:
  /// the message as the filter worded it.
  static std::string GetMessageText(const char* eventText);

  /// Turns edge lines with `FeatureEdge` into feature-line polylines (the
  /// POLYLINES output); false with error on bad input.
  static bool MakePolylines(
    vtkPolyData* edgeLines, double cornerAngleDegrees, vtkPolyData* output, std::string& error);

protected:
  vtkFeatureLines();
  ~vtkFeatureLines() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method;
  int OutputMode = FEATURE_EDGES;
  double FeatureAngle, HighAngle, LowAngle;
  char* ModelFileName = nullptr;
  double Bias = 0.0;
  double SVMMu, SVMBeta, SVMLambda, SVMSigma;
  double DihedralMu, DihedralBeta, DihedralLambda, DihedralSigma, ThetaTrue;
  bool PlanarCreases = true;
  bool CleanPartCreases = true;
  bool FragmentRemoval = true;
  bool ExactFeatures = false;
  double CornerAngle;
#ifndef __VTK_WRAP__
  std::vector<StageTiming> StageTimings;
  std::string StageError;
#endif
  vtkIdType NumberOfEdges = 0;
  vtkIdType NumberOfFeatureEdges = 0;

private:
  vtkFeatureLines(const vtkFeatureLines&) = delete;
  void operator=(const vtkFeatureLines&) = delete;

  /// Every edge with the method's arrays, or nullptr after vtkErrorMacro.
  vtkSmartPointer<vtkPolyData> RunMethod(vtkPolyData* mesh);
  /// Runs one stage on input; its errors become this filter's, its
  /// progress a part [from, to] of this filter's.
  vtkSmartPointer<vtkPolyData> RunStage(
    vtkAlgorithm* stage, vtkPolyData* input, const char* name, double from, double to);
};

#endif
