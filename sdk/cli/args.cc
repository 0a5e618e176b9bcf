#include "args.h"

#include <cerrno>
#include <cstdlib>
#include <limits>

namespace urbanmvs::cli {

Args::Args(int argc, char** argv, const std::set<std::string>& flags,
           const std::set<std::string>& switches) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool has_value = false;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    if (switches.count(name)) {
      if (has_value) throw UsageError("--" + name + " takes no value");
      values_[name] = "1";
    } else if (flags.count(name)) {
      if (!has_value) {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = value;
    } else {
      throw UsageError("unknown option --" + name + " (see --help)");
    }
  }
}

bool Args::Has(const std::string& name) const { return values_.count(name) != 0; }

std::string Args::Get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Args::GetInt(const std::string& name, int fallback) const {
  if (!Has(name)) return fallback;
  const std::string v = Get(name);
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0') throw UsageError("--" + name + ": not an integer: '" + v + "'");
  if (errno == ERANGE || x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
    throw UsageError("--" + name + ": out of range: '" + v + "'");
  return static_cast<int>(x);
}

double Args::GetDouble(const std::string& name, double fallback) const {
  if (!Has(name)) return fallback;
  const std::string v = Get(name);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') throw UsageError("--" + name + ": not a number: '" + v + "'");
  return x;
}

std::pair<int, int> Args::GetRange(const std::string& name, std::pair<int, int> fallback) const {
  if (!Has(name)) return fallback;
  const std::string v = Get(name);
  auto parse = [&](const std::string& s) {
    char* end = nullptr;
    errno = 0;
    const long x = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || x < 0) {
      throw UsageError("--" + name + ": expected A:B, A: or A with frame numbers >= 0, got '" + v +
                       "'");
    }
    if (errno == ERANGE || x > std::numeric_limits<int>::max())
      throw UsageError("--" + name + ": frame number out of range in '" + v + "'");
    return static_cast<int>(x);
  };
  const size_t colon = v.find(':');
  if (colon == std::string::npos) {
    const int a = parse(v);
    return {a, a};
  }
  const int a = parse(v.substr(0, colon));
  const std::string b = v.substr(colon + 1);
  const int last = b.empty() ? -1 : parse(b);
  if (last != -1 && last < a) throw UsageError("--" + name + ": empty range '" + v + "'");
  return {a, last};
}

}  // namespace urbanmvs::cli
