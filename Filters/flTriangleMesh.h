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

/// The frame every FeatureLines computation works in: coordinates centred on
/// the mesh's bounding box and scaled by a power of two so that its largest
/// half-extent lies in [0.5, 1). Products of coordinates (cross products,
/// squared lengths) then neither overflow on a 1e300 mesh nor underflow on a
/// 1e-300 one, and a part far from the origin keeps the precision of its
/// details. The scale is a power of two, so scaling is exact; the features
/// are dimensionless, so only lengths reported back to the user
/// (toInputLength) depend on it.
struct FEATURELINESFILTERS_EXPORT CoordinateFrame
{
  Vec3 centre = Vec3::Zero(); ///< in input coordinates
  double scale = 1.0;         ///< frame coordinates = (input - centre) * scale
  double toInputLength(double length) const { return length / scale; }
};

/// The frame of a bounding box (the identity for an empty or flat-to-a-point
/// box). Never overflows, even for a box from -DBL_MAX to DBL_MAX.
FEATURELINESFILTERS_EXPORT CoordinateFrame frameOf(const BoundingBox& box);

/// Bounding box of the finite points (zero when there is none).
FEATURELINESFILTERS_EXPORT BoundingBox finiteBoundingBox(const std::vector<Vec3>& points);

/// Moves the finite points into frame (non-finite ones are left as they are).
FEATURELINESFILTERS_EXPORT void moveToFrame(
  std::vector<Vec3>& points, const CoordinateFrame& frame);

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
  CoordinateFrame frame;              ///< where the points were moved (identity if not)
};

/// Checks and cleans a mesh in place before any edge is built.
/// With moveToOwnFrame (what the filters do), the points are first moved
/// into the mesh's own frame (CoordinateFrame, from the bounding box of the
/// points the triangles use; returned in the diagnostics), so that every
/// later computation sees coordinates of order 1 whatever the unit and
/// position of the part; without it they keep their coordinates.
/// Points with exactly the same coordinates as a point of smaller id are
/// merged into it for the topology (triangles are renumbered to the smaller
/// id; points are never renumbered or removed), so that a mesh written with
/// one vertex per face corner, as STL exports are, is not cut into pieces.
/// Fatal (error set): no triangles, vertex ids out of range, NaN or infinite
/// coordinates on a used point. Cleaned: triangles with a repeated vertex id
/// and repeated triangles (same three vertices, any order) are removed, so
/// they cannot fake non-manifold edges. Counted only: zero-area triangles
/// (kept; their normal is zero and the dihedral angle of their edges is 0)
/// and isolated points (kept; points are never renumbered).
FEATURELINESFILTERS_EXPORT MeshDiagnostics prepareMesh(
  TriangleMesh& mesh, bool moveToOwnFrame = false);

/// One-line summary of the non-fatal findings, empty when there are none.
FEATURELINESFILTERS_EXPORT std::string describeCleaning(const MeshDiagnostics& diagnostics);

} // namespace fl

#endif
