// SPDX-License-Identifier: BSD-3-Clause
#include "flTangentPlaneAngle.h"

#include "flBoxTree.h"
#include "flMath.h"
#include "flParallel.h"
#include "flSamplingKeys.h"
#include "flSimd.h"

#include <vtkSMPThreadLocal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace fl
{

namespace
{
/// The first scale a candidate belongs to is stored in a byte.
constexpr std::size_t MaximumScales = 255;
/// How many times the mean-normal angle's plane is turned to bisect the
/// two sides' mean normals (Estimator::meanNormalAngles).
constexpr int MeanNormalSplits = 4;

/// Total area over the number of triangles of non-zero area: the mean
/// number of triangles per unit area is its inverse (the median would
/// overstate it on CAD exports, whose few large planar triangles hold most
/// of the area).
double meanPositiveArea(const TriangleGeometry& geometry)
{
  double total = 0.0;
  std::size_t count = 0;
  for (double a : geometry.areas)
  {
    if (a > 0.0)
    {
      total += a;
      ++count;
    }
  }
  return count > 0 ? total / static_cast<double>(count) : 0.0;
}

/// Squared distance from centre to the farthest vertex of triangle t.
double farthestVertex2(const TriangleMesh& mesh, std::int32_t t, const Vec3& centre)
{
  double far2 = 0.0;
  for (std::int32_t v : mesh.triangles[t])
  {
    far2 = std::max(far2, (mesh.points[v] - centre).squaredNorm());
  }
  return far2;
}

/// The vertices of a triangle relative to its barycentre, rounded to float:
/// the grid keeps them beside the barycentre so that most candidates are
/// placed in their ring without reading the mesh (RingCollector).
struct VertexOffsets
{
  std::array<float, 9> xyz;

  Vec3 offset(int k) const
  {
    return { this->xyz[3 * k], this->xyz[3 * k + 1], this->xyz[3 * k + 2] };
  }
  /// The largest |offset|.
  double reach() const
  {
    return std::sqrt(std::max({ this->offset(0).squaredNorm(), this->offset(1).squaredNorm(),
      this->offset(2).squaredNorm() }));
  }
};

std::vector<VertexOffsets> vertexOffsets(const TriangleMesh& mesh, const TriangleGeometry& geometry)
{
  std::vector<VertexOffsets> offsets(mesh.triangles.size());
  for (std::size_t t = 0; t < offsets.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 o = mesh.points[mesh.triangles[t][k]] - geometry.barycentres[t];
      for (int c = 0; c < 3; ++c)
      {
        offsets[t].xyz[3 * k + c] = static_cast<float>(o[c]);
      }
    }
  }
  return offsets;
}

/// Uniform grid over the barycentres of the triangles with a non-zero area,
/// in compressed rows (cell offsets + ids in cell order), built once. Cells
/// of one x-row are contiguous, so a box query reads one run per (y, z).
class BarycentreGrid
{
public:
  /// Indexes the triangles of non-zero area whose sampling key is below
  /// keyLimit (all of them with an empty keys vector), each with its vertex
  /// offsets, its normal and its area times weight.
  BarycentreGrid(const TriangleGeometry& geometry, double cellSize,
    const std::vector<VertexOffsets>& offsets, const std::vector<Vec3>& normals, double weight,
    const std::vector<std::uint32_t>& keys, std::uint64_t keyLimit)
    : Keys(keys)
    , KeyLimit(keyLimit)
  {
    const std::size_t n = geometry.barycentres.size();
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 hi = -lo;
    std::size_t indexed = 0;
    for (std::size_t t = 0; t < n; ++t)
    {
      if (this->indexes(geometry, t))
      {
        lo = lo.cwiseMin(geometry.barycentres[t]);
        hi = hi.cwiseMax(geometry.barycentres[t]);
        ++indexed;
      }
    }
    if (indexed == 0)
    {
      lo = hi = Vec3::Zero();
    }
    this->Origin = lo;
    this->chooseDimensions(hi - lo, cellSize, indexed);
    this->fill(geometry, offsets, normals, weight);
  }

  /// Calls visitRun(begin, end) for runs of slots [begin, end) that hold
  /// every indexed triangle whose barycentre lies within reach of centre,
  /// except that the cells entirely within hole of centre may be passed
  /// over. Each (y, z) row of cells is read only over the cells that meet
  /// the ball and miss the hole; the caller tests the slots of a run (they
  /// are contiguous in memory, so that they can be tested several at a
  /// time). reach: a radius slightly above the one the caller tests, so
  /// that rounding in the bounds of the cells never drops a point.
  template <typename VisitRun>
  void forEachRunInRing(const Vec3& centre, double hole, double reach, VisitRun&& visitRun) const
  {
    std::array<int, 3> lo, hi;
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = this->cellCoordinate(centre[k] - reach, k);
      hi[k] = this->cellCoordinate(centre[k] + reach, k);
    }
    const double reach2 = reach * reach;
    const double hole2 = hole > 0.0 ? hole * hole : -1.0;
    for (int z = lo[2]; z <= hi[2]; ++z)
    {
      const double nearZ = this->nearestOffset(centre[2], z, 2);
      const double farZ = this->farthestOffset(centre[2], z, 2);
      for (int y = lo[1]; y <= hi[1]; ++y)
      {
        const double nearYZ = nearZ + this->nearestOffset(centre[1], y, 1);
        if (nearYZ > reach2)
        {
          continue;
        }
        const double halfWidth = std::sqrt(reach2 - nearYZ);
        const int first = std::max(lo[0], this->cellCoordinate(centre[0] - halfWidth, 0));
        const int last = std::min(hi[0], this->cellCoordinate(centre[0] + halfWidth, 0));
        // Cells [holeFirst, holeLast] lie within the hole: every point of
        // them is nearer the centre than hole.
        int holeFirst = last + 1, holeLast = last;
        const double farYZ = farZ + this->farthestOffset(centre[1], y, 1);
        if (farYZ < hole2)
        {
          const double holeWidth = std::sqrt(hole2 - farYZ);
          holeFirst = static_cast<int>(
            std::ceil((centre[0] - holeWidth - this->Origin[0]) * this->InverseCellSize));
          holeLast = static_cast<int>(std::floor(
                       (centre[0] + holeWidth - this->Origin[0]) * this->InverseCellSize)) -
                     1;
          holeFirst = std::max(holeFirst, first);
          holeLast = std::min(holeLast, last);
          if (holeFirst > holeLast)
          {
            holeFirst = last + 1;
            holeLast = last;
          }
        }
        const std::size_t row = (static_cast<std::size_t>(z) * this->Dims[1] + y) * this->Dims[0];
        this->visitCells(row, first, holeFirst - 1, visitRun);
        this->visitCells(row, holeLast + 1, last, visitRun);
      }
    }
  }

  /// The largest reach of the offsets given to the constructor.
  double largestReach() const { return this->LargestReach; }

  /// The triangle in a slot, its barycentre by coordinate, and component c
  /// of the offset of its vertex k, rounded to float, at [3 k + c].
  std::int32_t id(std::int32_t slot) const { return this->Ids[slot]; }
  const double* coordinates(int c) const { return this->Barycentres[c].data(); }
  const float* offsets(int kc) const { return this->Offsets[kc].data(); }
  Vec3 barycentre(std::int32_t slot) const
  {
    return { this->Barycentres[0][slot], this->Barycentres[1][slot], this->Barycentres[2][slot] };
  }
  /// What the region growing reads of the triangle in a slot, in slot
  /// order (near in memory for triangles near in space).
  const Vec3& normal(std::int32_t slot) const { return this->Normals[slot]; }
  double weightedArea(std::int32_t slot) const { return this->WeightedAreas[slot]; }
  Vec3 offset(std::int32_t slot, int k) const
  {
    return { this->Offsets[3 * k][slot], this->Offsets[3 * k + 1][slot],
      this->Offsets[3 * k + 2][slot] };
  }

private:
  template <typename VisitRun>
  void visitCells(std::size_t row, int first, int last, VisitRun& visitRun) const
  {
    if (first <= last)
    {
      visitRun(this->Start[row + first], this->Start[row + last + 1]);
    }
  }

  /// Squared distance from coordinate x to the slab of cells c on axis k
  /// (0 inside it); the cells at the ends of the grid extend to infinity,
  /// as cellCoordinate clamps.
  double nearestOffset(double x, int c, int k) const
  {
    const double low = c == 0 ? -std::numeric_limits<double>::infinity()
                              : this->Origin[k] + c / this->InverseCellSize;
    const double high = c == this->Dims[k] - 1 ? std::numeric_limits<double>::infinity()
                                               : this->Origin[k] + (c + 1) / this->InverseCellSize;
    const double d = x < low ? low - x : (x > high ? x - high : 0.0);
    return d * d;
  }

  /// Squared distance from x to the farthest point of the slab of cells c
  /// (infinite for the end cells, which extend to infinity).
  double farthestOffset(double x, int c, int k) const
  {
    if (c == 0 || c == this->Dims[k] - 1)
    {
      return std::numeric_limits<double>::infinity();
    }
    const double low = this->Origin[k] + c / this->InverseCellSize;
    const double high = this->Origin[k] + (c + 1) / this->InverseCellSize;
    const double d = std::max(std::abs(x - low), std::abs(high - x));
    return d * d;
  }

  bool indexes(const TriangleGeometry& geometry, std::size_t t) const
  {
    return geometry.areas[t] > 0.0 && (this->Keys.empty() || this->Keys[t] < this->KeyLimit);
  }

  /// Cells of about cellSize, but never many more cells than triangles, so
  /// that a tiny radius on a large mesh cannot blow up the memory.
  void chooseDimensions(const Vec3& size, double cellSize, std::size_t indexed)
  {
    const double maxCells = std::max<double>(4096.0, 2.0 * static_cast<double>(indexed));
    double h = cellSize > 0.0 ? cellSize : std::max(size.maxCoeff(), 1.0);
    for (;;)
    {
      double cells = 1.0;
      for (int k = 0; k < 3; ++k)
      {
        // Clamped before the conversion: on extreme extents the ratio can
        // exceed any int, or be NaN (an infinite extent over an infinite h).
        const double ratio = std::ceil(size[k] / h);
        this->Dims[k] = ratio > 1.0 ? static_cast<int>(std::min(ratio, 1e9)) : 1;
        cells *= this->Dims[k];
      }
      if (cells <= maxCells)
      {
        break;
      }
      h *= std::cbrt(cells / maxCells) * 1.01;
    }
    this->InverseCellSize = 1.0 / h;
  }

  void fill(const TriangleGeometry& geometry, const std::vector<VertexOffsets>& offsets,
    const std::vector<Vec3>& normals, double weight)
  {
    const std::size_t cells =
      static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
    const std::size_t n = geometry.barycentres.size();
    std::vector<std::size_t> cellOf(n, cells);
    this->Start.assign(cells + 1, 0);
    for (std::size_t t = 0; t < n; ++t)
    {
      if (this->indexes(geometry, t))
      {
        cellOf[t] = this->cellIndex(geometry.barycentres[t]);
        ++this->Start[cellOf[t] + 1];
      }
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      this->Start[c + 1] += this->Start[c];
    }
    this->Ids.resize(this->Start[cells]);
    this->Normals.resize(this->Start[cells]);
    this->WeightedAreas.resize(this->Start[cells]);
    for (std::vector<double>& coordinate : this->Barycentres)
    {
      coordinate.resize(this->Start[cells]);
    }
    for (std::vector<float>& component : this->Offsets)
    {
      component.resize(this->Start[cells]);
    }
    std::vector<std::int32_t> next(this->Start.begin(), this->Start.end() - 1);
    for (std::size_t t = 0; t < n; ++t)
    {
      if (cellOf[t] < cells)
      {
        const std::int32_t slot = next[cellOf[t]]++;
        this->Ids[slot] = static_cast<std::int32_t>(t);
        this->Normals[slot] = normals[t];
        // Times a power of two: exact.
        this->WeightedAreas[slot] = geometry.areas[t] * weight;
        for (int c = 0; c < 3; ++c)
        {
          this->Barycentres[c][slot] = geometry.barycentres[t][c];
        }
        for (int kc = 0; kc < 9; ++kc)
        {
          this->Offsets[kc][slot] = offsets[t].xyz[kc];
        }
        this->LargestReach = std::max(this->LargestReach, offsets[t].reach());
      }
    }
  }

  int cellCoordinate(double x, int k) const
  {
    const double c = std::floor((x - this->Origin[k]) * this->InverseCellSize);
    // NaN (an infinite extent) goes to cell 0, like values below the grid.
    return c > 0.0 ? static_cast<int>(std::min<double>(c, this->Dims[k] - 1)) : 0;
  }

  std::size_t cellIndex(const Vec3& p) const
  {
    return (static_cast<std::size_t>(this->cellCoordinate(p[2], 2)) * this->Dims[1] +
             this->cellCoordinate(p[1], 1)) *
             this->Dims[0] +
           this->cellCoordinate(p[0], 0);
  }

  const std::vector<std::uint32_t>& Keys;
  const std::uint64_t KeyLimit;
  Vec3 Origin = Vec3::Zero();
  double InverseCellSize = 1.0;
  std::array<int, 3> Dims = { 1, 1, 1 };
  std::vector<std::int32_t> Start;
  std::vector<std::int32_t> Ids;
  /// By coordinate and by slot, so that slots load several to a vector.
  std::array<std::vector<double>, 3> Barycentres;
  std::array<std::vector<float>, 9> Offsets; ///< [3 k + c][slot]
  std::vector<Vec3> Normals;
  std::vector<double> WeightedAreas;
  double LargestReach = 0.0;
};

