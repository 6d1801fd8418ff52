// SPDX-License-Identifier: BSD-3-Clause
// The SVM model file reader (fl::SvmModel::read) on arbitrary bytes. A model
// it accepts must be valid and usable: its decision on a vector of zeros, of
// large values and of NaNs is computed (the sanitizers watch the reads).
#include "flParallel.h"
#include "flSvmModel.h"

#include <cstdlib>
#include <limits>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool initialized = []
  {
    fl::initializeParallel(1); // the parallel path, without a thread pool's cost per run
    return true;
  }();
  (void)initialized;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  fl::SvmModel model;
  std::string error;
  if (!fl::SvmModel::read(in, "fuzz.model", model, error))
  {
    if (error.empty())
    {
      std::abort();
    }
    return 0;
  }
  if (!model.isValid())
  {
    std::abort(); // read accepted a model that validate refuses
  }
  const std::size_t n = model.featureCount();
  for (double value : { 0.0, 1e300, std::numeric_limits<double>::quiet_NaN() })
  {
    const std::vector<double> features(2 * n, value);
    model.decision(features.data());
    model.decisions(features);
  }
  std::ostringstream out;
  model.write(out);
  return 0;
}
