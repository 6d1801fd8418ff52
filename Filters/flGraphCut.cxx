// SPDX-License-Identifier: BSD-3-Clause
#include "flGraphCut.h"

#include "flMath.h"
#include "flParallel.h"
#include "flThreshold.h"

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>

#include <sys/mman.h>

namespace fl
{

namespace
{
/// The flow network: vertices 0 .. n-1 are the free edges, n the source and
/// n + 1 the sink. 32-bit vertex and arc ids keep it small.
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
  boost::no_property, boost::no_property, std::uint32_t, std::uint32_t>;
using Arc = boost::graph_traits<Graph>::edge_descriptor;

/// Reverse arc of each arc from one 32-bit id per arc: the reverse of u->v
/// starts at v, the target of the arc, so only its id needs storing.
struct ReverseArcMap
{
  using key_type = Arc;
  using value_type = Arc;
  using reference = Arc;
  using category = boost::readable_property_map_tag;
  const Graph* graph;
  const std::uint32_t* reverse;
};

inline Arc get(const ReverseArcMap& map, const Arc& arc)
{
  return Arc(boost::target(arc, *map.graph), map.reverse[get(boost::edge_index, *map.graph, arc)]);
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Sums term(i) over [0, n) in fixed blocks whose partial sums are added in
/// block order, so the result does not depend on the number of threads.
/// term may also write per-item results (each i is visited once).
template <typename Term>
double blockedSum(std::size_t n, Term&& term)
{
  constexpr std::size_t block = 8192;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<double> partial(blocks, 0.0);
  parallelFor(0, blocks,
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t b = first; b < last; ++b)
      {
        double sum = 0.0;
        const std::size_t end = std::min(n, (b + 1) * block);
        for (std::size_t i = b * block; i < end; ++i)
        {
          sum += term(i);
        }
        partial[b] = sum;
      }
    });
  double total = 0.0;
  for (double s : partial)
  {
    total += s;
  }
  return total;
}

/// Asks for transparent huge pages on a large buffer before its first
/// touch: the network of a million-edge mesh is hundreds of MB, and faulting
/// it in 4 KiB pages costs seconds on virtual machines (measured here: 340 MB
/// in 2.3-3.1 s with 4 KiB pages, 0.6-1.5 s with huge pages). Only a hint.
void adviseLargePages(void* data, std::size_t bytes)
{
#ifdef MADV_HUGEPAGE
  constexpr std::size_t huge = std::size_t(2) << 20;
  if (bytes < 4 * huge)
  {
    return;
  }
  // madvise wants a page-aligned start: the 2 MiB-aligned part of the buffer.
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

/// v.resize(n) with the new storage advised for huge pages before it is
/// zeroed.
template <typename T>
void sizeForLargePages(std::vector<T>& v, std::size_t n)
{
  if (n > v.capacity())
  {
    std::vector<T>().swap(v);
    v.reserve(n);
    adviseLargePages(v.data(), n * sizeof(T));
  }
  v.resize(n);
}

double pairCount(const GraphCutParameters& p)
{
  return p.orderedPairs ? 2.0 : 1.0;
}

bool isFixed(const GraphCutParameters& p, std::uint8_t type)
{
  return p.fixBorderEdges && type != InteriorEdge;
}

/// Eh(x, y) of equation 3.
double pairEnergy(const GraphCutParameters& p, std::uint8_t x, std::uint8_t y, double alpha)
{
  if (x != y)
  {
    return 0.0;
  }
  return x ? alpha : p.beta;
}

std::string checkFinite(const char* name, double value)
{
  if (!std::isfinite(value))
  {
    return std::string(name) + " must be a finite number (got " + std::to_string(value) + ")";
  }
  return {};
}

std::string describe(const char* name, double value, const char* rule, const char* why)
{
  std::ostringstream text;
  text << name << " must be " << rule << " (got " << value << "): " << why;
  return text.str();
}
} // namespace

const char* dataTermName(GraphCutDataTerm term)
{
  return term == GraphCutDataTerm::SVM ? "svm" : "dihedral";
}

GraphCutParameters GraphCutParameters::paperDefaults(GraphCutDataTerm term)
{
  GraphCutParameters p;
  p.dataTerm = term;
  if (term == GraphCutDataTerm::SVM)
  {
    p.mu = 0.1;
    p.beta = 0.0;
  }
  else
  {
    p.mu = 2.0;
    p.beta = 1e-3;
  }
  p.lambda = 15.0;
  p.sigma = 10.0;
  return p;
}

bool isSubmodular(double e00, double e01, double e10, double e11)
{
  return e00 + e11 <= e01 + e10;
}

std::string checkGraphCutParameters(const GraphCutParameters& p)
{
  const std::pair<const char*, double> values[] = { { "mu", p.mu }, { "beta", p.beta },
    { "lambda", p.lambda }, { "sigma", p.sigma }, { "theta_true", p.thetaTrue },
    { "bias", p.bias } };
  for (const auto& [name, value] : values)
  {
    std::string error = checkFinite(name, value);
    if (!error.empty())
    {
      return error;
    }
  }
  if (p.mu < 0.0)
  {
    return describe("mu", p.mu, ">= 0",
      "a negative weight rewards neighbours with different labels; the energy is then not "
      "submodular and a graph cut cannot minimise it");
  }
  if (p.beta < 0.0)
  {
    return describe("beta", p.beta, ">= 0",
      "Eh(0,0) + Eh(1,1) >= Eh(0,1) + Eh(1,0) = 0 is needed for a submodular energy");
  }
  if (p.lambda < 0.0)
  {
    return describe("lambda", p.lambda, ">= 0",
      "a negative lambda makes alpha reward misaligned, dissimilar edges most");
  }
  if (p.sigma <= 0.0)
  {
    return describe("sigma", p.sigma, "> 0", "it divides the dihedral-angle difference in alpha");
  }
  if (p.thetaTrue < 0.0 || p.thetaTrue > Pi)
  {
    return describe("theta_true", p.thetaTrue, "in [0, pi] radians",
      "it is the dihedral angle at which both labels cost the same");
  }
  // With these values alpha > 0, and every pair energy of -mu * c * Eh,
  // E00 = -mu c beta, E11 = -mu c alpha, E01 = E10 = 0, is submodular:
  // E00 + E11 = -mu c (beta + alpha) <= 0. The network construction checks
  // each pair again with the alpha it computed.
  return {};
}

GraphCutInput makeGraphCutInput(const TriangleMesh& mesh, const MeshEdges& edges,
  const std::vector<double>& dihedralDegrees, std::vector<double> svmDecision)
{
  GraphCutInput input;
  input.types = edges.types;
  input.dihedralAngles.resize(dihedralDegrees.size());
  parallelFor(0, dihedralDegrees.size(),
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t e = first; e < last; ++e)
      {
        input.dihedralAngles[e] = dihedralDegrees[e] * RadiansPerDegree;
      }
    });
  input.svmDecision = std::move(svmDecision);
  input.adjacency = computeEdgeAdjacency(mesh, edges);
  return input;
}

