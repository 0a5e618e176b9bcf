// Internal helpers shared by the readers and writers: whole-file reads with clear errors, atomic
// writes (temp file in the same folder + rename, so a crash never leaves a half-written file) and
// strict number parsing for the text formats.
#pragma once

#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace urbanmvs::io::internal {

// The whole file as bytes. Throws InputError(path, "cannot open: <reason>") when it cannot be read,
// and InputError(path, "larger than ...") past max_bytes (a device or the wrong file).
std::string ReadFileBytes(const std::string& path,
                          size_t max_bytes = std::numeric_limits<size_t>::max());

// "cannot open: No such file or directory" from errno, for InputError problems.
std::string OpenErrorProblem();

// A file written under a temporary name beside `path` and renamed onto it by Commit(). If Commit()
// is never reached (an exception), the destructor removes the temporary file and `path` is left
// untouched.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* file() { return file_; }
  // Writes bytes; throws InputError(path, ...) on a write failure (disk full).
  void Write(const void* data, size_t size);
  void Write(const std::string& bytes) { Write(bytes.data(), bytes.size()); }
  // Flushes, closes and renames onto the final path.
  void Commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
};

// Writes `bytes` to `path` atomically.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

// Creates `dir` and its parents; throws InputError(dir, ...) on failure.
void CreateDirectories(const std::string& dir);

// Splits on blanks (spaces, tabs, CR).
std::vector<std::string> SplitWords(const std::string& line);

// Strict conversions: the whole token must be a number; doubles must be finite. Return false
// otherwise.
bool ParseDouble(const std::string& token, double* value);
bool ParseInt64(const std::string& token, int64_t* value);
bool ParseUint64(const std::string& token, uint64_t* value);

// Parses `tokens` as finite doubles. On failure throws InputError(path, "<where>: '<token>' is not
// a finite number"), `where` being e.g. "line 3 (P2)".
std::vector<double> ParseDoubles(const std::vector<std::string>& tokens, const std::string& path,
                                 const std::string& where);

// The lines of a text file (without line terminators).
std::vector<std::string> SplitLines(const std::string& text);

// Joins a folder and a file name with exactly one '/'.
std::string JoinPath(const std::string& dir, const std::string& name);

}  // namespace urbanmvs::io::internal
