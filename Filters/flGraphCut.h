// SPDX-License-Identifier: BSD-3-Clause
// Globally consistent edge labelling (paper section 5): the exact minimum of
// the energy of equation (1) by an s-t minimum cut (Kolmogorov and Zabih
// 2004), solved with Boost.Graph's Boykov-Kolmogorov max-flow.
//
//   E(w) = sum_e Ed(w_e) - mu * c * sum_{unordered pairs {e, e'}} Eh(w_e, w_e')
//
// The pairs are the unordered pairs of distinct edges that share a vertex
// (fl::computeEdgeAdjacency). The paper sums over "the set of ordered pairs
// of adjacent edges", which visits every unordered pair twice: c = 2 with
// GraphCutParameters::orderedPairs (the default, so that the paper's mu
// means what it meant there), c = 1 without. Every choice is explained in
// docs/graph-cut.md.
//
// Data terms, with label 1 = feature edge:
//   SVM (eq. 2):      Ed(1) = exp(-d), Ed(0) = exp(d), d = SVMDecision + bias
//   dihedral (eq. 5): Ed(1) = (2 theta_true - |theta|)^2, Ed(0) = theta^2
// Pairwise term (eq. 3, 4): Eh(0,1) = Eh(1,0) = 0, Eh(0,0) = beta,
//   Eh(1,1) = alpha = exp(-lambda (|cos theta - cos theta'| / sigma + 1 - cos T))
// with theta the unsigned dihedral angles (radians) of the two edges and T
// the turning angle at their shared vertex.
#ifndef flGraphCut_h
#define flGraphCut_h