/// The flat spheres of the approximate estimator: a kd-tree over the
/// triangles of non-zero area (split on barycentres, boxes of their
/// vertices), each node with the box of its triangles' unit normals.
/// A sphere is flat when every candidate in it has its normal within half
/// the tolerance a of the first seed's, n0 (and the second seed too). The
/// two region normals are then normalised sums of such normals, inside the
/// same cone around n0, so they are within a of each other whatever the
/// growing accepts: the estimator's result lies in [0, a], and so does the
/// seeds' own angle, which a flat sphere returns without growing.
class FlatSpheres
{
public:
  FlatSpheres(const TriangleMesh& mesh, const TriangleGeometry& geometry,
    const std::vector<Vec3>& normals, double toleranceDegrees)
    : Mesh(mesh)
    , Normals(normals)
  {
    // |u - n0| <= 2 sin(a / 4) for unit u within a / 2 of n0.
    const double quarter = 0.25 * toleranceDegrees / DegreesPerRadian;
    this->Limit2 = 4.0 * std::sin(quarter) * std::sin(quarter);
    std::vector<Vec3> points;
    std::vector<Box3> boxes;
    for (std::size_t t = 0; t < geometry.areas.size(); ++t)
    {
      if (geometry.areas[t] > 0.0)
      {
        this->Ids.push_back(static_cast<std::int32_t>(t));
        points.push_back(geometry.barycentres[t]);
        Box3 box;
        for (std::int32_t v : mesh.triangles[t])
        {
          box.extend(mesh.points[v]);
        }
        boxes.push_back(box);
      }
    }
    this->Tree.build(points, boxes, 8);
    const auto& nodes = this->Tree.nodes();
    this->NormalBoxes.resize(nodes.size());
    for (std::int32_t k : this->Tree.bottomUpOrder())
    {
      const BoxTree::Node& node = nodes[k];
      Box3& box = this->NormalBoxes[k];
      if (node.isLeaf())
      {
        for (std::int32_t i = node.begin; i < node.end; ++i)
        {
          box.extend(normals[this->Ids[this->Tree.order()[i]]]);
        }
      }
      else
      {
        box.extend(this->NormalBoxes[node.left]);
        box.extend(this->NormalBoxes[node.right]);
      }
    }
  }

  /// The squared radius below which the spheres at centre are flat for the
  /// seeds of normals n0 and n1: the smallest squared distance from centre
  /// to the farthest vertex of a triangle (seeds aside) whose normal leaves
  /// the cone, searched within radius2 (infinite when there is none, 0
  /// when n1 leaves the cone). Branch and bound,
  /// nearer child first; a node whose normals all lie in the cone is
  /// skipped whole.
  double flatRadius2(const Vec3& centre, double radius2, const Vec3& n0, const Vec3& n1,
    const std::array<std::int32_t, 2>& seeds) const
  {
    if ((n1 - n0).squaredNorm() > this->Limit2)
    {
      return 0.0;
    }
    // Nothing leaves the cone within radius2: every sphere is flat.
    const double none = std::numeric_limits<double>::infinity();
    double best2 = radius2;
    bool found = false;
    if (this->Tree.empty())
    {
      return none;
    }
    const auto& nodes = this->Tree.nodes();
    std::array<std::int32_t, BoxTree::StackSize> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0)
    {
      const std::int32_t k = stack[--top];
      const BoxTree::Node& node = nodes[k];
      if (!(node.box.squaredDistance(centre) <= best2) ||
          this->NormalBoxes[k].squaredFarthest(n0) <= this->Limit2)
      {
        continue;
      }
      if (!node.isLeaf())
      {
        const double left2 = nodes[node.left].box.squaredDistance(centre);
        const double right2 = nodes[node.right].box.squaredDistance(centre);
        // The nearer child is popped first.
        stack[top++] = left2 <= right2 ? node.right : node.left;
        stack[top++] = left2 <= right2 ? node.left : node.right;
        continue;
      }
      for (std::int32_t i = node.begin; i < node.end; ++i)
      {
        const std::int32_t t = this->Ids[this->Tree.order()[i]];
        if (t != seeds[0] && t != seeds[1] && (this->Normals[t] - n0).squaredNorm() > this->Limit2)
        {
          const double far2 = farthestVertex2(this->Mesh, t, centre);
          if (far2 <= best2)
          {
            best2 = far2;
            found = true;
          }
        }
      }
    }
    return found ? best2 : none;
  }

