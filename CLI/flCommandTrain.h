// SPDX-License-Identifier: BSD-3-Clause
// featurelines train: the SVM edge classifier from labelled meshes (docs/svm.md).
#ifndef flCommandTrain_h
#define flCommandTrain_h

#include <string>
#include <vector>

namespace fl::cli
{

/// featurelines train --out MODEL MESH... (see docs/cli.md, docs/svm.md).
int trainCommand(const std::vector<std::string>& args);

} // namespace fl::cli

#endif
