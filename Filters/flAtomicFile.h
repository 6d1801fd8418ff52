// SPDX-License-Identifier: BSD-3-Clause
// Output files that never half-exist: written to a temporary file in the
// destination folder and renamed over the destination when complete.
#ifndef flAtomicFile_h
#define flAtomicFile_h

#include "FeatureLinesFiltersModule.h"

#include <functional>
#include <iosfwd>
#include <string>

namespace fl
{

/// Writes the file at temporaryPath; false with error set on failure.
using FileWriter = std::function<bool(const std::string& temporaryPath, std::string& error)>;

/// The temporary file writeAtomically uses for path (.NAME.part-PID-N.EXT
/// for NAME.EXT): hidden, with the same extension, in the same
/// folder (so that the rename stays on one file system and is atomic), named
/// after the process so that two processes writing the same file do not
/// share it.
FEATURELINESFILTERS_EXPORT std::string temporaryPathFor(const std::string& path);

/// Runs write on temporaryPathFor(path) and renames the result to path.
/// On failure (write returns false, or the rename fails) the temporary file
/// is removed and path is left as it was: the previous file, or none.
/// While write runs, the temporary file is registered so that
/// removeTemporaryFilesOnSignals' handlers delete it on SIGINT or SIGTERM.
FEATURELINESFILTERS_EXPORT bool writeAtomically(
  const std::string& path, const FileWriter& write, std::string& error);

/// writeAtomically for a text or binary stream: write fills the stream; a
/// stream error (disk full, ...) is a failure.
FEATURELINESFILTERS_EXPORT bool writeStreamAtomically(
  const std::string& path, const std::function<void(std::ostream&)>& write, std::string& error);

/// Installs SIGINT and SIGTERM handlers that remove the temporary files of
/// the writes in progress, then end the process by the same signal (so the
/// caller still sees "killed by SIGINT"). For programs, not libraries: it
/// replaces the handlers in place.
FEATURELINESFILTERS_EXPORT void removeTemporaryFilesOnSignals();

} // namespace fl

#endif