private:
  const TriangleMesh& Mesh;
  const std::vector<Vec3>& Normals;
  double Limit2 = 0.0;
  std::vector<std::int32_t> Ids; ///< triangle of each tree item
  BoxTree Tree;
  std::vector<Box3> NormalBoxes; ///< [node]
};

/// A few units in the last place of the largest coordinate of the mesh: the
/// rounding of a difference of two of its points.
double coordinateRoundingSlack(const TriangleMesh& mesh)
{
  double largest = 0.0;
  for (const Vec3& p : mesh.points)
  {
    largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  return 16.0 * std::numeric_limits<double>::epsilon() * largest;
}

/// 2^level for every sampling level: a sample's area weight.
constexpr std::array<double, MaximumSamplingLevel + 1> LevelWeights = []
{
  std::array<double, MaximumSamplingLevel + 1> weights{};
  double w = 1.0;
  for (double& x : weights)
  {
    x = w;
    w *= 2.0;
  }
  return weights;
}();

/// Relative rounding allowance of the distance bounds of collectRing.
constexpr double RoundingSlack = 1e-12;

/// Where a candidate with farthest-vertex squared distance far2 falls in a
/// ring (inner2, outer2] of an edge's spheres: -1 inside the ring's inner
/// sphere, -2 beyond its outer one, otherwise the first scale whose sphere
/// holds it. Monotone in far2, so two bounds of far2 in the same class
/// give far2's class.
struct RingClasses
{
  double inner2;
  double outer2;
  const std::vector<double>& radii2;

  int of(double far2) const
  {
    if (far2 > this->outer2)
    {
      return -2;
    }
    if (far2 <= this->inner2)
    {
      return -1;
    }
    // The number of radii below far2 (sorted; the last is >= far2 here),
    // counted without a branch per radius.
    int first = 0;
    for (double r2 : this->radii2)
    {
      first += r2 < far2;
    }
    return first;
  }

  /// The supremum of the squared distances below the class c: every far2
  /// above it (and in c's upper end) is in c.
  double lowerEnd(int c) const
  {
    if (c == -2)
    {
      return this->outer2;
    }
    if (c == -1)
    {
      return -std::numeric_limits<double>::infinity();
    }
    return c == 0 ? this->inner2 : std::max(this->inner2, this->radii2[c - 1]);
  }
};

/// A triangle inside the largest sphere of an edge, as collected (small, so
/// that sorting moves little memory).
struct Candidate
{
  double priority; ///< |distance of its barycentre to the separating plane|
  std::int32_t triangle;
  std::int32_t slot;       ///< in the grid of its sampling level
  std::uint8_t side;       ///< 0: right (signed distance >= 0), 1: left
  std::uint8_t firstScale; ///< smallest scale whose sphere contains all three vertices
  std::uint8_t level;      ///< its sampling level

  bool operator<(const Candidate& o) const
  {
    // The id breaks ties so that the order, hence the result, is unique.
    return priority != o.priority ? priority < o.priority : triangle < o.triangle;
  }
};

/// The candidates of an edge, in a buffer that only grows: room is made
/// once per run of grid slots, so that adding one is a store.
class CandidateList
{
public:
  void clear() { this->Count = 0; }
  /// Makes room for n more.
  void reserve(std::size_t n)
  {
    if (this->Count + n > this->Items.size())
    {
      this->Items.resize(std::max(2 * this->Items.size(), this->Count + n));
    }
  }
  /// After reserve().
  void add(const Candidate& c) { this->Items[this->Count++] = c; }
  std::size_t size() const { return this->Count; }
  const Candidate& operator[](std::size_t i) const { return this->Items[i]; }

private:
  std::vector<Candidate> Items;
  std::size_t Count = 0;
};

/// Sorts candidates by (priority, triangle), the order of Candidate's <,
/// without moving them: a stable radix sort of the priorities rounded to
/// float (rounding is monotone, so it never inverts two of them), then the
/// runs of equal rounded values, rare, sorted exactly. Several times faster
/// than a comparison sort on the thousands of candidates of a large sphere.
class CandidateOrder
{
public:
  /// The indices of the candidates in sorted order (valid until the next call).
  const std::vector<std::uint64_t>& sort(const CandidateList& candidates)
  {
    const std::size_t n = candidates.size();
    this->Keys.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const float rounded = static_cast<float>(candidates[i].priority);
      std::uint32_t bits;
      std::memcpy(&bits, &rounded, sizeof bits);
      this->Keys[i] = (static_cast<std::uint64_t>(bits) << 32) | i;
    }
    if (n <= SmallSort)
    {
      // Too few for the passes of the radix sort to pay.
      sortExactly(candidates, this->Keys.begin(), this->Keys.end());
    }
    else
    {
      this->radixSortHighHalf();
      for (auto run = this->Keys.begin(); run != this->Keys.end();)
      {
        const auto end = std::find_if(
          run, this->Keys.end(), [&](std::uint64_t key) { return (key >> 32) != (*run >> 32); });
        sortExactly(candidates, run, end);
        run = end;
      }
    }
    for (std::uint64_t& key : this->Keys)
    {
      key &= 0xffffffffu;
    }
    return this->Keys;
  }

private:
  static constexpr std::size_t SmallSort = 64;

  /// Sorts keys by the order of the candidates in their low halves.
  static void sortExactly(const CandidateList& candidates,
    std::vector<std::uint64_t>::iterator begin, std::vector<std::uint64_t>::iterator end)
  {
    if (end - begin > 1)
    {
      std::sort(begin, end,
        [&](std::uint64_t a, std::uint64_t b)
        { return candidates[a & 0xffffffffu] < candidates[b & 0xffffffffu]; });
    }
  }

  /// Stable LSD radix sort of Keys by their upper 32 bits, one byte a pass;
  /// a byte that all keys share needs no pass.
  void radixSortHighHalf()
  {
    const std::size_t n = this->Keys.size();
    std::array<std::array<std::uint32_t, 256>, 4> counts{};
    for (std::uint64_t key : this->Keys)
    {
      for (int d = 0; d < 4; ++d)
      {
        ++counts[d][(key >> (32 + 8 * d)) & 0xffu];
      }
    }
    this->Buffer.resize(n);
    for (int d = 0; d < 4; ++d)
    {
      auto& count = counts[d];
      if (count[(this->Keys[0] >> (32 + 8 * d)) & 0xffu] == n)
      {
        continue;
      }
      std::uint32_t offset = 0;
      for (std::uint32_t& c : count)
      {
        const std::uint32_t k = c;
        c = offset;
        offset += k;
      }
      for (std::uint64_t key : this->Keys)
      {
        this->Buffer[count[(key >> (32 + 8 * d)) & 0xffu]++] = key;
      }
      this->Keys.swap(this->Buffer);
    }
  }

  std::vector<std::uint64_t> Keys;
  std::vector<std::uint64_t> Buffer;
};

/// The candidates of one ring of an edge's spheres, taken from the runs of
/// grid slots that its query reads: the triangles (seeds aside) whose
/// barycentre lies within the ball and whose farthest vertex falls in the
/// ring. The farthest vertex's squared distance far2 is estimated from the
/// float offsets; its class in the ring is taken from the estimate when the
/// margin leaves no doubt (nearly every triangle), from far2 otherwise, so
/// the class is always far2's. On a processor with AVX2 four slots are
/// tested at a time; both paths give the same candidates.
struct RingCollector
{
  const TriangleMesh& mesh;
  const BarycentreGrid& grid;
  const RingClasses classes;
  const Vec3& centre;
  const Vec3& planeNormal;
  const std::array<std::int32_t, 2>& seeds;
  const double radius2; ///< of the ball that barycentres must lie in
  const double margin;  ///< bound of |far2 - its estimate|
  const std::uint8_t level;
  CandidateList& candidates;

  /// A class of add(): the estimate left the class in doubt.
  static constexpr int Unsettled = -3;

  void collect(std::int32_t begin, std::int32_t end)
  {
    this->candidates.reserve(static_cast<std::size_t>(end - begin));
#if defined(FL_SIMD_AVX2)
    if (simd::avx2())
    {
      begin = this->collectAvx2(begin, end);
    }
#endif
    for (std::int32_t slot = begin; slot < end; ++slot)
    {
      const Vec3 u = this->grid.barycentre(slot) - this->centre;
      if (squaredLength(u) > this->radius2)
      {
        continue;
      }
      double estimate = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        estimate = std::max(estimate, squaredLength(u + this->grid.offset(slot, k)));
      }
      const int ring = this->classes.of(estimate + this->margin);
      this->add(slot, u, estimate - this->margin > this->classes.lowerEnd(ring) ? ring : Unsettled);
    }
  }

