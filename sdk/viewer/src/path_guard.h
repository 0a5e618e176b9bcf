// Which file of the served folder a request names, if any: the one check between a URL and the
// file system.
#pragma once

#include <filesystem>
#include <string>

namespace urbanmvs::viewer::internal {

enum class PathCheck {
  kOk,         // *resolved is a regular file inside the root
  kForbidden,  // absolute, "..", a NUL byte, or a symbolic link that leads out of the root (403)
  kNotFound,   // nothing there, or not a regular file (a folder: no listings) (404)
};

// `relative` is the URL-decoded path after the route's prefix ("export/0_0.pcd"). `root` must be
// canonical (std::filesystem::canonical). On kOk, *resolved is the canonical path of the file.
PathCheck ResolveUnder(const std::filesystem::path& root, const std::string& relative,
                       std::filesystem::path* resolved);

// Whether canonical `path` is `root` or lies below it (component-wise, so /a/bc is not under /a/b).
bool IsUnder(const std::filesystem::path& root, const std::filesystem::path& path);

}  // namespace urbanmvs::viewer::internal
