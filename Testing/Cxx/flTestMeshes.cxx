// SPDX-License-Identifier: BSD-3-Clause
#include "flTestMeshes.h"

#include "flMath.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace fl::test
{

namespace
{
/// Grid triangulation over [x0, x1] x [0, size] with jittered inner points.
TriangleMesh jitteredGrid(
  int nx, int ny, double x0, double x1, double size, double jitter, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  TriangleMesh mesh;
  const double dx = (x1 - x0) / nx, dy = size / ny;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      double x = x0 + i * dx, y = j * dy;
      const bool innerX = i > 0 && i<nx, innerY = j> 0 && j < ny;
      const double jx = uniform(rng), jy = uniform(rng);
      if (innerX)
      {
        x += jitter * dx * jx;
      }
      if (innerY)
      {
        y += jitter * dy * jy;
      }
      mesh.points.emplace_back(x, y, 0.0);
    }
  }
  addGridTriangles(mesh, nx, ny, rng);
  return mesh;
}
} // namespace

void addGridTriangles(TriangleMesh& mesh, int nx, int ny, std::mt19937& rng)
{
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (rng() % 2)
      {
        mesh.triangles.push_back({ a, b, c });
        mesh.triangles.push_back({ a, c, d });
      }
      else
      {
        mesh.triangles.push_back({ a, b, d });
        mesh.triangles.push_back({ b, c, d });
      }
    }
  }
}

TriangleMesh irregularPlane(int n, double size, double jitter, unsigned seed)
{
  return jitteredGrid(n, n, 0.0, size, size, jitter, seed);
}

TriangleMesh creasedPlane(int n, double creaseDegrees, double jitter, unsigned seed)
{
  // Grid over [-1, 1] x [0, 2] with the column x = 0 kept straight (it is
  // not jittered in x because n is even and x = 0 is a grid line whose
  // points we snap back), then the x > 0 half rotated about the y axis.
  TriangleMesh mesh = jitteredGrid(2 * n, 2 * n, -1.0, 1.0, 2.0, jitter, seed);
  const double dx = 1.0 / n;
  const double t = fl::toRadians(creaseDegrees);
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
  {
    Vec3& p = mesh.points[k];
    const int column = static_cast<int>(k % (2 * n + 1));
    if (column == n)
    {
      p.x() = 0.0;
    }
    else if (column < n)
    {
      p.x() = std::min(p.x(), -0.05 * dx);
    }
    else
    {
      p.x() = std::max(p.x(), 0.05 * dx);
    }
    if (p.x() > 0.0)
    {
      const double r = p.x();
      p.x() = r * std::cos(t);
      p.z() = r * std::sin(t);
    }
  }
  return mesh;
}

TriangleMesh box(int n, double a, double b, double c)
{
  TriangleMesh mesh;
  const Vec3 size(a, b, c);
  // Each face: origin corner, two axis directions (u x v points outward).
  struct Face
  {
    Vec3 origin, u, v;
  };
  const std::array<Face, 6> faces = { {
    { Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0) }, // z = 0, normal -z
    { Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0) }, // z = c, normal +z
    { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1) }, // y = 0, normal -y
    { Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0) }, // y = b, normal +y
    { Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0) }, // x = 0, normal -x
    { Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) }, // x = a, normal +x
  } };
  // Shared points: index them by integer lattice coordinates.
  std::vector<int> lattice((n + 1) * (n + 1) * (n + 1), -1);
  auto point = [&](const Vec3& unit)
  {
    const int i = static_cast<int>(std::lround(unit.x() * n));
    const int j = static_cast<int>(std::lround(unit.y() * n));
    const int k = static_cast<int>(std::lround(unit.z() * n));
    int& slot = lattice[(k * (n + 1) + j) * (n + 1) + i];
    if (slot < 0)
    {
      slot = static_cast<int>(mesh.points.size());
      mesh.points.push_back(unit.cwiseProduct(size));
    }
    return slot;
  };
  for (const Face& f : faces)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        auto at = [&](int di, int dj)
        { return point(f.origin + f.u * (double(i + di) / n) + f.v * (double(j + dj) / n)); };
        const int p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
        mesh.triangles.push_back({ p00, p10, p11 });
        mesh.triangles.push_back({ p00, p11, p01 });
      }
    }
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : mesh.points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const Triangle& t : mesh.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

std::string updateAndCaptureError(vtkAlgorithm* algorithm)
{
  std::string message;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&message);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* text)
    {
      auto* m = static_cast<std::string*>(client);
      if (m->empty())
      {
        *m = text ? static_cast<const char*>(text) : "error";
      }
    });
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, onError);
  // The executive reports "Algorithm ... returned failure" as a second
  // error: keep it out of the output window too.
  vtkNew<vtkCallbackCommand> ignore;
  const unsigned long executiveTag =
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, ignore);
  algorithm->Update();
  algorithm->RemoveObserver(tag);
  algorithm->GetExecutive()->RemoveObserver(executiveTag);
  return message;
}

std::string dataFile(const std::string& name)
{
  return std::string(FEATURELINES_DATA_DIR) + "/" + name;
}

std::string tempFile(const std::string& name)
{
  return std::string(FEATURELINES_TEST_TEMP) + "/" + name;
}

std::string fileText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int parallelThreads()
{
  const char* value = std::getenv("FEATURELINES_TEST_THREADS");
  const int threads = value ? std::atoi(value) : 0;
  return threads > 0 ? threads : 2;
}

int runCli(const std::string& arguments, std::string& output, const std::string& shellPrefix)
{
  const std::string command =
    shellPrefix + std::string("\"") + FEATURELINES_CLI + "\" " + arguments + " 2>&1";
  output.clear();
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
  {
    return -1;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
  {
    output.append(buffer, n);
  }
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace fl::test
