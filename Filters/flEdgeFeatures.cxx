// SPDX-License-Identifier: BSD-3-Clause
#include "flEdgeFeatures.h"

#include "flBatchedFor.h"
#include "flMath.h"
#include "flParallel.h"
#include "flStopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace fl
{

namespace
{
/// Measures of the curvature group, in vector order within one scale.
const char* const CurvatureMeasures[] = { "kmin", "kmax", "kgauss", "kmean", "kmax_minus_kmin" };
constexpr std::size_t NumberOfCurvatureMeasures = 5;
constexpr std::size_t NumberOfFirstFeatures = 4;

std::string scaleTag(double scale, ScaleReference reference)
{
  char buffer[64];
  const double rounded = std::round(scale);
  if (rounded == scale && scale >= 0.0 && scale < 100.0)
  {
    std::snprintf(buffer, sizeof buffer, "%02d", static_cast<int>(rounded));
  }
  else
  {
    std::snprintf(buffer, sizeof buffer, "%g", scale);
    for (char* c = buffer; *c; ++c)
    {
      if (*c == '.')
      {
        *c = 'p';
      }
    }
  }
  std::string tag = buffer;
  switch (reference)
  {
    case ScaleReference::SmallestSide:
      break;
    case ScaleReference::Diagonal:
      tag += "_diag";
      break;
    case ScaleReference::MeanEdgeLength:
      tag += "_edge";
      break;
    case ScaleReference::GyrationRadius:
      tag += "_rg";
      break;
  }
  return tag;
}

/// cos of an angle in degrees, exact at the conventional 0 and 180.
double cosDegrees(double degrees)
{
  if (degrees == 180.0)
  {
    return -1.0;
  }
  if (degrees == 0.0)
  {
    return 1.0;
  }
  return std::cos(degrees * RadiansPerDegree);
}

/// Element q of angles, the one at index min(floor(q n), n - 1) in
/// increasing order (q = 0.5: the upper middle); angles is reordered.
double quantileOf(std::vector<double>& angles, double q)
{
  const std::size_t n = angles.size();
  const std::size_t k = std::min(static_cast<std::size_t>(q * static_cast<double>(n)), n - 1);
  const auto at = angles.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(angles.begin(), at, angles.end());
  return *at;
}

/// Quantile q of the dihedral angles of the edges with two triangles (0
/// when none); the median (q = 0.5): flat regions dominate it, so it
/// measures the angle that noise and tessellation give an edge that is not
/// a crease.
double interiorDihedralQuantile(
  const MeshEdges& edges, const std::vector<double>& dihedral, double q = 0.5)
{
  std::vector<double> interior;
  interior.reserve(dihedral.size());
  for (std::size_t e = 0; e < dihedral.size(); ++e)
  {
    if (edges.types[e] == InteriorEdge)
    {
      interior.push_back(dihedral[e]);
    }
  }
  return interior.empty() ? 0.0 : quantileOf(interior, q);
}

/// The angle in degrees of a cosine, clamped to [-1, 1].
double acosDegrees(double c)
{
  return std::acos(std::max(-1.0, std::min(1.0, c))) / RadiansPerDegree;
}

/// Where each group's columns are in a row of EdgeFeatures::values, in
/// vector order (the order of edgeFeatureNames and edgeFeatureGroups).
struct ColumnLayout
{
  std::size_t firstFour = 0;       ///< NumberOfFirstFeatures columns
  std::size_t tangentPlane = 0;    ///< one per tangent-plane scale
  std::size_t curvature = 0;       ///< NumberOfCurvatureMeasures per curvature scale
  std::size_t saliency = 0;        ///< one per curvature scale
  std::size_t parallelCrease = 0;  ///< when hasParallelCrease
  std::size_t meanNormal = 0;      ///< meanNormalCount columns
  std::size_t meanNormalCount = 0; ///< 0 without the mean-normal angles
  std::size_t meshContext = 0;     ///< when hasMeshContext
  bool hasParallelCrease = false;
  bool hasMeshContext = false;
  std::size_t count = 0; ///< columns in a row

  /// Column of curvature measure c (CurvatureMeasures) at curvature scale s.
  std::size_t curvatureColumn(std::size_t s, std::size_t c) const
  {
    return this->curvature + s * NumberOfCurvatureMeasures + c;
  }
};

/// The mean-normal angles are features at the smallest tangent-plane
/// scales only (EdgeFeatureParameters::meanNormalAngle).
std::size_t meanNormalScales(const EdgeFeatureParameters& parameters)
{
  return std::min(MeanNormalFeatureScales, parameters.tangentPlane.scales.size());
}

ColumnLayout columnLayout(const EdgeFeatureParameters& parameters)
{
  ColumnLayout layout;
  layout.firstFour = 0;
  layout.tangentPlane = layout.firstFour + NumberOfFirstFeatures;
  layout.curvature = layout.tangentPlane + parameters.tangentPlane.scales.size();
  layout.saliency =
    layout.curvature + NumberOfCurvatureMeasures * parameters.curvatureScales.size();
  std::size_t next = layout.saliency + parameters.curvatureScales.size();
  layout.hasParallelCrease = parameters.parallelCrease;
  if (layout.hasParallelCrease)
  {
    layout.parallelCrease = next++;
  }
  layout.meanNormal = next;
  layout.meanNormalCount = parameters.meanNormalAngle ? meanNormalScales(parameters) : 0;
  next += layout.meanNormalCount;
  layout.hasMeshContext = parameters.meshContext;
  if (layout.hasMeshContext)
  {
    layout.meshContext = next++;
  }
  layout.count = next;
  return layout;
}
} // namespace

const char* edgeFeatureGroupName(EdgeFeatureGroup group)
{
  switch (group)
  {
    case EdgeFeatureGroup::FirstFour:
      return "first four";
    case EdgeFeatureGroup::TangentPlane:
      return "tangent plane";
    case EdgeFeatureGroup::Curvature:
      return "curvature";
    case EdgeFeatureGroup::Saliency:
      return "saliency";
    case EdgeFeatureGroup::ParallelCrease:
      return "parallel crease";
    case EdgeFeatureGroup::MeanNormal:
      return "mean normal";
    case EdgeFeatureGroup::MeshContext:
      return "mesh context";
  }
  return "unknown";
}

std::string checkEdgeFeatureParameters(const EdgeFeatureParameters& p)
{
  std::string problem = checkTangentPlaneAngleParameters(p.tangentPlane);
  if (!problem.empty())
  {
    return problem;
  }
  if (p.curvatureScales.empty())
  {
    return "no curvature scale";
  }
  for (std::size_t i = 0; i < p.curvatureScales.size(); ++i)
  {
    const double s = p.curvatureScales[i];
    if (!(s > 0.0) || !std::isfinite(s))
    {
      std::ostringstream msg;
      msg << "curvature scale " << i + 1 << " must be a finite number > 0, got " << s;
      return msg.str();
    }
    if (i > 0 && !(s > p.curvatureScales[i - 1]))
    {
      return "the curvature scales must be strictly increasing";
    }
  }
  problem = checkCurvatureParameters(p.curvature);
  if (!problem.empty())
  {
    return problem;
  }
  // A whole percentage, so that the feature's name gives it back.
  const double percent = 100 * p.localContextQuantile;
  if (!(percent >= 1 && percent <= 99) || std::abs(percent - std::round(percent)) > 1e-9)
  {
    std::ostringstream msg;
    msg << "the local context quantile must be a whole percentage from 0.01 to 0.99, got "
        << p.localContextQuantile;
    return msg.str();
  }
  return checkSaliencyParameters(p.saliency);
}

namespace
{
/// The local context quantile that the last of names gives: the q of
/// localContextName(q) for the whole percentages q, else 0.5.
double contextQuantileOfNames(const std::vector<std::string>& names)
{
  for (int percent = 1; !names.empty() && percent <= 99; ++percent)
  {
    if (names.back() == localContextName(percent / 100.0))
    {
      return percent / 100.0;
    }
  }
  return 0.5;
}
} // namespace

bool matchFeatureNames(
  const std::vector<std::string>& names, EdgeFeatureSet& set, EdgeFeatureParameters& parameters)
{
  const double quantile = contextQuantileOfNames(names);
  for (EdgeFeatureSet candidate :
    { EdgeFeatureSet::Invariant, EdgeFeatureSet::Degrees, EdgeFeatureSet::Paper })
  {
    const EdgeFeatureParameters own = edgeFeatureSetParameters(candidate);
    for (AngleEncoding angles : { AngleEncoding::Degrees, AngleEncoding::Cosine })
    {
      for (bool context : { true, false })
      {
        for (CurvatureSign sign : { CurvatureSign::Signed, CurvatureSign::Absolute })
        {
          for (bool parallel : { true, false })
          {
            for (bool meanNormal : { own.meanNormalAngle, !own.meanNormalAngle })
            {
              for (bool local : { own.localContext, !own.localContext })
              {
                EdgeFeatureParameters p = own;
                p.angles = angles;
                p.meshContext = context;
                p.localContext = local;
                p.localContextQuantile = quantile;
                p.curvature.sign = sign;
                p.parallelCrease = parallel;
                p.meanNormalAngle = meanNormal;
                if (names == edgeFeatureNames(p))
                {
                  set = candidate;
                  parameters = p;
                  return true;
                }
              }
            }
          }
        }
      }
    }
  }
  return false;
}

std::vector<std::string> edgeFeatureNames(const EdgeFeatureParameters& parameters)
{
  const bool degrees = parameters.angles == AngleEncoding::Degrees;
  std::vector<std::string> names =
    degrees ? std::vector<std::string>{ "dihedral_deg", "opposite_vertex_normals_deg",
      "max_dihedral_at_vertices_deg", "normal_variation_deg" }
            : std::vector<std::string>{ "cos_dihedral", "cos_opposite_vertex_normals",
                "min_cos_dihedral_at_vertices", "normal_variation" };
  const ScaleReference reference = parameters.tangentPlane.reference;
  for (double s : parameters.tangentPlane.scales)
  {
    names.push_back(
      degrees ? "tpa_" + scaleTag(s, reference) + "_deg" : "cos_tpa_" + scaleTag(s, reference));
  }
  const std::string curvatureSuffix =
    std::string(parameters.curvature.sign == CurvatureSign::Absolute ? "_abs" : "") +
    (parameters.scaleFreeCurvature ? "_kr" : "");
  for (double s : parameters.curvatureScales)
  {
    for (const char* measure : CurvatureMeasures)
    {
      names.push_back(std::string(measure) + "_" + scaleTag(s, reference) + curvatureSuffix);
    }
  }
  const std::string saliencySuffix =
    parameters.saliencyCurvature == SaliencyCurvature::Mean ? "_mean" : "";
  for (double s : parameters.curvatureScales)
  {
    names.push_back("saliency_" + scaleTag(s, reference) + curvatureSuffix + saliencySuffix);
  }
  if (parameters.parallelCrease)
  {
    names.emplace_back("parallel_crease_deg");
  }
  if (parameters.meanNormalAngle)
  {
    for (std::size_t k = 0; k < meanNormalScales(parameters); ++k)
    {
      const double s = parameters.tangentPlane.scales[k];
      names.push_back(
        degrees ? "mna_" + scaleTag(s, reference) + "_deg" : "cos_mna_" + scaleTag(s, reference));
    }
  }
  if (parameters.meshContext)
  {
    names.emplace_back(parameters.localContext ? localContextName(parameters.localContextQuantile)
                                               : "mesh_median_dihedral_deg");
  }
  return names;
}

const char* edgeFeatureSetName(EdgeFeatureSet set)
{
  switch (set)
  {
    case EdgeFeatureSet::Paper:
      return "paper";
    case EdgeFeatureSet::Degrees:
      return "degrees";
    case EdgeFeatureSet::Invariant:
      return "invariant";
  }
  return "unknown";
}

bool parseEdgeFeatureSet(const std::string& name, EdgeFeatureSet& out)
{
  for (EdgeFeatureSet set :
    { EdgeFeatureSet::Paper, EdgeFeatureSet::Degrees, EdgeFeatureSet::Invariant })
  {
    if (name == edgeFeatureSetName(set))
    {
      out = set;
      return true;
    }
  }
  return false;
}

EdgeFeatureParameters edgeFeatureSetParameters(EdgeFeatureSet set)
{
  EdgeFeatureParameters p;
  if (set == EdgeFeatureSet::Paper)
  {
    return p;
  }
  p.angles = AngleEncoding::Degrees;
  p.meshContext = true;
  if (set == EdgeFeatureSet::Invariant)
  {
    // The noise around each edge rather than over the whole mesh: finely
    // meshed places of a part are noisier than its long creases
    // (docs/features.md, "Local context").
    p.localContext = true;
    // About the paper's balls on a compact part (the radius of gyration of a
    // cube's surface is 0.65 times its side), without its collapse on thin
    // ones (docs/features.md, "Scale reference").
    p.tangentPlane.reference = ScaleReference::GyrationRadius;
    p.tangentPlane.scales = { 2, 4, 6, 8, 10, 12, 14, 16, 18 };
    // The spheres hold a fixed sample beyond about 512 triangles: the cost
    // per edge then grows with the log of the resolution, not linearly
    // (docs/tangent-plane-angle.md, "Sampled spheres").
    p.tangentPlane.sampleBudget = DefaultTangentPlaneSampleBudget;
    // Spheres on one planar face and ball boundaries across planar faces
    // cost nothing, within stated bounds (docs/features.md, "Approximate
    // neighbourhoods"); a budget of 0 turns these off too.
    p.tangentPlane.flatTolerance = DefaultTangentPlaneFlatTolerance;
    p.tangentPlane.ringThinning = DefaultTangentPlaneRingThinning;
    p.curvature.skipTolerance = DefaultCurvatureSkipTolerance;
    p.saliency.nodeTolerance = DefaultSaliencyNodeTolerance;
    p.saliency.cutTolerance = DefaultSaliencyCutTolerance;
    p.curvatureScales = { 1, 3, 6, 9, 12 };
    p.scaleFreeCurvature = true;
    // Over pi r^2 and without a minimum radius, K r of a straight crease of
    // angle beta through the ball is 2 beta / pi whether the ball holds many
    // rings or lies inside the first (it then sees the edges at the vertex
    // alone): the smallest scales do not explode on fine meshes nor follow
    // the long edges of CAD exports (docs/features.md, "Invariant features").
    p.curvature.area = BallArea::Disc;
    p.curvature.minimumRadiusFactor = 0.0;
    // |Kmin| <= |Kmax|: a concave crease reads as the convex one of the same
    // angle, so that the many convex creases of the training parts teach
    // both (signed, concave creases among crowded features were missed:
    // docs/features.md, "Invariant features").
    p.curvature.sign = CurvatureSign::Absolute;
    // Not the parallel crease: it lowered the noisy F1 of held-out models
    // and did not raise the clean one (docs/features.md, "Parallel crease").
  }
  return p;
}

std::vector<EdgeFeatureGroup> edgeFeatureGroups(const EdgeFeatureParameters& parameters)
{
  const ColumnLayout layout = columnLayout(parameters);
  std::vector<EdgeFeatureGroup> groups(layout.count, EdgeFeatureGroup::FirstFour);
  std::fill(groups.begin() + static_cast<std::ptrdiff_t>(layout.tangentPlane),
    groups.begin() + static_cast<std::ptrdiff_t>(layout.curvature), EdgeFeatureGroup::TangentPlane);
  std::fill(groups.begin() + static_cast<std::ptrdiff_t>(layout.curvature),
    groups.begin() + static_cast<std::ptrdiff_t>(layout.saliency), EdgeFeatureGroup::Curvature);
  std::fill(groups.begin() + static_cast<std::ptrdiff_t>(layout.saliency),
    groups.begin() +
      static_cast<std::ptrdiff_t>(layout.saliency + parameters.curvatureScales.size()),
    EdgeFeatureGroup::Saliency);
  if (layout.hasParallelCrease)
  {
    groups[layout.parallelCrease] = EdgeFeatureGroup::ParallelCrease;
  }
  std::fill_n(groups.begin() + static_cast<std::ptrdiff_t>(layout.meanNormal),
    layout.meanNormalCount, EdgeFeatureGroup::MeanNormal);
  if (layout.hasMeshContext)
  {
    groups[layout.meshContext] = EdgeFeatureGroup::MeshContext;
  }
  return groups;
}

std::vector<Vec3> areaWeightedVertexNormals(const TriangleMesh& mesh, const MeshEdges& edges,
  const std::vector<Vec3>& triangleNormals, const std::vector<double>& areas)
{
  const std::size_t n = mesh.points.size();
  std::vector<Vec3> normals(n, Vec3::Zero());
  parallelFor(0, n,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        // Every triangle at v has exactly two edges at v: each one is added
        // twice, which the normalisation removes.
        Vec3 sum = Vec3::Zero();
        for (std::int32_t k = edges.vertexOffsets[v]; k < edges.vertexOffsets[v + 1]; ++k)
        {
          const std::int32_t e = edges.vertexEdges[k];
          for (int j = 0; j < edges.triangleCount(e); ++j)
          {
            const std::int32_t t = edges.triangle(e, j);
            sum += areas[t] * triangleNormals[t];
          }
        }
        const double length = sum.norm();
        normals[v] = length > 0.0 ? Vec3(sum / length) : Vec3::Zero();
      }
    });
  return normals;
}

