// SPDX-License-Identifier: BSD-3-Clause
// featurelines evaluate: a method scored against a ground truth (docs/evaluation.md).
#ifndef flCommandEvaluate_h
#define flCommandEvaluate_h

#include <string>
#include <vector>

namespace fl::cli
{

/// featurelines evaluate IN --truth IN.edges [--method NAME] (see --help, docs/cli.md).
int evaluateCommand(const std::vector<std::string>& args);

} // namespace fl::cli

#endif
