// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGraphCutEdgeLabeler
 * @brief   Globally consistent feature edges by graph cut (paper section 5).
 *
 * Labels every edge by the exact minimum of the energy of equation (1) of
 * the paper (see flGraphCut.h and docs/graph-cut.md): a data term per edge
 * plus a reward for adjacent edges (sharing a vertex) with equal labels,
 * largest for aligned feature edges with similar dihedral angles.
 *
 * Data terms (DataTerm):
 * - SVM (default, the paper's "SVM+G"): from the cell array `SVMDecision`
 *   of edge lines (the output of the SVM Edge Classifier), plus Bias.
 * - Dihedral ("dih+G"): from the dihedral angle, with ThetaTrue, the angle
 *   at which both labels cost the same. Takes a triangle mesh or edge lines
 *   with `DihedralAngle`.
 *
 * Parameters: the paper uses different values for the two data terms, so
 * each term has its own set (SVMMu, SVMBeta, SVMLambda, SVMSigma, Bias and
 * DihedralMu, DihedralBeta, DihedralLambda, DihedralSigma, ThetaTrue), each
 * initialised to the paper's values: switching DataTerm switches to that
 * term's parameters, and a value set for one term never leaks into the
 * other. Out-of-range values are not clamped: the filter reports an error
 * saying which value breaks the energy (e.g. a negative mu makes it
 * non-submodular).
 *
 * Output: edge lines with `FeatureEdge` (unsigned char, the graph-cut
 * label) and `FeatureScore` (the data term's own score, so that its ROC
 * curve stays available: the SVM decision value, or the dihedral angle in
 * degrees); other input arrays are kept. Field data: `GraphCutEnergy` (the
 * energy of the labelling), `Method`, `DataTerm` and the parameters used.
 *
 * PlanarCreases (SVM term, default on; not in the paper): edges whose
 * dihedral angle is at least PlanarCreaseAngle and whose tangent-plane
 * angles (the `TangentPlaneAngle` array of the edge features) agree with it
 * within PlanarCreaseTolerance at every scale are feature edges whatever
 * the energy says: creases between planar regions, which the threshold
 * finds and a model can miss where creases crowd (docs/graph-cut.md); and
 * shallow ones, of fl::ShallowCreaseAngle (10 degrees) or more, whose
 * curvature balls (the scale-free kmin/kmax of `EdgeFeatures`) bend as that
 * crease alone would and that are isolated (fl::isolatedCrease: no edge of
 * about their angle beside them one triangle away, as the facet edges of a
 * curved surface tessellated in strips have). Field data
 * `PlanarCreaseEdges` counts them.
 *
 * CleanPartCreases (SVM term, default on; not in the paper): on a clean
 * part, one where at least fl::CleanPartFlatShare of the edges are flat
 * (dihedral angle below fl::CleanPartFlatAngle degrees) or
 * fl::CleanPartExactFlatShare exactly flat (below
 * fl::CleanPartExactFlatAngle), which noise does not leave, an edge of at
 * least PlanarCreaseAngle whose tangent-plane angles spread over at most
 * fl::CleanCreaseSpread times its dihedral angle is a feature edge when its
 * decision is within fl::DefaultCleanCreaseMargin of the cut (d + Bias >
 * -margin; fl::cleanPartCreases), or at any decision when it is isolated
 * (fl::isolatedCrease) and its tangent-plane angles are all at least
 * PlanarCreaseAngle. Field data `CleanCreaseEdges` counts
 * those labelled so that are not planar creases.
 *
 * FragmentRemoval (SVM term, default on; not in the paper): after the rules
 * above, a feature edge in a group of fewer than fl::FragmentEdges (3)
 * feature edges joined through their vertices whose decision alone does not
 * make it one (d + Bias <= 0) is a normal edge (fl::removeFragments). Field
 * data `RemovedFragmentEdges` counts them.
 */
#ifndef vtkGraphCutEdgeLabeler_h
#define vtkGraphCutEdgeLabeler_h

#include "vtkEdgeLinesAlgorithm.h"

#include "flGraphCut.h"

class FEATURELINESFILTERS_EXPORT vtkGraphCutEdgeLabeler : public vtkEdgeLinesAlgorithm
{
public:
  static vtkGraphCutEdgeLabeler* New();
  vtkTypeMacro(vtkGraphCutEdgeLabeler, vtkEdgeLinesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DataTerms
  {
    SVM_DATA_TERM = 0,
    DIHEDRAL_DATA_TERM = 1
  };

  ///@{
  /// Data term of the energy: SVM_DATA_TERM (default) or DIHEDRAL_DATA_TERM.
  vtkSetClampMacro(DataTerm, int, SVM_DATA_TERM, DIHEDRAL_DATA_TERM);
  vtkGetMacro(DataTerm, int);
  void SetDataTermToSVM() { this->SetDataTerm(SVM_DATA_TERM); }
  void SetDataTermToDihedral() { this->SetDataTerm(DIHEDRAL_DATA_TERM); }
  ///@}

  ///@{
  /// Parameters of the SVM data term (paper: mu 0.1, beta 0, lambda 15,
  /// sigma 10). Bias is added to every decision value (default 0; the paper
  /// sweeps it over [-2, 1] for its ROC curves).
  vtkSetMacro(SVMMu, double);
  vtkGetMacro(SVMMu, double);
  vtkSetMacro(SVMBeta, double);
  vtkGetMacro(SVMBeta, double);
  vtkSetMacro(SVMLambda, double);
  vtkGetMacro(SVMLambda, double);
  vtkSetMacro(SVMSigma, double);
  vtkGetMacro(SVMSigma, double);
  vtkSetMacro(Bias, double);
  vtkGetMacro(Bias, double);
  ///@}

  ///@{
  /// Parameters of the dihedral data term (paper: mu 2, beta 1e-3, lambda
  /// 15, sigma 10). ThetaTrue in degrees, [0, 180]: the dihedral angle at
  /// which both labels cost the same (default fl::DefaultThetaTrueDegrees;
  /// the paper sweeps it over [0, 180] for its ROC curves).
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
  /// Count each unordered pair of adjacent edges twice, as the paper's sum
  /// over ordered pairs does (default on; off halves the pairwise term).
  vtkSetMacro(OrderedPairs, bool);
  vtkGetMacro(OrderedPairs, bool);
  vtkBooleanMacro(OrderedPairs, bool);
  ///@}

  ///@{
  /// Fix border and non-manifold edges to label 1, feature edges by
  /// definition (default on). Off: they get their data term like other
  /// edges (dihedral angle 180 degrees; SVMDecision for the SVM term).
  vtkSetMacro(FixBorderEdges, bool);
  vtkGetMacro(FixBorderEdges, bool);
  vtkBooleanMacro(FixBorderEdges, bool);
  ///@}

  ///@{
  /// The planar-crease rule of the SVM term (see the class description):
  /// on/off (default on), the smallest dihedral angle (degrees, default
  /// fl::DefaultPlanarCreaseAngle) and the tolerance (degrees, default
  /// fl::DefaultPlanarCreaseTolerance).
  vtkSetMacro(PlanarCreases, bool);
  vtkGetMacro(PlanarCreases, bool);
  vtkBooleanMacro(PlanarCreases, bool);
  vtkSetMacro(PlanarCreaseAngle, double);
  vtkGetMacro(PlanarCreaseAngle, double);
  vtkSetMacro(PlanarCreaseTolerance, double);
  vtkGetMacro(PlanarCreaseTolerance, double);
  ///@}

  ///@{
  /// The clean-part crease rule of the SVM term (see the class
  /// description), default on.
  vtkSetMacro(CleanPartCreases, bool);
  vtkGetMacro(CleanPartCreases, bool);
  vtkBooleanMacro(CleanPartCreases, bool);
  ///@}

  ///@{
  /// The fragment removal of the SVM term (see the class description),
  /// default on.
  vtkSetMacro(FragmentRemoval, bool);
  vtkGetMacro(FragmentRemoval, bool);
  vtkBooleanMacro(FragmentRemoval, bool);
  ///@}

  /// The clean-part creases (fl::cleanPartCreases) of edge lines with a
  /// `TangentPlaneAngle` array, data what ReadInput made of them and
  /// parallelCreases fl::parallelCreaseAngles of data (no isolated ones
  /// when empty); empty when lines have no tangent-plane angles.
  static std::vector<std::uint8_t> CleanCreaseEdges(vtkPolyData* lines,
    const vtkEdgeLinesInput& data, const std::vector<double>& parallelCreases, double angle);

  /// The planar creases (fl::planarCreases) of edge lines with
  /// `DihedralAngle` (data.DihedralAngles, one per edge) and a
  /// `TangentPlaneAngle` array of one component per scale; empty when it has
  /// none. The shallow ones must be isolated: parallelCreases is
  /// fl::parallelCreaseAngles of data (none when empty).
  static std::vector<std::uint8_t> PlanarCreaseEdges(vtkPolyData* lines,
    const vtkEdgeLinesInput& data, const std::vector<double>& parallelCreases, double angle,
    double tolerance);

  /// fl::parallelCreaseAngles of what ReadInput made of edge lines.
  static std::vector<double> ParallelCreases(const vtkEdgeLinesInput& data);

  /// The parameters of the current DataTerm as the solver takes them
  /// (angles in radians).
  fl::GraphCutParameters GetGraphCutParameters() const;

  /// "svm-graphcut" or "dihedral-graphcut": the CLI method this filter runs.
  const char* GetMethodName() const;

protected:
  vtkGraphCutEdgeLabeler();
  ~vtkGraphCutEdgeLabeler() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int DataTerm = SVM_DATA_TERM;
  double SVMMu, SVMBeta, SVMLambda, SVMSigma, Bias;
  double DihedralMu, DihedralBeta, DihedralLambda, DihedralSigma, ThetaTrue;
  bool OrderedPairs = true;
  bool FixBorderEdges = true;
  bool PlanarCreases = true;
  double PlanarCreaseAngle = fl::DefaultPlanarCreaseAngle;
  double PlanarCreaseTolerance = fl::DefaultPlanarCreaseTolerance;
  bool CleanPartCreases = true;
  bool FragmentRemoval = true;

private:
  vtkGraphCutEdgeLabeler(const vtkGraphCutEdgeLabeler&) = delete;
  void operator=(const vtkGraphCutEdgeLabeler&) = delete;

  /// Reads the input into a solver input; false (with vtkErrorMacro) when an
  /// array the data term needs is missing.
  bool BuildInput(vtkPolyData* input, vtkPolyData* output, fl::GraphCutInput& graphInput);
  void WriteResults(vtkPolyData* output, const fl::GraphCutInput& graphInput,
    const fl::GraphCutParameters& p, const fl::GraphCutResult& result);
};

#endif
