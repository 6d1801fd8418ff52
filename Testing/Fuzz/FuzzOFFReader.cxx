// SPDX-License-Identifier: BSD-3-Clause
// The OFF reader (fl::readOFF) on arbitrary bytes: it must return true or
// false with a message, never crash, and a soup it accepts must be
// consistent (every id in range, offsets increasing).
#include "flFuzzInput.h"
#include "flMeshIO.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = fl::fuzz::writeInput(data, size, "off");
  fl::PolygonSoup soup;
  std::string error;
  if (!fl::readOFF(path, soup, error))
  {
    if (error.empty())
    {
      std::abort(); // a failure must say why
    }
    return 0;
  }
  if (soup.offsets.empty() || soup.offsets.front() != 0 ||
      soup.offsets.back() != static_cast<std::int64_t>(soup.indices.size()))
  {
    std::abort();
  }
  for (std::size_t k = 1; k < soup.offsets.size(); ++k)
  {
    if (soup.offsets[k] - soup.offsets[k - 1] < 3)
    {
      std::abort();
    }
  }
  for (std::int64_t id : soup.indices)
  {
    if (id < 0 || static_cast<std::size_t>(id) >= soup.points.size())
    {
      std::abort();
    }
  }
  return 0;
}
