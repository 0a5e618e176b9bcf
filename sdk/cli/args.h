// A small flag parser shared by the subcommands: positional arguments plus --name VALUE /
// --name=VALUE flags and boolean --switches. Unknown flags are errors, so typos never pass
// silently.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace urbanmvs::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `flags`: names that take a value; `switches`: names that do not. Both without the leading "--".
  // Throws UsageError on an unknown flag or a flag without its value.
  Args(int argc, char** argv, const std::set<std::string>& flags,
       const std::set<std::string>& switches = {});

  bool Help() const { return help_; }
  const std::vector<std::string>& Positional() const { return positional_; }
  bool Has(const std::string& name) const;
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  int GetInt(const std::string& name, int fallback) const;
  double GetDouble(const std::string& name, double fallback) const;
  // "A:B" (inclusive), "A:" (to the end), "A" (one frame). Returns {first, last}; last = -1 for "to
  // the end".
  std::pair<int, int> GetRange(const std::string& name, std::pair<int, int> fallback) const;

 private:
  bool help_ = false;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

}  // namespace urbanmvs::cli
