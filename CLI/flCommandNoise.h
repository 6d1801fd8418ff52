// SPDX-License-Identifier: BSD-3-Clause
// featurelines noise: the paper's Gaussian vertex noise.
#ifndef flCommandNoise_h
#define flCommandNoise_h

#include <string>
#include <vector>

namespace fl::cli
{

/// featurelines noise IN -o OUT --sigma PCT (see --help, docs/cli.md).
int noiseCommand(const std::vector<std::string>& args);

} // namespace fl::cli

#endif
