// What the fuzz targets share: the library reads files, so an input's bytes are written to files in
// a folder of this process; inputs for readers of several files are split at a separator line.
//
// A reader's answer to bad input is InputError naming the file and the problem. Anything else that
// escapes (std::bad_alloc, std::out_of_range, a yaml-cpp exception) ends the process through
// std::terminate, and libFuzzer reports it as a crash, like a sanitizer finding or a hang.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "urbanmvs/core/error.h"

namespace urbanmvs::fuzz {

// Runs `read`: true if it returned, false if it rejected the input with InputError (printed with
// URBANMVS_PRINT_ERRORS=1, to review the messages of a corpus: fuzzer DIR -runs=0).
template <class Read>
bool Accepts(Read&& read) {
  try {
    read();
    return true;
  } catch (const InputError& e) {
    if (std::getenv("URBANMVS_PRINT_ERRORS")) std::fprintf(stderr, "  error: %s\n", e.what());
    return false;
  }
}

// The input as a string.
inline std::string Bytes(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Separates the files of one input, e.g. cameras.txt, images.txt and points3D.txt of a COLMAP
// model. A line of its own, so that text seeds stay readable; binary seeds use it too.
inline constexpr const char kFileSeparator[] = "\n--urbanmvs-fuzz-next-file--\n";

// A fresh folder of this process (under $TMPDIR, else /dev/shm or /tmp), removed at exit.
const std::string& WorkDir();

// WorkDir()/name, its folders created (for the library's own writers).
std::string InputPath(const std::string& name);
// Writes `bytes` to InputPath(name) and returns the path.
std::string WriteInputFile(const std::string& name, const std::string& bytes);

// The input split at kFileSeparator into exactly `parts` pieces: missing pieces are empty, and the
// last one keeps any further separators.
std::vector<std::string> SplitInput(const uint8_t* data, size_t size, size_t parts);

}  // namespace urbanmvs::fuzz
