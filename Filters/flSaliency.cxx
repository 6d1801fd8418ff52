// SPDX-License-Identifier: BSD-3-Clause
#include "flSaliency.h"

#include "flBatchedFor.h"
#include "flSimd.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fl
{

std::string checkSaliencyParameters(const SaliencyParameters& p)
{
  if (!(p.scaleFactor > 0.0) || !std::isfinite(p.scaleFactor))
  {
    std::ostringstream msg;
    msg << "the saliency scale factor must be a finite number > 0, got " << p.scaleFactor;
    return msg.str();
  }
  if (!(p.nodeTolerance >= 0.0) || !std::isfinite(p.nodeTolerance))
  {
    std::ostringstream msg;
    msg << "the saliency node tolerance must be a finite number >= 0, got " << p.nodeTolerance;
    return msg.str();
  }
  if (!(p.cutTolerance >= 0.0) || !std::isfinite(p.cutTolerance))
  {
    std::ostringstream msg;
    msg << "the saliency cut tolerance must be a finite number >= 0, got " << p.cutTolerance;
    return msg.str();
  }
  return {};
}

GaussianMean::GaussianMean(const std::vector<Vec3>& points, const std::vector<double>& values,
  const std::vector<char>& include, double nodeTolerance, double cutTolerance)
  : NodeTolerance(nodeTolerance)
  // A cut node must be small enough for the moments too.
  , CutTolerance(nodeTolerance > 0.0 ? std::min(cutTolerance, nodeTolerance) : 0.0)
{
  std::vector<Vec3> kept;
  std::vector<Box3> boxes;
  std::vector<double> keptValues;
  std::vector<std::int32_t> keptIds;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (include.empty() || include[i])
    {
      keptIds.push_back(static_cast<std::int32_t>(i));
      kept.push_back(points[i]);
      keptValues.push_back(values[i]);
      Box3 box;
      box.extend(points[i]);
      boxes.push_back(box);
    }
  }
  // Leaves of up to 48 points (24 to 48): with the points summed in vector
  // lanes, a larger leaf costs less than the walk down to smaller ones, and
  // fewer, larger leaves qualify for the moments, so the sums are closer to
  // the exact ones too (docs/features.md, "How the sums run").
  Tree.build(kept, boxes, 48);
  for (std::vector<double>* lane : { &X, &Y, &Z, &Values })
  {
    lane->reserve(kept.size() + LanePadding);
  }
  LeafOrder.reserve(kept.size());
  for (std::int32_t i : Tree.order())
  {
    LeafOrder.push_back(keptIds[i]);
    X.push_back(kept[i].x());
    Y.push_back(kept[i].y());
    Z.push_back(kept[i].z());
    Values.push_back(keptValues[i]);
  }
  for (std::vector<double>* lane : { &X, &Y, &Z, &Values })
  {
    lane->resize(kept.size() + LanePadding, 0.0);
  }
  if (this->NodeTolerance > 0.0)
  {
    this->buildNodeSums();
    this->NodeRadii.reserve(this->Nodes.size());
    for (const NodeSums& sums : this->Nodes)
    {
      this->NodeRadii.push_back(sums.radius);
    }
  }
}

void GaussianMean::setValues(const std::vector<double>& values)
{
  for (std::size_t i = 0; i < this->LeafOrder.size(); ++i)
  {
    if (static_cast<std::size_t>(this->LeafOrder[i]) >= values.size())
    {
      throw std::invalid_argument("GaussianMean::setValues: fewer values than points");
    }
    this->Values[i] = values[this->LeafOrder[i]];
  }
  if (this->NodeTolerance > 0.0)
  {
    this->buildNodeSums();
  }
}