std::string checkGraphCutInput(const GraphCutInput& input, GraphCutDataTerm term)
{
  const std::size_t n = input.size();
  if (input.dihedralAngles.size() != n)
  {
    return "dihedral angles: " + std::to_string(input.dihedralAngles.size()) + " values for " +
           std::to_string(n) + " edges";
  }
  if (term == GraphCutDataTerm::SVM && input.svmDecision.size() != n)
  {
    return "the SVM data term needs one decision value per edge (" +
           std::to_string(input.svmDecision.size()) + " values for " + std::to_string(n) +
           " edges)";
  }
  const EdgeAdjacency& adj = input.adjacency;
  if (adj.turningAngle.size() != adj.pairs.size())
  {
    return "adjacency: turning angles and pairs differ in number";
  }
  std::atomic<std::size_t> badEdges{ 0 }, badDecisions{ 0 }, badPairs{ 0 };
  parallelFor(0, n,
    [&](std::size_t first, std::size_t last)
    {
      std::size_t bad = 0, badD = 0;
      for (std::size_t e = first; e < last; ++e)
      {
        bad += !std::isfinite(input.dihedralAngles[e]);
        badD += term == GraphCutDataTerm::SVM && !std::isfinite(input.svmDecision[e]);
      }
      badEdges += bad;
      badDecisions += badD;
    });
  parallelFor(0, adj.pairs.size(),
    [&](std::size_t first, std::size_t last)
    {
      std::size_t bad = 0;
      for (std::size_t k = first; k < last; ++k)
      {
        const auto& pair = adj.pairs[k];
        bad += pair[0] < 0 || pair[1] < 0 || static_cast<std::size_t>(pair[0]) >= n ||
               static_cast<std::size_t>(pair[1]) >= n || pair[0] == pair[1] ||
               !std::isfinite(adj.turningAngle[k]);
      }
      badPairs += bad;
    });
  if (badEdges > 0)
  {
    return std::to_string(badEdges.load()) + " edges have a NaN or infinite dihedral angle";
  }
  if (badDecisions > 0)
  {
    return std::to_string(badDecisions.load()) + " edges have a NaN or infinite SVM decision value";
  }
  if (badPairs > 0)
  {
    return std::to_string(badPairs.load()) +
           " adjacent pairs name an edge out of range, the same edge twice, or a NaN turning angle";
  }
  return {};
}

UnaryEnergy dataEnergy(const GraphCutParameters& p, double dihedralRadians, double svmDecision)
{
  if (p.dataTerm == GraphCutDataTerm::SVM)
  {
    const double d = svmDecision + p.bias;
    return { std::exp(d), std::exp(-d) };
  }
  const double t = std::abs(dihedralRadians);
  const double rest = 2.0 * p.thetaTrue - t;
  return { t * t, rest * rest };
}

