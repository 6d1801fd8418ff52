// SPDX-License-Identifier: BSD-3-Clause
// Static kd-tree over items with a bounding box (points or segments), used by
// the ball queries of the curvature tensor and of the saliency measure.
#ifndef flBoxTree_h
#define flBoxTree_h

#include "flTriangleMesh.h"

#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace fl
{

/// Axis-aligned box.
struct FEATURELINESFILTERS_EXPORT Box3
{
  // Empty box: extending it by anything gives that thing's box.
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p)
  {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Box3& b)
  {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  /// Squared distance from p to the nearest point of the box.
  double squaredDistance(const Vec3& p) const
  {
    const Vec3 d = (min - p).cwiseMax(p - max).cwiseMax(0.0);
    return d.squaredNorm();
  }
  /// Squared distance from p to the farthest point of the box.
  double squaredFarthest(const Vec3& p) const
  {
    return (p - min).cwiseAbs().cwiseMax((max - p).cwiseAbs()).squaredNorm();
  }
  double squaredDiagonal() const { return (max - min).squaredNorm(); }
};

/// Balanced kd-tree built once over n items, each with a splitting point and
/// a bounding box. Node k covers items order()[begin, end); its box bounds
/// the boxes of those items. Leaves hold at most leafSize items. Node 0 is
/// the root.
///
/// Building depends only on the input (median splits with a deterministic
/// tie order), so every query gives the same result whatever the thread
/// count. Aggregates over nodes are kept by the users in arrays indexed by
/// node, filled bottom-up with forEachNodeBottomUp.
class FEATURELINESFILTERS_EXPORT BoxTree
{
public:
  struct Node
  {
    Box3 box;
    std::int32_t begin = 0;
    std::int32_t end = 0;
    std::int32_t left = -1; ///< first child, -1 for a leaf
    std::int32_t right = -1;
    bool isLeaf() const { return left < 0; }
  };

  /// Deepest possible tree for 2^31 items with leaves of one item, plus slack:
  /// the size of the fixed traversal stacks.
  static constexpr int MaximumDepth = 64;
  /// Size of a fixed depth-first traversal stack (two children per level).
  static constexpr int StackSize = 2 * MaximumDepth + 2;

  void build(const std::vector<Vec3>& points, const std::vector<Box3>& boxes, int leafSize = 8);

  const std::vector<Node>& nodes() const { return Nodes; }
  /// Item ids in leaf order.
  const std::vector<std::int32_t>& order() const { return Order; }
  bool empty() const { return Nodes.empty(); }

  /// Node ids such that every child comes before its parent.
  const std::vector<std::int32_t>& bottomUpOrder() const { return BottomUp; }

  /// The ball query: depth first from the root, left child before right,
  /// skipping every node whose box lies farther from centre than the ball of
  /// squared radius r2, and handing item(i) every item of the leaves reached,
  /// i its position in order() (in leaf order). The order of the calls
  /// depends only on the tree and the ball, so sums over them are
  /// reproducible.
  template <class Item>
  void forEachInBall(const Vec3& centre, double r2, Item&& item) const
  {
    NoWholeNodes none;
    this->visitBall(centre, r2, none, item);
  }

  /// The same, but a node whose box lies entirely inside the ball is handed
  /// whole(k), k its id, instead of being opened (for users that keep
  /// aggregates per node).
  template <class Whole, class Item>
  void forEachInBall(const Vec3& centre, double r2, Whole&& whole, Item&& item) const
  {
    NoSkip keep;
    this->visitBall(centre, r2, whole, keep, item);
  }

  /// The same, and a node that crosses the sphere is first offered to
  /// skip(k): when it returns true the node is left out, not opened (for
  /// users that may neglect a node by what its aggregates bound).
  template <class Whole, class Skip, class Item>
  void forEachInBall(const Vec3& centre, double r2, Whole&& whole, Skip&& skip, Item&& item) const
  {
    this->visitBall(centre, r2, whole, skip, item);
  }

  /// The same without whole nodes: every node that meets the ball is first
  /// offered to take(k); when it returns true the node is left out, not
  /// opened (for users that account for it from their aggregates).
  template <class Take, class Item>
  void forEachInBallUnlessTaken(const Vec3& centre, double r2, Take&& take, Item&& item) const
  {
    NoWholeNodes none;
    this->visitBall(centre, r2, none, take, item);
  }

  /// forEachInBallUnlessTaken for several queries at once (lanes 0 to
  /// lanes - 1, at most 32), in one walk that loads each node once for all
  /// of them, handing each leaf reached whole: outside(l, k) tells that
  /// node k lies outside lane l's ball, take(l, k) is lane l's take, and
  /// leaf(l, begin, end) gets the positions in order() of a leaf's items
  /// (for users that sum them in vector lanes). Each lane gets the calls,
  /// in the order, of its own query alone.
  template <class Outside, class Take, class Leaf>
  void forEachLeafInBallsUnlessTaken(int lanes, Outside&& outside, Take&& take, Leaf&& leaf) const
  {
    if (this->Nodes.empty() || lanes <= 0)
    {
      return;
    }
    struct Entry
    {
      std::int32_t node;
      std::uint32_t lanes;
    };
    std::array<Entry, StackSize> stack;
    int top = 0;
    stack[top++] = { 0, lanes >= 32 ? ~0u : (1u << lanes) - 1u };
    while (top > 0)
    {
      const Entry entry = stack[--top];
      const Node& node = this->Nodes[entry.node];
      std::uint32_t open = 0;
      for (std::uint32_t m = entry.lanes; m != 0; m &= m - 1)
      {
        const int l = __builtin_ctz(m);
        if (!outside(l, entry.node) && !take(l, entry.node))
        {
          open |= 1u << l;
        }
      }
      if (open == 0)
      {
        continue;
      }
      if (!node.isLeaf())
      {
        stack[top++] = { node.right, open };
        stack[top++] = { node.left, open };
        continue;
      }
      for (std::uint32_t m = open; m != 0; m &= m - 1)
      {
        leaf(__builtin_ctz(m), node.begin, node.end);
      }
    }
  }

private:
  struct NoWholeNodes
  {
  };
  struct NoSkip
  {
  };

  template <class Whole, class Item>
  void visitBall(const Vec3& centre, double r2, Whole& whole, Item& item) const
  {
    NoSkip keep;
    this->visitBall(centre, r2, whole, keep, item);
  }

  template <class Whole, class Skip, class Item>
  void visitBall(const Vec3& centre, double r2, Whole& whole, Skip& skip, Item& item) const
  {
    if (this->Nodes.empty())
    {
      return;
    }
    std::array<std::int32_t, StackSize> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0)
    {
      const std::int32_t k = stack[--top];
      const Node& node = this->Nodes[k];
      if (node.box.squaredDistance(centre) > r2)
      {
        continue;
      }
      if constexpr (!std::is_same_v<Whole, NoWholeNodes>)
      {
        if (node.box.squaredFarthest(centre) <= r2)
        {
          whole(k);
          continue;
        }
      }
      if constexpr (!std::is_same_v<Skip, NoSkip>)
      {
        if (skip(k))
        {
          continue;
        }
      }
      if (!node.isLeaf())
      {
        stack[top++] = node.right;
        stack[top++] = node.left;
        continue;
      }
      for (std::int32_t i = node.begin; i < node.end; ++i)
      {
        item(i);
      }
    }
  }

  std::vector<Node> Nodes;
  std::vector<std::int32_t> Order;
  std::vector<std::int32_t> BottomUp;
};

/// The positions 0 .. n-1 of the points sorted along a Morton (Z-order)
/// curve of their bounding box, ties by position: loops that query a tree
/// or a grid around each point run faster in this order, as neighbouring
/// queries read the same memory. Depends on the points only.
FEATURELINESFILTERS_EXPORT std::vector<std::int32_t> spatialOrder(const std::vector<Vec3>& points);

} // namespace fl

#endif
