// SPDX-License-Identifier: BSD-3-Clause
// Shared helpers of the SVM tests (TestSvm*.cxx, TestDefaultModel.cxx):
// small labelled problems, training on them, model files.
#ifndef flTestSvm_h
#define flTestSvm_h

#include "flSvmModel.h"
#include "flSvmTraining.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fl::test
{
constexpr std::size_t Features = 4;

std::vector<std::string> featureNames(std::size_t n = Features);

/// A labelled problem: feature edges have x0 in [0.6, 1] (separable with a
/// margin from the normal ones in [0, 0.4]), x1 correlates, x2 is noise and
/// x3 = offset + scale * x0 (a feature far from [-1, 1]). The first sample
/// is a feature edge when featureFirst, a normal one otherwise.
struct Problem
{
  std::vector<double> features;
  std::vector<std::uint8_t> labels;
};

Problem makeProblem(std::size_t n, unsigned seed, bool featureFirst = true, double offset = 0.0,
  double scale = 1.0, double positiveRate = 0.25);

SvmTrainingParameters smallParameters();

SvmSampleSet sampleSet(const std::vector<Problem>& meshes, const SvmTrainingParameters& params);

SvmTrainingResult train(const std::vector<Problem>& meshes,
  const SvmTrainingParameters& params = smallParameters(), int version = 3);

double aucOf(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels);

void writeText(const std::string& path, const std::string& text);

/// The error of loading a model file with this text (which must fail).
std::string loadError(const std::string& text);

/// The model file with one line replaced (by the first line starting with prefix).
std::string replaceLine(
  const std::string& text, const std::string& prefix, const std::string& line);

/// A model trained once on two small problems.
const SvmTrainingResult& sharedModel();

/// The same decision function with libsvm's other label order (as older
/// libsvm versions and other tools write it): labels swapped, signs flipped.
SvmModel withSwappedLabels(const SvmModel& model);
} // namespace fl::test

#endif