double alignmentWeight(
  double lambda, double sigma, double theta, double otherTheta, double turningAngle)
{
  const double similarity = std::abs(std::cos(theta) - std::cos(otherTheta)) / sigma;
  // 1 - cos T without the cancellation of the difference near T = 0.
  const double s = std::sin(0.5 * turningAngle);
  const double alignment = 2.0 * s * s;
  return std::exp(-lambda * (similarity + alignment));
}

namespace
{
/// Equation 1 for labels, with alpha of pair k from alphaOf(k).
template <typename AlphaOf>
double energyOf(const GraphCutInput& input, const GraphCutParameters& p,
  const std::vector<std::uint8_t>& labels, AlphaOf&& alphaOf)
{
  const bool svm = p.dataTerm == GraphCutDataTerm::SVM;
  const double data = blockedSum(input.size(),
    [&](std::size_t e)
    {
      const UnaryEnergy u =
        dataEnergy(p, input.dihedralAngles[e], svm ? input.svmDecision[e] : 0.0);
      return labels[e] ? u.label1 : u.label0;
    });
  const auto& pairs = input.adjacency.pairs;
  const double pairwise = blockedSum(pairs.size(), [&](std::size_t k)
    { return pairEnergy(p, labels[pairs[k][0]], labels[pairs[k][1]], alphaOf(k)); });
  return data - p.mu * pairCount(p) * pairwise;
}
} // namespace

double graphCutEnergy(
  const GraphCutInput& input, const GraphCutParameters& p, const std::vector<std::uint8_t>& labels)
{
  const EdgeAdjacency& adj = input.adjacency;
  return energyOf(input, p, labels,
    [&](std::size_t k)
    {
      const auto& pair = adj.pairs[k];
      return alignmentWeight(p.lambda, p.sigma, input.dihedralAngles[pair[0]],
        input.dihedralAngles[pair[1]], adj.turningAngle[k]);
    });
}

/// Everything kept between solves. The energy is rewritten as
///   E(x) = constant + sum_v a_v x_v + sum_{free pairs} K/2 [x_u != x_v]
/// (Kolmogorov-Zabih): a pair term with E00 = A = -mu c beta, E11 = D =
/// -mu c alpha, E01 = E10 = 0 equals A + (D - A)/2 (x_u + x_v) +
/// K/2 [x_u != x_v] with K = -(A + D) >= 0, so each pair gives two mutually
/// reverse arcs of capacity K/2 and adds (D - A)/2 to both a_u and a_v.
/// Fixed edges (label 1) turn their pairs into D on the free neighbour's
/// a_v, or into a constant. a_v > 0 becomes an arc source->v (cut when v
/// is on the sink side, label 1), a_v < 0 an arc v->sink of capacity -a_v.
struct GraphCutSolver::Network
{
  bool InputChecked[2] = { false, false }; ///< per GraphCutDataTerm

  // alpha of every pair, for (AlphaLambda, AlphaSigma).
  bool HasAlpha = false;
  double AlphaLambda = 0.0, AlphaSigma = 0.0;
  std::vector<double> Alpha;

  // The network, for the pairwise parameters below.
  bool Built = false;
  double Mu = 0.0, Beta = 0.0;
  bool OrderedPairs = true, FixBorderEdges = true;
  std::vector<std::int32_t> NodeOfEdge; ///< -1 for fixed edges
  std::size_t Nodes = 0;
  std::unique_ptr<Graph> FlowGraph;
  std::vector<std::uint32_t> Reverse;
  /// Capacities, also the max-flow's residual capacities: Boost's
  /// Boykov-Kolmogorov reads the capacity map only to initialise the
  /// residual map, so one array serves both (168 MB less on a 1.5M-edge
  /// mesh). A max-flow run consumes it; restoreCapacities rewrites it.
  std::vector<double> Capacity;
  bool CapacitiesFresh = false;
  std::vector<double> PairUnary; ///< sum of the pair terms' share of a_v
  double PairConstant = 0.0;

  // Scratch of the max-flow, reused.
  std::vector<Arc> Predecessor;
  std::vector<boost::default_color_type> Color;
  std::vector<std::uint32_t> Distance;

  bool matches(const GraphCutParameters& p) const
  {
    return Built && Mu == p.mu && Beta == p.beta && OrderedPairs == p.orderedPairs &&
           FixBorderEdges == p.fixBorderEdges;
  }

  std::uint32_t sourceVertex() const { return static_cast<std::uint32_t>(Nodes); }
  std::uint32_t sinkVertex() const { return static_cast<std::uint32_t>(Nodes + 1); }
  /// Index of the first arc of vertex v's row (build's layout, which the
  /// graph keeps), from the graph's public interface.
  std::uint32_t rowStart(std::size_t v) const
  {
    const Graph& g = *FlowGraph;
    return static_cast<std::uint32_t>(
      get(boost::edge_index, g, *boost::out_edges(static_cast<std::uint32_t>(v), g).first));
  }

  void computeAlpha(const GraphCutInput& input, const GraphCutParameters& p);
  std::string build(const GraphCutInput& input, const GraphCutParameters& p);
  void numberNodes(const GraphCutInput& input, const GraphCutParameters& p);
  void linkTerminals(const std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& sources,
    std::vector<std::uint32_t>& column);
  void restoreCapacities(const GraphCutInput& input, bool reverseArcs = false);
};

