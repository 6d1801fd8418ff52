// SPDX-License-Identifier: BSD-3-Clause
// The paper's estimator of the angle between the two tangent planes of an
// edge (section 3; the points it leaves open are settled in NOTES.md and in
// docs/tangent-plane-angle.md): robust region growing in a sphere around
// the edge, at several radii at once.
#ifndef flTangentPlaneAngle_h
#define flTangentPlaneAngle_h

#include "flMeshEdges.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fl
{

/// What the scales of the estimator are relative to.
enum class ScaleReference
{
  SmallestSide,   ///< smallest bounding-box side (the paper's "min BB"); scales in %
  Diagonal,       ///< bounding-box diagonal; scales in %
  MeanEdgeLength, ///< mean edge length; scales are multiples of it
  /// Radius of gyration of the surface (root mean square distance of its
  /// area to its area centroid); scales in %. Invariant under rotation,
  /// independent of the tessellation, and it does not collapse on thin
  /// plates or long shafts as the smallest side does (docs/features.md,
  /// "Scale reference").
  GyrationRadius
};

/// Radius of gyration of the triangle surface about its area centroid:
/// sqrt(integral |x - c|^2 dA / A), integrated exactly over every triangle;
/// 0 when the total area is 0.
FEATURELINESFILTERS_EXPORT double surfaceGyrationRadius(const TriangleMesh& mesh);

/// The sample budget of the default (invariant) feature set: the smallest
/// power of two that kept the default method within 0.002 AUC and 0.005 F1
/// of the exact estimator on the evaluation meshes it samples
/// (docs/tangent-plane-angle.md, "Sampled spheres").
constexpr std::size_t DefaultTangentPlaneSampleBudget = 512;
/// The largest TangentPlaneAngleParameters::ringThinning.
constexpr int MaximumRingThinning = 8;
/// The ring thinning of the default (invariant) feature set: the second
/// sampled ring holds half of what the budget alone gives it, the further
/// ones a quarter (docs/tangent-plane-angle.md, "Thinned rings").
constexpr int DefaultTangentPlaneRingThinning = 2;

/// The flat-sphere tolerance of the approximate estimator, degrees: far
/// below any angle the features tell apart, far above the rounding of the
/// normals of coplanar triangles (docs/tangent-plane-angle.md, "Flat
/// spheres").
constexpr double DefaultTangentPlaneFlatTolerance = 0.01;

struct FEATURELINESFILTERS_EXPORT TangentPlaneAngleParameters
{
  /// Sphere radii: % of the reference; for MeanEdgeLength, multiples of the
  /// mean edge length. Positive and strictly increasing.
  std::vector<double> scales = { 4, 7, 10, 13, 16, 19, 22, 25, 28 };
  ScaleReference reference = ScaleReference::SmallestSide;
  /// A candidate joins a region when the angle between its normal and the
  /// region's normal is below this (degrees, in (0, 180)).
  double acceptanceAngle = 23.0;
  /// The radius at an edge is never below factor * the shortest edge of its
  /// two incident triangles (0 disables this floor).
  double minimumRadiusFactor = 2.0;
  /// Test every rejected candidate once more against the final region normal.
  bool retestRejected = true;
  /// 0: every triangle in the sphere takes part (the reference, quadratic in
  /// the resolution at fixed relative scales). Otherwise the sphere is read
  /// in rings: every triangle out to the radius r0 where a flat disc holds
  /// this many triangles of the mean area (pi r0^2 = budget x mean area),
  /// then, out to r0 2^(l/2), a fixed sample of rate 2^-l of them, each
  /// weighted by its area x 2^l: about budget / 2 candidates per ring, so
  /// the cost per edge grows with the log of the resolution
  /// (docs/tangent-plane-angle.md, "Sampled spheres"). The samples are
  /// nested and drawn by a hash of each triangle's shape and place relative
  /// to the part, so they do not change with a rigid motion, a uniform
  /// scaling, renumbering or the orientation.
  std::size_t sampleBudget = 0;
  /// With a sample budget: ring l >= 1 holds a sample of rate 2^-(l + t),
  /// t = min(ringThinning, l - 1), weighted by its area x 2^(l + t), about
  /// budget / 2^(1 + t) candidates; rings 0 and 1 are as without it.
  int ringThinning = 0;
  /// With a sample budget (the approximate estimator), degrees: at a scale
  /// whose sphere holds only triangles with normals within half this angle
  /// of the edge's first triangle's (the second included), the edge gets
  /// the angle of its two triangles, without growing regions. The
  /// estimator's region normals there are means of such normals, so the
  /// error is at most this angle (docs/tangent-plane-angle.md, "Flat
  /// spheres"). 0 disables it; the exact estimator (budget 0) never uses
  /// it. The invariant feature set uses DefaultTangentPlaneFlatTolerance.
  double flatTolerance = 0.0;
  /// Also compute TangentPlaneAngles::meanNormalDegrees (not in the paper).
  bool meanNormalAngles = false;
};

/// Length in mesh units that the scales refer to (smallest bbox side, bbox
/// diagonal, mean edge length or radius of gyration). 0 for a flat mesh with SmallestSide: every
/// radius then falls back to the minimum radius.
FEATURELINESFILTERS_EXPORT double scaleReferenceLength(
  const TriangleMesh& mesh, const MeshEdges& edges, ScaleReference reference);

/// Nominal radius of each scale in mesh units, before the per-edge minimum.
FEATURELINESFILTERS_EXPORT std::vector<double> scaleRadii(
  const TangentPlaneAngleParameters& parameters, double referenceLength);

/// "smallest", "diagonal", "mean-edge" or "gyration" (the CLI's and the
/// field data's names).
FEATURELINESFILTERS_EXPORT const char* scaleReferenceName(ScaleReference reference);

/// Inverse of scaleReferenceName; false for an unknown name.
FEATURELINESFILTERS_EXPORT bool parseScaleReference(const std::string& name, ScaleReference& out);

/// Name of a scale for array components: "4%" for the bounding-box
/// references, "4x" (times the mean edge length) for MeanEdgeLength.
FEATURELINESFILTERS_EXPORT std::string scaleLabel(ScaleReference reference, double scale);

struct FEATURELINESFILTERS_EXPORT TangentPlaneAngles
{
  std::size_t numberOfScales = 0;
  /// Edge-major: degrees[e * numberOfScales + s]; 180 on border (and
  /// non-manifold) edges.
  std::vector<double> degrees;
  /// With TangentPlaneAngleParameters::meanNormalAngles, the same layout:
  /// the angle between the area-weighted mean normals of all the triangles
  /// in the sphere on each side of a plane through the edge's midpoint that
  /// bisects those two normals, seeds included, without the acceptance
  /// test (the sums of the sampled rings weighted as in the growing); the
  /// dihedral angle where the estimator gives it (degenerate edges, flat
  /// spheres), 180 on border and non-manifold edges. Noise tilts single
  /// triangles but hardly the vector area of a patch, so this angle stays
  /// that of the two faces where the growing stops at its seeds; a second
  /// crease in the sphere bends it.
  std::vector<double> meanNormalDegrees;
  /// Total candidate triangles tested, re-tests included (for the benchmark).
  std::uint64_t candidatesVisited = 0;
  /// Interior edges where two regions cannot be set up: an incident triangle
  /// of zero area, or a pair folded so flat onto each other that the
  /// bisecting plane does not put them on opposite sides. They get their
  /// dihedral angle at every scale.
  std::uint64_t degenerateEdges = 0;
  /// Edges whose every sphere is flat, and values (edge, scale) that are
  /// (TangentPlaneAngleParameters::flatTolerance): no region grown there.
  std::uint64_t flatEdges = 0;
  std::uint64_t flatValues = 0;

  double at(std::size_t e, std::size_t s) const { return degrees[e * numberOfScales + s]; }
};

/// Runs the estimator on every edge at every scale, in parallel over edges
/// (fl::parallelFor); the result does not depend on the number of threads.
/// progress, when given, is called from the calling thread only, with the
/// fraction of edges done. Throws std::invalid_argument when the parameters
/// are invalid (see checkTangentPlaneAngleParameters) or when edges and
/// geometry do not belong to mesh.
FEATURELINESFILTERS_EXPORT TangentPlaneAngles estimateTangentPlaneAngles(const TriangleMesh& mesh,
  const MeshEdges& edges, const TriangleGeometry& geometry,
  const TangentPlaneAngleParameters& parameters, const std::function<void(double)>& progress = {});

/// The estimator at the listed edges only, in the listed order:
/// degrees[i * numberOfScales + s] is edge edgeIds[i] at scale s, the same
/// number estimateTangentPlaneAngles gives there (the scale reference is
/// still that of the whole mesh). For samples in benchmarks and for callers
/// that need a few edges. Throws std::invalid_argument as above and for an
/// edge id out of range.
FEATURELINESFILTERS_EXPORT TangentPlaneAngles estimateTangentPlaneAnglesAt(const TriangleMesh& mesh,
  const MeshEdges& edges, const TriangleGeometry& geometry,
  const TangentPlaneAngleParameters& parameters, const std::vector<std::int32_t>& edgeIds,
  const std::function<void(double)>& progress = {});

/// Empty when valid, else why not (no scales, non-positive or unsorted
/// scales, acceptance angle outside (0, 180), negative minimum radius factor,
/// unknown reference).
FEATURELINESFILTERS_EXPORT std::string checkTangentPlaneAngleParameters(
  const TangentPlaneAngleParameters& parameters);

/// Triangle normals flipped where needed so that neighbours across every
/// manifold edge agree (orientation propagated from the smallest triangle id
/// of each edge-connected component, whose own orientation is kept). The
/// unchanged normals on a consistently oriented mesh; on a non-orientable
/// one the first orientation reached wins.
FEATURELINESFILTERS_EXPORT std::vector<Vec3> consistentlyOrientedNormals(
  const MeshEdges& edges, const TriangleGeometry& geometry);

} // namespace fl

#endif