std::vector<double> normalVariation(const TriangleMesh& mesh, const MeshEdges& edges,
  const std::vector<Vec3>& triangleNormals, const std::vector<double>& areas,
  const std::vector<Vec3>& vertexNormals)
{
  const std::size_t n = mesh.points.size();
  std::vector<double> variation(n, 1.0);
  parallelFor(0, n,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        const bool vanished = vertexNormals[v].squaredNorm() == 0.0;
        double lowest = 1.0;
        for (std::int32_t k = edges.vertexOffsets[v]; k < edges.vertexOffsets[v + 1]; ++k)
        {
          const std::int32_t e = edges.vertexEdges[k];
          for (int j = 0; j < edges.triangleCount(e); ++j)
          {
            const std::int32_t t = edges.triangle(e, j);
            if (areas[t] > 0.0)
            {
              lowest = vanished ? -1.0 : std::min(lowest, vertexNormals[v].dot(triangleNormals[t]));
            }
          }
        }
        variation[v] = std::max(-1.0, std::min(1.0, lowest));
      }
    });
  return variation;
}

namespace
{
using Progress = std::function<void(double)>;

/// The first four (and the dihedral angles of out): cos dihedral, opposite
/// vertex normals, min cos dihedral at the endpoints, normal variation.
void addFirstFourColumns(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const EdgeFeatureParameters& parameters,
  const ColumnLayout& layout, EdgeFeatures& out)
{
  const std::size_t nf = layout.count;
  const std::size_t ne = edges.size();
  const bool degrees = parameters.angles == AngleEncoding::Degrees;
  out.dihedralAngles = computeDihedralAngles(edges, geometry);
  std::vector<double> cosDihedral(ne);
  for (std::size_t e = 0; e < ne; ++e)
  {
    cosDihedral[e] = cosDegrees(out.dihedralAngles[e]);
  }
  const std::vector<Vec3> orientedNormals = consistentlyOrientedNormals(edges, geometry);
  const std::vector<Vec3> vertexNormals =
    areaWeightedVertexNormals(mesh, edges, orientedNormals, geometry.areas);
  const std::vector<double> variation =
    normalVariation(mesh, edges, orientedNormals, geometry.areas, vertexNormals);
  const std::size_t np = mesh.points.size();
  std::vector<double> minCos(np, 1.0);
  parallelFor(0, np,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        double lowest = 1.0;
        for (std::int32_t k = edges.vertexOffsets[v]; k < edges.vertexOffsets[v + 1]; ++k)
        {
          lowest = std::min(lowest, cosDihedral[edges.vertexEdges[k]]);
        }
        minCos[v] = lowest;
      }
    });
  parallelFor(0, ne,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t e = begin; e < end; ++e)
      {
        double* row = &out.values[e * nf + layout.firstFour];
        const std::int32_t a = edges.vertices[e][0];
        const std::int32_t b = edges.vertices[e][1];
        double opposite = -1.0;
        if (edges.types[e] == InteriorEdge)
        {
          const Vec3& n0 = vertexNormals[edges.opposite(e, 0)];
          const Vec3& n1 = vertexNormals[edges.opposite(e, 1)];
          opposite = (n0.squaredNorm() > 0.0 && n1.squaredNorm() > 0.0)
                       ? std::max(-1.0, std::min(1.0, n0.dot(n1)))
                       : 0.0;
        }
        if (degrees)
        {
          // The same four measures as angles; each endpoint's value is
          // converted before the mean, as the mean is taken per endpoint.
          row[0] = out.dihedralAngles[e];
          row[1] = acosDegrees(opposite);
          row[2] = 0.5 * (acosDegrees(minCos[a]) + acosDegrees(minCos[b]));
          row[3] = 0.5 * (acosDegrees(variation[a]) + acosDegrees(variation[b]));
        }
        else
        {
          row[0] = cosDihedral[e];
          row[1] = opposite;
          row[2] = 0.5 * (minCos[a] + minCos[b]);
          row[3] = 0.5 * (variation[a] + variation[b]);
        }
      }
    });
}

