// SPDX-License-Identifier: BSD-3-Clause
// Inputs with known answers for the graph-cut tests and benchmark.
#ifndef flTestMeshesGraphCut_h
#define flTestMeshesGraphCut_h

#include "flGraphCut.h"

#include <cstdint>
#include <random>
#include <vector>

namespace fl::test
{

/// A small random energy: at most maxEdges edges with random types (some
/// border and non-manifold), dihedral angles in [0, pi] (pi on borders),
/// SVM decision values and geometry. Half of the instances are the edges of
/// a 3 x 3-point mesh (16 edges) with random crease and vertex noise, the
/// others random segments between a few random points, some of them on a
/// common line so that turning angles of 0 and pi occur.
GraphCutInput randomGraphCutInput(std::mt19937& rng, int maxEdges = 16);

/// Random parameters for a data term: mu, beta, lambda, sigma, theta_true,
/// bias and both switches drawn over their whole valid ranges (mu and beta
/// sometimes exactly 0).
GraphCutParameters randomGraphCutParameters(std::mt19937& rng, GraphCutDataTerm term);

/// A creased plane (flTestMeshes.h creasedPlane) with Gaussian vertex
/// noise, and which of its edges lie on the crease.
struct NoisyCrease
{
  TriangleMesh mesh;
  MeshEdges edges;
  std::vector<double> dihedralDegrees;
  std::vector<std::uint8_t> crease; ///< 1 on the edges of the crease line
};

/// n: half the grid resolution (2n x 2n cells); noisePercent: sigma in % of
/// the largest side (the paper uses 0.5).
NoisyCrease noisyCrease(int n, double creaseDegrees, double noisePercent, std::uint64_t seed);

/// Synthetic SVM decision values for a crease: +1 on crease edges except
/// every gapEvery-th one (-0.3), random values in [-2, -0.6] elsewhere with
/// `spikes` isolated +0.3 spikes on edges that touch neither the crease nor
/// the border nor another spike. The gap and spike edges are returned.
std::vector<double> syntheticDecision(const NoisyCrease& crease, int gapEvery, int spikes,
  unsigned seed, std::vector<std::int32_t>& gaps, std::vector<std::int32_t>& spikeEdges);

} // namespace fl::test

#endif
