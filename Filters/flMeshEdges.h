// SPDX-License-Identifier: BSD-3-Clause
// Edge topology of a triangle mesh, shared by every FeatureLines stage.
#ifndef flMeshEdges_h
#define flMeshEdges_h

#include "flTriangleMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace fl
{

/// Values of the `EdgeType` array.
enum EdgeType : std::uint8_t
{
  InteriorEdge = 0,   ///< exactly two incident triangles
  BorderEdge = 1,     ///< one incident triangle
  NonManifoldEdge = 2 ///< three or more incident triangles
};

/// Unique undirected edges of a triangle mesh.
///
/// Edges are numbered in increasing (smaller vertex id, larger vertex id)
/// order, so the numbering depends only on the triangles, not on their order
/// or orientation. Incidences are stored in compressed rows (offsets + flat
/// arrays) to stay small on million-triangle meshes.
struct FEATURELINESFILTERS_EXPORT MeshEdges
{
  /// Endpoints of each edge, vertices[e][0] < vertices[e][1].
  std::vector<std::array<std::int32_t, 2>> vertices;
  /// Incident triangles of edge e: incidentTriangles[triangleOffsets[e] ..
  /// triangleOffsets[e + 1]), in increasing triangle id.
  std::vector<std::int32_t> triangleOffsets;
  std::vector<std::int32_t> incidentTriangles;
  /// For each incidence, the vertex of that triangle opposite to the edge.
  std::vector<std::int32_t> oppositeVertices;
  /// For each incidence, true when the triangle runs along the edge from
  /// vertices[e][0] to vertices[e][1] (its orientation relative to the edge).
  std::vector<std::uint8_t> forward;
  /// EdgeType of each edge.
  std::vector<std::uint8_t> types;
  /// Edges of vertex v: vertexEdges[vertexOffsets[v] .. vertexOffsets[v + 1]),
  /// in increasing edge id.
  std::vector<std::int32_t> vertexOffsets;
  std::vector<std::int32_t> vertexEdges;
  /// Edges of triangle t, opposite to its vertices 2, 0 and 1 respectively:
  /// (t0,t1), (t1,t2), (t2,t0).
  std::vector<std::array<std::int32_t, 3>> triangleEdges;

  std::size_t size() const { return vertices.size(); }
  int triangleCount(std::size_t e) const { return triangleOffsets[e + 1] - triangleOffsets[e]; }
  std::int32_t triangle(std::size_t e, int k) const
  {
    return incidentTriangles[triangleOffsets[e] + k];
  }
  std::int32_t opposite(std::size_t e, int k) const
  {
    return oppositeVertices[triangleOffsets[e] + k];
  }
  /// Edge id joining a and b (any order), or -1 when there is none.
  std::int32_t find(std::int32_t a, std::int32_t b) const;
  /// The endpoint of e that is not v.
  std::int32_t otherVertex(std::size_t e, std::int32_t v) const
  {
    return vertices[e][0] == v ? vertices[e][1] : vertices[e][0];
  }
};

/// Builds the edge topology in O(number of triangles). The mesh must have
/// passed prepareMesh (vertex ids in range, no collapsed triangles).
FEATURELINESFILTERS_EXPORT MeshEdges buildMeshEdges(const TriangleMesh& mesh);

/// Edges given as segments (e.g. the line cells of edge lines), kept in the
/// given order, with vertex incidence; there are no triangle incidences.
FEATURELINESFILTERS_EXPORT MeshEdges buildEdgesFromSegments(std::size_t numberOfPoints,
  std::vector<std::array<std::int32_t, 2>> segments, std::vector<std::uint8_t> types);

/// Pairs of distinct edges that share a vertex, each unordered pair once
/// (first < second), with the turning angle at the shared vertex: 0 when the
/// second edge continues the first in a straight line, pi when it folds back.
struct FEATURELINESFILTERS_EXPORT EdgeAdjacency
{
  std::vector<std::array<std::int32_t, 2>> pairs;
  std::vector<std::int32_t> sharedVertex;
  std::vector<double> turningAngle; ///< radians in [0, pi]
};

FEATURELINESFILTERS_EXPORT EdgeAdjacency computeEdgeAdjacency(
  const TriangleMesh& mesh, const MeshEdges& edges);

/// Angle in radians in [0, pi] between two non-zero vectors, accurate near 0 and pi.
FEATURELINESFILTERS_EXPORT double angleBetween(const Vec3& a, const Vec3& b);

/// Turning angle (radians) at shared vertex v between edges (a, v) and (v, b).
FEATURELINESFILTERS_EXPORT double turningAngle(const Vec3& a, const Vec3& v, const Vec3& b);

/// Unsigned dihedral angle of every edge in degrees: the angle between the
/// unit normals of the two incident triangles (0 on a plane), corrected for
/// inconsistent orientation of the two triangles. 180 on border and
/// non-manifold edges; 0 when a normal is zero (zero-area triangle).
FEATURELINESFILTERS_EXPORT std::vector<double> computeDihedralAngles(
  const MeshEdges& edges, const TriangleGeometry& geometry);

/// The vertices opposite to edge e, appended to out: those of its incident
/// triangles when edges has them (buildMeshEdges), otherwise every common
/// neighbour of its two endpoints (buildEdgesFromSegments: the triangles of
/// edge lines, which keep no faces, plus any other 3-cycle through e).
FEATURELINESFILTERS_EXPORT void appendOppositeVertices(
  const MeshEdges& edges, std::size_t e, std::vector<std::int32_t>& out);

/// The parallel crease of every edge, degrees: the largest dihedral angle
/// among the edges at its opposite vertices (appendOppositeVertices) that do
/// not touch it and run within 45 degrees of its direction; 0 when there is
/// none, 180 on border and non-manifold edges. A facet edge of a coarsely
/// tessellated curved surface has the next facet edge there, parallel and
/// of about its angle; a crease between planes has flat edges there.
FEATURELINESFILTERS_EXPORT std::vector<double> parallelCreaseAngles(
  const std::vector<Vec3>& points, const MeshEdges& edges, const std::vector<double>& dihedral);

/// Signed dihedral angle in radians of an interior edge: positive on a convex
/// crease, negative on a concave one, 0 on a plane and on other edge types.
/// This is the beta(g) of the normal-cycle curvature tensor.
FEATURELINESFILTERS_EXPORT double signedDihedralAngle(const TriangleMesh& mesh,
  const MeshEdges& edges, const TriangleGeometry& geometry, std::size_t e);

/// Unit normal of triangle k of edge e, flipped when needed so that it agrees
/// with the orientation of the edge's first triangle.
FEATURELINESFILTERS_EXPORT Vec3 orientedNormal(
  const MeshEdges& edges, const TriangleGeometry& geometry, std::size_t e, int k);

/// Orientation of every triangle relative to its stored winding, from
/// propagating consistency across manifold edges.
struct FEATURELINESFILTERS_EXPORT TriangleOrientation
{
  /// +1 keeps the stored winding, -1 reverses it.
  std::vector<std::int8_t> sign;
  /// Edge-connected component of every triangle (through interior edges),
  /// numbered in order of their smallest triangle id.
  std::vector<std::int32_t> component;
  std::size_t numberOfComponents = 0;
};

/// Signs that make neighbours across every interior edge agree, propagated
/// from the smallest triangle id of each component (whose winding is kept).
/// On a non-orientable component the first orientation reached wins.
FEATURELINESFILTERS_EXPORT TriangleOrientation consistentOrientation(const MeshEdges& edges);

/// What orientOutward did.
struct FEATURELINESFILTERS_EXPORT OutwardOrientation
{
  std::size_t components = 0;
  std::size_t reversedTriangles = 0;
};

/// Rewinds the triangles of mesh (and updates edges to match) so that every
/// edge-connected component is consistently oriented with a non-negative
/// signed volume, measured about the component's area centroid: outward
/// normals on a closed part, whatever the input's winding (inward, outward,
/// mixed per part or per triangle). Signed quantities (the normal-cycle
/// curvatures) are then the same for a mesh and its reversed copy; edge ids,
/// points and the unsigned measures do not change. edges must be
/// buildMeshEdges(mesh).
FEATURELINESFILTERS_EXPORT OutwardOrientation orientOutward(TriangleMesh& mesh, MeshEdges& edges);

} // namespace fl

#endif
