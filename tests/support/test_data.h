// Where tests find the real KITTI samples: $URBANMVS_DATA, else ../shared/data beside the source
// tree. Tests that need them call URBANMVS_REQUIRE_DATA(subdir) and are skipped (with the reason)
// when absent.
#pragma once

#include <string>

#include <gtest/gtest.h>

namespace urbanmvs::testing {

// The repository's source tree (configs/, examples/): $URBANMVS_SOURCE_DIR, else the configured
// one.
std::string SourceDir();
// Root of the data folder (may not exist).
std::string DataRoot();
// DataRoot()/relative, or "" if it does not exist.
std::string DataPath(const std::string& relative);
// A fresh empty temporary directory for this test (removed when the process exits, unless
// URBANMVS_KEEP_TEST_FILES is set).
std::string TempDir(const std::string& name);

}  // namespace urbanmvs::testing

#define URBANMVS_REQUIRE_DATA(var, relative)                                                 \
  const std::string var = ::urbanmvs::testing::DataPath(relative);                           \
  if (var.empty()) {                                                                         \
    GTEST_SKIP() << "data not found: " << ::urbanmvs::testing::DataRoot() << "/" << relative \
                 << " (set URBANMVS_DATA)";                                                  \
  }
