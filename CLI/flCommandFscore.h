// SPDX-License-Identifier: BSD-3-Clause
// featurelines fscore: F-score ranking of the edge features (docs/features.md).
#ifndef flCommandFscore_h
#define flCommandFscore_h

#include <string>
#include <vector>

namespace fl::cli
{

/// featurelines fscore MESH... [--truth T]... [--noise PCT] (see --help).
int fscoreCommand(const std::vector<std::string>& args);

} // namespace fl::cli

#endif
