// SPDX-License-Identifier: BSD-3-Clause
#include "flBoxTree.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fl
{

void BoxTree::build(const std::vector<Vec3>& points, const std::vector<Box3>& boxes, int leafSize)
{
  Nodes.clear();
  BottomUp.clear();
  const auto n = static_cast<std::int32_t>(points.size());
  Order.resize(points.size());
  for (std::int32_t i = 0; i < n; ++i)
  {
    Order[i] = i;
  }
  if (n == 0)
  {
    return;
  }
  leafSize = std::max(leafSize, 1);
  Nodes.reserve(2 * static_cast<std::size_t>(n / leafSize + 1));

  // Iterative build with an explicit work list; children are appended, so
  // every child id is larger than its parent's and the reverse of the node
  // array is a valid bottom-up order.
  Nodes.push_back(Node{ Box3(), 0, n, -1, -1 });
  for (std::size_t k = 0; k < Nodes.size(); ++k)
  {
    const std::int32_t begin = Nodes[k].begin, end = Nodes[k].end;
    Box3 box;
    Box3 spread; // of the splitting points
    for (std::int32_t i = begin; i < end; ++i)
    {
      box.extend(boxes[Order[i]]);
      spread.extend(points[Order[i]]);
    }
    Nodes[k].box = box;
    if (end - begin <= leafSize)
    {
      continue;
    }
    int axis = 0;
    (spread.max - spread.min).maxCoeff(&axis);
    const std::int32_t middle = begin + (end - begin) / 2;
    // Ties broken by item id: the split is a function of the input only.
    std::nth_element(Order.begin() + begin, Order.begin() + middle, Order.begin() + end,
      [&](std::int32_t a, std::int32_t b)
      {
        const double pa = points[a][axis], pb = points[b][axis];
        return pa != pb ? pa < pb : a < b;
      });
    const auto left = static_cast<std::int32_t>(Nodes.size());
    Nodes[k].left = left;
    Nodes[k].right = left + 1;
    Nodes.push_back(Node{ Box3(), begin, middle, -1, -1 });
    Nodes.push_back(Node{ Box3(), middle, end, -1, -1 });
  }
  BottomUp.resize(Nodes.size());
  for (std::size_t k = 0; k < Nodes.size(); ++k)
  {
    BottomUp[k] = static_cast<std::int32_t>(Nodes.size() - 1 - k);
  }
}

namespace
{
/// The 21 low bits of v spread to every third bit.
std::uint64_t spreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
} // namespace

std::vector<std::int32_t> spatialOrder(const std::vector<Vec3>& points)
{
  // Points that are not finite (unused ones may be) rank with the lowest
  // corner of the finite ones' box.
  Box3 bounds;
  for (const Vec3& p : points)
  {
    if (p.allFinite())
    {
      bounds.extend(p);
    }
  }
  // Halved, so that the extent of coordinates near +-1e308 stays finite.
  const Vec3 low = 0.5 * bounds.min;
  const double halfExtent = (0.5 * bounds.max - low).maxCoeff();
  const double cells = static_cast<double>((1 << 21) - 1);
  std::vector<std::pair<std::uint64_t, std::int32_t>> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    std::uint64_t code = 0;
    for (int axis = 0; axis < 3 && points[i].allFinite() && halfExtent > 0.0; ++axis)
    {
      // The fraction first: cells / halfExtent overflows on a tiny extent.
      const double fraction = (0.5 * points[i][axis] - low[axis]) / halfExtent;
      const double cell = std::clamp(fraction * cells, 0.0, cells);
      code |= spreadBits(static_cast<std::uint64_t>(cell)) << axis;
    }
    keys[i] = { code, static_cast<std::int32_t>(i) };
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::int32_t> order(points.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    order[i] = keys[i].second;
  }
  return order;
}

} // namespace fl
