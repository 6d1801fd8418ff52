// SPDX-License-Identifier: BSD-3-Clause
// Centre-surround "similarity" measure of Mesh Saliency (Lee, Varshney and
// Jacobs 2005), per vertex (docs/features.md, "Choices").
#ifndef flSaliency_h
#define flSaliency_h

#include "flBoxTree.h"

#include <functional>
#include <string>
#include <vector>

namespace fl
{

struct FEATURELINESFILTERS_EXPORT SaliencyParameters
{
  /// Gaussian scale s at a vertex, as a fraction of the curvature ball
  /// radius used there. 0.5 makes the centre Gaussian, cut at 2s, cover the
  /// curvature ball, and the surround one, cut at 4s, twice its radius.
  double scaleFactor = 0.5;
  /// Approximate Gaussian sums (0: exact). A tree node whose points lie
  /// within nodeTolerance x s of their centroid, and entirely inside the
  /// cut of a Gaussian of scale s (or 2s, for twice that radius), enters
  /// that Gaussian's sums through its moments, to second order
  /// (GaussianMean::centreAndSurround); the relative error of its weight is
  /// then at most about 2.3 nodeTolerance^3. The invariant feature set uses
  /// DefaultSaliencyNodeTolerance.
  double nodeTolerance = 0.0;
  /// Approximate sums across the Gaussians' cuts (0: exact; needs a node
  /// tolerance). A node within cutTolerance x s of its centroid that
  /// straddles the cut of G(., s) (at 2s) and lies inside that of G(., 2s),
  /// or within twice that and straddles the cut of G(., 2s) (at 4s) outside
  /// the cut of G(., s), enters the cut Gaussian's sums by the part of its
  /// count and of its values inside the cut, estimated from their radial
  /// mean and spread (GaussianMean::centreAndSurround). Without it the
  /// points of a band a leaf wide along each cut are summed one by one,
  /// and their number per query grows as the square root of the mesh.
  double cutTolerance = 0.0;
};

/// Bound, relative to the range of the values, of the difference between
/// the AVX2 and portable Gaussian means (float exponentials; 3e-9
/// measured in Saliency.VectorLanesFollowThePortableSums).
constexpr double VectorisedSaliencyTolerance = 1e-6;

/// The invariant feature set's saliency node tolerance (docs/features.md,
/// "Approximate neighbourhoods").
constexpr double DefaultSaliencyNodeTolerance = 0.3;
/// The invariant feature set's saliency cut tolerance (docs/features.md,
/// "Approximate neighbourhoods").
constexpr double DefaultSaliencyCutTolerance = 0.1;

/// Empty when valid, otherwise what is wrong.
FEATURELINESFILTERS_EXPORT std::string checkSaliencyParameters(const SaliencyParameters& p);

/// Gaussian-weighted mean of a per-point value around a centre:
///   G(c, s) = sum over points x with |x - c| <= 2s of value(x) w(x) / sum w(x),
///   w(x) = exp(-|x - c|^2 / (2 s^2)),
/// over the points given to the constructor (a kd-tree answers the ball
/// query; the sums run in a fixed order, so results are reproducible).
class FEATURELINESFILTERS_EXPORT GaussianMean
{
public:
  /// points and values must have the same size; only the points with
  /// include[i] != 0 take part (all when include is empty).
  GaussianMean(const std::vector<Vec3>& points, const std::vector<double>& values,
    const std::vector<char>& include = {}, double nodeTolerance = 0.0, double cutTolerance = 0.0);

  /// Replaces the values (one per point given to the constructor) and the
  /// sums over them, keeping the tree: the same results as a GaussianMean
  /// built anew over the same points with these values.
  void setValues(const std::vector<double>& values);

  /// G(centre, s) for s > 0; 0 when no point lies within 2s.
  double mean(const Vec3& centre, double s) const;

