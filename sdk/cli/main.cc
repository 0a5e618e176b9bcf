// urbanmvs: the command-line front end. `urbanmvs COMMAND --help` describes each command.
#include <cstring>
#include <exception>
#include <iostream>

#include "args.h"
#include "command.h"
#include "urbanmvs/core/error.h"

namespace {

void PrintUsage() {
  std::cout
      << "usage: urbanmvs COMMAND [ARGS] (urbanmvs COMMAND --help for details)\n\ncommands:\n";
  for (const auto& c : urbanmvs::cli::Commands()) {
    std::cout << "  " << c.name << std::string(16 - std::min<size_t>(15, std::strlen(c.name)), ' ')
              << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    PrintUsage();
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : urbanmvs::cli::Commands()) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const urbanmvs::cli::UsageError& e) {
      std::cerr << "urbanmvs " << c.name << ": " << e.what() << "\n";
      return 2;
    } catch (const urbanmvs::InputError& e) {
      std::cerr << "urbanmvs " << c.name << ": error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "urbanmvs " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "urbanmvs: unknown command '" << argv[1] << "' (urbanmvs --help lists them)\n";
  return 2;
}
