// SPDX-License-Identifier: BSD-3-Clause
#include "flParallel.h"

#include <cstdlib>
#include <mutex>

namespace fl
{

void initializeParallel(int threads)
{
  static std::once_flag backendChosen;
  std::call_once(backendChosen,
    []
    {
      if (std::getenv("VTK_SMP_BACKEND_IN_USE") == nullptr)
      {
        vtkSMPTools::SetBackend("STDThread");
      }
    });
  if (threads > 0)
  {
    vtkSMPTools::Initialize(threads);
  }
}

int parallelThreads()
{
  initializeParallel();
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

} // namespace fl