  /// G(centre, s) and G(centre, 2s) in one pass over the points within 4s.
  /// With a node tolerance t, a node of radius at most t s about its
  /// centroid c inside the cut of G(., s), or of radius at most 2 t s inside
  /// the cut of G(., 2s) and outside that of G(., s), enters that
  /// Gaussian's sums through its moments: w expanded to second order about
  /// c, sum w(x) = w(c) (n - a tr S + g^T S g / 2) and sum w(x) value(x) =
  /// w(c) (V + g.M - a tr T + g^T T g / 2), with a = 1 / (2 sigma^2), g = -2a
  /// (c - centre), V, M, S and T the sums of value, (x - c) value,
  /// (x - c)(x - c)^T and value (x - c)(x - c)^T over the node.
  /// With a cut tolerance too, a node of radius at most cutTolerance s
  /// (2 cutTolerance s) that straddles the cut at 2s (4s) adds to that
  /// Gaussian the part of it inside the cut: its points' distances to the
  /// centre, to second order, are taken as spread evenly over the interval
  /// of their mean and variance, and w, to first order along the radius,
  /// is integrated over the part of that interval inside the cut; the
  /// values likewise, from their value-weighted mean and variance.
  /// The single points are summed four at a time on processors with AVX2
  /// (flSimd.h), in a fixed order, their weights' exponentials taken in
  /// float (within 2e-7 of std::exp): the means differ from the portable
  /// path's by less than 1e-6 of the values' range
  /// (VectorisedSaliencyTolerance).
  void centreAndSurround(
    const Vec3& centre, double s, double& centreMean, double& surroundMean) const;

  /// The most centres centresAndSurrounds takes at once.
  static constexpr int MaximumLanes = 8;

  /// centreAndSurround at count (1 to MaximumLanes) centres, each with its
  /// own s, in one walk of the tree that loads each node once for all of
  /// them: the same results as one centre at a time. Nearby centres share
  /// most of their walk.
  void centresAndSurrounds(int count, const Vec3* centres, const double* scales,
    double* centreMeans, double* surroundMeans) const;

  /// The ids (in the points given) of the points taking part, in the tree's
  /// leaf order: queries made in this order read the tree from the cache.
  const std::vector<std::int32_t>& leafOrder() const { return LeafOrder; }

  /// Forces the portable point sums (tests compare the two paths).
  void setPortable(bool portable) { this->Portable = portable; }

private:
  /// Per tree node: what the approximate sums read.
  struct NodeSums
  {
    Vec3 centroid = Vec3::Zero();
    Vec3 moment = Vec3::Zero();                            ///< sum (x - centroid) value(x)
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();      ///< sum (x - c)(x - c)^T
    Eigen::Matrix3d valueSpread = Eigen::Matrix3d::Zero(); ///< sum value(x) (x - c)(x - c)^T
    double count = 0.0;
    double values = 0.0;
    double radius = 0.0; ///< bounds |x - centroid|
  };
  void buildNodeSums();
  Vec3 point(std::int32_t i) const { return Vec3(X[i], Y[i], Z[i]); }

  BoxTree Tree;
  /// The points' coordinates and values in the tree's leaf order, one array
  /// each so that a leaf's points load into vector lanes; padded by
  /// LanePadding zeros.
  std::vector<double> X, Y, Z, Values;
  std::vector<std::int32_t> LeafOrder;
  static constexpr std::size_t LanePadding = 7;
  double NodeTolerance = 0.0;
  double CutTolerance = 0.0;
  bool Portable = false;
  std::vector<NodeSums> Nodes;   ///< [tree node], with a node tolerance
  std::vector<double> NodeRadii; ///< [tree node]: Nodes[k].radius
};

/// S(v) = |G(C, v, s_v) - G(C, v, 2 s_v)| at every point v with ballRadius[v] > 0
/// (0 elsewhere), with s_v = scaleFactor * ballRadius[v] and C = curvature,
/// in parallel; progress (calling thread) goes from first to last.
FEATURELINESFILTERS_EXPORT std::vector<double> computeSaliency(const TriangleMesh& mesh,
  const std::vector<double>& curvature, const std::vector<double>& ballRadius,
  const SaliencyParameters& parameters, const std::function<void(double)>& progress = {},
  double first = 0.0, double last = 1.0);

/// The points the saliency is computed at: ballRadius[v] > 0.
FEATURELINESFILTERS_EXPORT std::vector<char> saliencyPoints(const std::vector<double>& ballRadius);

/// computeSaliency with the Gaussians of a GaussianMean built over
/// mesh.points with include = saliencyPoints(ballRadius), its tolerances
/// those of the parameters and its values the curvature (setValues): the
/// tree is built once for several scales.
FEATURELINESFILTERS_EXPORT std::vector<double> computeSaliency(const TriangleMesh& mesh,
  const GaussianMean& gaussian, const std::vector<double>& ballRadius,
  const SaliencyParameters& parameters, const std::function<void(double)>& progress = {},
  double first = 0.0, double last = 1.0);

} // namespace fl

#endif
