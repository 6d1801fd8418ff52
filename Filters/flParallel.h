// SPDX-License-Identifier: BSD-3-Clause
// Thin wrapper over vtkSMPTools so that the plain algorithm classes keep VTK
// types out of their interfaces while still running on its thread pool.
#ifndef flParallel_h
#define flParallel_h

#include "FeatureLinesFiltersModule.h"

#include <vtkSMPTools.h>

#include <cstddef>

namespace fl
{

/// Selects vtkSMPTools' STDThread backend (ParaView's VTK defaults to the
/// Sequential one) unless VTK_SMP_BACKEND_IN_USE already chose, and sets the
/// number of threads when threads > 0. Safe to call more than once.
FEATURELINESFILTERS_EXPORT void initializeParallel(int threads = 0);

/// Number of threads vtkSMPTools will use.
FEATURELINESFILTERS_EXPORT int parallelThreads();

/// Calls body(begin, end) on disjoint chunks covering [first, last).
template <typename Body>
void parallelFor(std::size_t first, std::size_t last, Body&& body)
{
  initializeParallel();
  vtkSMPTools::For(static_cast<vtkIdType>(first), static_cast<vtkIdType>(last),
    [&body](vtkIdType b, vtkIdType e)
    { body(static_cast<std::size_t>(b), static_cast<std::size_t>(e)); });
}

} // namespace fl

#endif
