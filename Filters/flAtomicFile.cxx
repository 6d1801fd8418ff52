// SPDX-License-Identifier: BSD-3-Clause
#include "flAtomicFile.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>

namespace fl
{

namespace
{
// The signal handler may only read what is lock-free: fixed buffers and
// sig_atomic_t flags. A slot's path is complete before its flag is set and
// the flag is cleared before the path is reused.
constexpr std::size_t Slots = 16;
constexpr std::size_t MaxPath = 4096;
char slotPath[Slots][MaxPath];
volatile std::sig_atomic_t slotUsed[Slots];
std::mutex slotMutex;

int registerTemporary(const std::string& path)
{
  if (path.size() >= MaxPath)
  {
    return -1; // still written atomically, only not removed on a signal
  }
  const std::lock_guard<std::mutex> lock(slotMutex);
  for (std::size_t s = 0; s < Slots; ++s)
  {
    if (slotUsed[s] == 0)
    {
      std::memcpy(slotPath[s], path.c_str(), path.size() + 1);
      slotUsed[s] = 1;
      return static_cast<int>(s);
    }
  }
  return -1;
}

void unregisterTemporary(int slot)
{
  if (slot >= 0)
  {
    const std::lock_guard<std::mutex> lock(slotMutex);
    slotUsed[slot] = 0;
  }
}

extern "C" void removeTemporariesAndDie(int signal)
{
  for (std::size_t s = 0; s < Slots; ++s)
  {
    if (slotUsed[s] != 0)
    {
      ::unlink(slotPath[s]); // async-signal-safe, unlike std::remove
    }
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}
} // namespace

std::string temporaryPathFor(const std::string& path)
{
  static std::atomic<unsigned> counter{ 0 };
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  // The extension stays last: some writers (VTK's PLY writer) write nothing
  // to a file name without theirs.
  const std::size_t dot = name.find_last_of('.');
  const std::string stem = dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
  const std::string extension = stem.size() == name.size() ? std::string() : name.substr(dot);
  return folder + "." + stem + ".part-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++) + extension;
}

bool writeAtomically(const std::string& path, const FileWriter& write, std::string& error)
{
  const std::string temporary = temporaryPathFor(path);
  const int slot = registerTemporary(temporary);
  bool ok = write(temporary, error);
  // The writer's messages name the file the user asked for.
  for (std::size_t at = error.find(temporary); at != std::string::npos;
       at = error.find(temporary, at + path.size()))
  {
    error.replace(at, temporary.size(), path);
  }
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    error = "cannot replace '" + path + "': " + std::strerror(errno);
    ok = false;
  }
  if (!ok)
  {
    std::remove(temporary.c_str());
  }
  unregisterTemporary(slot);
  return ok;
}

bool writeStreamAtomically(
  const std::string& path, const std::function<void(std::ostream&)>& write, std::string& error)
{
  return writeAtomically(
    path,
    [&](const std::string& temporary, std::string& message)
    {
      std::ofstream out(temporary, std::ios::binary);
      if (!out)
      {
        message = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
      }
      write(out);
      out.flush();
      if (!out)
      {
        message = "error while writing '" + path + "'";
        return false;
      }
      return true;
    },
    error);
}

void removeTemporaryFilesOnSignals()
{
  std::signal(SIGINT, removeTemporariesAndDie);
  std::signal(SIGTERM, removeTemporariesAndDie);
}

} // namespace fl
