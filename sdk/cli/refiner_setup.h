// What the commands that run PatchMatch share: the Ref stage, and the error of a run that could
// reconstruct nothing.
#pragma once

#include <memory>
#include <string>

#include "args.h"
#include "config_sections.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/mvs/patch_match_options.h"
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

// Why a run of `frames` frames reconstructed none (every frame was skipped for want of sources).
inline std::string NothingReconstructed(const mvs::PatchMatchOptions& patch_match, int frames) {
  return StrCat("no frame could be reconstructed: none of the ", frames,
                " frame(s) has a source view at least patch_match.min_baseline ",
                patch_match.min_baseline, " m away within ", patch_match.max_source_offset,
                " frames (a single frame, or a car that does not move)");
}

}  // namespace urbanmvs::cli