/// EdgeFeatureParameters::parallelCrease, from out.dihedralAngles.
void addParallelCreaseColumn(
  const TriangleMesh& mesh, const MeshEdges& edges, const ColumnLayout& layout, EdgeFeatures& out)
{
  const std::vector<double> parallel = parallelCreaseAngles(mesh.points, edges, out.dihedralAngles);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    out.values[e * layout.count + layout.parallelCrease] = parallel[e];
  }
}

/// The tangent-plane angles (and out.tangentPlaneAngles), one column per
/// scale; progress goes from 0 to 1.
void addTangentPlaneColumns(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const EdgeFeatureParameters& parameters,
  const ColumnLayout& layout, EdgeFeatures& out, const Progress& progress)
{
  const std::size_t nf = layout.count;
  const std::size_t nScales = parameters.tangentPlane.scales.size();
  const bool degrees = parameters.angles == AngleEncoding::Degrees;
  TangentPlaneAngleParameters estimator = parameters.tangentPlane;
  estimator.meanNormalAngles = layout.meanNormalCount > 0;
  out.tangentPlaneAngles = estimateTangentPlaneAngles(mesh, edges, geometry, estimator, progress);
  const std::vector<double>& mean = out.tangentPlaneAngles.meanNormalDegrees;
  parallelFor(0, edges.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t e = begin; e < end; ++e)
      {
        for (std::size_t s = 0; s < nScales; ++s)
        {
          const double angle = out.tangentPlaneAngles.at(e, s);
          out.values[e * nf + layout.tangentPlane + s] = degrees ? angle : cosDegrees(angle);
          if (s < layout.meanNormalCount)
          {
            const double m = mean[e * nScales + s];
            out.values[e * nf + layout.meanNormal + s] = degrees ? m : cosDegrees(m);
          }
        }
      }
    });
}

