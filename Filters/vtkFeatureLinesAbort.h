// SPDX-License-Identifier: BSD-3-Clause
// Aborting a long filter (vtkAlgorithm::CheckAbort): the filters hand the fl
// algorithms a progress callback that reports progress and throws
// fl::Cancelled once the user has aborted (checked after every batch of the
// parallel loops), and check again between their stages. An aborted filter
// returns 0 with an empty output. Not installed, not wrapped.
#ifndef vtkFeatureLinesAbort_h
#define vtkFeatureLinesAbort_h

#include "flBatchedFor.h"

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>

#include <functional>

namespace vtkFeatureLinesAbort
{

/// Reports first + (last - first) * fraction on algorithm, then throws
/// fl::Cancelled if it was aborted.
inline std::function<void(double)> Progress(vtkAlgorithm* algorithm, double first, double last)
{
  return [=](double fraction)
  {
    algorithm->UpdateProgress(first + (last - first) * fraction);
    if (algorithm->CheckAbort())
    {
      throw fl::Cancelled();
    }
  };
}

/// True (and output emptied) when algorithm was aborted: the check between
/// stages.
inline bool Requested(vtkAlgorithm* algorithm, vtkDataObject* output)
{
  if (!algorithm->CheckAbort())
  {
    return false;
  }
  if (output != nullptr)
  {
    output->Initialize();
  }
  return true;
}

/// Runs compute; false (and output emptied) when it stopped with
/// fl::Cancelled.
inline bool Run(vtkDataObject* output, const std::function<void()>& compute)
{
  try
  {
    compute();
    return true;
  }
  catch (const fl::Cancelled&)
  {
    if (output != nullptr)
    {
      output->Initialize();
    }
    return false;
  }
}

} // namespace vtkFeatureLinesAbort

#endif
