#include "path_guard.h"

#include <algorithm>

namespace fs = std::filesystem;

namespace urbanmvs::viewer::internal {

bool IsUnder(const fs::path& root, const fs::path& path) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == path.end() || *r != *p) return false;
  }
  return true;
}

PathCheck ResolveUnder(const fs::path& root, const std::string& relative, fs::path* resolved) {
  if (relative.empty()) return PathCheck::kNotFound;
  if (relative.find('\0') != std::string::npos || relative.front() == '/' ||
      relative.front() == '\\') {
    return PathCheck::kForbidden;
  }
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.has_root_name()) return PathCheck::kForbidden;
  if (std::any_of(rel.begin(), rel.end(), [](const fs::path& c) { return c == ".."; }))
    return PathCheck::kForbidden;
  std::error_code ec;
  // Every link on the way is resolved, so a link anywhere in the path that leads out is caught.
  const fs::path target = fs::weakly_canonical(root / rel, ec);
  if (ec) return PathCheck::kNotFound;
  if (!IsUnder(root, target)) return PathCheck::kForbidden;
  if (!fs::is_regular_file(target, ec)) return PathCheck::kNotFound;
  *resolved = target;
  return PathCheck::kOk;
}

}  // namespace urbanmvs::viewer::internal
