// Writes a whole text file atomically: into a temporary file in the same folder, then a rename over
// the target (atomic on POSIX file systems), so a crash or a full disk never leaves a half-written
// report.
#pragma once

#include <string>

namespace urbanmvs::eval::internal {

// Throws InputError naming `path` if the folder is missing or the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace urbanmvs::eval::internal
