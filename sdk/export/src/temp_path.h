// A temporary file name beside a target: write it, then Commit() renames it over the target. Until
// then (or if the writer throws) the target is untouched, and the destructor removes the temporary.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "urbanmvs/core/error.h"

namespace urbanmvs::map_export::internal {

class TempPath {
 public:
  explicit TempPath(std::string target) : target_(std::move(target)) {
    const std::filesystem::path t(target_);
    temp_ = (t.parent_path() / ("." + t.filename().string() + ".tmp." + std::to_string(::getpid())))
                .string();
  }
  ~TempPath() {
    if (!committed_) {
      std::error_code ec;
      std::filesystem::remove(temp_, ec);
    }
  }
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;

  const std::string& path() const { return temp_; }
  void Commit() {
    std::error_code ec;
    std::filesystem::rename(temp_, target_, ec);
    if (ec) throw InputError(target_, "cannot write: rename failed: " + ec.message());
    committed_ = true;
  }

 private:
  std::string target_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace urbanmvs::map_export::internal