#include "flMath.h"
#include "flMeshEdges.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fl
{

enum class GraphCutDataTerm : std::uint8_t
{
  SVM = 0,     ///< equation 2, from the SVM decision value d(e)
  Dihedral = 1 ///< equation 5, from the dihedral angle
};

/// "svm" or "dihedral".
FEATURELINESFILTERS_EXPORT const char* dataTermName(GraphCutDataTerm term);

/// Default theta_true of the dihedral term in degrees. The paper gives none
/// (it sweeps theta_true over [0, pi] for its ROC curves); see
/// docs/graph-cut.md for how this value was chosen.
constexpr double DefaultThetaTrueDegrees = 65.0;

/// Largest |d(e) + bias| the SVM term accepts: exp(500) ~ 1e217 keeps every
/// data term, and their sum over millions of edges, finite. Real decision
/// values are a few units; larger ones mean a broken model or input.
constexpr double MaxAbsDecision = 500.0;

struct FEATURELINESFILTERS_EXPORT GraphCutParameters
{
  GraphCutDataTerm dataTerm = GraphCutDataTerm::Dihedral;
  double mu = 2.0;                                       ///< weight of the pairwise term, >= 0
  double beta = 1e-3;                                    ///< Eh(0, 0), >= 0
  double lambda = 15.0;                                  ///< alignment tolerance of alpha, >= 0
  double sigma = 10.0;                                   ///< similarity tolerance of alpha, > 0
  double thetaTrue = toRadians(DefaultThetaTrueDegrees); ///< radians, [0, pi]
  double bias = 0.0; ///< added to every SVM decision value (SVM term only)
  /// Count each unordered pair of adjacent edges twice, as the paper's sum
  /// over ordered pairs does (equivalent to doubling mu). Default true.
  bool orderedPairs = true;
  /// Border and non-manifold edges are feature edges by definition (paper
  /// section 2): when true (default) they are fixed to label 1 and only
  /// shape their neighbours' labels through the pairwise term; when false
  /// they get their data term like any other edge (dihedral angle pi).
  bool fixBorderEdges = true;

  /// The paper's values for a data term (section 6): SVM mu 0.1, beta 0;
  /// dihedral mu 2, beta 1e-3; both lambda 15, sigma 10. bias 0,
  /// theta_true DefaultThetaTrueDegrees.
  static GraphCutParameters paperDefaults(GraphCutDataTerm term);
};

/// Empty when the parameters give a submodular energy that can be
/// minimised, otherwise a message saying which parameter is wrong and why:
/// NaN or infinite values, mu < 0, beta < 0, lambda < 0, sigma <= 0,
/// theta_true outside [0, pi].
FEATURELINESFILTERS_EXPORT std::string checkGraphCutParameters(const GraphCutParameters& p);

/// Kolmogorov-Zabih regularity of a pair term: e00 + e11 <= e01 + e10.
FEATURELINESFILTERS_EXPORT bool isSubmodular(double e00, double e01, double e10, double e11);

/// Values of GraphCutInput::cleanCreases (fl::cleanPartCreases).
enum CleanCreaseKind : std::uint8_t
{
  NotACleanCrease = 0,
  CleanCreaseCandidate = 1, ///< a feature edge when d(e) + bias > -margin
  IsolatedCleanCrease = 2   ///< a feature edge at any decision
};

/// What the energy reads, one entry per edge (fl::MeshEdges order).
struct FEATURELINESFILTERS_EXPORT GraphCutInput
{
  std::vector<std::uint8_t> types;    ///< EdgeType of each edge
  std::vector<double> dihedralAngles; ///< unsigned dihedral angle, radians (pi on borders)
  std::vector<double> svmDecision;    ///< d(e) without bias; SVM term only
  EdgeAdjacency adjacency;            ///< adjacent pairs with their turning angles
  /// SVM term only, empty or one per edge: edges labelled feature whatever
  /// the energy says (fl::planarCreases), after every solve.
  std::vector<std::uint8_t> forcedFeatures;
  /// SVM term only, empty or one per edge: creases of clean parts
  /// (fl::cleanPartCreases), feature edges after every solve when their
  /// decision is within cleanCreaseMargin of the cut, d(e) + bias >
  /// -cleanCreaseMargin (CleanCreaseCandidate), or at any decision
  /// (IsolatedCleanCrease).
  std::vector<std::uint8_t> cleanCreases;
  double cleanCreaseMargin = 0.0;
  /// SVM term only: after the rules above, fl::removeFragments at the
  /// solve's bias (not in the paper; docs/graph-cut.md, "Fragments").
  bool removeFragments = false;

  std::size_t size() const { return types.size(); }
  /// Whether edge e is a clean-part crease that holds at this bias: an
  /// isolated one, or a candidate within the margin.
  bool cleanCreaseHolds(std::size_t e, double bias) const
  {
    return cleanCreases.size() == size() && svmDecision.size() == size() && cleanCreases[e] &&
           (cleanCreases[e] == IsolatedCleanCrease || svmDecision[e] + bias > -cleanCreaseMargin);
  }
};

/// Builds the input from mesh edges: points (only they are read from mesh),
/// the dihedral angles in degrees as vtkEdgeLinesAlgorithm computes them,
/// and, for the SVM term, the decision values (may be empty).
FEATURELINESFILTERS_EXPORT GraphCutInput makeGraphCutInput(const TriangleMesh& mesh,
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees,
  std::vector<double> svmDecision = {});

/// Empty when input can be labelled with the data term, else why not
/// (sizes differ, pair indices out of range, non-finite values, no
/// decision values for the SVM term).
FEATURELINESFILTERS_EXPORT std::string checkGraphCutInput(
  const GraphCutInput& input, GraphCutDataTerm term);

/// Default angle and tolerance of fl::planarCreases, degrees.
constexpr double DefaultPlanarCreaseAngle = 30.0;
constexpr double DefaultPlanarCreaseTolerance = 1.0;
/// Shallow planar creases (fl::planarCreases with bending): smallest
/// dihedral angle, degrees, and relative tolerance of the bending.
constexpr double ShallowCreaseAngle = 10.0;
constexpr double ShallowCreaseBendingTolerance = 0.1;
/// An edge is an isolated crease when its parallel crease
/// (fl::parallelCreaseAngles: the largest dihedral angle of the edges beside
/// it one triangle away) is below this share of its own dihedral angle. The
/// next facet edge of a curved surface tessellated in strips has about the
/// edge's angle there; a crease between planes has flat edges there.
constexpr double IsolatedCreaseParallelShare = 0.75;
FEATURELINESFILTERS_EXPORT bool isolatedCrease(
  double dihedralDegrees, double parallelCreaseDegrees);

/// The edges that are creases of at least minimumAngle between planar
/// regions at every scale (not in the paper; docs/graph-cut.md): dihedral
/// angle >= minimumAngle (with fl::ThresholdAngleTolerance), the
/// tangent-plane angles of all scales within tolerance of each other and
/// the first within tolerance of the dihedral angle. tangentPlaneAngles is
/// row-major, edges x scales, degrees; scales == 0 gives no edge.
/// With bending (row-major, edges x bendingScales: max(|Kmin r|, |Kmax r|)
/// of each curvature ball, the scale-free curvatures of docs/features.md),
/// an edge of at least ShallowCreaseAngle that meets the tangent-plane
/// condition is one too when every ball bends as one straight crease of
/// its angle beta alone would, 2 beta / pi within
/// ShallowCreaseBendingTolerance of it: an isolated crease between planes,
/// which neither a curved surface (the bending grows with the ball) nor
/// noise imitates. With parallel (one per edge, fl::parallelCreaseAngles),
/// such an edge must also be isolated at the scale of the mesh
/// (fl::isolatedCrease), which a curved surface tessellated in strips
/// narrower than the smallest ball is not.
FEATURELINESFILTERS_EXPORT std::vector<std::uint8_t> planarCreases(
  const std::vector<double>& dihedralDegrees, const std::vector<double>& tangentPlaneAngles,
  std::size_t scales, double minimumAngle = DefaultPlanarCreaseAngle,
  double tolerance = DefaultPlanarCreaseTolerance, const std::vector<double>& bending = {},
  std::size_t bendingScales = 0, const std::vector<double>& parallel = {});

/// Clean-part creases (fl::cleanPartCreases): an edge is flat below
/// CleanPartFlatAngle degrees, exactly flat below CleanPartExactFlatAngle;
/// a part is clean when at least CleanPartFlatShare of its edges are flat
/// or at least CleanPartExactFlatShare are exactly flat (a part of curved
/// surfaces, a shaft, has few flat edges, but its planar ends are exactly
/// flat, which noise of 0.1 % leaves 0.0 to 0.4 % of the edges); a
/// candidate's tangent-plane angles spread over at most CleanCreaseSpread
/// times its dihedral angle; it is a feature edge when d(e) + bias >
/// -DefaultCleanCreaseMargin, or at any decision when it is an isolated
/// crease of minimumAngle at every scale.
constexpr double CleanPartFlatAngle = 0.5;
constexpr double CleanPartFlatShare = 0.1;
constexpr double CleanPartExactFlatAngle = 0.01;
constexpr double CleanPartExactFlatShare = 0.01;
constexpr double CleanCreaseSpread = 0.3;
constexpr double DefaultCleanCreaseMargin = 0.75;

/// The creases of clean parts (not in the paper; docs/graph-cut.md): the
/// edges of dihedral angle >= minimumAngle (with
/// fl::ThresholdAngleTolerance) whose tangent-plane angles (row-major,
/// edges x scales, degrees) spread over at most CleanCreaseSpread times
/// the dihedral angle, on a connected part (edges joined through their
/// vertices) where at least CleanPartFlatShare of the edges have a
/// dihedral angle below CleanPartFlatAngle, or CleanPartExactFlatShare
/// below CleanPartExactFlatAngle. Flat edges are what the planar faces of
/// a CAD tessellation have and what noise destroys, so the rule is off on
/// noisy parts. Each such edge is
/// a CleanCreaseCandidate, or with parallel (one per edge,
/// fl::parallelCreaseAngles) an IsolatedCleanCrease when it is isolated
/// (fl::isolatedCrease) and its tangent-plane angles are all at least
/// minimumAngle: the threshold's crease without its facet edges of coarsely
/// tessellated curved surfaces, which have the next facet edge beside them.
/// vertices is one pair per edge; scales == 0 gives no edge.
FEATURELINESFILTERS_EXPORT std::vector<std::uint8_t> cleanPartCreases(
  const std::vector<double>& dihedralDegrees, const std::vector<double>& tangentPlaneAngles,
  std::size_t scales, const std::vector<std::array<std::int32_t, 2>>& vertices,
  double minimumAngle = DefaultPlanarCreaseAngle, const std::vector<double>& parallel = {});

/// Fragments: groups of fewer than FragmentEdges feature edges joined
/// through their vertices.
constexpr std::size_t FragmentEdges = 3;

/// Clears the label of every interior edge that lies in a fragment (its
/// connected group of labelled edges, through the adjacent pairs of
/// input.adjacency, has fewer than FragmentEdges edges) and that the SVM
/// alone would not label, d(e) + bias <= 0: what the rules and the pairwise
/// term add on their own, one or two edges at a time. Border and
/// non-manifold edges keep their label and count in their group; so do the
/// forced features and the clean creases that hold (cleanCreaseHolds) of a
/// clean part (flat edges as in cleanPartCreases),
/// where a short crease of a coarse mesh is one or two edges long. Returns
/// how many labels it cleared.
FEATURELINESFILTERS_EXPORT std::size_t removeFragments(
  const GraphCutInput& input, double bias, std::vector<std::uint8_t>& labels);

/// Ed(0) and Ed(1) of one edge.
struct UnaryEnergy
{
  double label0 = 0.0;
  double label1 = 0.0;
};
FEATURELINESFILTERS_EXPORT UnaryEnergy dataEnergy(
  const GraphCutParameters& p, double dihedralRadians, double svmDecision);

/// alpha of equation 4.
FEATURELINESFILTERS_EXPORT double alignmentWeight(
  double lambda, double sigma, double theta, double otherTheta, double turningAngle);

/// E(labels) evaluated term by term from equation 1 (not from a flow).
/// Labels are 0 or 1 per edge; input and parameters must have passed the
/// checks. Deterministic: the same value for any number of threads.
FEATURELINESFILTERS_EXPORT double graphCutEnergy(
  const GraphCutInput& input, const GraphCutParameters& p, const std::vector<std::uint8_t>& labels);

struct FEATURELINESFILTERS_EXPORT GraphCutTimings
{
  double weights = 0.0;      ///< alpha of every pair, seconds (0 when reused)
  double construction = 0.0; ///< arcs and pairwise capacities, seconds (0 when reused)
  double terminals = 0.0;    ///< data terms and terminal capacities, seconds
  double maxFlow = 0.0;      ///< Boykov-Kolmogorov, seconds
  double energy = 0.0;       ///< labels and energy from the definition, seconds
  double total() const { return weights + construction + terminals + maxFlow + energy; }
};

struct FEATURELINESFILTERS_EXPORT GraphCutResult
{
  std::string error;                ///< empty on success
  std::vector<std::uint8_t> labels; ///< 1 = feature edge
  double energy = 0.0;              ///< E(labels), from the definition
  /// Max flow plus the constant of the construction: the minimum energy as
  /// the cut sees it. Equal to energy up to rounding (a consistency check).
  double flowEnergy = 0.0;
  double maxFlow = 0.0;
  std::size_t freeEdges = 0;            ///< variables of the cut
  std::size_t fixedEdges = 0;           ///< border and non-manifold edges fixed to 1
  std::size_t graphArcs = 0;            ///< arcs of the flow network, reverse arcs included
  std::size_t removedFragmentEdges = 0; ///< labels fl::removeFragments cleared
  GraphCutTimings timings;
};

/// Solves the energy for one input, several times if needed: the flow
/// network (arcs, pairwise capacities) is built on the first solve and kept
/// while mu, beta, lambda, sigma, orderedPairs and fixBorderEdges stay the
/// same, so that a sweep over bias or theta_true only recomputes the
/// terminal capacities. The input must outlive the solver and not change.
class FEATURELINESFILTERS_EXPORT GraphCutSolver
{
public:
  explicit GraphCutSolver(const GraphCutInput& input);
  ~GraphCutSolver();
  GraphCutSolver(const GraphCutSolver&) = delete;
  GraphCutSolver& operator=(const GraphCutSolver&) = delete;

  /// Checks input and parameters (result.error on failure), then labels.
  GraphCutResult solve(const GraphCutParameters& p);

  /// Called once per sweep value, in order, with that value's result.
  using SweepVisitor =
    std::function<void(std::size_t index, double value, const GraphCutResult& result)>;

  /// Solves with p.bias = each of biases (SVM term); returns the first error
  /// (empty on success), after which the sweep stops.
  std::string sweepBias(
    const GraphCutParameters& p, const std::vector<double>& biases, const SweepVisitor& visit);

  /// Solves with p.thetaTrue = each of thetas (radians, dihedral term).
  std::string sweepThetaTrue(
    const GraphCutParameters& p, const std::vector<double>& thetas, const SweepVisitor& visit);

private:
  struct Network;
  const GraphCutInput& Input;
  std::unique_ptr<Network> Net;
};

/// One-shot: GraphCutSolver(input).solve(p).
FEATURELINESFILTERS_EXPORT GraphCutResult solveGraphCut(
  const GraphCutInput& input, const GraphCutParameters& p);

} // namespace fl

#endif
