// SPDX-License-Identifier: BSD-3-Clause
// featurelines detect: the feature edges of a mesh.
#ifndef flCommandDetect_h
#define flCommandDetect_h

#include <string>
#include <vector>

namespace fl::cli
{

/// featurelines detect IN -o OUT.vtp [--method NAME] (see --help, docs/cli.md).
int detectCommand(const std::vector<std::string>& args);

} // namespace fl::cli

#endif