void GaussianMean::buildNodeSums()
{
  const auto& nodes = this->Tree.nodes();
  this->Nodes.assign(nodes.size(), NodeSums{});
  for (std::int32_t k : this->Tree.bottomUpOrder())
  {
    const BoxTree::Node& node = nodes[k];
    NodeSums& sums = this->Nodes[k];
    if (node.isLeaf())
    {
      for (std::int32_t i = node.begin; i < node.end; ++i)
      {
        sums.centroid += this->point(i);
      }
      sums.count = node.end - node.begin;
      sums.centroid /= sums.count;
      for (std::int32_t i = node.begin; i < node.end; ++i)
      {
        const Vec3 offset = this->point(i) - sums.centroid;
        const double value = this->Values[i];
        const Eigen::Matrix3d outer = offset * offset.transpose();
        sums.values += value;
        sums.moment += offset * value;
        sums.spread += outer;
        sums.valueSpread += value * outer;
        sums.radius = std::max(sums.radius, offset.norm());
      }
      continue;
    }
    const NodeSums& left = this->Nodes[node.left];
    const NodeSums& right = this->Nodes[node.right];
    sums.count = left.count + right.count;
    sums.centroid = (left.count * left.centroid + right.count * right.centroid) / sums.count;
    sums.values = left.values + right.values;
    for (const NodeSums* child : { &left, &right })
    {
      // The child's moments moved from its centroid to the node's.
      const Vec3 shift = child->centroid - sums.centroid;
      const Eigen::Matrix3d outer = shift * shift.transpose();
      sums.moment += child->moment + shift * child->values;
      sums.spread += child->spread + child->count * outer;
      sums.valueSpread += child->valueSpread + shift * child->moment.transpose() +
                          child->moment * shift.transpose() + child->values * outer;
      sums.radius = std::max(sums.radius, shift.norm() + child->radius);
    }
  }
}

