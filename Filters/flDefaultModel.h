// SPDX-License-Identifier: BSD-3-Clause
// Where the shipped default SVM model is looked up (docs/svm.md).
#ifndef flDefaultModel_h
#define flDefaultModel_h

#include "FeatureLinesFiltersModule.h"

#include <string>
#include <vector>

namespace fl
{

/// File name of the shipped default model.
FEATURELINESFILTERS_EXPORT const char* defaultSvmModelFileName();

/// The places searched for the default model, in order: $FEATURELINES_MODEL
/// when set (and then only it), the install location relative to the
/// FeatureLinesFilters library (LIBDIR/../share/featurelines/), the source
/// tree's Data/ (a path compiled in, for the build tree).
FEATURELINESFILTERS_EXPORT std::vector<std::string> defaultSvmModelCandidates();

/// The first existing candidate, or false with a message listing where it
/// looked.
FEATURELINESFILTERS_EXPORT bool findDefaultSvmModel(std::string& path, std::string& error);

} // namespace fl

#endif