private:
  /// The squared length in the order the vector path sums it.
  static double squaredLength(const Vec3& v)
  {
    return (v.x() * v.x() + v.y() * v.y()) + v.z() * v.z();
  }

  /// Adds the triangle of slot (u: its barycentre - centre, ring: the class
  /// of its far2 or Unsettled) if it is a candidate of the ring.
  void add(std::int32_t slot, const Vec3& u, int ring)
  {
    const std::int32_t t = this->grid.id(slot);
    if (t == this->seeds[0] || t == this->seeds[1])
    {
      return;
    }
    if (ring == Unsettled)
    {
      ring = this->classes.of(farthestVertex2(this->mesh, t, this->centre));
    }
    if (ring < 0)
    {
      return;
    }
    const double distance = this->planeNormal.dot(u);
    this->candidates.add(
      { std::abs(distance), t, slot, static_cast<std::uint8_t>(distance >= 0.0 ? 0 : 1),
        static_cast<std::uint8_t>(ring), this->level });
  }

#if defined(FL_SIMD_AVX2)
  __attribute__((target("avx2"))) static __m256d squaredLength(__m256d x, __m256d y, __m256d z)
  {
    return _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)), _mm256_mul_pd(z, z));
  }

  /// The scalar loop of collect() on four slots at a time, up to the last
  /// full group of four; returns where it stopped. Each lane computes what
  /// the scalar loop does, in the same order, without FMA; a lane goes on to
  /// add() unless it is outside the ball, or settled outside the ring.
  __attribute__((target("avx2"))) std::int32_t collectAvx2(std::int32_t begin, std::int32_t end)
  {
    const double* x = this->grid.coordinates(0);
    const double* y = this->grid.coordinates(1);
    const double* z = this->grid.coordinates(2);
    const __m256d cx = _mm256_set1_pd(this->centre.x());
    const __m256d cy = _mm256_set1_pd(this->centre.y());
    const __m256d cz = _mm256_set1_pd(this->centre.z());
    const __m256d radius2 = _mm256_set1_pd(this->radius2);
    const __m256d margin = _mm256_set1_pd(this->margin);
    const __m256d inner2 = _mm256_set1_pd(this->classes.inner2);
    const __m256d outer2 = _mm256_set1_pd(this->classes.outer2);
    const __m256d below = _mm256_set1_pd(-std::numeric_limits<double>::infinity());
    const __m256d one = _mm256_set1_pd(1.0);
    std::int32_t slot = begin;
    for (; slot + 4 <= end; slot += 4)
    {
      const __m256d ux = _mm256_sub_pd(_mm256_loadu_pd(x + slot), cx);
      const __m256d uy = _mm256_sub_pd(_mm256_loadu_pd(y + slot), cy);
      const __m256d uz = _mm256_sub_pd(_mm256_loadu_pd(z + slot), cz);
      const int inBall =
        _mm256_movemask_pd(_mm256_cmp_pd(squaredLength(ux, uy, uz), radius2, _CMP_LE_OQ));
      if (inBall == 0)
      {
        continue;
      }
      __m256d estimate = _mm256_setzero_pd();
      for (int k = 0; k < 3; ++k)
      {
        const __m256d ox = _mm256_cvtps_pd(_mm_loadu_ps(this->grid.offsets(3 * k) + slot));
        const __m256d oy = _mm256_cvtps_pd(_mm_loadu_ps(this->grid.offsets(3 * k + 1) + slot));
        const __m256d oz = _mm256_cvtps_pd(_mm_loadu_ps(this->grid.offsets(3 * k + 2) + slot));
        estimate = _mm256_max_pd(estimate,
          squaredLength(_mm256_add_pd(ux, ox), _mm256_add_pd(uy, oy), _mm256_add_pd(uz, oz)));
      }
      // RingClasses::of(high) and lowerEnd of that class, lane by lane.
      const __m256d high = _mm256_add_pd(estimate, margin);
      __m256d count = _mm256_setzero_pd();
      __m256d lowerEnd = inner2;
      for (double r2 : this->classes.radii2)
      {
        const __m256d radius = _mm256_set1_pd(r2);
        const __m256d under = _mm256_cmp_pd(radius, high, _CMP_LT_OQ);
        count = _mm256_add_pd(count, _mm256_and_pd(under, one));
        lowerEnd = _mm256_max_pd(lowerEnd, _mm256_blendv_pd(below, radius, under));
      }
      const __m256d beyond = _mm256_cmp_pd(high, outer2, _CMP_GT_OQ);
      const __m256d inside = _mm256_cmp_pd(high, inner2, _CMP_LE_OQ);
      lowerEnd = _mm256_blendv_pd(lowerEnd, outer2, beyond);
      lowerEnd = _mm256_blendv_pd(lowerEnd, below, inside);
      const __m256d settled = _mm256_cmp_pd(_mm256_sub_pd(estimate, margin), lowerEnd, _CMP_GT_OQ);
      const int settledOutside =
        _mm256_movemask_pd(_mm256_and_pd(settled, _mm256_or_pd(beyond, inside)));
      int lanes = inBall & ~settledOutside;
      if (lanes == 0)
      {
        continue;
      }
      alignas(32) double counts[4];
      _mm256_store_pd(counts, count);
      const int settledLanes = _mm256_movemask_pd(settled);
      for (; lanes != 0; lanes &= lanes - 1)
      {
        const int lane = __builtin_ctz(lanes);
        const Vec3 u = this->grid.barycentre(slot + lane) - this->centre;
        this->add(
          slot + lane, u, (settledLanes >> lane) & 1 ? static_cast<int>(counts[lane]) : Unsettled);
      }
    }
    return slot;
  }
#endif
};

/// A sorted candidate with what the region growing reads, gathered once per
/// edge so that the growing at every scale streams through memory.
struct Visit
{
  Vec3 normal;
  double area;
  std::uint8_t side;
  std::uint8_t firstScale;
};

/// The growing regions of one edge, per side (0: right, 1: left) and scale:
/// the area-weighted sum of their normals. The region normal is
/// sum / |sum|; the acceptance test compares with the sum directly, without
/// normalising it after every addition (a square root and a division on the
/// critical path of the growing). Stored by component (the x of every
/// scale, then y, then z, per side) so that four scales load into one
/// vector.
struct RegionSums
{
  std::size_t stride = 0;     ///< the scales, rounded up to a multiple of 4
  std::vector<double> values; ///< [(3 side + component) stride + scale], and 3 more

  void reset(std::size_t scales)
  {
    this->stride = (scales + 3) / 4 * 4;
    // A vector of four from the last scale reads 3 values past the end.
    this->values.assign(6 * this->stride + 3, 0.0);
  }
  double* component(int side, int c) { return this->values.data() + (3 * side + c) * this->stride; }
  const double* component(int side, int c) const
  {
    return this->values.data() + (3 * side + c) * this->stride;
  }
  Vec3 sum(int side, std::size_t s) const
  {
    return Vec3(
      this->component(side, 0)[s], this->component(side, 1)[s], this->component(side, 2)[s]);
  }
  void seed(int side, std::size_t s, const Vec3& n, double area)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->component(side, c)[s] = area * n[c];
    }
  }
  void add(int side, std::size_t s, const Vec3& n, double area)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->component(side, c)[s] += area * n[c];
    }
  }
  Vec3 normal(int side, std::size_t s) const
  {
    const Vec3 v = this->sum(side, s);
    const double length = v.norm();
    return length > 0.0 ? Vec3(v / length) : Vec3::Zero();
  }
};

/// The acceptance test: angle(n, sum) < acceptance angle, for a unit n,
/// written n.sum > cos * |sum| and squared to avoid the square root.
struct Acceptance
{
  double cos;
  double cos2;

  bool operator()(const Vec3& n, const Vec3& sum) const
  {
    const double d = n.dot(sum);
    const double limit2 = this->cos2 * sum.squaredNorm();
    return this->cos >= 0.0 ? d > 0.0 && d * d > limit2 : d >= 0.0 || d * d < limit2;
  }
};

/// Per-thread buffers, reused by every edge the thread processes.
struct Scratch
{
  CandidateList candidates;
  CandidateOrder order;
  std::vector<Visit> visits; ///< the candidates in visiting order
  RegionSums regions;
  /// Rejected candidates (indices into visits) of [2 * scale + side].
  std::vector<std::vector<std::int32_t>> rejected;
  std::vector<double> radii2;
  /// Estimator::meanNormalAngles: per visit, its barycentre less the
  /// edge's midpoint; sums per first scale and side.
  std::vector<Vec3> offsets;
  std::vector<Vec3> meanSums;
  std::uint64_t visited = 0;
  std::uint64_t degenerate = 0;
  std::uint64_t flat = 0;
  std::uint64_t flatValues = 0;
};