namespace
{
/// Weighted sums of one Gaussian.
struct Sums
{
  double weights = 0.0;
  double values = 0.0;
  double mean() const { return weights > 0.0 ? values / weights : 0.0; }
};

/// Adds a node of a GaussianMean, its moments given, to the sums of a
/// Gaussian exp(scale |x - centre|^2), scale = -1 / (2 sigma^2), to second
/// order about the node's centroid (GaussianMean::centreAndSurround); u is
/// centroid - centre and w the Gaussian there.
template <class Node>
void addNodeAt(const Node& node, const Vec3& u, double w, double scale, Sums& sums)
{
  // w(c + d) / w(c) = exp(g.d + scale |d|^2), g = 2 scale u.
  const Vec3 g = 2.0 * scale * u;
  sums.weights += w * (node.count + scale * node.spread.trace() + 0.5 * g.dot(node.spread * g));
  sums.values += w * (node.values + g.dot(node.moment) + scale * node.valueSpread.trace() +
                       0.5 * g.dot(node.valueSpread * g));
}

template <class Node>
void addNode(const Node& node, const Vec3& centre, double scale, Sums& sums)
{
  const Vec3 u = node.centroid - centre;
  addNodeAt(node, u, std::exp(scale * u.squaredNorm()), scale, sums);
}

/// addNode to both Gaussians of a pair, G(., s) and G(., 2s): the inner
/// weight is the outer one to the fourth power (one exponential).
template <class Node>
void addNodeToBoth(
  const Node& node, const Vec3& centre, double outerScale, Sums& inner, Sums& outer)
{
  const Vec3 u = node.centroid - centre;
  const double wOuter = std::exp(outerScale * u.squaredNorm());
  const double w2 = wOuter * wOuter;
  addNodeAt(node, u, w2 * w2, 4.0 * outerScale, inner);
  addNodeAt(node, u, wOuter, outerScale, outer);
}

/// Part of sum over a node of f(x) w(x) with |x - centre| <= cut, for the
/// points' radial offsets t = |x - centre| - |c - centre| spread evenly
/// over [mean - a, mean + a], a^2 = 3 variance, total the node's sum of f,
/// and w(x) = w(c) exp(kappa t) (first order along the radius).
double insideCut(
  double total, double mean, double variance, double wCentroid, double kappa, double room)
{
  const double a = std::sqrt(3.0 * std::max(variance, 0.0));
  const double low = mean - a;
  const double high = std::min(mean + a, room);
  if (high <= low)
  {
    return 0.0;
  }
  const double width = 2.0 * a;
  if (width <= 1e-12 * std::abs(room) || std::abs(kappa) * width < 1e-8)
  {
    // No spread to speak of, or a flat weight: the part inside, at w(c).
    return width > 0.0 ? total * wCentroid * (high - low) / width : total * wCentroid;
  }
  return total * wCentroid * (std::exp(kappa * high) - std::exp(kappa * low)) / (kappa * width);
}

/// Adds the part of a node inside the cut |x - centre| <= cut to the sums
/// of exp(scale |x - centre|^2) (GaussianMean::centreAndSurround).
template <class Node>
void addCutNode(const Node& node, const Vec3& centre, double scale, double cut, Sums& sums)
{
  const Vec3 u = node.centroid - centre;
  const double d = u.norm();
  if (!(d > 0.0))
  {
    return; // a node about the centre does not straddle a cut of radius > its own
  }
  const Vec3 radial = u / d;
  const double w = std::exp(scale * d * d);
  const double kappa = 2.0 * scale * d;
  const double room = cut - d;
  // |x - centre| - d = radial.(x - c) + |(x - c)_perp|^2 / (2d) to second order.
  const double countRadial = radial.dot(node.spread * radial);
  const double countMean = (node.spread.trace() - countRadial) / (2.0 * d * node.count);
  const double countVariance = countRadial / node.count;
  sums.weights += insideCut(node.count, countMean, countVariance, w, kappa, room);
  if (node.values == 0.0)
  {
    return;
  }
  // The values' own radial mean and spread when they are weights (positive
  // sums); otherwise the points' spread, each point carrying the mean value.
  const double valueRadial = radial.dot(node.valueSpread * radial);
  const double first = radial.dot(node.moment) / node.values;
  const double valueMean =
    first + (node.valueSpread.trace() - valueRadial) / (2.0 * d * node.values);
  const double valueVariance = valueRadial / node.values - first * first;
  if (node.values > 0.0 && valueRadial >= 0.0 && valueVariance >= 0.0)
  {
    sums.values += insideCut(node.values, valueMean, valueVariance, w, kappa, room);
  }
  else
  {
    sums.values += insideCut(node.values, countMean, countVariance, w, kappa, room);
  }
}

/// The vector lanes' share of a query's point sums (AVX2 path), added to
/// the scalar sums once at the end, lane by lane in a fixed order.
struct LaneSums
{
  alignas(32) double outerWeights[4] = { 0, 0, 0, 0 };
  alignas(32) double outerValues[4] = { 0, 0, 0, 0 };
  alignas(32) double innerWeights[4] = { 0, 0, 0, 0 };
  alignas(32) double innerValues[4] = { 0, 0, 0, 0 };

  void addTo(Sums& inner, Sums& outer) const
  {
    const auto total = [](const double* a) { return (a[0] + a[1]) + (a[2] + a[3]); };
    outer.weights += total(outerWeights);
    outer.values += total(outerValues);
    inner.weights += total(innerWeights);
    inner.values += total(innerValues);
  }
};

/// One query's sums over single points: G(., 2s) cut at 4s, and G(., s) =
/// its weight to the fourth power, cut at 2s.
struct PointSums
{
  const double* x;
  const double* y;
  const double* z;
  const double* values;
  Vec3 centre;
  double outerScale; ///< -1 / (2 (2s)^2)
  double innerCut2;
  double outerCut2;