void GraphCutSolver::Network::computeAlpha(const GraphCutInput& input, const GraphCutParameters& p)
{
  const EdgeAdjacency& adj = input.adjacency;
  std::vector<double> cosines(input.size());
  parallelFor(0, input.size(),
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t e = first; e < last; ++e)
      {
        cosines[e] = std::cos(input.dihedralAngles[e]);
      }
    });
  Alpha.resize(adj.pairs.size());
  const double lambda = p.lambda, sigma = p.sigma;
  parallelFor(0, adj.pairs.size(),
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t k = first; k < last; ++k)
      {
        // alignmentWeight with the cosines computed once per edge.
        const double similarity =
          std::abs(cosines[adj.pairs[k][0]] - cosines[adj.pairs[k][1]]) / sigma;
        const double s = std::sin(0.5 * adj.turningAngle[k]);
        Alpha[k] = std::exp(-lambda * (similarity + 2.0 * s * s));
      }
    });
  HasAlpha = true;
  AlphaLambda = p.lambda;
  AlphaSigma = p.sigma;
}

void GraphCutSolver::Network::numberNodes(const GraphCutInput& input, const GraphCutParameters& p)
{
  NodeOfEdge.resize(input.size());
  Nodes = 0;
  for (std::size_t e = 0; e < input.size(); ++e)
  {
    NodeOfEdge[e] = isFixed(p, input.types[e]) ? -1 : static_cast<std::int32_t>(Nodes++);
  }
}

/// Rows of node v: [v->sink, v->source, pair arcs...]; the source row lists
/// source->v and the sink row sink->v, both in node order. The arc to the
/// sink comes first because Boost's direct-path search looks it up by a
/// linear scan of the row. sources[a] and column[a] are the ends of arc a.
void GraphCutSolver::Network::linkTerminals(const std::vector<std::uint32_t>& start,
  std::vector<std::uint32_t>& sources, std::vector<std::uint32_t>& column)
{
  const std::uint32_t n = static_cast<std::uint32_t>(Nodes);
  const std::uint32_t sourceRow = start[n], sinkRow = start[n + 1];
  parallelFor(0, Nodes,
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t i = first; i < last; ++i)
      {
        const auto v = static_cast<std::uint32_t>(i);
        const std::uint32_t toSink = start[v], toSource = start[v] + 1;
        const std::uint32_t fromSource = sourceRow + v, fromSink = sinkRow + v;
        sources[toSink] = sources[toSource] = v;
        sources[fromSource] = n;
        sources[fromSink] = n + 1;
        column[toSink] = n + 1;
        column[toSource] = n;
        column[fromSource] = v;
        column[fromSink] = v;
      }
    });
}

std::string GraphCutSolver::Network::build(const GraphCutInput& input, const GraphCutParameters& p)
{
  numberNodes(input, p);
  const auto& pairs = input.adjacency.pairs;
  const std::size_t n = Nodes;

  // Row lengths: two terminal arcs per node plus one arc per free-free pair.
  std::vector<std::uint32_t> start(n + 3, 0);
  std::uint64_t arcs = 4 * static_cast<std::uint64_t>(n);
  for (const auto& pair : pairs)
  {
    const std::int32_t a = NodeOfEdge[pair[0]], b = NodeOfEdge[pair[1]];
    if (a >= 0 && b >= 0)
    {
      ++start[a + 1];
      ++start[b + 1];
      arcs += 2;
    }
  }
  if (arcs >= std::numeric_limits<std::uint32_t>::max() ||
      n + 2 >= std::numeric_limits<std::uint32_t>::max())
  {
    return "the flow network would have more than 2^32 arcs (" + std::to_string(arcs) + ")";
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    start[v + 1] += start[v] + 2;
  }
  start[n + 1] = start[n] + static_cast<std::uint32_t>(n);
  start[n + 2] = start[n + 1] + static_cast<std::uint32_t>(n);

  // The arcs' ends. Boost's in-place constructor takes the column over
  // without copying it and keeps the arcs in this order (they are sorted by
  // source already); the sources it needs live in the buffer of the reverse
  // arcs until then, and the capacities come last, so that the network
  // needs no more memory while it is built than once it is.
  FlowGraph.reset();
  std::vector<std::uint32_t> column;
  sizeForLargePages(column, arcs);
  sizeForLargePages(Reverse, arcs);
  std::vector<std::uint32_t>& sources = Reverse;
  PairUnary.assign(n, 0.0);
  linkTerminals(start, sources, column);

  // Pair arcs, in pair order so that the sums below are deterministic.
  const double c = pairCount(p);
  const double e00 = -p.mu * c * p.beta;
  PairConstant = 0.0;
  std::vector<std::uint32_t> fill(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    fill[v] = start[v] + 2;
  }
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const std::int32_t a = NodeOfEdge[pairs[k][0]], b = NodeOfEdge[pairs[k][1]];
    const double e11 = -p.mu * c * Alpha[k];
    if (!isSubmodular(e00, 0.0, 0.0, e11))
    {
      std::ostringstream text;
      text << "the energy is not submodular: pair " << k << " has E00 + E11 = " << e00 + e11
           << " > E01 + E10 = 0 (mu " << p.mu << ", beta " << p.beta << ", alpha " << Alpha[k]
           << ")";
      return text.str();
    }
    if (a >= 0 && b >= 0)
    {
      const std::uint32_t ab = fill[a]++, ba = fill[b]++;
      sources[ab] = column[ba] = static_cast<std::uint32_t>(a);
      sources[ba] = column[ab] = static_cast<std::uint32_t>(b);
      PairUnary[a] += 0.5 * (e11 - e00);
      PairUnary[b] += 0.5 * (e11 - e00);
      PairConstant += e00;
    }
    else if (a >= 0 || b >= 0)
    {
      PairUnary[a >= 0 ? a : b] += e11; // the fixed edge has label 1
    }
    else
    {
      PairConstant += e11;
    }
  }

  FlowGraph = std::make_unique<Graph>(
    boost::construct_inplace_from_sources_and_targets, sources, column, n + 2);
  std::vector<std::uint32_t>().swap(start); // the graph has its own
  Reverse.resize(arcs);
  Mu = p.mu;
  Beta = p.beta;
  OrderedPairs = p.orderedPairs;
  FixBorderEdges = p.fixBorderEdges;
  sizeForLargePages(Capacity, arcs);
  restoreCapacities(input, true);
  Predecessor.resize(n + 2);
  Color.resize(n + 2);
  Distance.resize(n + 2);
  Built = true;
  return {};
}