/// The curvature measures of every vertex at one scale (perVertex, vertex
/// major, NumberOfCurvatureMeasures each) and the value the saliency is
/// computed on (measure).
void vertexCurvatureMeasures(const VertexCurvatures& k, const EdgeFeatureParameters& parameters,
  std::vector<double>& perVertex, std::vector<double>& measure)
{
  parallelFor(0, measure.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        // Frame curvature = input curvature / frameScale.
        const double unit = parameters.scaleFreeCurvature ? k.radius[v] : parameters.frameScale;
        const double kmin = unit * k.kmin[v], kmax = unit * k.kmax[v];
        double* m = &perVertex[v * NumberOfCurvatureMeasures];
        m[0] = kmin;
        m[1] = kmax;
        m[2] = kmin * kmax;
        m[3] = 0.5 * (kmin + kmax);
        m[4] = kmax - kmin;
        measure[v] = parameters.saliencyCurvature == SaliencyCurvature::Mean
                       ? m[3]
                       : std::max(std::abs(kmin), std::abs(kmax));
      }
    });
}

/// Per-edge means of the per-vertex curvature measures and saliency of
/// curvature scale s.
void addCurvatureAndSaliencyColumns(const MeshEdges& edges, const ColumnLayout& layout,
  std::size_t s, const std::vector<double>& perVertex, const std::vector<double>& saliency,
  EdgeFeatures& out)
{
  const std::size_t nf = layout.count;
  parallelFor(0, edges.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t e = begin; e < end; ++e)
      {
        const std::int32_t a = edges.vertices[e][0];
        const std::int32_t b = edges.vertices[e][1];
        double* row = &out.values[e * nf];
        for (std::size_t c = 0; c < NumberOfCurvatureMeasures; ++c)
        {
          row[layout.curvatureColumn(s, c)] = 0.5 * (perVertex[a * NumberOfCurvatureMeasures + c] +
                                                      perVertex[b * NumberOfCurvatureMeasures + c]);
        }
        row[layout.saliency + s] = 0.5 * (saliency[a] + saliency[b]);
      }
    });
}

