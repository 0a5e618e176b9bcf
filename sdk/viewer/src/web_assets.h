// The page's files (sdk/viewer/web), embedded at build time by embed_web.cmake.
#pragma once

#include <cstddef>
#include <string>

namespace urbanmvs::viewer::internal {

struct WebAsset {
  const char* path;  // URL path: "/", "/index.html", "/viewer.js", ...
  const char* mime;
  const unsigned char* data;
  size_t size;
};

// The asset served at `path`, or null.
const WebAsset* FindWebAsset(const std::string& path);

}  // namespace urbanmvs::viewer::internal