/// The pair capacities and the zero capacities of the terminal arcs' reverse
/// arcs, written by build and again after every max-flow run (in pair order,
/// so always the same values); the terminal capacities are rewritten by
/// every solve. With reverseArcs (build), also the reverse of every arc:
/// the terminal arcs' by their rows, the pair arcs' in pair order.
void GraphCutSolver::Network::restoreCapacities(const GraphCutInput& input, bool reverseArcs)
{
  const std::uint32_t sourceRow = rowStart(Nodes), sinkRow = rowStart(Nodes + 1);
  parallelFor(0, Nodes,
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t v = first; v < last; ++v)
      {
        const std::uint32_t toSink = rowStart(v), toSource = toSink + 1;
        const auto fromSource = static_cast<std::uint32_t>(sourceRow + v),
                   fromSink = static_cast<std::uint32_t>(sinkRow + v);
        Capacity[toSource] = 0.0;
        Capacity[fromSink] = 0.0;
        if (reverseArcs)
        {
          Reverse[toSink] = fromSink;
          Reverse[fromSink] = toSink;
          Reverse[toSource] = fromSource;
          Reverse[fromSource] = toSource;
        }
      }
    });
  const double c = OrderedPairs ? 2.0 : 1.0;
  const double e00 = -Mu * c * Beta;
  std::vector<std::uint32_t> fill(Nodes);
  for (std::size_t v = 0; v < Nodes; ++v)
  {
    fill[v] = rowStart(v) + 2;
  }
  const auto& pairs = input.adjacency.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const std::int32_t a = NodeOfEdge[pairs[k][0]], b = NodeOfEdge[pairs[k][1]];
    if (a >= 0 && b >= 0)
    {
      const double e11 = -Mu * c * Alpha[k];
      const std::uint32_t ab = fill[a]++, ba = fill[b]++;
      Capacity[ab] = Capacity[ba] = -0.5 * (e00 + e11);
      if (reverseArcs)
      {
        Reverse[ab] = ba;
        Reverse[ba] = ab;
      }
    }
  }
  CapacitiesFresh = true;
}

GraphCutSolver::GraphCutSolver(const GraphCutInput& input)
  : Input(input)
  , Net(std::make_unique<Network>())
{
}

GraphCutSolver::~GraphCutSolver() = default;