/// The curvature and saliency groups (and out.referenceLength,
/// out.curvatureRadii), per vertex once per scale; progress from first to
/// first + span.
void addCurvatureAndSaliency(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const EdgeFeatureParameters& parameters,
  const ColumnLayout& layout, EdgeFeatures& out, const Progress& report, double first, double span)
{
  out.referenceLength = scaleReferenceLength(mesh, edges, parameters.tangentPlane.reference);
  {
    TangentPlaneAngleParameters scales = parameters.tangentPlane;
    scales.scales = parameters.curvatureScales;
    out.curvatureRadii = scaleRadii(scales, out.referenceLength);
  }
  // Without a sample budget every neighbourhood is computed exactly: the
  // reference the approximations are measured against.
  CurvatureParameters curvature = parameters.curvature;
  SaliencyParameters saliencyParameters = parameters.saliency;
  if (parameters.tangentPlane.sampleBudget == 0)
  {
    curvature.skipTolerance = 0.0;
    saliencyParameters.nodeTolerance = 0.0;
    saliencyParameters.cutTolerance = 0.0;
  }
  Stopwatch watch;
  const NormalCycle cycle(mesh, edges, geometry);
  watch.addTo(out.timings.curvature, out.cpuTimings.curvature);
  const std::size_t np = mesh.points.size();
  const std::size_t nScales = parameters.curvatureScales.size();
  std::vector<double> perVertex(np * NumberOfCurvatureMeasures);
  std::vector<double> measure(np);
  // The saliency's tree is built at the first scale, its values replaced at
  // the next ones: every scale's balls have the same centres.
  std::unique_ptr<GaussianMean> gaussian;
  const double step = span / static_cast<double>(nScales);
  for (std::size_t s = 0; s < nScales; ++s)
  {
    const double base = first + step * static_cast<double>(s);
    watch.restart();
    const VertexCurvatures k = computeVertexCurvatures(
      mesh, cycle, out.curvatureRadii[s], curvature, report, base, base + 0.6 * step);
    vertexCurvatureMeasures(k, parameters, perVertex, measure);
    watch.addTo(out.timings.curvature, out.cpuTimings.curvature);

    watch.restart();
    if (!gaussian)
    {
      gaussian = std::make_unique<GaussianMean>(mesh.points, measure, saliencyPoints(k.radius),
        saliencyParameters.nodeTolerance, saliencyParameters.cutTolerance);
    }
    else
    {
      gaussian->setValues(measure);
    }
    const std::vector<double> saliency = computeSaliency(
      mesh, *gaussian, k.radius, saliencyParameters, report, base + 0.6 * step, base + step);
    watch.addTo(out.timings.saliency, out.cpuTimings.saliency);

    watch.restart();
    addCurvatureAndSaliencyColumns(edges, layout, s, perVertex, saliency, out);
    watch.addTo(out.timings.assembly, out.cpuTimings.assembly);
  }
}

