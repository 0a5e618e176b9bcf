#include "urbanmvs/core/memory_usage.h"

#include <fstream>
#include <string>

#if defined(__unix__)
#include <sys/resource.h>
#endif

namespace urbanmvs {

double ResidentMiB() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  return 0;
}

double PeakResidentMiB() {
#if defined(__unix__)
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) return static_cast<double>(usage.ru_maxrss) / 1024.0;
#endif
  return 0;
}

}  // namespace urbanmvs
