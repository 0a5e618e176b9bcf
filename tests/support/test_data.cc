#include "test_data.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace urbanmvs::testing {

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

std::string TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("urbanmvs_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace urbanmvs::testing
