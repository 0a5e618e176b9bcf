// What the commands that run PatchMatch share: the Ref stage, and the error of a run that could
// reconstruct nothing (the pipeline's).
#pragma once

#include <memory>
#include <string>

#include "args.h"
#include "config_sections.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/pipeline/reconstructor.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace urbanmvs::cli {

// A refiner with `options` on PatchMatch's backend (it runs where PatchMatch keeps the maps) when
// `patch_match.refine` is on, else null; it must outlive the run. Bad options: FailOptions (the
// config's file and line where it sets the key).
inline std::unique_ptr<refine::GraphRefiner> MakeRefiner(refine::RefinerOptions options,
                                                         const mvs::PatchMatchOptions& patch_match,
                                                         const io::Config& config) {
  options.backend = patch_match.backend;
  std::string error;
  if (!options.Check(&error)) FailOptions(config, "refine", error);
  if (!patch_match.refine) return nullptr;
  return std::make_unique<refine::GraphRefiner>(options);
}

// Why a run reconstructed nothing: pipeline::NothingReconstructed.
using pipeline::NothingReconstructed;

}  // namespace urbanmvs::cli
