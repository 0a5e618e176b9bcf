#include "test_data.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace urbanmvs::testing {

std::string SourceDir() {
  if (const char* src = std::getenv("URBANMVS_SOURCE_DIR")) return src;
  return URBANMVS_TEST_SOURCE_DIR;
}

std::string DataRoot() {
  if (const char* env = std::getenv("URBANMVS_DATA")) return env;
  if (const char* src = std::getenv("URBANMVS_SOURCE_DIR")) {
    return (fs::path(src).parent_path() / "shared" / "data").string();
  }
  return (fs::path(URBANMVS_TEST_SOURCE_DIR).parent_path() / "shared" / "data").string();
}

std::string DataPath(const std::string& relative) {
  const fs::path p = fs::path(DataRoot()) / relative;
  return fs::exists(p) ? p.string() : std::string();
}

namespace {

// Folders made by TempDir(), removed when the test process exits (kept if URBANMVS_KEEP_TEST_FILES
// is set).
std::vector<fs::path>& TempDirs() {
  static std::vector<fs::path> dirs;
  return dirs;
}

void RemoveTempDirs() {
  if (std::getenv("URBANMVS_KEEP_TEST_FILES") != nullptr) return;
  for (const fs::path& p : TempDirs()) {
    std::error_code ignored;
    fs::remove_all(p, ignored);
  }
}

}  // namespace

std::string TempDir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("urbanmvs_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  if (TempDirs().empty()) std::atexit(RemoveTempDirs);
  TempDirs().push_back(p);
  return p.string();
}

}  // namespace urbanmvs::testing
