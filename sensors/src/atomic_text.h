// Whole text files written atomically: a temporary file in the same folder, then a rename over the
// target, so an interrupted study never leaves a half-written CSV.
#pragma once

#include <string>

namespace urbanmvs::sensors::internal {

// Throws InputError naming `path` if the folder is missing or the file cannot be written.
void WriteTextAtomically(const std::string& path, const std::string& contents);

}  // namespace urbanmvs::sensors::internal
