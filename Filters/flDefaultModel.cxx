// SPDX-License-Identifier: BSD-3-Clause
#include "flDefaultModel.h"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>

#ifndef FEATURELINES_SOURCE_DATA_DIR
#define FEATURELINES_SOURCE_DATA_DIR ""
#endif

namespace fl
{

const char* defaultSvmModelFileName()
{
  return "featurelines-default.model";
}

namespace
{
/// Directory of the shared library holding this code.
std::filesystem::path libraryDirectory()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&defaultSvmModelFileName), &info) == 0 ||
      info.dli_fname == nullptr)
  {
    return std::filesystem::path();
  }
  std::error_code ec;
  const std::filesystem::path library = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::filesystem::path() : library.parent_path();
}
} // namespace

std::vector<std::string> defaultSvmModelCandidates()
{
  const char* env = std::getenv("FEATURELINES_MODEL");
  if (env != nullptr && *env != '\0')
  {
    return { env };
  }
  std::vector<std::string> candidates;
  // Installed: DATADIR/featurelines beside the library's LIBDIR; the library
  // is in LIBDIR itself or in LIBDIR/paraview-5.11/plugins/FeatureLines, so
  // look in share/featurelines of the library's directory and its ancestors.
  std::filesystem::path dir = libraryDirectory();
  for (int up = 0; up < 5 && !dir.empty(); ++up)
  {
    candidates.push_back((dir / "share" / "featurelines" / defaultSvmModelFileName()).string());
    if (dir == dir.parent_path())
    {
      break;
    }
    dir = dir.parent_path();
  }
  const std::string source = FEATURELINES_SOURCE_DATA_DIR;
  if (!source.empty())
  {
    candidates.push_back((std::filesystem::path(source) / defaultSvmModelFileName()).string());
  }
  return candidates;
}

bool findDefaultSvmModel(std::string& path, std::string& error)
{
  const std::vector<std::string> candidates = defaultSvmModelCandidates();
  for (const std::string& candidate : candidates)
  {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec))
    {
      path = candidate;
      return true;
    }
  }
  const char* env = std::getenv("FEATURELINES_MODEL");
  if (env != nullptr && *env != '\0')
  {
    error = std::string("the SVM model named by FEATURELINES_MODEL, '") + env + "', does not exist";
    return false;
  }
  error = std::string("the default SVM model '") + defaultSvmModelFileName() +
          "' was not found (looked in:";
  for (const std::string& candidate : candidates)
  {
    error += " " + candidate;
  }
  error += "); give a model file, or set FEATURELINES_MODEL (docs/svm.md)";
  return false;
}

} // namespace fl