/// The estimator for one mesh and one parameter set; estimate() is called
/// concurrently for different edges and only reads the members.
class Estimator
{
public:
  Estimator(const TriangleMesh& mesh, const MeshEdges& edges, const TriangleGeometry& geometry,
    const TangentPlaneAngleParameters& parameters)
    : Mesh(mesh)
    , Edges(edges)
    , Geometry(geometry)
    , Normals(consistentlyOrientedNormals(edges, geometry))
    , Radii(scaleRadii(parameters, scaleReferenceLength(mesh, edges, parameters.reference)))
    , CosAcceptance(std::cos(parameters.acceptanceAngle / DegreesPerRadian))
    , Accepts{ CosAcceptance, CosAcceptance * CosAcceptance }
    , MinimumRadiusFactor(parameters.minimumRadiusFactor)
    , Retest(parameters.retestRejected)
    , MeanNormals(parameters.meanNormalAngles)
    , Budget(parameters.sampleBudget)
    , Thinning(parameters.ringThinning)
    , Keys(this->Budget > 0 ? triangleSamplingKeys(mesh, geometry) : std::vector<std::uint32_t>{})
    , MeanArea(this->Budget > 0 ? meanPositiveArea(geometry) : 0.0)
    , CoordinateSlack(coordinateRoundingSlack(mesh))
  {
    this->buildGrids(mesh, edges);
    if (this->Budget > 0 && parameters.flatTolerance > 0.0)
    {
      this->Flat =
        std::make_unique<FlatSpheres>(mesh, geometry, this->Normals, parameters.flatTolerance);
    }
  }

  std::size_t numberOfScales() const { return this->Radii.size(); }

  /// Writes the angle (degrees) of edge e at every scale into out, and
  /// when meanOut is not null its mean-normal angles
  /// (TangentPlaneAngleParameters::meanNormalAngles) into meanOut.
  void estimate(std::size_t e, Scratch& scratch, double* out, double* meanOut) const
  {
    const std::size_t nScales = this->Radii.size();
    if (this->Edges.types[e] != InteriorEdge)
    {
      std::fill(out, out + nScales, 180.0);
      fillMean(meanOut, 0, nScales, 180.0);
      return;
    }
    const std::array<std::int32_t, 2> seeds = { this->Edges.triangle(e, 0),
      this->Edges.triangle(e, 1) };
    const Vec3& a = this->Mesh.points[this->Edges.vertices[e][0]];
    const Vec3& b = this->Mesh.points[this->Edges.vertices[e][1]];
    const Vec3 midpoint = 0.5 * (a + b);
    // Seed normals: the first as made consistent over the mesh, the second
    // flipped to agree with it across e (they agree on any orientable mesh;
    // orientedNormal also settles the pair on a non-orientable one).
    const Vec3& n0 = this->Normals[seeds[0]];
    const bool flipped0 = n0.dot(this->Geometry.normals[seeds[0]]) < 0.0;
    const Vec3 oriented1 = orientedNormal(this->Edges, this->Geometry, e, 1);
    const Vec3 n1 = flipped0 ? Vec3(-oriented1) : oriented1;
    Vec3 planeNormal;
    if (!this->separatingPlane(b - a, midpoint, seeds, n0, n1, planeNormal))
    {
      ++scratch.degenerate;
      const double dihedral = n0.squaredNorm() == 0.0 || n1.squaredNorm() == 0.0
                                ? 0.0
                                : angleBetween(n0, n1) * DegreesPerRadian;
      std::fill(out, out + nScales, dihedral);
      fillMean(meanOut, 0, nScales, dihedral);
      return;
    }
    this->sphereRadii(e, scratch);
    // The scales below firstGrown are flat spheres (FlatSpheres).
    std::size_t firstGrown = 0;
    if (this->Flat)
    {
      const double flat2 = this->Flat->flatRadius2(midpoint, scratch.radii2.back(), n0, n1, seeds);
      while (firstGrown < nScales && scratch.radii2[firstGrown] < flat2)
      {
        ++firstGrown;
      }
      const double seedsAngle = angleBetween(n0, n1) * DegreesPerRadian;
      std::fill(out, out + firstGrown, seedsAngle);
      fillMean(meanOut, 0, firstGrown, seedsAngle);
      scratch.flatValues += firstGrown;
      if (firstGrown == nScales)
      {
        ++scratch.flat;
        return;
      }
    }
    this->collectCandidates(midpoint, planeNormal, seeds, scratch);
    this->growRegions(seeds, n0, n1, firstGrown, scratch, out);
    if (meanOut)
    {
      this->meanNormalAngles(seeds, n0, n1, planeNormal, firstGrown, scratch, meanOut);
    }
  }

private:
  static void fillMean(double* meanOut, std::size_t first, std::size_t last, double value)
  {
    if (meanOut)
    {
      std::fill(meanOut + first, meanOut + last, value);
    }
  }

  /// The angle between the area-weighted sums of the normals of the
  /// candidates on each side of a plane through the edge's midpoint (seeds
  /// included), at the scales from firstGrown on, in degrees: no
  /// acceptance test. The sum of area-weighted normals over a patch is its
  /// vector area, which depends on the patch's boundary alone, so noise
  /// inside the sphere averages out however much it tilts single triangles
  /// (long skinny ones included), where the growing stops at its seeds.
  /// The plane is not the seeds' bisector: noise tilts the seeds and the
  /// edge itself, and a plane through a tilted edge cuts into both faces
  /// further out. It is made the bisector of the two sides' mean normals
  /// at the smallest grown scale (normal m0 - m1), MeanNormalSplits times,
  /// starting from the separating plane of the growing.
  void meanNormalAngles(const std::array<std::int32_t, 2>& seeds, const Vec3& n0, const Vec3& n1,
    const Vec3& planeNormal, std::size_t firstGrown, Scratch& scratch, double* meanOut) const
  {
    const std::size_t nScales = this->Radii.size();
    const std::array<Vec3, 2> seedSums = { Vec3(this->Geometry.areas[seeds[0]] * n0),
      Vec3(this->Geometry.areas[seeds[1]] * n1) };
    Vec3 plane = planeNormal;
    const auto sideOf = [&](std::size_t i) { return scratch.offsets[i].dot(plane) >= 0.0 ? 0 : 1; };
    for (int split = 0; split < MeanNormalSplits; ++split)
    {
      std::array<Vec3, 2> sums = seedSums;
      std::array<Vec3, 2> moments = { Vec3::Zero(), Vec3::Zero() };
      std::array<double, 2> areas = { 0.0, 0.0 };
      for (std::size_t i = 0; i < scratch.visits.size(); ++i)
      {
        const Visit& v = scratch.visits[i];
        if (v.firstScale <= firstGrown)
        {
          const int side = sideOf(i);
          sums[side] += v.area * v.normal;
          moments[side] += v.area * scratch.offsets[i];
          areas[side] += v.area;
        }
      }
      const double l0 = sums[0].norm(), l1 = sums[1].norm();
      if (!(l0 > 0.0 && l1 > 0.0 && areas[0] > 0.0 && areas[1] > 0.0))
      {
        break;
      }
      Vec3 next = sums[0] / l0 - sums[1] / l1;
      const double length = next.norm();
      if (!(length > 1e-9))
      {
        break; // the sides are parallel: no bisector to turn to
      }
      next /= length;
      // Side 0 stays the side of sums[0]: its centroid on the positive side.
      if ((moments[0] / areas[0] - moments[1] / areas[1]).dot(next) < 0.0)
      {
        next = -next;
      }
      plane = next;
    }
    // Sums of the candidates whose first scale is s, per side: [2 s + side].
    std::vector<Vec3>& added = scratch.meanSums;
    added.assign(2 * nScales, Vec3::Zero());
    for (std::size_t i = 0; i < scratch.visits.size(); ++i)
    {
      const Visit& v = scratch.visits[i];
      added[2 * std::max<std::size_t>(v.firstScale, firstGrown) + sideOf(i)] += v.area * v.normal;
    }
    std::array<Vec3, 2> sums = seedSums;
    for (std::size_t s = firstGrown; s < nScales; ++s)
    {
      sums[0] += added[2 * s];
      sums[1] += added[2 * s + 1];
      meanOut[s] = angleBetween(sums[0], sums[1]) * DegreesPerRadian;
    }
  }

  /// The sampling level at this distance from the edge: the smallest l with
  /// pi r^2 / (mean area 2^l) <= budget (at most MaximumSamplingLevel); 0
  /// when exact.
  int samplingLevelAt(double radius) const
  {
    if (this->Budget == 0 || !(this->MeanArea > 0.0))
    {
      return 0;
    }
    const double ratio =
      Pi * radius * radius / (this->MeanArea * static_cast<double>(this->Budget));
    return ratio > 1.0
             ? std::min(MaximumSamplingLevel, static_cast<int>(std::ceil(std::log2(ratio))))
             : 0;
  }

