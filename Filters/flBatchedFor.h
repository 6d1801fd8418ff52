// SPDX-License-Identifier: BSD-3-Clause
// Parallel loop run in a few sequential batches so that progress can be
// reported between them from the calling thread (VTK's UpdateProgress must
// not be called from worker threads), and the work stopped there when the
// user aborts.
#ifndef flBatchedFor_h
#define flBatchedFor_h

#include "flParallel.h"

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>

namespace fl
{

/// Thrown by a progress callback to stop a long computation (the user
/// aborted it). The algorithms call progress only from the calling thread,
/// between parallel batches, and are exception safe: the exception leaves
/// them with no work left running and no result.
struct FEATURELINESFILTERS_EXPORT Cancelled : std::exception
{
  const char* what() const noexcept override { return "cancelled"; }
};

/// Calls body(begin, end) on chunks covering [0, n), in parallel, in about
/// `batches` sequential batches; after each batch calls
/// progress(first + (last - first) * done / n) on the calling thread. When
/// progress throws (fl::Cancelled), no further batch starts. Batches have
/// at least minimumBatch items (by default a few thousand, which keeps the
/// scheduling overhead low; fewer for expensive items).
template <typename Body>
void batchedParallelFor(std::size_t n, Body&& body, const std::function<void(double)>& progress,
  double first = 0.0, double last = 1.0, std::size_t batches = 20, std::size_t minimumBatch = 4096)
{
  if (n == 0)
  {
    return;
  }
  const std::size_t size =
    std::max<std::size_t>((n + batches - 1) / batches, std::max<std::size_t>(minimumBatch, 1));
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
