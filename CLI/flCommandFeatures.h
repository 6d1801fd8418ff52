// SPDX-License-Identifier: BSD-3-Clause
// featurelines features: every edge with every per-edge array (docs/cli.md).
#ifndef flCommandFeatures_h
#define flCommandFeatures_h

#include <string>
#include <vector>

namespace fl::cli
{

/// featurelines features IN -o OUT.vtp [--scales LIST] [--reference NAME] ... (see --help).
int featuresCommand(const std::vector<std::string>& args);

} // namespace fl::cli

#endif
