// What a map folder was made from (its run.txt): a resumed run must read the same frames, or the
// map would claim frames it never fused, or fuse some twice.
#pragma once

#include <string>

#include "urbanmvs/core/sequence.h"

namespace urbanmvs::pipeline::internal {

inline constexpr const char* kRunFile = "run.txt";

// "dataset <canonical path>\nframes <n> from <first> to <last>\n".
std::string RunIdentity(const std::string& source, const Sequence& sequence);

// Before a resume touches the map in `map_dir`: throws InputError naming run.txt when the map was
// made from other frames. A map without run.txt (an earlier version) passes.
void CheckResumedRun(const std::string& map_dir, const std::string& identity);

}  // namespace urbanmvs::pipeline::internal