GraphCutResult GraphCutSolver::solve(const GraphCutParameters& p)
{
  GraphCutResult result;
  result.error = checkGraphCutParameters(p);
  if (!result.error.empty())
  {
    return result;
  }
  Network& net = *Net;
  // The input does not change: check it once per data term.
  bool& checked = net.InputChecked[static_cast<int>(p.dataTerm)];
  if (!checked)
  {
    result.error = checkGraphCutInput(Input, p.dataTerm);
    if (!result.error.empty())
    {
      return result;
    }
    checked = true;
  }
  auto clock = std::chrono::steady_clock::now();
  if (!net.HasAlpha || net.AlphaLambda != p.lambda || net.AlphaSigma != p.sigma)
  {
    net.computeAlpha(Input, p);
    net.Built = false;
    result.timings.weights = secondsSince(clock);
  }
  if (!net.matches(p))
  {
    clock = std::chrono::steady_clock::now();
    result.error = net.build(Input, p);
    result.timings.construction = secondsSince(clock);
    if (!result.error.empty())
    {
      return result;
    }
  }

  // Terminal capacities from the data terms; the constant of the rewriting.
  clock = std::chrono::steady_clock::now();
  if (!net.CapacitiesFresh)
  {
    net.restoreCapacities(Input);
  }
  const bool svm = p.dataTerm == GraphCutDataTerm::SVM;
  const std::uint32_t sourceRow = net.rowStart(net.Nodes);
  // exp(|d|) must stay far from overflow, for every edge (fixed ones too:
  // their Ed(1) enters the energy).
  std::atomic<std::size_t> overflows{ 0 };
  const double unaryConstant = blockedSum(Input.size(),
    [&](std::size_t e)
    {
      const double d = svm ? Input.svmDecision[e] : 0.0;
      if (svm && !(std::abs(d + p.bias) <= MaxAbsDecision))
      {
        ++overflows;
        return 0.0;
      }
      const UnaryEnergy u = dataEnergy(p, Input.dihedralAngles[e], d);
      const std::int32_t v = net.NodeOfEdge[e];
      if (v < 0)
      {
        return u.label1;
      }
      const double a = u.label1 - u.label0 + net.PairUnary[v];
      net.Capacity[sourceRow + v] = std::max(a, 0.0);
      net.Capacity[net.rowStart(v)] = std::max(-a, 0.0);
      // Ed(0) + min(a, 0), written without the cancellation of
      // Ed(0) + Ed(1) - Ed(0) when a < 0.
      return a < 0.0 ? u.label1 + net.PairUnary[v] : u.label0;
    });
  if (overflows > 0)
  {
    std::ostringstream text;
    text << overflows.load() << " edges have an SVM decision value + bias too large for the "
         << "energy (|d + bias| must not exceed " << MaxAbsDecision
         << ", exp(d) overflows near 709)";
    result.error = text.str();
    return result;
  }
  result.timings.terminals = secondsSince(clock);

  clock = std::chrono::steady_clock::now();
  result.maxFlow = 0.0;
  if (net.Nodes > 0)
  {
    Graph& graph = *net.FlowGraph;
    const auto arcIndex = get(boost::edge_index, graph);
    const auto vertexIndex = get(boost::vertex_index, graph);
    result.maxFlow = boost::boykov_kolmogorov_max_flow(graph,
      boost::make_iterator_property_map(net.Capacity.begin(), arcIndex),
      boost::make_iterator_property_map(net.Capacity.begin(), arcIndex),
      ReverseArcMap{ &graph, net.Reverse.data() },
      boost::make_iterator_property_map(net.Predecessor.begin(), vertexIndex),
      boost::make_iterator_property_map(net.Color.begin(), vertexIndex),
      boost::make_iterator_property_map(net.Distance.begin(), vertexIndex), vertexIndex,
      net.sourceVertex(), net.sinkVertex());
  }
  net.CapacitiesFresh = net.Nodes == 0;
  result.timings.maxFlow = secondsSince(clock);

  // The source side (black: the source search tree) is label 0.
  clock = std::chrono::steady_clock::now();
  result.labels.resize(Input.size());
  const auto black = boost::color_traits<boost::default_color_type>::black();
  parallelFor(0, Input.size(),
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t e = first; e < last; ++e)
      {
        const std::int32_t v = net.NodeOfEdge[e];
        result.labels[e] = v < 0 || net.Color[v] != black ? 1 : 0;
      }
    });
  if (p.dataTerm == GraphCutDataTerm::SVM && Input.forcedFeatures.size() == Input.size())
  {
    for (std::size_t e = 0; e < Input.size(); ++e)
    {
      result.labels[e] |= Input.forcedFeatures[e];
    }
  }
  if (p.dataTerm == GraphCutDataTerm::SVM && !Input.cleanCreases.empty())
  {
    for (std::size_t e = 0; e < Input.size(); ++e)
    {
      if (Input.cleanCreaseHolds(e, p.bias))
      {
        result.labels[e] = 1;
      }
    }
  }
  if (p.dataTerm == GraphCutDataTerm::SVM && Input.removeFragments)
  {
    result.removedFragmentEdges = removeFragments(Input, p.bias, result.labels);
  }
  result.energy = energyOf(Input, p, result.labels, [&](std::size_t k) { return net.Alpha[k]; });
  result.flowEnergy = unaryConstant + net.PairConstant + result.maxFlow;
  result.freeEdges = net.Nodes;
  result.fixedEdges = Input.size() - net.Nodes;
  result.graphArcs = boost::num_edges(*net.FlowGraph);
  result.timings.energy = secondsSince(clock);
  return result;
}

std::string GraphCutSolver::sweepBias(
  const GraphCutParameters& p, const std::vector<double>& biases, const SweepVisitor& visit)
{
  GraphCutParameters q = p;
  for (std::size_t i = 0; i < biases.size(); ++i)
  {
    q.bias = biases[i];
    const GraphCutResult result = solve(q);
    if (!result.error.empty())
    {
      return result.error;
    }
    visit(i, biases[i], result);
  }
  return {};
}