/// EdgeFeatureParameters::meshContext (and localContext), from
/// out.dihedralAngles.
void addMeshContextColumn(const MeshEdges& edges, const EdgeFeatureParameters& parameters,
  const ColumnLayout& layout, EdgeFeatures& out)
{
  if (parameters.localContext)
  {
    const std::vector<double> context =
      localDihedralQuantile(edges, out.dihedralAngles, parameters.localContextQuantile);
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      out.values[e * layout.count + layout.meshContext] = context[e];
    }
    return;
  }
  const double median = interiorDihedralQuantile(edges, out.dihedralAngles);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    out.values[e * layout.count + layout.meshContext] = median;
  }
}
} // namespace

namespace
{
/// The edges that touch e's endpoints or a vertex joined to one of them,
/// sorted and unique, into ring (vertices is scratch space).
void neighbourhoodEdges(const MeshEdges& edges, std::size_t e, std::vector<std::int32_t>& vertices,
  std::vector<std::int32_t>& ring)
{
  const std::array<std::int32_t, 2> ends = edges.vertices[e];
  vertices.assign(ends.begin(), ends.end());
  for (std::int32_t v : ends)
  {
    for (std::int32_t k = edges.vertexOffsets[v]; k < edges.vertexOffsets[v + 1]; ++k)
    {
      vertices.push_back(edges.otherVertex(edges.vertexEdges[k], v));
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  ring.clear();
  for (std::int32_t v : vertices)
  {
    ring.insert(ring.end(), edges.vertexEdges.begin() + edges.vertexOffsets[v],
      edges.vertexEdges.begin() + edges.vertexOffsets[v + 1]);
  }
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
}
} // namespace

std::vector<double> localDihedralQuantile(
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees, double q)
{
  // NaN until the edge's neighbourhood gives a quantile: the mesh's, which
  // copies every angle, is computed only for the rare edges whose
  // neighbourhood has no interior edge.
  std::vector<double> out(edges.size(), std::numeric_limits<double>::quiet_NaN());
  parallelFor(0, edges.size(),
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::int32_t> vertices;
      std::vector<std::int32_t> ring;
      std::vector<double> angles;
      for (std::size_t e = begin; e < end; ++e)
      {
        neighbourhoodEdges(edges, e, vertices, ring);
        angles.clear();
        for (std::int32_t f : ring)
        {
          if (edges.types[f] == InteriorEdge)
          {
            angles.push_back(dihedralDegrees[f]);
          }
        }
        if (!angles.empty())
        {
          out[e] = quantileOf(angles, q);
        }
      }
    });
  if (std::any_of(out.begin(), out.end(), [](double m) { return std::isnan(m); }))
  {
    const double fallback = interiorDihedralQuantile(edges, dihedralDegrees, q);
    std::replace_if(
      out.begin(), out.end(), [](double m) { return std::isnan(m); }, fallback);
  }
  return out;
}

std::vector<double> localMedianDihedral(
  const MeshEdges& edges, const std::vector<double>& dihedralDegrees)
{
  return localDihedralQuantile(edges, dihedralDegrees, 0.5);
}

std::string localContextName(double q)
{
  if (q == 0.5)
  {
    return "local_median_dihedral_deg";
  }
  char name[32];
  std::snprintf(
    name, sizeof(name), "local_q%02d_dihedral_deg", static_cast<int>(std::lround(100 * q)));
  return name;
}

EdgeFeatures computeEdgeFeatures(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const EdgeFeatureParameters& parameters,
  const std::function<void(double)>& progress)
{
  const std::string problem = checkEdgeFeatureParameters(parameters);
  if (!problem.empty())
  {
    throw std::invalid_argument(problem);
  }
  if (edges.vertexOffsets.size() != mesh.points.size() + 1 ||
      edges.triangleEdges.size() != mesh.triangles.size() ||
      geometry.normals.size() != mesh.triangles.size() ||
      geometry.areas.size() != mesh.triangles.size())
  {
    throw std::invalid_argument("edges and triangle geometry do not belong to the mesh");
  }
  auto report = [&](double fraction)
  {
    if (progress)
    {
      progress(fraction);
    }
  };

  EdgeFeatures out;
  out.names = edgeFeatureNames(parameters);
  out.numberOfFeatures = out.names.size();
  const ColumnLayout layout = columnLayout(parameters);
  if (layout.count != out.numberOfFeatures)
  {
    throw std::logic_error("the feature names and the column layout disagree");
  }
  out.values.assign(edges.size() * layout.count, 0.0);

  Stopwatch watch;
  addFirstFourColumns(mesh, edges, geometry, parameters, layout, out);
  if (layout.hasParallelCrease)
  {
    addParallelCreaseColumn(mesh, edges, layout, out);
  }
  watch.addTo(out.timings.firstFour, out.cpuTimings.firstFour);
  report(0.02);

  watch.restart();
  addTangentPlaneColumns(mesh, edges, geometry, parameters, layout, out,
    [&](double fraction) { report(0.02 + 0.68 * fraction); });
  watch.addTo(out.timings.tangentPlane, out.cpuTimings.tangentPlane);
  report(0.7);

  addCurvatureAndSaliency(mesh, edges, geometry, parameters, layout, out, report, 0.7, 0.3);
  if (layout.hasMeshContext)
  {
    addMeshContextColumn(edges, parameters, layout, out);
  }
  report(1.0);
  return out;
}

std::vector<double> fScores(const std::vector<double>& samples, std::size_t featureCount,
  const std::vector<std::uint8_t>& labels)
{
  const std::size_t rows = labels.size();
  std::vector<double> scores(featureCount, std::numeric_limits<double>::quiet_NaN());
  if (featureCount == 0 || samples.size() != rows * featureCount)
  {
    return scores;
  }
  std::size_t positives = 0;
  for (std::uint8_t l : labels)
  {
    positives += l != 0;
  }
  const std::size_t negatives = rows - positives;
  if (positives < 2 || negatives < 2)
  {
    return scores;
  }
  for (std::size_t i = 0; i < featureCount; ++i)
  {
    // Two passes (means, then squared deviations) for accuracy.
    double sumPositive = 0.0, sumNegative = 0.0;
    for (std::size_t r = 0; r < rows; ++r)
    {
      (labels[r] ? sumPositive : sumNegative) += samples[r * featureCount + i];
    }
    const double meanPositive = sumPositive / static_cast<double>(positives);
    const double meanNegative = sumNegative / static_cast<double>(negatives);
    const double mean = (sumPositive + sumNegative) / static_cast<double>(rows);
    double squaresPositive = 0.0, squaresNegative = 0.0;
    for (std::size_t r = 0; r < rows; ++r)
    {
      const double x = samples[r * featureCount + i];
      if (labels[r])
      {
        squaresPositive += (x - meanPositive) * (x - meanPositive);
      }
      else
      {
        squaresNegative += (x - meanNegative) * (x - meanNegative);
      }
    }
    const double numerator =
      (meanPositive - mean) * (meanPositive - mean) + (meanNegative - mean) * (meanNegative - mean);
    const double denominator = squaresPositive / static_cast<double>(positives - 1) +
                               squaresNegative / static_cast<double>(negatives - 1);
    if (denominator > 0.0)
    {
      scores[i] = numerator / denominator;
    }
    else
    {
      scores[i] = numerator > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    }
  }
  return scores;
}

SummaryStatistics summarize(const std::vector<double>& values)
{
  SummaryStatistics stats;
  double sum = 0.0;
  for (double v : values)
  {
    if (!std::isfinite(v))
    {
      continue;
    }
    if (stats.count == 0)
    {
      stats.minimum = stats.maximum = v;
    }
    stats.minimum = std::min(stats.minimum, v);
    stats.maximum = std::max(stats.maximum, v);
    sum += v;
    ++stats.count;
  }
  if (stats.count == 0)
  {
    return stats;
  }
  stats.mean = sum / static_cast<double>(stats.count);
  if (stats.count > 1)
  {
    double squares = 0.0;
    for (double v : values)
    {
      if (std::isfinite(v))
      {
        squares += (v - stats.mean) * (v - stats.mean);
      }
    }
    stats.sdev = std::sqrt(squares / static_cast<double>(stats.count - 1));
  }
  return stats;
}

} // namespace fl
