// Writing a file so that a crash never leaves it half-written: the bytes go to a temporary file in
// the same folder, which is then renamed onto the path. Throws InputError(path, problem) if the
// folder is missing or the write fails (the temporary file is removed; an existing file at `path`
// is left untouched).
#pragma once

#include <string>

namespace urbanmvs::io {

void WriteFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace urbanmvs::io
