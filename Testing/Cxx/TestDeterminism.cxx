// SPDX-License-Identifier: BSD-3-Clause
// Determinism: every method writes byte-identical .vtp files for 1, 2 and 8
// threads and for two runs with the same options, on several meshes.
#include "flTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace fl;

namespace
{
std::string fileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

class Determinism : public ::testing::TestWithParam<const char*>
{
};
} // namespace

TEST_P(Determinism, SameFileForAnyThreadCountAndRun)
{
  const std::string method = GetParam();
  for (const char* mesh : { "bracket", "fandisk", "roof_box" })
  {
    std::string reference;
    for (const char* run : { "1", "2", "8", "8 again" })
    {
      const std::string threads = std::string(run).substr(0, 1);
      const std::string out = test::tempFile("determinism-" + method + "-" + mesh + ".vtp");
      std::string output;
      ASSERT_EQ(test::runCli("detect " + test::dataFile(std::string(mesh) + ".off") + " -o " + out +
                               " --all-edges --method " + method + " --threads " + threads,
                  output),
        0)
        << output;
      const std::string bytes = fileBytes(out);
      ASSERT_GT(bytes.size(), 1000u) << out;
      if (reference.empty())
      {
        reference = bytes;
      }
      else
      {
        EXPECT_TRUE(bytes == reference) << method << " on " << mesh << ", " << run << " threads";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, Determinism,
  ::testing::Values("threshold", "hysteresis", "svm", "dihedral-graphcut", "svm-graphcut"),
  [](const ::testing::TestParamInfo<const char*>& info)
  {
    std::string name = info.param;
    name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
    return name;
  });
