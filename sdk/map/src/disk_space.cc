#include "disk_space.h"

#include <sys/stat.h>
#include <sys/statvfs.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "urbanmvs/core/log.h"

namespace fs = std::filesystem;

namespace urbanmvs::map::internal {
namespace {

// The mount point of the file system that holds `path` (an existing path): the last folder on the
// way up before the device number changes.
fs::path MountPoint(const fs::path& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return path;
  fs::path point = path;
  while (point.has_relative_path()) {
    struct stat up;
    const fs::path parent = point.parent_path();
    if (::stat(parent.c_str(), &up) != 0 || up.st_dev != st.st_dev) break;
    point = parent;
  }
  return point;
}

// mountinfo escapes blanks and backslashes in paths as \ooo.
std::string Unescape(const std::string& s) {
  auto octal = [](char c) { return c >= '0' && c <= '7'; };
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 3 < s.size() && octal(s[i + 1]) && octal(s[i + 2]) && octal(s[i + 3])) {
      out += static_cast<char>((s[i + 1] - '0') * 64 + (s[i + 2] - '0') * 8 + (s[i + 3] - '0'));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

// The device and file system type of the mount at `point` ("" when unknown).
std::string DeviceOf(const fs::path& point) {
  std::ifstream in("/proc/self/mountinfo");
  std::string line, found;
  while (std::getline(in, line)) {
    // id parent major:minor root mount-point options [optional...] - type source super-options
    std::istringstream words(line);
    std::string id, parent, device, root, mount_point;
    words >> id >> parent >> device >> root >> mount_point;
    if (Unescape(mount_point) != point.string()) continue;
    std::string word;
    while (words >> word && word != "-") {
    }
    std::string type, source;
    words >> type >> source;
    found = Unescape(source) + " (" + type + ")";  // the last mount on a point is the visible one
  }
  return found;
}

}  // namespace

std::string DescribeDisk(const std::string& path) {
  std::error_code ec;
  fs::path existing = fs::absolute(path, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing.has_relative_path()) {
    existing = existing.parent_path();
  }
  existing = fs::weakly_canonical(existing, ec);
  const fs::path point = MountPoint(existing);
  const std::string device = DeviceOf(point);
  std::string text = "disk " + (device.empty() ? "" : device + " mounted on ") + point.string();
  struct statvfs vfs;
  if (::statvfs(existing.c_str(), &vfs) == 0) {
    const unsigned long long unit = vfs.f_frsize;
    text += StrCat(": ", vfs.f_bavail * unit, " of ", vfs.f_blocks * unit, " bytes free");
  }
  return text;
}

}  // namespace urbanmvs::map::internal