  void add(std::int32_t begin, std::int32_t end, Sums& inner, Sums& outer) const
  {
    for (std::int32_t i = begin; i < end; ++i)
    {
      const double d2 = (Vec3(x[i], y[i], z[i]) - centre).squaredNorm();
      if (d2 > outerCut2)
      {
        continue;
      }
      const double wOuter = std::exp(outerScale * d2);
      outer.weights += wOuter;
      outer.values += wOuter * values[i];
      if (d2 <= innerCut2)
      {
        // exp(-d2 / 2s^2) = exp(-d2 / 8s^2)^4
        const double w2 = wOuter * wOuter;
        const double wInner = w2 * w2;
        inner.weights += wInner;
        inner.values += wInner * values[i];
      }
    }
  }

#if defined(FL_SIMD_AVX2)
  /// add() eight points at a time, with float exponentials; the lanes past
  /// end (the arrays are padded) are masked out.
  __attribute__((target("avx2,fma"))) void addAvx2(
    std::int32_t begin, std::int32_t end, LaneSums& lanes) const
  {
    __m256d ow = _mm256_load_pd(lanes.outerWeights);
    __m256d ov = _mm256_load_pd(lanes.outerValues);
    __m256d iw = _mm256_load_pd(lanes.innerWeights);
    __m256d iv = _mm256_load_pd(lanes.innerValues);
    const __m256d cx = _mm256_set1_pd(centre.x());
    const __m256d cy = _mm256_set1_pd(centre.y());
    const __m256d cz = _mm256_set1_pd(centre.z());
    const __m256d scale = _mm256_set1_pd(outerScale);
    const __m256d inCut2 = _mm256_set1_pd(innerCut2);
    const __m256d outCut2 = _mm256_set1_pd(outerCut2);
    const __m256d lane = _mm256_set_pd(3.0, 2.0, 1.0, 0.0);
    const __m256d last = _mm256_set1_pd(static_cast<double>(end));
    // Eight points a step: their distances in double, four at a time, and
    // their weights' exponentials in eight float lanes (the arguments lie
    // in [-2, 0], where the float exponential is within 2e-7 of std::exp).
    for (std::int32_t i = begin; i < end; i += 8)
    {
      __m256d d2[2], kept[2];
      int anyKept = 0;
      for (int h = 0; h < 2; ++h)
      {
        const std::int32_t k = i + 4 * h;
        const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(x + k), cx);
        const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(y + k), cy);
        const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(z + k), cz);
        d2[h] = _mm256_fmadd_pd(dx, dx, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dz, dz)));
        const __m256d index = _mm256_add_pd(_mm256_set1_pd(static_cast<double>(k)), lane);
        kept[h] = _mm256_and_pd(
          _mm256_cmp_pd(index, last, _CMP_LT_OQ), _mm256_cmp_pd(d2[h], outCut2, _CMP_LE_OQ));
        anyKept |= _mm256_movemask_pd(kept[h]);
      }
      if (anyKept == 0)
      {
        continue;
      }
      const __m256 exponentials =
        simd::expNonPositive8(_mm256_set_m128(_mm256_cvtpd_ps(_mm256_mul_pd(scale, d2[1])),
          _mm256_cvtpd_ps(_mm256_mul_pd(scale, d2[0]))));
      for (int h = 0; h < 2; ++h)
      {
        const __m256d value = _mm256_loadu_pd(values + i + 4 * h);
        const __m128 half =
          h == 0 ? _mm256_castps256_ps128(exponentials) : _mm256_extractf128_ps(exponentials, 1);
        const __m256d w = _mm256_and_pd(_mm256_cvtps_pd(half), kept[h]);
        ow = _mm256_add_pd(ow, w);
        ov = _mm256_fmadd_pd(w, value, ov);
        const __m256d w2 = _mm256_mul_pd(w, w);
        const __m256d wInner =
          _mm256_and_pd(_mm256_mul_pd(w2, w2), _mm256_cmp_pd(d2[h], inCut2, _CMP_LE_OQ));
        iw = _mm256_add_pd(iw, wInner);
        iv = _mm256_fmadd_pd(wInner, value, iv);
      }
    }
    _mm256_store_pd(lanes.outerWeights, ow);
    _mm256_store_pd(lanes.outerValues, ov);
    _mm256_store_pd(lanes.innerWeights, iw);
    _mm256_store_pd(lanes.innerValues, iv);
  }
