// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the fuzz targets: a file holding the fuzz input (the
// readers take paths, as the CLI does) and quiet VTK error output.
#ifndef flFuzzInput_h
#define flFuzzInput_h

#include <vtkObject.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <unistd.h>

namespace fl::fuzz
{

/// Writes data to a per-process file in /dev/shm (or $TMPDIR) named with the
/// given extension and returns its path; the same path on every call.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& ext)
{
  static const std::string stem = []
  {
    const char* dir = std::getenv("FEATURELINES_FUZZ_TMP");
    return std::string(dir ? dir : "/dev/shm") + "/featurelines-fuzz-" +
           std::to_string(static_cast<long long>(getpid()));
  }();
  // Removed when the process ends.
  static struct Files
  {
    std::set<std::string> paths;
    ~Files()
    {
      for (const std::string& p : paths)
      {
        std::remove(p.c_str());
      }
    }
  } files;
  const std::string path = stem + "." + ext;
  files.paths.insert(path);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f)
  {
    if (size > 0)
    {
      std::fwrite(data, 1, size, f);
    }
    std::fclose(f);
  }
  return path;
}

/// Errors are expected on most inputs: keep them off stderr (they slow the
/// fuzzer down and bury its reports).
inline void silenceVtk()
{
  vtkObject::GlobalWarningDisplayOff();
}

} // namespace fl::fuzz

#endif
