// SPDX-License-Identifier: BSD-3-Clause
// Test meshes for the tangent-plane-angle estimator.
#ifndef flTestMeshesTPA_h
#define flTestMeshesTPA_h

#include "flTriangleMesh.h"

#include <vector>

namespace fl::test
{

/// A folded strip: the plane z = 0 for u < creases[0], bent about lines
/// parallel to the y axis at arc lengths creases[k] (k increasing) by
/// turnDegrees[k] (positive: towards +z). Parameter domain u in [-1, 1],
/// y in [0, 2], spacing 1 / n in both directions; inner grid points are
/// jittered by up to jitter / n (jitter < 0.5) except along u on the crease
/// columns, which stay straight, so no triangle straddles a crease and the
/// dihedral angle of crease edges is exactly the turn. creases must be
/// multiples of 1 / n in (-1, 1). Consistently oriented (normal +z on the
/// flat part).
TriangleMesh foldedStrip(int n, const std::vector<double>& creases,
  const std::vector<double>& turnDegrees, double jitter = 0.3, unsigned seed = 11);

/// mesh with Gaussian vertex noise of sigmaPercent % of its largest side
/// (fl::addGaussianNoise), seeded.
TriangleMesh withNoise(TriangleMesh mesh, double sigmaPercent = 0.5, unsigned seed = 3);

/// irregularPlane(n) rotated so that no bounding-box side is zero, with the
/// orientation of every k-th triangle reversed (k <= 0: none).
TriangleMesh tiltedPlane(int n, int flipEvery = 0);

/// Distance of p to the line through a with unit direction u.
double distanceToLine(const Vec3& p, const Vec3& a, const Vec3& u);

} // namespace fl::test

#endif
