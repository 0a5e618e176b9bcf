// The main() of every benchmark: a usage error exits with 2, any other error with 1, each message
// prefixed with the program's name.
#pragma once

#include <exception>
#include <iostream>

#include "args.h"

namespace urbanmvs::benchmarks {

inline int BenchmarkMain(const char* name, int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const cli::UsageError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace urbanmvs::benchmarks
