// The Ref stage of a command's PatchMatch run, one copy for every command that runs PatchMatch.
#pragma once

#include <memory>
#include <string>

#include "args.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace urbanmvs::cli {

// A refiner with `options` on PatchMatch's backend (it runs where PatchMatch keeps the maps) when
// `patch_match.refine` is on, else null; it must outlive the run. Throws UsageError("refine.<field>
// ...") for bad options.
inline std::unique_ptr<refine::GraphRefiner> MakeRefiner(
    refine::RefinerOptions options, const mvs::PatchMatchOptions& patch_match) {
  options.backend = patch_match.backend;
  std::string error;
  if (!options.Check(&error)) throw UsageError("refine." + error);
  if (!patch_match.refine) return nullptr;
  return std::make_unique<refine::GraphRefiner>(options);
}

}  // namespace urbanmvs::cli