  /// The sample ring `level` reads: rate 2^-samplingRate(level), that is
  /// 2^-l thinned by 2^-min(thinning, l - 1). The first sampled ring keeps
  /// the budget's density, the next ones thin out progressively: a mesh
  /// just large enough to be sampled moves little, a very fine one saves
  /// most of its far rings.
  int samplingRate(int level) const
  {
    return level == 0 ? 0
                      : std::min(MaximumSamplingLevel, level + std::min(this->Thinning, level - 1));
  }

  /// One grid per sampling level up to that of the largest nominal radius;
  /// the grid of level l holds the triangles whose key is below 2^(32 - l).
  void buildGrids(const TriangleMesh& mesh, const MeshEdges& edges)
  {
    const double meanEdge = scaleReferenceLength(mesh, edges, ScaleReference::MeanEdgeLength);
    const double largest = this->Radii.back();
    const int top = this->samplingLevelAt(largest);
    const std::vector<VertexOffsets> offsets = vertexOffsets(mesh, this->Geometry);
    this->Grids.reserve(static_cast<std::size_t>(top) + 1);
    for (int level = 0; level <= top; ++level)
    {
      // The radius where this level's ring ends.
      double reach = largest;
      if (level < top)
      {
        this->RingEnds2.push_back(
          std::ldexp(this->MeanArea * static_cast<double>(this->Budget), level) / Pi);
        reach = std::min(reach, std::sqrt(this->RingEnds2.back()));
      }
      // A quarter of that radius keeps the cells read close to the ring
      // (forEachInRing reads each row only where it meets it); the mean
      // edge length (times the spacing of the sample) keeps cells from being
      // emptier than one triangle.
      const int rate = this->samplingRate(level);
      const double cell = std::max(0.25 * reach, meanEdge * std::sqrt(std::ldexp(1.0, rate)));
      // A sample of rate 2^-rate weights its areas by 2^rate.
      this->Grids.emplace_back(this->Geometry, cell, offsets, this->Normals, LevelWeights[rate],
        this->Keys, std::uint64_t(1) << (32 - rate));
    }
  }

  /// The plane through the edge that bisects its two triangles, oriented so
  /// that seed 0 lies on the >= 0 (right) side. False when it does not put
  /// the seeds strictly on opposite sides (degenerate pair).
  bool separatingPlane(const Vec3& direction, const Vec3& midpoint,
    const std::array<std::int32_t, 2>& seeds, const Vec3& n0, const Vec3& n1, Vec3& normal) const
  {
    if (n0.squaredNorm() == 0.0 || n1.squaredNorm() == 0.0)
    {
      return false;
    }
    normal = direction.cross(n0 + n1);
    const double length = normal.norm();
    if (!(length > 0.0))
    {
      return false;
    }
    normal /= length;
    const double d0 = normal.dot(this->Geometry.barycentres[seeds[0]] - midpoint);
    const double d1 = normal.dot(this->Geometry.barycentres[seeds[1]] - midpoint);
    if (d0 < 0.0)
    {
      normal = -normal;
    }
    return d0 * d1 < 0.0;
  }

  /// Fills scratch.radii2 with the squared radius of each scale at e.
  void sphereRadii(std::size_t e, Scratch& scratch) const
  {
    const double floorRadius = this->MinimumRadiusFactor * this->shortestSeedEdge(e);
    scratch.radii2.resize(this->Radii.size());
    for (std::size_t s = 0; s < this->Radii.size(); ++s)
    {
      const double r = std::max(this->Radii[s], floorRadius);
      scratch.radii2[s] = r * r;
    }
  }

  /// Fills scratch.candidates with the triangles inside the largest sphere
  /// (radii from sphereRadii), sorted by distance to the separating plane.
  void collectCandidates(const Vec3& midpoint, const Vec3& planeNormal,
    const std::array<std::int32_t, 2>& seeds, Scratch& scratch) const
  {
    const double largest2 = scratch.radii2.back();
    scratch.candidates.clear();
    // Ring l of the sphere (between the radii where levels l - 1 and l end)
    // is read from the sample of level l; the last ring reaches the largest
    // sphere.
    const int top = static_cast<int>(this->Grids.size()) - 1;
    double inner2 = -1.0;
    for (int level = 0; level <= top && inner2 < largest2; ++level)
    {
      const double outer2 = level == top ? largest2 : std::min(largest2, this->RingEnds2[level]);
      this->collectRing(midpoint, planeNormal, seeds, level, inner2, outer2, scratch);
      inner2 = outer2;
    }
    const std::vector<std::uint64_t>& order = scratch.order.sort(scratch.candidates);
    scratch.visits.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      const Candidate& c = scratch.candidates[order[i]];
      const BarycentreGrid& grid = this->Grids[c.level];
      scratch.visits[i] = { grid.normal(c.slot), grid.weightedArea(c.slot), c.side, c.firstScale };
    }
    if (this->MeanNormals)
    {
      scratch.offsets.resize(order.size());
      for (std::size_t i = 0; i < order.size(); ++i)
      {
        const Candidate& c = scratch.candidates[order[i]];
        scratch.offsets[i] = this->Grids[c.level].barycentre(c.slot) - midpoint;
      }
    }
  }

  /// Adds the triangles of the sample of this level whose three vertices
  /// lie within sqrt(outer2) of the midpoint but not all within sqrt(inner2).
  void collectRing(const Vec3& midpoint, const Vec3& planeNormal,
    const std::array<std::int32_t, 2>& seeds, int level, double inner2, double outer2,
    Scratch& scratch) const
  {
    const RingClasses classes{ inner2, outer2, scratch.radii2 };
    // A triangle with its three vertices in the sphere has its barycentre
    // there too, so the barycentre query misses no candidate. One whose
    // barycentre lies within the inner radius less its reach has its three
    // vertices within the inner sphere: the query may pass those over.
    const BarycentreGrid& grid = this->Grids[level];
    const double hole = inner2 > 0.0 ? (std::sqrt(inner2) - (1.0 + 1e-6) * grid.largestReach()) *
                                           (1.0 - RoundingSlack) -
                                         4.0 * this->CoordinateSlack
                                     : 0.0;
    const double radius = std::sqrt(outer2);
    // |far2 - far2 from the float offsets| <= margin: the float rounding of
    // an offset (2^-24 of the reach) and of the differences of coordinates,
    // over distances of at most the radius plus the reach.
    const double span = radius + grid.largestReach();
    const double error = 1.2e-7 * grid.largestReach() + 4.0 * this->CoordinateSlack;
    const double margin = 2.0 * span * error + error * error +
                          8.0 * std::numeric_limits<double>::epsilon() * span * span;
    RingCollector collector{ this->Mesh, grid, classes, midpoint, planeNormal, seeds,
      radius * radius, margin, static_cast<std::uint8_t>(level), scratch.candidates };
    grid.forEachRunInRing(midpoint, hole,
      radius * (1.0 + RoundingSlack) + 2.0 * this->CoordinateSlack,
      [&](std::int32_t begin, std::int32_t end) { collector.collect(begin, end); });
  }

  /// Region growing at every scale from firstGrown on, in one pass over the
  /// sorted candidates: a candidate is offered, in turn, to the regions of
  /// every such scale whose sphere holds it. The scales do not interact
  /// (each has its own regions and rejected lists), so this is the growing
  /// of each scale on its own, with the independent scales interleaved.
  /// Writes the angle between the two final region normals of each of those
  /// scales, in degrees.
  void growRegions(const std::array<std::int32_t, 2>& seeds, const Vec3& n0, const Vec3& n1,
    std::size_t firstGrown, Scratch& scratch, double* out) const
  {
    const std::size_t nScales = this->Radii.size();
    RegionSums& regions = scratch.regions;
    regions.reset(nScales);
    scratch.rejected.resize(2 * nScales);
    for (std::size_t s = firstGrown; s < nScales; ++s)
    {
      regions.seed(0, s, n0, this->Geometry.areas[seeds[0]]);
      regions.seed(1, s, n1, this->Geometry.areas[seeds[1]]);
      scratch.rejected[2 * s].clear();
      scratch.rejected[2 * s + 1].clear();
    }
    std::uint64_t visited = 0;
#if defined(FL_SIMD_AVX2)
    if (simd::avx2())
    {
      visited = this->growAvx2(firstGrown, scratch);
    }
    else
#endif
    {
      visited = this->grow(firstGrown, scratch);
    }
    if (this->Retest)
    {
      for (std::size_t k = 2 * firstGrown; k < 2 * nScales; ++k)
      {
        // Against the normal the growing ended with, so that the re-test
        // does not depend on the order of the rejected triangles.
        const int side = static_cast<int>(k % 2);
        const std::size_t s = k / 2;
        const Vec3 final = regions.normal(side, s);
        for (std::int32_t i : scratch.rejected[k])
        {
          const Visit& c = scratch.visits[i];
          if (c.normal.dot(final) > this->CosAcceptance)
          {
            regions.add(side, s, c.normal, c.area);
          }
        }
        visited += scratch.rejected[k].size();
      }
    }
    scratch.visited += visited;
    for (std::size_t s = firstGrown; s < nScales; ++s)
    {
      out[s] = angleBetween(regions.normal(0, s), regions.normal(1, s)) * DegreesPerRadian;
    }
  }

  /// The growing of growRegions over the sorted candidates (scratch.visits),
  /// at the scales from firstGrown on; returns the number of offers.
  std::uint64_t grow(std::size_t firstGrown, Scratch& scratch) const
  {
    const std::size_t nScales = this->Radii.size();
    RegionSums& regions = scratch.regions;
    std::uint64_t visited = 0;
    const auto nVisits = static_cast<std::int32_t>(scratch.visits.size());
    for (std::int32_t i = 0; i < nVisits; ++i)
    {
      const Visit& c = scratch.visits[i];
      const std::size_t first = std::max<std::size_t>(c.firstScale, firstGrown);
      visited += nScales - first;
      for (std::size_t s = first; s < nScales; ++s)
      {
        if (this->Accepts(c.normal, regions.sum(c.side, s)))
        {
          regions.add(c.side, s, c.normal, c.area);
        }
        else
        {
          scratch.rejected[2 * s + c.side].push_back(i);
        }
      }
    }
    return visited;
  }