std::string GraphCutSolver::sweepThetaTrue(
  const GraphCutParameters& p, const std::vector<double>& thetas, const SweepVisitor& visit)
{
  GraphCutParameters q = p;
  for (std::size_t i = 0; i < thetas.size(); ++i)
  {
    q.thetaTrue = thetas[i];
    const GraphCutResult result = solve(q);
    if (!result.error.empty())
    {
      return result.error;
    }
    visit(i, thetas[i], result);
  }
  return {};
}

bool isolatedCrease(double dihedralDegrees, double parallelCreaseDegrees)
{
  return parallelCreaseDegrees < IsolatedCreaseParallelShare * dihedralDegrees;
}

std::vector<std::uint8_t> planarCreases(const std::vector<double>& dihedralDegrees,
  const std::vector<double>& tangentPlaneAngles, std::size_t scales, double minimumAngle,
  double tolerance, const std::vector<double>& bending, std::size_t bendingScales,
  const std::vector<double>& parallel)
{
  std::vector<std::uint8_t> out(dihedralDegrees.size(), 0);
  if (scales == 0 || tangentPlaneAngles.size() != dihedralDegrees.size() * scales)
  {
    return out;
  }
  const bool withBending = bendingScales > 0 && bending.size() == out.size() * bendingScales;
  for (std::size_t e = 0; e < out.size(); ++e)
  {
    const double dihedral = dihedralDegrees[e];
    const double* tpa = tangentPlaneAngles.data() + e * scales;
    const auto [low, high] = std::minmax_element(tpa, tpa + scales);
    if (!(*high - *low <= tolerance && std::abs(tpa[0] - dihedral) <= tolerance))
    {
      continue;
    }
    if (dihedral >= minimumAngle - ThresholdAngleTolerance)
    {
      out[e] = 1;
    }
    else if (withBending && dihedral >= ShallowCreaseAngle &&
             (parallel.size() != out.size() || isolatedCrease(dihedral, parallel[e])))
    {
      const double crease = dihedral / 90.0; // 2 beta / pi, beta in radians
      const double* b = bending.data() + e * bendingScales;
      out[e] =
        std::all_of(b, b + bendingScales,
          [&](double v) { return std::abs(v - crease) <= ShallowCreaseBendingTolerance * crease; })
          ? 1
          : 0;
    }
  }
  return out;
}

namespace
{
/// Union-find over ids 0 .. n-1 (vertices or edges), the smaller root kept.
struct UnionFind
{
  std::vector<std::int32_t> root;
  explicit UnionFind(std::size_t n)
    : root(n)
  {
    std::iota(root.begin(), root.end(), 0);
  }
  std::int32_t find(std::int32_t x)
  {
    while (root[x] != x)
    {
      root[x] = root[root[x]];
      x = root[x];
    }
    return x;
  }
  void join(std::int32_t a, std::int32_t b)
  {
    a = find(a);
    b = find(b);
    root[std::max(a, b)] = std::min(a, b);
  }
};

/// Part (vertex-connected component) of every edge, numbered 0, 1, ...
std::vector<std::int32_t> edgeParts(
  const std::vector<std::array<std::int32_t, 2>>& vertices, std::int32_t& parts)
{
  std::int32_t points = 0;
  for (const auto& v : vertices)
  {
    points = std::max({ points, v[0] + 1, v[1] + 1 });
  }
  UnionFind sets(static_cast<std::size_t>(points));
  for (const auto& v : vertices)
  {
    sets.join(v[0], v[1]);
  }
  std::vector<std::int32_t> number(static_cast<std::size_t>(points), -1);
  parts = 0;
  std::vector<std::int32_t> part(vertices.size());
  for (std::size_t e = 0; e < vertices.size(); ++e)
  {
    std::int32_t& n = number[sets.find(vertices[e][0])];
    if (n < 0)
    {
      n = parts++;
    }
    part[e] = n;
  }
  return part;
}

/// How flat an edge is for cleanParts: 2 exactly flat (dihedral below
/// CleanPartExactFlatAngle), 1 flat (below CleanPartFlatAngle), 0 not;
/// perDegree 1 for a dihedral angle in degrees, toRadians(1) in radians.
std::uint8_t flatness(double dihedral, double perDegree = 1.0)
{
  return dihedral < CleanPartExactFlatAngle * perDegree ? 2
         : dihedral < CleanPartFlatAngle * perDegree    ? 1
                                                        : 0;
}

/// Whether the part of each edge (part[e] < parts) is clean: at least
/// CleanPartFlatShare of its edges flat, or CleanPartExactFlatShare exactly
/// flat (flatness).
std::vector<std::uint8_t> cleanParts(const std::vector<std::int32_t>& part, std::size_t parts,
  const std::vector<std::uint8_t>& flatness)
{
  std::vector<std::size_t> flat(parts, 0), exact(parts, 0), total(parts, 0);
  for (std::size_t e = 0; e < part.size(); ++e)
  {
    total[part[e]] += 1;
    flat[part[e]] += flatness[e] != 0 ? 1 : 0;
    exact[part[e]] += flatness[e] == 2 ? 1 : 0;
  }
  std::vector<std::uint8_t> clean(part.size());
  for (std::size_t e = 0; e < part.size(); ++e)
  {
    const double edges = static_cast<double>(total[part[e]]);
    clean[e] = !(static_cast<double>(flat[part[e]]) < CleanPartFlatShare * edges) ||
               !(static_cast<double>(exact[part[e]]) < CleanPartExactFlatShare * edges);
  }
  return clean;
}

/// cleanParts of the edges of input, parts joined through its adjacent pairs
/// (the same parts as edgeParts).
std::vector<std::uint8_t> onCleanParts(const GraphCutInput& input)
{
  const std::size_t n = input.size();
  UnionFind sets(n);
  for (const auto& pair : input.adjacency.pairs)
  {
    sets.join(pair[0], pair[1]);
  }
  std::vector<std::int32_t> part(n);
  std::vector<std::uint8_t> flat(n);
  for (std::size_t e = 0; e < n; ++e)
  {
    part[e] = sets.find(static_cast<std::int32_t>(e));
    flat[e] = flatness(input.dihedralAngles[e], toRadians(1.0));
  }
  return cleanParts(part, n, flat);
}
} // namespace

