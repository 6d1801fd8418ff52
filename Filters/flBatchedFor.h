// SPDX-License-Identifier: BSD-3-Clause
// Parallel loop run in a few sequential batches so that progress can be
// reported between them from the calling thread (VTK's UpdateProgress must
// not be called from worker threads).
#ifndef flBatchedFor_h
#define flBatchedFor_h

#include "flParallel.h"

#include <algorithm>
#include <cstddef>
#include <functional>

namespace fl
{

/// Calls body(begin, end) on chunks covering [0, n), in parallel, in about
/// `batches` sequential batches; after each batch calls
/// progress(first + (last - first) * done / n) on the calling thread.
template <typename Body>
void batchedParallelFor(std::size_t n, Body&& body, const std::function<void(double)>& progress,
  double first = 0.0, double last = 1.0, std::size_t batches = 20)
{
  if (n == 0)
  {
    return;
  }
  // Batches of at least a few thousand items keep the scheduling overhead low.
  const std::size_t size = std::max<std::size_t>((n + batches - 1) / batches, 4096);
  for (std::size_t begin = 0; begin < n; begin += size)
  {
    const std::size_t end = std::min(n, begin + size);
    parallelFor(begin, end, body);
    if (progress)
    {
      progress(first + (last - first) * static_cast<double>(end) / static_cast<double>(n));
    }
  }
}

} // namespace fl

#endif
