// The one error type for bad input: a file that is missing, truncated or corrupt, a NaN pose, an
// empty scan, a config key that does not exist. The message always names the source (usually a
// path) and the problem, so the CLI can print it as one line: "<source>: <problem>".
#pragma once

#include <stdexcept>
#include <string>

namespace urbanmvs {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& problem)
      : std::runtime_error(source.empty() ? problem : source + ": " + problem),
        source_(source),
        problem_(problem) {}

  // The file (or other named input) that is bad.
  const std::string& source() const { return source_; }
  // What is wrong with it.
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::string problem_;
};

// Thrown when a stage is asked for something this build cannot do (e.g. the CUDA backend in a build
// without CUDA, or on a machine without a GPU).
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace urbanmvs
