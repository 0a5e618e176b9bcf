// urbanmvs-seed-study: `urbanmvs seed-study` as a program of its own. It links only what the study
// needs (no PCL), so it travels to machines without the libraries of the other commands
// (sensors/README.md).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "args.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::cli {
int RunSeedStudy(int argc, char** argv);
}

int main(int argc, char** argv) {
  // The command parses its arguments after its own name, as `urbanmvs seed-study ARGS`.
  std::vector<char*> args(argv, argv + argc);
  try {
    return urbanmvs::cli::RunSeedStudy(argc, args.data());
  } catch (const urbanmvs::cli::UsageError& e) {
    std::cerr << "urbanmvs-seed-study: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "urbanmvs-seed-study: error: " << e.what() << "\n";
    return 1;
  }
}
