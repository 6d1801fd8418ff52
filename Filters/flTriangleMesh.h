// SPDX-License-Identifier: BSD-3-Clause
// Plain triangle mesh used by every FeatureLines algorithm. No VTK types: the
// vtk filters convert to and from vtkPolyData (see vtkFeatureLinesMesh.h).
#ifndef flTriangleMesh_h
#define flTriangleMesh_h

#include "FeatureLinesFiltersModule.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fl
{

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<std::int32_t, 3>;

struct FEATURELINESFILTERS_EXPORT BoundingBox
{
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  Vec3 size() const { return max - min; }
  double smallestDimension() const { return size().minCoeff(); }
  double largestDimension() const { return size().maxCoeff(); }
  double diagonal() const { return size().norm(); }
};

struct FEATURELINESFILTERS_EXPORT TriangleMesh
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;

  std::size_t numberOfPoints() const { return points.size(); }
  std::size_t numberOfTriangles() const { return triangles.size(); }

  /// Bounding box of the points used by at least one triangle.
  BoundingBox boundingBox() const;
};

/// Per-triangle geometry computed once and shared by the estimators.
struct FEATURELINESFILTERS_EXPORT TriangleGeometry
{
  std::vector<Vec3> normals;     ///< unit normals (zero for degenerate triangles)
  std::vector<double> areas;     ///< areas
  std::vector<Vec3> barycentres; ///< centroids
};

FEATURELINESFILTERS_EXPORT TriangleGeometry computeTriangleGeometry(const TriangleMesh& mesh);

/// What preparing a mesh found. An empty error means it can be processed.
struct FEATURELINESFILTERS_EXPORT MeshDiagnostics
{
  std::string error;                  ///< fatal problem, empty when none
  std::size_t collapsedTriangles = 0; ///< removed: a vertex id repeated
  std::size_t duplicateTriangles = 0; ///< removed: same vertex set as an earlier one
  std::size_t zeroAreaTriangles = 0;  ///< kept, with a zero normal
  std::size_t isolatedPoints = 0;     ///< points used by no triangle
  std::size_t mergedPoints = 0;       ///< exact duplicates of an earlier point
};

/// Checks and cleans a mesh in place before any edge is built.
/// Points with exactly the same coordinates as a point of smaller id are
/// merged into it for the topology (triangles are renumbered to the smaller
/// id; the point array itself is never changed), so that a mesh written with
/// one vertex per face corner, as STL exports are, is not cut into pieces.
/// Fatal (error set): no triangles, vertex ids out of range, NaN or infinite
/// coordinates on a used point. Cleaned: triangles with a repeated vertex id
/// and repeated triangles (same three vertices, any order) are removed, so
/// they cannot fake non-manifold edges. Counted only: zero-area triangles
/// (kept; their normal is zero and the dihedral angle of their edges is 0)
/// and isolated points (kept; points are never renumbered).
FEATURELINESFILTERS_EXPORT MeshDiagnostics prepareMesh(TriangleMesh& mesh);

/// One-line summary of the non-fatal findings, empty when there are none.
FEATURELINESFILTERS_EXPORT std::string describeCleaning(const MeshDiagnostics& diagnostics);

} // namespace fl

#endif