#if defined(FL_SIMD_AVX2)
  /// grow() with each candidate offered to four scales at a time: the
  /// acceptance test and the sums of the portable loop, operation for
  /// operation (products and sums rounded apart, as without FMA), so that
  /// both give the same bits.
  __attribute__((target("avx2"))) std::uint64_t growAvx2(
    std::size_t firstGrown, Scratch& scratch) const
  {
    const std::size_t nScales = this->Radii.size();
    const __m256d cos2 = _mm256_set1_pd(this->Accepts.cos2);
    const __m256d zero = _mm256_setzero_pd();
    const __m256d laneIndices = _mm256_set_pd(3.0, 2.0, 1.0, 0.0);
    const bool acute = this->Accepts.cos >= 0.0;
    std::uint64_t visited = 0;
    const auto nVisits = static_cast<std::int32_t>(scratch.visits.size());
    for (std::int32_t i = 0; i < nVisits; ++i)
    {
      const Visit& c = scratch.visits[i];
      const std::size_t first = std::max<std::size_t>(c.firstScale, firstGrown);
      visited += nScales - first;
      double* x = scratch.regions.component(c.side, 0);
      double* y = scratch.regions.component(c.side, 1);
      double* z = scratch.regions.component(c.side, 2);
      const __m256d nx = _mm256_set1_pd(c.normal.x());
      const __m256d ny = _mm256_set1_pd(c.normal.y());
      const __m256d nz = _mm256_set1_pd(c.normal.z());
      const __m256d ax = _mm256_set1_pd(c.area * c.normal.x());
      const __m256d ay = _mm256_set1_pd(c.area * c.normal.y());
      const __m256d az = _mm256_set1_pd(c.area * c.normal.z());
      for (std::size_t s = first; s < nScales; s += 4)
      {
        const __m256d sx = _mm256_loadu_pd(x + s);
        const __m256d sy = _mm256_loadu_pd(y + s);
        const __m256d sz = _mm256_loadu_pd(z + s);
        const __m256d d = _mm256_add_pd(
          _mm256_add_pd(_mm256_mul_pd(nx, sx), _mm256_mul_pd(ny, sy)), _mm256_mul_pd(nz, sz));
        const __m256d norm2 = _mm256_add_pd(
          _mm256_add_pd(_mm256_mul_pd(sx, sx), _mm256_mul_pd(sy, sy)), _mm256_mul_pd(sz, sz));
        const __m256d limit2 = _mm256_mul_pd(cos2, norm2);
        const __m256d d2 = _mm256_mul_pd(d, d);
        const __m256d accept = acute ? _mm256_and_pd(_mm256_cmp_pd(d, zero, _CMP_GT_OQ),
                                         _mm256_cmp_pd(d2, limit2, _CMP_GT_OQ))
                                     : _mm256_or_pd(_mm256_cmp_pd(d, zero, _CMP_GE_OQ),
                                         _mm256_cmp_pd(d2, limit2, _CMP_LT_OQ));
        // Lanes past the last scale (the next component's, or padding) are
        // written back as they were and not rejected.
        const __m256d inRange =
          _mm256_cmp_pd(laneIndices, _mm256_set1_pd(static_cast<double>(nScales - s)), _CMP_LT_OQ);
        const __m256d add = _mm256_and_pd(accept, inRange);
        _mm256_storeu_pd(x + s, _mm256_blendv_pd(sx, _mm256_add_pd(sx, ax), add));
        _mm256_storeu_pd(y + s, _mm256_blendv_pd(sy, _mm256_add_pd(sy, ay), add));
        _mm256_storeu_pd(z + s, _mm256_blendv_pd(sz, _mm256_add_pd(sz, az), add));
        const int rejected = _mm256_movemask_pd(_mm256_andnot_pd(accept, inRange));
        for (int lanes = rejected; lanes != 0; lanes &= lanes - 1)
        {
          const std::size_t scale = s + static_cast<std::size_t>(__builtin_ctz(lanes));
          scratch.rejected[2 * scale + c.side].push_back(i);
        }
      }
    }
    return visited;
  }
#endif

  double shortestSeedEdge(std::size_t e) const
  {
    const Vec3& a = this->Mesh.points[this->Edges.vertices[e][0]];
    const Vec3& b = this->Mesh.points[this->Edges.vertices[e][1]];
    double shortest = (b - a).norm();
    for (int k = 0; k < 2; ++k)
    {
      const Vec3& o = this->Mesh.points[this->Edges.opposite(e, k)];
      shortest = std::min({ shortest, (o - a).norm(), (o - b).norm() });
    }
    return shortest;
  }

  const TriangleMesh& Mesh;
  const MeshEdges& Edges;
  const TriangleGeometry& Geometry;
  const std::vector<Vec3> Normals;
  const std::vector<double> Radii;
  const double CosAcceptance;
  const Acceptance Accepts;
  const double MinimumRadiusFactor;
  const bool Retest;
  const bool MeanNormals; ///< TangentPlaneAngleParameters::meanNormalAngles
  const std::size_t Budget;
  const int Thinning;                    ///< TangentPlaneAngleParameters::ringThinning
  const std::vector<std::uint32_t> Keys; ///< empty when exact
  const double MeanArea;
  /// Absolute rounding allowance of a distance between two points of the
  /// mesh (a few units in the last place of its largest coordinate).
  const double CoordinateSlack;
  std::vector<BarycentreGrid> Grids; ///< [sampling level]
  std::unique_ptr<FlatSpheres> Flat; ///< null when exact or without a tolerance
  /// Squared radius where the ring of each level but the last ends.
  std::vector<double> RingEnds2;
};

void checkInputs(const TriangleMesh& mesh, const MeshEdges& edges, const TriangleGeometry& geometry)
{
  const std::size_t nTriangles = mesh.triangles.size();
  if (geometry.normals.size() != nTriangles || geometry.areas.size() != nTriangles ||
      geometry.barycentres.size() != nTriangles)
  {
    throw std::invalid_argument("tangent-plane angle: the triangle geometry is not the mesh's");
  }
  if (edges.triangleEdges.size() != nTriangles ||
      edges.triangleOffsets.size() != edges.size() + 1 || edges.types.size() != edges.size())
  {
    throw std::invalid_argument("tangent-plane angle: the edges are not those of the triangle mesh "
                                "(edge lines have no triangles)");
  }
}
} // namespace

double scaleReferenceLength(
  const TriangleMesh& mesh, const MeshEdges& edges, ScaleReference reference)
{
  switch (reference)
  {
    case ScaleReference::SmallestSide:
      return mesh.boundingBox().smallestDimension();
    case ScaleReference::Diagonal:
      return mesh.boundingBox().diagonal();
    case ScaleReference::MeanEdgeLength:
    {
      if (edges.size() == 0)
      {
        return 0.0;
      }
      double sum = 0.0;
      for (const auto& v : edges.vertices)
      {
        sum += (mesh.points[v[1]] - mesh.points[v[0]]).norm();
      }
      return sum / static_cast<double>(edges.size());
    }
    case ScaleReference::GyrationRadius:
      return surfaceGyrationRadius(mesh);
  }
  return 0.0;
}

