// SPDX-License-Identifier: BSD-3-Clause
// Meshes with known geometry for the unit tests.
#ifndef flTestMeshes_h
#define flTestMeshes_h

#include "flTriangleMesh.h"

#include <vtkSmartPointer.h>

#include <random>
#include <string>

class vtkAlgorithm;
class vtkPolyData;

namespace fl::test
{

/// Appends the triangles of an nx x ny grid whose (nx + 1) x (ny + 1) points
/// are mesh.points row by row: each cell split along a diagonal drawn from rng.
void addGridTriangles(TriangleMesh& mesh, int nx, int ny, std::mt19937& rng);

/// Irregular triangulation of the square [0, size]^2 in the plane z = 0: an
/// n x n grid whose inner points are jittered by up to jitter * spacing and
/// whose cells are split along a random diagonal. Seeded.
TriangleMesh irregularPlane(int n, double size = 1.0, double jitter = 0.3, unsigned seed = 7);

/// Two half-planes meeting along the y axis at an interior dihedral angle
/// of (180 - creaseDegrees): x < 0 is flat, x > 0 rises by creaseDegrees.
/// The dihedral angle at crease edges is creaseDegrees. Irregular as above.
TriangleMesh creasedPlane(int n, double creaseDegrees, double jitter = 0.3, unsigned seed = 7);

/// Closed axis-aligned box [0,a]x[0,b]x[0,c] with n subdivisions per side
/// (consistently outward oriented).
TriangleMesh box(int n, double a = 1.0, double b = 1.0, double c = 1.0);

/// TriangleMesh as vtkPolyData (double points, triangle polys).
vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh);

/// Updates the algorithm and returns its first error message (empty when
/// it ran without error); the message does not reach the output window.
std::string updateAndCaptureError(vtkAlgorithm* algorithm);

/// Path of a file in Data/ and in the test's temporary folder.
std::string dataFile(const std::string& name);
std::string tempFile(const std::string& name);

/// The whole content of a file, byte for byte ("" when it cannot be read).
std::string fileText(const std::string& path);

/// Threads of the tests that compare one thread with several:
/// $FEATURELINES_TEST_THREADS when set (the TSan script runs them with 2
/// and 8, scripts/sanitize-tsan.sh), else 2.
int parallelThreads();

/// Runs the featurelines CLI with arguments; returns its exit code and puts
/// stdout + stderr in output. shellPrefix, when given, is run by the same
/// shell first (e.g. "ulimit -v 900000;").
int runCli(const std::string& arguments, std::string& output, const std::string& shellPrefix = "");

} // namespace fl::test

#endif