std::vector<std::uint8_t> cleanPartCreases(const std::vector<double>& dihedralDegrees,
  const std::vector<double>& tangentPlaneAngles, std::size_t scales,
  const std::vector<std::array<std::int32_t, 2>>& vertices, double minimumAngle,
  const std::vector<double>& parallel)
{
  std::vector<std::uint8_t> out(dihedralDegrees.size(), 0);
  if (scales == 0 || tangentPlaneAngles.size() != dihedralDegrees.size() * scales ||
      vertices.size() != dihedralDegrees.size())
  {
    return out;
  }
  std::int32_t parts = 0;
  const std::vector<std::int32_t> part = edgeParts(vertices, parts);
  std::vector<std::uint8_t> flat(out.size());
  for (std::size_t e = 0; e < out.size(); ++e)
  {
    flat[e] = flatness(dihedralDegrees[e]);
  }
  const std::vector<std::uint8_t> clean = cleanParts(part, static_cast<std::size_t>(parts), flat);
  for (std::size_t e = 0; e < out.size(); ++e)
  {
    const double dihedral = dihedralDegrees[e];
    if (!(dihedral >= minimumAngle - ThresholdAngleTolerance) || !clean[e])
    {
      continue;
    }
    const double* tpa = tangentPlaneAngles.data() + e * scales;
    const auto [low, high] = std::minmax_element(tpa, tpa + scales);
    if (!(*high - *low <= CleanCreaseSpread * dihedral))
    {
      continue;
    }
    // Isolated, and a crease of the minimum angle at every scale: what the
    // threshold finds, without its facet edges of curved surfaces.
    const bool isolated = parallel.size() == out.size() && isolatedCrease(dihedral, parallel[e]) &&
                          *low >= minimumAngle - ThresholdAngleTolerance;
    out[e] = isolated ? IsolatedCleanCrease : CleanCreaseCandidate;
  }
  return out;
}

std::size_t removeFragments(
  const GraphCutInput& input, double bias, std::vector<std::uint8_t>& labels)
{
  const std::size_t n = labels.size();
  if (input.svmDecision.size() != n || input.types.size() != n || input.dihedralAngles.size() != n)
  {
    return 0;
  }
  UnionFind groups(n);
  for (const auto& pair : input.adjacency.pairs)
  {
    if (labels[pair[0]] && labels[pair[1]])
    {
      groups.join(pair[0], pair[1]);
    }
  }
  std::vector<std::uint32_t> groupSize(n, 0);
  for (std::size_t e = 0; e < n; ++e)
  {
    groupSize[groups.find(static_cast<std::int32_t>(e))] += labels[e] ? 1 : 0;
  }
  std::vector<std::uint8_t> clean; // onCleanParts, when a ruled fragment needs it
  std::size_t removed = 0;
  for (std::size_t e = 0; e < n; ++e)
  {
    if (!labels[e] || input.types[e] != InteriorEdge ||
        groupSize[groups.find(static_cast<std::int32_t>(e))] >= FragmentEdges ||
        input.svmDecision[e] + bias > 0.0)
    {
      continue;
    }
    // On a clean part the geometric rules are trusted alone: a short crease
    // of a coarse mesh is one or two edges long.
    const bool ruled = (input.forcedFeatures.size() == n && input.forcedFeatures[e]) ||
                       input.cleanCreaseHolds(e, bias);
    if (ruled && clean.empty())
    {
      clean = onCleanParts(input);
    }
    if (ruled && clean[e])
    {
      continue;
    }
    labels[e] = 0;
    ++removed;
  }
  return removed;
}

GraphCutResult solveGraphCut(const GraphCutInput& input, const GraphCutParameters& p)
{
  GraphCutSolver solver(input);
  return solver.solve(p);
}

} // namespace fl