#endif
};
} // namespace

namespace
{
/// One centre of a walk of GaussianMean::centresAndSurrounds, with the
/// constants of its scale and its sums.
struct Query
{
  double s = 0.0;
  double innerNode = 0.0;
  double outerNode = 0.0;
  double innerBand = 0.0;
  double outerBand = 0.0;
  double near2 = 0.0; ///< squared distance to the box of the node being looked at
  PointSums points{}; ///< the centre, the cuts and the outer Gaussian's scale
  Sums inner, outer;
  LaneSums lanes;
};
} // namespace

void GaussianMean::centreAndSurround(
  const Vec3& centre, double s, double& centreMean, double& surroundMean) const
{
  this->centresAndSurrounds(1, &centre, &s, &centreMean, &surroundMean);
}

void GaussianMean::centresAndSurrounds(int count, const Vec3* centres, const double* scales,
  double* centreMeans, double* surroundMeans) const
{
  if (count < 1 || count > MaximumLanes)
  {
    throw std::invalid_argument("GaussianMean: 1 to " + std::to_string(MaximumLanes) +
                                " centres at a time, got " + std::to_string(count));
  }
  std::array<Query, MaximumLanes> queries;
  for (int l = 0; l < count; ++l)
  {
    Query& q = queries[l];
    const double s = scales[l];
    q.s = s > 0.0 ? s : 0.0;
    q.innerNode = this->NodeTolerance * s;
    q.outerNode = 2.0 * q.innerNode;
    q.innerBand = this->CutTolerance * s;
    q.outerBand = 2.0 * q.innerBand;
    // -1 / (2 (2s)^2), and the cuts (2s)^2 and (4s)^2.
    q.points = PointSums{ X.data(), Y.data(), Z.data(), Values.data(), centres[l], -0.125 / (s * s),
      4.0 * s * s, 16.0 * s * s };
  }
  if (!Tree.empty())
  {
#if defined(FL_SIMD_AVX2)
    const bool vectorised = !this->Portable && simd::avx2();
#endif
    const auto& nodes = this->Tree.nodes();
    const auto outside = [&](int l, std::int32_t k)
    {
      Query& q = queries[l];
      q.near2 = nodes[k].box.squaredDistance(q.points.centre);
      return !(q.s > 0.0) || q.near2 > q.points.outerCut2;
    };
    const auto leaf = [&](int l, std::int32_t begin, std::int32_t end)
    {
      Query& q = queries[l];
#if defined(FL_SIMD_AVX2)
      if (vectorised)
      {
        q.points.addAvx2(begin, end, q.lanes);
        return;
      }
#endif
      q.points.add(begin, end, q.inner, q.outer);
    };
    if (this->NodeTolerance > 0.0)
    {
      // A node small enough and inside a cut enters through its moments.
      const auto take = [&](int l, std::int32_t k)
      {
        Query& q = queries[l];
        // The radius alone rules out most nodes the query opens: it is read
        // from its own array, the node's sums only when they are added.
        const double radius = this->NodeRadii[k];
        if (radius > q.outerNode)
        {
          return false;
        }
        const Vec3& centre = q.points.centre;
        const double outerScale = q.points.outerScale;
        const Box3& box = nodes[k].box;
        const NodeSums& sums = this->Nodes[k];
        const double far2 = box.squaredFarthest(centre);
        if (radius <= q.innerNode && far2 <= q.points.innerCut2)
        {
          addNodeToBoth(sums, centre, outerScale, q.inner, q.outer);
          return true;
        }
        const double near2 = q.near2; // of node k: outside(l, k) comes first
        if (far2 <= q.points.outerCut2 && near2 > q.points.innerCut2)
        {
          addNode(sums, centre, outerScale, q.outer);
          return true;
        }
        // Across a cut: the node's part inside it, from its radial spread.
        if (radius <= q.innerBand && far2 <= q.points.outerCut2 && near2 <= q.points.innerCut2)
        {
          addCutNode(sums, centre, 4.0 * outerScale, 2.0 * q.s, q.inner);
          addNode(sums, centre, outerScale, q.outer);
          return true;
        }
        if (radius <= q.outerBand && near2 > q.points.innerCut2)
        {
          addCutNode(sums, centre, outerScale, 4.0 * q.s, q.outer);
          return true;
        }
        return false;
      };
      this->Tree.forEachLeafInBallsUnlessTaken(count, outside, take, leaf);
    }
    else
    {
      this->Tree.forEachLeafInBallsUnlessTaken(
        count, outside, [](int, std::int32_t) { return false; }, leaf);
    }
  }
  for (int l = 0; l < count; ++l)
  {
    Query& q = queries[l];
    q.lanes.addTo(q.inner, q.outer);
    centreMeans[l] = q.inner.mean();
    surroundMeans[l] = q.outer.mean();
  }
}

