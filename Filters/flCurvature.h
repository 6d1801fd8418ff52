// SPDX-License-Identifier: BSD-3-Clause
// Principal curvatures from the normal-cycle curvature tensor of
// Cohen-Steiner and Morvan (2003), per vertex, over balls of a given radius
// (docs/features.md, "Choices").
#ifndef flCurvature_h
#define flCurvature_h

#include "flBoxTree.h"
#include "flMeshEdges.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace fl
{

/// How the two tangent eigenvalues of the tensor become Kmin and Kmax.
enum class CurvatureSign
{
  /// Signed curvatures, Kmin <= Kmax: positive where the surface bends away
  /// from its normal (convex, for outward normals). Needs a consistently
  /// oriented mesh; flipping every triangle flips both signs.
  Signed,
  /// Absolute values, |Kmin| <= |Kmax| (what the authors' earlier code did):
  /// independent of the orientation, but Kmin * Kmax is then never negative.
  Absolute
};

/// What the sum of edge tensors in a ball is divided by.
enum class BallArea
{
  /// The area of the mesh inside the ball, measured on the same clipped
  /// edges as the tensor: each edge carries a third of the area of its
  /// triangles, and counts for the fraction of its length inside the ball.
  /// Numerator and denominator then see the same edges, so the error of
  /// cutting the mesh at the sphere cancels to first order, and a ball that
  /// sticks out of the mesh (at a border) is not read as flatter.
  Mesh,
  /// pi r^2, the area of a flat disc (the authors' earlier code). Exactly the
  /// area of a sphere's cap cut by a ball centred on the sphere.
  Disc
};

/// The skip tolerance of the approximate ball query, in units of the
/// scale-free curvature K r: far below any difference the features tell
/// apart (a 45-degree crease reads K r = 0.5), far above the turning of
/// the rounded coordinates of a planar face.
constexpr double DefaultCurvatureSkipTolerance = 1e-4;

struct FEATURELINESFILTERS_EXPORT CurvatureParameters
{
  /// The ball radius at vertex v is never below this factor times the
  /// longest edge at v: the estimator needs whole rings of edges (inside the
  /// 1-ring it sees only the edges at v; over a disc area it then grows as
  /// 1 / r). On a geodesic
  /// sphere the worst error is 6 % at 1 x, 4 % at 2.5 x and under 2 % from
  /// 2.75 x on. 0 disables it.
  double minimumRadiusFactor = 3.0;
  CurvatureSign sign = CurvatureSign::Signed;
  /// Adds half the normal eigenvalue to each principal curvature, so that
  /// Kmin + Kmax is the trace of the tensor (the mean-curvature measure of
  /// the ball, which the tilt of the tangent planes inside a large ball does
  /// not bias). Without it a sphere of radius R reads (1 - r^2 / 4R^2) / R
  /// (2.9 % low at r = 0.34 R, the paper's largest ball on a sphere).
  bool preserveTrace = true;
  BallArea area = BallArea::Mesh;
  /// With BallArea::Disc, the approximate ball query (the edge features use
  /// it only when approximate, fl::TangentPlaneAngleParameters::sampleBudget
  /// > 0): a group of edges crossing the sphere whose total turning
  /// (sum of |beta| x length) fits in what is left of skipTolerance x pi r
  /// is left out instead of clipped. Flat edges turn by nothing, so on
  /// planar faces the sphere costs nothing to cross. The tensor then moves
  /// by at most skipTolerance x pi r (Frobenius norm), so each eigenvalue
  /// times r / (pi r^2) by at most skipTolerance, and each scale-free
  /// principal curvature by 1.5 times it with preserveTrace
  /// (docs/features.md, "Approximate neighbourhoods"). 0: every crossing edge
  /// clipped; the invariant feature set uses DefaultCurvatureSkipTolerance.
  double skipTolerance = 0.0;
};

/// Empty when valid, otherwise what is wrong.
FEATURELINESFILTERS_EXPORT std::string checkCurvatureParameters(const CurvatureParameters& p);

/// Principal curvatures and directions read from one tensor.
struct FEATURELINESFILTERS_EXPORT PrincipalCurvatures
{
  double kmin = 0.0;
  double kmax = 0.0;
  Vec3 normal = Vec3::Zero();       ///< eigenvector of the eigenvalue closest to 0
  Vec3 minDirection = Vec3::Zero(); ///< direction of Kmin (unit)
  Vec3 maxDirection = Vec3::Zero(); ///< direction of Kmax (unit)
};

/// Eigen-decomposition of a normal-cycle tensor: the eigenvalue closest to
/// zero belongs to the normal; the other two are the principal curvatures,
/// and the eigenvector of each is the direction of the *other* one
/// (the tensor integrates the edge directions, across which the surface bends).
/// With preserveTrace, half the normal eigenvalue is added to each of the two
/// others (see CurvatureParameters::preserveTrace).
FEATURELINESFILTERS_EXPORT PrincipalCurvatures principalCurvatures(
  const Eigen::Matrix3d& tensor, CurvatureSign sign, bool preserveTrace = true);

/// Normal-cycle tensor of a mesh, ready for ball queries:
///   T(c, r) = 1 / area(B) * sum over edges g of beta(g) |g inside B(c, r)| u u^T
/// with beta(g) the signed dihedral angle (fl::signedDihedralAngle), u the
/// unit direction of g and |g inside B| the length of g clipped to the ball.
/// The edges sit in a kd-tree whose nodes store the sums of their edges'
/// tensors and areas: a node inside the ball is added whole, only edges that
/// cross the sphere are clipped, so a query costs about the number of edges
/// near the ball's boundary rather than inside it.
class FEATURELINESFILTERS_EXPORT NormalCycle
{
public:
  NormalCycle(const TriangleMesh& mesh, const MeshEdges& edges, const TriangleGeometry& geometry);

  /// Tensor over the ball of centre c and radius r > 0 (zero when the ball
  /// holds no area). With BallArea::Disc and skipTolerance > 0, the
  /// approximate query (CurvatureParameters::skipTolerance).
  Eigen::Matrix3d tensor(const Vec3& centre, double radius, BallArea area = BallArea::Mesh,
    double skipTolerance = 0.0) const;

  /// Longest edge at each vertex (0 for isolated points).
  const std::vector<double>& longestEdge() const { return LongestEdge; }
  /// The mesh's vertices in a spatial order (spatialOrder): per-vertex
  /// queries made in this order read the tree from the cache.
  const std::vector<std::int32_t>& vertexOrder() const { return VertexOrder; }

private:
  struct Segment
  {
    Vec3 a;
    Vec3 b;
    double beta; ///< signed dihedral angle
    double area; ///< a third of the area of the incident triangles
  };
  using Sums = std::array<double, 7>; // tensor xx, xy, xz, yy, yz, zz; area
  /// skip: the total turning that may be left out (0: none).
  Sums sums(const Vec3& centre, double radius, double skip) const;

  std::vector<Segment> Segments;
  BoxTree Tree;
  std::vector<Sums> NodeSums;
  std::vector<double> NodeTurning; ///< sum of |beta| x length over each node
  std::vector<double> LongestEdge;
  std::vector<std::int32_t> VertexOrder;
};

/// Per-vertex curvatures at one radius.
struct FEATURELINESFILTERS_EXPORT VertexCurvatures
{
  std::vector<double> kmin;
  std::vector<double> kmax;
  std::vector<double> radius; ///< ball radius actually used at each vertex
};

/// Kmin and Kmax at every point of the mesh (0 at points used by no edge),
/// over balls of radius max(radius, minimumRadiusFactor * longest edge at v),
/// in parallel; progress (from the calling thread) goes from first to last.
FEATURELINESFILTERS_EXPORT VertexCurvatures computeVertexCurvatures(const TriangleMesh& mesh,
  const NormalCycle& cycle, double radius, const CurvatureParameters& parameters,
  const std::function<void(double)>& progress = {}, double first = 0.0, double last = 1.0);

} // namespace fl

#endif
