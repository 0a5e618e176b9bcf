#include "fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "urbanmvs/core/log.h"

namespace urbanmvs::fuzz {

namespace fs = std::filesystem;

namespace {

void RemoveWorkDir() {
  std::error_code ec;
  fs::remove_all(WorkDir(), ec);
}

}  // namespace

const std::string& WorkDir() {
  static const std::string dir = [] {
    // In memory where there is /dev/shm: every input is written to a file, and a disk-backed
    // folder costs about two thirds of the executions per second.
    const char* tmp = std::getenv("TMPDIR");
    std::error_code ec;
    const std::string base = tmp != nullptr && *tmp != '\0'     ? tmp
                             : fs::is_directory("/dev/shm", ec) ? "/dev/shm"
                                                                : "/tmp";
    std::string pattern = base + "/urbanmvs-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a folder from " + pattern);
    }
    return pattern;
  }();
  static const bool registered = std::atexit(RemoveWorkDir) == 0;
  (void)registered;
  return dir;
}

std::string InputPath(const std::string& name) {
  const fs::path path = fs::path(WorkDir()) / name;
  fs::create_directories(path.parent_path());
  return path.string();
}

std::string WriteInputFile(const std::string& name, const std::string& bytes) {
  const std::string path = InputPath(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !written) throw std::runtime_error("cannot write " + path);
  return path;
}

std::vector<std::string> SplitInput(const uint8_t* data, size_t size, size_t parts) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string separator = kFileSeparator;
  std::vector<std::string> pieces;
  size_t start = 0;
  while (pieces.size() + 1 < parts) {
    const size_t end = input.find(separator, start);
    if (end == std::string::npos) break;
    pieces.push_back(input.substr(start, end - start));
    start = end + separator.size();
  }
  pieces.push_back(start <= input.size() ? input.substr(start) : std::string());
  pieces.resize(parts);
  return pieces;
}

}  // namespace urbanmvs::fuzz

// libFuzzer calls this once before the first input: warnings of the readers would otherwise be
// printed for every input, and the folder is made before the first one is written. Readers that
// load frames in parallel (ReadKittiRaw) run on one thread unless URBANMVS_NUM_THREADS says
// otherwise: threads started for every input cost most of the time of a small one.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  urbanmvs::SetLogLevel(urbanmvs::LogLevel::kSilent);
  ::setenv("URBANMVS_NUM_THREADS", "1", 0);
  urbanmvs::fuzz::WorkDir();
  return 0;
}
