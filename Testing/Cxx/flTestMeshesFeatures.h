// SPDX-License-Identifier: BSD-3-Clause
// Curved test meshes for the edge-feature tests (curvature, saliency).
#ifndef flTestMeshesFeatures_h
#define flTestMeshesFeatures_h

#include "flTriangleMesh.h"

namespace fl::test
{

/// Closed UV sphere of radius R centred at the origin, outward oriented:
/// `rings` latitude bands (rings - 1 rings of points plus the two poles) and
/// `segments` points per ring; quads split along alternating diagonals.
TriangleMesh uvSphere(double radius, int rings, int segments);

/// Closed geodesic sphere of radius R centred at the origin, outward
/// oriented: an icosahedron whose faces are split `levels` times into four,
/// points pushed onto the sphere (20 * 4^levels triangles, nearly uniform).
TriangleMesh icoSphere(double radius, int levels);

/// Open cylinder (a tube, no caps) of radius R around the z axis, z in
/// [0, height], outward oriented: `segments` points around, `layers` bands
/// along; each ring is rotated by half a step from the previous one so that
/// the triangles are close to equilateral.
TriangleMesh cylinder(double radius, double height, int segments, int layers);

} // namespace fl::test

#endif
