#include "run_identity.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace fs = std::filesystem;

namespace urbanmvs::pipeline::internal {

std::string RunIdentity(const std::string& source, const Sequence& sequence) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(source, ec);
  return StrCat("dataset ", ec ? source : canonical.string(), "\nframes ", sequence.size(),
                " from ", sequence.frames.front().index, " to ", sequence.frames.back().index,
                "\n");
}

void CheckResumedRun(const std::string& map_dir, const std::string& identity) {
  const fs::path path = fs::path(map_dir) / kRunFile;
  std::ifstream in(path);
  if (!in) return;
  const std::string made((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (made == identity) return;
  auto one_line = [](std::string text) {
    for (char& c : text) c = c == '\n' ? ';' : c;
    return text;
  };
  throw InputError(
      path.string(),
      StrCat("the map was made from ", one_line(made), " this run reads ", one_line(identity),
             " --resume continues the same dataset and --frames (nothing changed)"));
}

}  // namespace urbanmvs::pipeline::internal
