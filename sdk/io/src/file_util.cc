#include "file_util.h"

#include "urbanmvs/io/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::io::internal {

namespace fs = std::filesystem;

std::string OpenErrorProblem() { return std::string("cannot open: ") + std::strerror(errno); }

std::string ReadFileBytes(const std::string& path, size_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "cannot open: is a folder, not a file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path, OpenErrorProblem());
  std::string bytes;
  char buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) {
    bytes.append(buffer, n);
    if (bytes.size() > max_bytes) {
      std::fclose(f);
      throw InputError(path,
                       StrCat("larger than ", max_bytes, " bytes: not the file expected here"));
    }
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw InputError(path, "read error");
  return bytes;
}

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  // A unique name per process and call, in the same folder so that rename() stays on one file
  // system.
  static std::atomic<int> counter{0};
  temp_path_ = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    const int error = errno;
    const fs::path dir =
        fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw InputError(path, "cannot write: folder " + dir.string() + " does not exist");
    }
    throw InputError(path, std::string("cannot write: ") + std::strerror(error));
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temp_path_.c_str());
  }
}

void AtomicFile::Write(const void* data, size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
    throw InputError(path_, std::string("write failed: ") + std::strerror(errno));
  }
}

void AtomicFile::Commit() {
  const bool flushed = std::fflush(file_) == 0;
  const int close_result = std::fclose(file_);
  file_ = nullptr;
  if (!flushed || close_result != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw InputError(path_, "write failed: " + reason);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw InputError(path_, "cannot rename the temporary file onto it: " + reason);
  }
}

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  AtomicFile file(path);
  file.Write(bytes);
  file.Commit();
}

}  // namespace urbanmvs::io::internal

namespace urbanmvs::io {

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  internal::WriteFileAtomically(path, bytes);
}

}  // namespace urbanmvs::io

namespace urbanmvs::io::internal {

namespace fs = std::filesystem;

void CreateDirectories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create the folder: " + ec.message());
}

std::vector<std::string> SplitWords(const std::string& line) {
  std::vector<std::string> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool ParseDouble(const std::string& token, double* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(token.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

bool ParseInt64(const std::string& token, int64_t* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(token.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) return false;
  *value = v;
  return true;
}

bool ParseUint64(const std::string& token, uint64_t* value) {
  if (token.empty() || token[0] == '-') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(token.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) return false;
  *value = v;
  return true;
}

std::vector<double> ParseDoubles(const std::vector<std::string>& tokens, const std::string& path,
                                 const std::string& where) {
  std::vector<double> values(tokens.size());
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (!ParseDouble(tokens[i], &values[i])) {
      throw InputError(path, where + ": '" + tokens[i] + "' is not a finite number");
    }
  }
  return values;
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::string JoinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  if (dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

}  // namespace urbanmvs::io::internal