double surfaceGyrationRadius(const TriangleMesh& mesh)
{
  // Two passes (centroid, then moments about it) so that a part far from the
  // origin loses no digits; a triangle's own second moment about its centroid
  // is area * (|a - g|^2 + |b - g|^2 + |c - g|^2) / 12.
  double area = 0.0;
  Vec3 weighted = Vec3::Zero();
  for (const Triangle& t : mesh.triangles)
  {
    const Vec3& a = mesh.points[t[0]];
    const Vec3& b = mesh.points[t[1]];
    const Vec3& c = mesh.points[t[2]];
    const double at = 0.5 * (b - a).cross(c - a).norm();
    area += at;
    weighted += at * (a + b + c) / 3.0;
  }
  if (!(area > 0.0))
  {
    return 0.0;
  }
  const Vec3 centroid = weighted / area;
  double moment = 0.0;
  for (const Triangle& t : mesh.triangles)
  {
    const Vec3 a = mesh.points[t[0]] - centroid;
    const Vec3 b = mesh.points[t[1]] - centroid;
    const Vec3 c = mesh.points[t[2]] - centroid;
    const double at = 0.5 * (b - a).cross(c - a).norm();
    const Vec3 g = (a + b + c) / 3.0;
    const double own =
      ((a - g).squaredNorm() + (b - g).squaredNorm() + (c - g).squaredNorm()) / 12.0;
    moment += at * (g.squaredNorm() + own);
  }
  return std::sqrt(moment / area);
}

std::vector<double> scaleRadii(
  const TangentPlaneAngleParameters& parameters, double referenceLength)
{
  const double unit = parameters.reference == ScaleReference::MeanEdgeLength
                        ? referenceLength
                        : referenceLength / 100.0;
  std::vector<double> radii;
  radii.reserve(parameters.scales.size());
  for (double s : parameters.scales)
  {
    radii.push_back(s * unit);
  }
  return radii;
}

const char* scaleReferenceName(ScaleReference reference)
{
  switch (reference)
  {
    case ScaleReference::SmallestSide:
      return "smallest";
    case ScaleReference::Diagonal:
      return "diagonal";
    case ScaleReference::MeanEdgeLength:
      return "mean-edge";
    case ScaleReference::GyrationRadius:
      return "gyration";
  }
  return "unknown";
}

bool parseScaleReference(const std::string& name, ScaleReference& out)
{
  for (ScaleReference r : { ScaleReference::SmallestSide, ScaleReference::Diagonal,
         ScaleReference::MeanEdgeLength, ScaleReference::GyrationRadius })
  {
    if (name == scaleReferenceName(r))
    {
      out = r;
      return true;
    }
  }
  return false;
}

std::string scaleLabel(ScaleReference reference, double scale)
{
  std::ostringstream label;
  label << scale << (reference == ScaleReference::MeanEdgeLength ? "x" : "%");
  return label.str();
}

std::string checkTangentPlaneAngleParameters(const TangentPlaneAngleParameters& parameters)
{
  const std::vector<double>& scales = parameters.scales;
  if (scales.empty())
  {
    return "no scales given";
  }
  if (scales.size() > MaximumScales)
  {
    return "at most " + std::to_string(MaximumScales) + " scales are supported";
  }
  for (std::size_t s = 0; s < scales.size(); ++s)
  {
    if (!(std::isfinite(scales[s]) && scales[s] > 0.0))
    {
      std::ostringstream msg;
      msg << "scale " << s + 1 << " (" << scales[s] << ") is not a positive number";
      return msg.str();
    }
    if (s > 0 && !(scales[s] > scales[s - 1]))
    {
      return "the scales must be strictly increasing";
    }
  }
  if (!(parameters.acceptanceAngle > 0.0 && parameters.acceptanceAngle < 180.0))
  {
    std::ostringstream msg;
    msg << "the acceptance angle (" << parameters.acceptanceAngle
        << ") must lie in (0, 180) degrees";
    return msg.str();
  }
  if (!(std::isfinite(parameters.minimumRadiusFactor) && parameters.minimumRadiusFactor >= 0.0))
  {
    return "the minimum radius factor must be a non-negative number";
  }
  if (parameters.ringThinning < 0 || parameters.ringThinning > MaximumRingThinning)
  {
    std::ostringstream msg;
    msg << "the ring thinning (" << parameters.ringThinning << ") must lie in [0, "
        << MaximumRingThinning << "]";
    return msg.str();
  }
  if (!(parameters.flatTolerance >= 0.0 && parameters.flatTolerance < 180.0))
  {
    std::ostringstream msg;
    msg << "the flat-sphere tolerance (" << parameters.flatTolerance
        << ") must lie in [0, 180) degrees";
    return msg.str();
  }
  switch (parameters.reference)
  {
    case ScaleReference::SmallestSide:
    case ScaleReference::Diagonal:
    case ScaleReference::MeanEdgeLength:
    case ScaleReference::GyrationRadius:
      return {};
  }
  return "unknown scale reference";
}

std::vector<Vec3> consistentlyOrientedNormals(
  const MeshEdges& edges, const TriangleGeometry& geometry)
{
  const TriangleOrientation orientation = consistentOrientation(edges);
  const std::size_t n = geometry.normals.size();
  std::vector<Vec3> normals(n);
  for (std::size_t t = 0; t < n; ++t)
  {
    normals[t] = orientation.sign[t] > 0 ? geometry.normals[t] : Vec3(-geometry.normals[t]);
  }
  return normals;
}

namespace
{
/// Runs the estimator on n edges, edge edgeAt(i) for i in [0, n), into
/// degrees[i * numberOfScales ...].
template <typename EdgeAt>
TangentPlaneAngles run(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const TangentPlaneAngleParameters& parameters, std::size_t n,
  EdgeAt&& edgeAt, const std::function<void(double)>& progress)
{
  const std::string problem = checkTangentPlaneAngleParameters(parameters);
  if (!problem.empty())
  {
    throw std::invalid_argument("tangent-plane angle: " + problem);
  }
  checkInputs(mesh, edges, geometry);
  const Estimator estimator(mesh, edges, geometry, parameters);
  TangentPlaneAngles result;
  result.numberOfScales = estimator.numberOfScales();
  result.degrees.resize(n * result.numberOfScales);
  if (parameters.meanNormalAngles)
  {
    result.meanNormalDegrees.resize(n * result.numberOfScales);
  }
  double* meanDegrees = parameters.meanNormalAngles ? result.meanNormalDegrees.data() : nullptr;

  // Edges in a spatial order of their midpoints: neighbouring edges read
  // the same grid cells and triangles. Each value goes to its edge's slot.
  std::vector<Vec3> midpoints(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& ends = edges.vertices[edgeAt(i)];
    midpoints[i] = 0.5 * (mesh.points[ends[0]] + mesh.points[ends[1]]);
  }
  const std::vector<std::int32_t> order = spatialOrder(midpoints);
  midpoints = {};

  vtkSMPThreadLocal<Scratch> scratch;
  // Progress may only be reported from this thread: edges go in blocks, each
  // block in parallel, with a report between blocks. Without a callback one
  // block avoids the barriers.
  const std::size_t blockSize = progress ? std::max<std::size_t>(1, (n + 99) / 100) : n;
  for (std::size_t begin = 0; begin < n; begin += blockSize)
  {
    const std::size_t end = std::min(n, begin + blockSize);
    parallelFor(begin, end,
      [&](std::size_t first, std::size_t last)
      {
        Scratch& local = scratch.Local();
        for (std::size_t j = first; j < last; ++j)
        {
          const std::size_t i = order[j];
          estimator.estimate(edgeAt(i), local, &result.degrees[i * result.numberOfScales],
            meanDegrees ? meanDegrees + i * result.numberOfScales : nullptr);
        }
      });
    if (progress)
    {
      progress(static_cast<double>(end) / static_cast<double>(n));
    }
  }
  // Integer sums: the same totals whatever the threads did.
  for (const Scratch& local : scratch)
  {
    result.candidatesVisited += local.visited;
    result.degenerateEdges += local.degenerate;
    result.flatEdges += local.flat;
    result.flatValues += local.flatValues;
  }
  return result;
}
} // namespace

TangentPlaneAngles estimateTangentPlaneAngles(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const TangentPlaneAngleParameters& parameters,
  const std::function<void(double)>& progress)
{
  return run(
    mesh, edges, geometry, parameters, edges.size(), [](std::size_t e) { return e; }, progress);
}

TangentPlaneAngles estimateTangentPlaneAnglesAt(const TriangleMesh& mesh, const MeshEdges& edges,
  const TriangleGeometry& geometry, const TangentPlaneAngleParameters& parameters,
  const std::vector<std::int32_t>& edgeIds, const std::function<void(double)>& progress)
{
  for (std::int32_t e : edgeIds)
  {
    if (e < 0 || static_cast<std::size_t>(e) >= edges.size())
    {
      throw std::invalid_argument(
        "tangent-plane angle: edge id " + std::to_string(e) + " out of range");
    }
  }
  return run(
    mesh, edges, geometry, parameters, edgeIds.size(),
    [&](std::size_t i) { return static_cast<std::size_t>(edgeIds[i]); }, progress);
}

} // namespace fl
