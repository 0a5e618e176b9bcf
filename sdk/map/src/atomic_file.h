// Whole-file reads and crash-safe writes: the bytes go to a temporary file in the target's folder,
// are flushed to the disk (fsync), and the file is renamed over the target, so a reader (or a run
// after a crash) sees either the old file or the complete new one.
#pragma once

#include <functional>
#include <string>

#include "urbanmvs/core/error.h"

namespace urbanmvs::map::internal {

using AtomicHook = std::function<void(const std::string&)>;

// A write that failed (disk full, read-only, ...): an InputError naming the file, told apart from
// the errors of reading so that the tile map can add what its folder still holds.
class WriteError : public InputError {
 public:
  using InputError::InputError;
};

// `hook`, if set, is called with "temp_written" after the temporary file is complete and before the
// rename (the crash tests exit there). Throws WriteError(path, reason) on failure.
void WriteFileAtomically(const std::string& path, const std::string& bytes,
                         const AtomicHook& hook = nullptr);

// Throws InputError(path, "cannot read: ...") if the file is missing or unreadable.
std::string ReadWholeFile(const std::string& path);

// True for the temporary files WriteFileAtomically leaves behind when it is interrupted.
bool IsTemporaryFileName(const std::string& file_name);

}  // namespace urbanmvs::map::internal
