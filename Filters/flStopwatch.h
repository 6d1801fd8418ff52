// SPDX-License-Identifier: BSD-3-Clause
// Wall and process CPU time of a piece of work, for the timings that the
// feature groups, the Feature Lines stages and `detect --timings` report.
#ifndef flStopwatch_h
#define flStopwatch_h

#include <chrono>
#include <ctime>

namespace fl
{

/// Wall and process CPU time (all threads) since the last restart.
struct Stopwatch
{
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();

  void restart()
  {
    wall = std::chrono::steady_clock::now();
    cpu = std::clock();
  }
  double wallSeconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpuSeconds() const { return static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC; }
  void addTo(double& wallTotal, double& cpuTotal) const
  {
    wallTotal += this->wallSeconds();
    cpuTotal += this->cpuSeconds();
  }
};

} // namespace fl

#endif