double GaussianMean::mean(const Vec3& centre, double s) const
{
  // G(c, s) is the surround of the pair at s / 2, cut at 2s.
  double inner = 0.0, outer = 0.0;
  centreAndSurround(centre, 0.5 * s, inner, outer);
  return outer;
}

std::vector<char> saliencyPoints(const std::vector<double>& ballRadius)
{
  std::vector<char> used(ballRadius.size(), 0);
  for (std::size_t v = 0; v < ballRadius.size(); ++v)
  {
    used[v] = ballRadius[v] > 0.0;
  }
  return used;
}

std::vector<double> computeSaliency(const TriangleMesh& mesh, const std::vector<double>& curvature,
  const std::vector<double>& ballRadius, const SaliencyParameters& parameters,
  const std::function<void(double)>& progress, double first, double last)
{
  const GaussianMean gaussian(mesh.points, curvature, saliencyPoints(ballRadius),
    parameters.nodeTolerance, parameters.cutTolerance);
  return computeSaliency(mesh, gaussian, ballRadius, parameters, progress, first, last);
}

std::vector<double> computeSaliency(const TriangleMesh& mesh, const GaussianMean& gaussian,
  const std::vector<double>& ballRadius, const SaliencyParameters& parameters,
  const std::function<void(double)>& progress, double first, double last)
{
  const std::size_t n = mesh.points.size();
  const std::vector<std::int32_t>& order = gaussian.leafOrder();
  if (ballRadius.size() != n ||
      static_cast<std::size_t>(std::count_if(
        ballRadius.begin(), ballRadius.end(), [](double r) { return r > 0.0; })) != order.size())
  {
    throw std::invalid_argument(
      "computeSaliency: the Gaussians were not built over the points with a ball radius");
  }
  std::vector<double> saliency(n, 0.0);
  // Queries in the tree's leaf order: neighbouring queries read the same
  // nodes.
  batchedParallelFor(
    order.size(),
    [&](std::size_t begin, std::size_t end)
    {
      // Neighbouring centres walk the tree together.
      constexpr int lanes = GaussianMean::MaximumLanes;
      std::array<Vec3, lanes> centres;
      std::array<double, lanes> scales, centreMeans, surroundMeans;
      for (std::size_t group = begin; group < end; group += lanes)
      {
        const int count = static_cast<int>(std::min<std::size_t>(lanes, end - group));
        for (int l = 0; l < count; ++l)
        {
          const std::int32_t v = order[group + l];
          centres[l] = mesh.points[v];
          scales[l] = parameters.scaleFactor * ballRadius[v];
        }
        gaussian.centresAndSurrounds(
          count, centres.data(), scales.data(), centreMeans.data(), surroundMeans.data());
        for (int l = 0; l < count; ++l)
        {
          saliency[order[group + l]] = std::abs(centreMeans[l] - surroundMeans[l]);
        }
      }
    },
    progress, first, last);
  return saliency;
}

} // namespace fl
