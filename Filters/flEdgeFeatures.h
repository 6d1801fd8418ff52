// SPDX-License-Identifier: BSD-3-Clause
// The paper's 43-dimensional edge feature vector (section 4, NOTES.md
// section 4) and the F-score ranking of features (Chen and Lin 2006).
// Definitions and the choices where the paper is silent: docs/features.md.
#ifndef flEdgeFeatures_h
#define flEdgeFeatures_h

#include "flCurvature.h"
#include "flSaliency.h"
#include "flTangentPlaneAngle.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fl
{

/// Version of the feature definitions below. A model records the names and
/// this version of the features it was trained on (fl::SvmModel) and refuses
/// others: bump it whenever the value of a feature changes for the same
/// name (a formula, a default parameter, a border convention).
constexpr int EdgeFeatureVersion = 1;

/// How many of the smallest tangent-plane scales give a mean-normal angle
/// feature (EdgeFeatureParameters::meanNormalAngle).
constexpr std::size_t MeanNormalFeatureScales = 3;

/// The four groups of the vector, in the order they appear in it.
enum class EdgeFeatureGroup
{
  FirstFour,      ///< cos dihedral, opposite vertex normals, min cos dihedral, normal variation
  TangentPlane,   ///< cos of the tangent-plane angle, one per scale
  Curvature,      ///< Kmin, Kmax, Kmin Kmax, (Kmin + Kmax) / 2, Kmax - Kmin, per curvature scale
  Saliency,       ///< centre-surround measure, one per curvature scale
  ParallelCrease, ///< EdgeFeatureParameters::parallelCrease
  MeanNormal,     ///< EdgeFeatureParameters::meanNormalAngle, MeanNormalFeatureScales of them
  MeshContext     ///< one value per mesh (EdgeFeatureParameters::meshContext)
};

/// "first four", "tangent plane", "curvature", "saliency".
FEATURELINESFILTERS_EXPORT const char* edgeFeatureGroupName(EdgeFeatureGroup group);

/// What the saliency measure is computed on.
enum class SaliencyCurvature
{
  /// max(|Kmin|, |Kmax|) (the authors' earlier code): orientation-free.
  MaxAbsolute,
  /// (Kmin + Kmax) / 2, the mean curvature of Lee, Varshney and Jacobs 2005.
  Mean
};

/// How the angle-valued features (the first four and the tangent-plane
/// angles) enter the vector.
enum class AngleEncoding
{
  /// The cosine of the angle, as in the paper. 1 - cos(theta) ~ theta^2 / 2
  /// squeezes small angles: a 20-degree crease is 0.06 away from a flat edge
  /// on a [-1, 1] feature, too close for the RBF kernel to tell apart.
  Cosine,
  /// The angle itself in degrees (0 flat, 180 on borders): linear in the
  /// angle, so shallow creases stay apart from flat edges
  /// (docs/features.md, "Angle encoding").
  Degrees
};

struct FEATURELINESFILTERS_EXPORT EdgeFeatureParameters
{
  /// The tangent-plane-angle estimator: its scales (default 4, 7, ..., 28 %),
  /// the reference length of every scale (also used by the curvature
  /// scales), the acceptance angle, the minimum radius and the re-test.
  TangentPlaneAngleParameters tangentPlane;
  /// Ball radii of the curvature and saliency features, in the units of
  /// tangentPlane.reference (default 1, 5, 9, 13, 17 % of the smallest side).
  std::vector<double> curvatureScales = { 1, 5, 9, 13, 17 };
  CurvatureParameters curvature;
  SaliencyParameters saliency;
  SaliencyCurvature saliencyCurvature = SaliencyCurvature::MaxAbsolute;
  AngleEncoding angles = AngleEncoding::Cosine;
  /// Append mesh_median_dihedral_deg, the median dihedral angle (degrees)
  /// of the mesh's interior edges, the same for every edge: the background
  /// angle of noise and tessellation that tells the classifier whether a
  /// 20-degree edge stands out on this mesh (not in the paper;
  /// docs/features.md, "Mesh context").
  bool meshContext = false;
  /// With meshContext, make the context local: local_median_dihedral_deg
  /// instead of mesh_median_dihedral_deg, the median dihedral angle
  /// (degrees) of the interior edges at the edge's endpoints and at their
  /// neighbours (fl::localMedianDihedral). A mesh meshed finely in places
  /// (small fillets and holes of a CAD part) is noisier there, against its
  /// edge length, than along its long creases, which one median for the
  /// whole mesh cannot tell (not in the paper; docs/features.md, "Local
  /// context").
  bool localContext = false;
  /// With localContext, the quantile of the neighbourhood's dihedral
  /// angles that the context takes: 0.5, the median
  /// (local_median_dihedral_deg), or a whole percentage in (0, 1), named
  /// local_qNN_dihedral_deg (NN = 100 quantile). A low quantile reads the
  /// angle of the neighbourhood's flattest edges: the noise floor, which
  /// the creases of a crowded place (a thread's flanks, one triangle wide)
  /// do not raise as they raise the median (docs/features.md, "Local
  /// context").
  double localContextQuantile = 0.5;
  /// Add parallel_crease_deg (before the mesh context): the largest
  /// dihedral angle, degrees, of the edges at the two opposite vertices
  /// that run within 45 degrees of the edge's direction without touching
  /// it; 0 when there is none, 180 on border and non-manifold edges. A
  /// crease between two smooth surfaces has no such neighbour (0 between
  /// planes), a facet edge of a coarsely tessellated cylinder has the next
  /// facet edge, of the same angle: the dihedral angle alone cannot tell
  /// them apart (not in the paper; in no feature set: measured in
  /// docs/features.md, "Parallel crease").
  bool parallelCrease = false;
  /// Add the mean-normal angles (after the parallel crease, before the mesh
  /// context), at the MeanNormalFeatureScales smallest tangent-plane
  /// scales: mna_RR_deg (cos_mna_RR with cosines),
  /// fl::TangentPlaneAngles::meanNormalDegrees. The growing of
  /// the tangent-plane angle stops at its seeds where noise tilts single
  /// triangles by more than the acceptance angle (long skinny triangles,
  /// fine meshes), and there gives the dihedral angle at every scale; the
  /// angle of the vector areas of the two sides does not (not in the paper;
  /// docs/features.md, "Mean-normal angle").
  bool meanNormalAngle = false;
  /// Multiply every curvature by the radius of the ball it was measured in
  /// (Kmin r, Kmax r, Kmin Kmax r^2, ...) and compute the saliency on
  /// max(|Kmin| r, |Kmax| r): dimensionless values that do not change with
  /// the unit of the mesh, and that a crease gives the same at every radius
  /// and resolution (about 2 beta / pi for a straight crease of angle beta
  /// through the ball) instead of growing as 1 / r. The names get "_kr".
  bool scaleFreeCurvature = false;
  /// Not a choice but a fact about the mesh: the scale of its
  /// fl::CoordinateFrame when its points were moved there (the filters do).
  /// Curvatures per unit length (scaleFreeCurvature off) are then reported
  /// per unit length of the input, as if computed on its own coordinates.
  double frameScale = 1.0;
};

/// The feature sets a model can be trained on.
enum class EdgeFeatureSet
{
  /// The paper's 43 features: cosines, scales in % of the smallest
  /// bounding-box side, curvatures per unit length (EdgeFeatureParameters{}).
  Paper,
  /// The paper's features with the angles in degrees and the mesh-context
  /// feature (the default model of version 1 of the data set).
  Degrees,
  /// The default: invariant under rotation, translation, uniform scaling,
  /// renumbering and the orientation of the triangles (with the mesh
  /// oriented by fl::orientOutward), and defined at scales relative to the
  /// part: angles in degrees, scales in % of the surface's radius of
  /// gyration, dimensionless curvatures, mesh context (docs/features.md,
  /// "Invariant features").
  Invariant
};

/// "paper", "degrees", "invariant" (the CLI's names).
FEATURELINESFILTERS_EXPORT const char* edgeFeatureSetName(EdgeFeatureSet set);

/// Inverse of edgeFeatureSetName; false for an unknown name.
FEATURELINESFILTERS_EXPORT bool parseEdgeFeatureSet(const std::string& name, EdgeFeatureSet& out);

/// The parameters of a feature set.
FEATURELINESFILTERS_EXPORT EdgeFeatureParameters edgeFeatureSetParameters(EdgeFeatureSet set);

/// Empty when valid, else why not.
FEATURELINESFILTERS_EXPORT std::string checkEdgeFeatureParameters(const EdgeFeatureParameters& p);

/// The feature set and the variant of it (angle encoding, mesh context,
/// whether it is local and its quantile, curvature sign, parallel crease,
/// mean-normal angle) whose edgeFeatureNames are names, as a model file
/// lists them; false when no set gives these names. Sets are tried
/// invariant, degrees, paper; within a set, the set's own variant first
/// wins when two give the same names.
FEATURELINESFILTERS_EXPORT bool matchFeatureNames(
  const std::vector<std::string>& names, EdgeFeatureSet& set, EdgeFeatureParameters& parameters);

/// Per edge, the quantile q of the dihedral angles (degrees,
/// dihedralDegrees[e]) of the interior edges that touch the edge's
/// endpoints or a neighbour of them, the edge itself included: of their n
/// angles in increasing order, the one at index min(floor(q n), n - 1) (q
/// = 0.5: the median, the upper one of an even count). An edge without such
/// an interior edge gets that quantile of the mesh's interior dihedral
/// angles (0 when there is none). Depends on the topology and the angles
/// only: invariant by rigid motion, scale and renumbering.
FEATURELINESFILTERS_EXPORT std::vector<double> localDihedralQuantile(
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees, double q);

/// localDihedralQuantile with q = 0.5.
FEATURELINESFILTERS_EXPORT std::vector<double> localMedianDihedral(
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees);

/// The name of the local context feature of quantile q:
/// local_median_dihedral_deg for 0.5, local_qNN_dihedral_deg otherwise.
FEATURELINESFILTERS_EXPORT std::string localContextName(double q);

/// The feature names, in vector order. With the default parameters, the 43
/// names of version EdgeFeatureVersion:
///   cos_dihedral, cos_opposite_vertex_normals, min_cos_dihedral_at_vertices,
///   normal_variation, cos_tpa_04, cos_tpa_07, ..., cos_tpa_28, then for each
///   curvature scale RR in 01, 05, 09, 13, 17: kmin_RR, kmax_RR, kgauss_RR
///   (Kmin Kmax), kmean_RR ((Kmin + Kmax) / 2), kmax_minus_kmin_RR, and last
///   saliency_01, ..., saliency_17.
/// A scale is written with two digits when it is a whole number below 100,
/// otherwise as %g with '.' -> 'p'; "_diag" or "_edge" follows it when the
/// reference is the diagonal or the mean edge length, and "_abs" follows the
/// curvature names with absolute curvatures, "_mean" the saliency names
/// with SaliencyCurvature::Mean. With AngleEncoding::Degrees the first five
/// kinds are dihedral_deg, opposite_vertex_normals_deg,
/// max_dihedral_at_vertices_deg, normal_variation_deg and tpa_RR_deg;
/// parallelCrease appends parallel_crease_deg and meshContext then
/// mesh_median_dihedral_deg (localContextName(localContextQuantile) with
/// localContext). Names thus change with the scales, their reference and
/// the variant of a measure, and a model refuses such features; the finer
/// parameters (acceptance angle, minimum radii, ...) are recorded in the
/// field data of vtkEdgeFeatureVector's output.
FEATURELINESFILTERS_EXPORT std::vector<std::string> edgeFeatureNames(
  const EdgeFeatureParameters& parameters = {});

/// Group of every feature, in vector order.
FEATURELINESFILTERS_EXPORT std::vector<EdgeFeatureGroup> edgeFeatureGroups(
  const EdgeFeatureParameters& parameters = {});

/// Wall time of each group (seconds), for the benchmark.
struct FEATURELINESFILTERS_EXPORT EdgeFeatureTimings
{
  double firstFour = 0.0; ///< with the parallel crease
  double tangentPlane = 0.0;
  double curvature = 0.0; ///< normal-cycle tree and the per-vertex tensors
  double saliency = 0.0;
  double assembly = 0.0; ///< per-edge means of the per-vertex values
};

struct FEATURELINESFILTERS_EXPORT EdgeFeatures
{
  std::vector<std::string> names;
  std::size_t numberOfFeatures = 0;
  /// Edge-major: values[e * numberOfFeatures + i], raw (unscaled).
  std::vector<double> values;
  /// Unsigned dihedral angle of every edge, degrees (180 on borders).
  std::vector<double> dihedralAngles;
  /// The estimator's angles in degrees, as fl::estimateTangentPlaneAngles.
  TangentPlaneAngles tangentPlaneAngles;
  /// Length the scales refer to, and the nominal curvature ball radii.
  double referenceLength = 0.0;
  std::vector<double> curvatureRadii;
  EdgeFeatureTimings timings;
  /// Process CPU time (all threads) of each group, for benchmarks on a
  /// shared machine; includes other threads of the process.
  EdgeFeatureTimings cpuTimings;

  double at(std::size_t e, std::size_t i) const { return values[e * numberOfFeatures + i]; }
};

/// Computes every feature of every edge. Per-vertex quantities (vertex
/// normals, normal variation, curvature tensors and saliency at each
/// curvature scale) are computed once for all vertices and averaged over the
/// two endpoints of each edge; everything runs in parallel with
/// fl::parallelFor and does not depend on the number of threads. progress,
/// when given, is called on the calling thread with the fraction done.
/// Throws std::invalid_argument when the parameters are invalid or edges and
/// geometry do not belong to mesh.
FEATURELINESFILTERS_EXPORT EdgeFeatures computeEdgeFeatures(const TriangleMesh& mesh,
  const MeshEdges& edges, const TriangleGeometry& geometry,
  const EdgeFeatureParameters& parameters = {}, const std::function<void(double)>& progress = {});

/// Area-weighted vertex normals (unit; zero at a vertex whose weighted sum
/// vanishes or that has no triangle) from the given triangle normals.
FEATURELINESFILTERS_EXPORT std::vector<Vec3> areaWeightedVertexNormals(const TriangleMesh& mesh,
  const MeshEdges& edges, const std::vector<Vec3>& triangleNormals,
  const std::vector<double>& areas);

/// Normal variation of Lee and Lee 2002 at every vertex: min over the
/// triangles f around v (of non-zero area) of n_v . n_f; 1 at vertices with
/// no such triangle, -1 where n_v vanishes although triangles have area.
FEATURELINESFILTERS_EXPORT std::vector<double> normalVariation(const TriangleMesh& mesh,
  const MeshEdges& edges, const std::vector<Vec3>& triangleNormals,
  const std::vector<double>& areas, const std::vector<Vec3>& vertexNormals);

// ---------------------------------------------------------------------------
// Feature ranking.

/// F-score of Chen and Lin (2006) of every column of samples (row-major,
/// featureCount columns), labels 0/1 per row:
///   F = ((m+ - m)^2 + (m- - m)^2) / (s+^2 + s-^2)
/// with m, m+, m- the means over all, positive and negative rows and s+^2,
/// s-^2 the sample variances (divided by n+ - 1, n- - 1) of each class.
/// A column with a zero denominator scores 0 when its numerator is 0 too
/// (constant feature) and +infinity otherwise (the classes are separated
/// by constant values). NaN for every column when a class has fewer than
/// two rows.
FEATURELINESFILTERS_EXPORT std::vector<double> fScores(const std::vector<double>& samples,
  std::size_t featureCount, const std::vector<std::uint8_t>& labels);

/// Min, max, mean and sample standard deviation (divided by n - 1) of the
/// finite values of a set (the statistics of the paper's Table 1).
struct FEATURELINESFILTERS_EXPORT SummaryStatistics
{
  std::size_t count = 0; ///< finite values used
  double minimum = 0.0;
  double maximum = 0.0;
  double mean = 0.0;
  double sdev = 0.0; ///< 0 for a single value
};

FEATURELINESFILTERS_EXPORT SummaryStatistics summarize(const std::vector<double>& values);

} // namespace fl

#endif
