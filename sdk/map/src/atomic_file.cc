#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "urbanmvs/core/error.h"

namespace fs = std::filesystem;

namespace urbanmvs::map::internal {
namespace {

constexpr const char* kTempMarker = ".tmp.";

void WriteAll(int fd, const std::string& bytes, const std::string& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw WriteError(path, std::string("cannot write: ") + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& bytes,
                         const AtomicHook& hook) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw WriteError(path, "cannot write: folder " + dir.string() + " does not exist");
  }
  // Hidden, and named after the target and the process, so concurrent writers never collide.
  const fs::path tmp =
      dir / ("." + target.filename().string() + kTempMarker + std::to_string(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path, std::string("cannot write: ") + std::strerror(errno));
  try {
    WriteAll(fd, bytes, path);
    if (::fsync(fd) != 0) {
      throw WriteError(path, std::string("cannot write: fsync failed: ") + std::strerror(errno));
    }
  } catch (...) {
    ::close(fd);
    fs::remove(tmp, ec);
    throw;
  }
  if (::close(fd) != 0) {
    const int error = errno;  // before the removal can change it
    fs::remove(tmp, ec);
    throw WriteError(path, std::string("cannot write: ") + std::strerror(error));
  }
  if (hook) hook("temp_written");
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(tmp, ec);
    throw WriteError(path, "cannot write: rename failed: " + reason);
  }
  // The rename itself must reach the disk before anything relies on it (the manifest commits
  // tiles; old generations are deleted after it).
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot read: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read: I/O error");
  return s.str();
}

bool IsTemporaryFileName(const std::string& file_name) {
  return !file_name.empty() && file_name[0] == '.' &&
         file_name.find(kTempMarker) != std::string::npos;
}

}  // namespace urbanmvs::map::internal
