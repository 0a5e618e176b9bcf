// Source-view selection: for each reference frame, the K temporal neighbours nearest in time whose baseline
// is large enough (i-1, i+1, i-2, i+2, ...; at the ends of the sequence the window shifts inwards, so frame 0
// uses 1, 2, 3, 4). Neighbours closer than min_baseline (a stopped car) are skipped and reported.
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/core/pose.h"
#include "urbanmvs/mvs/patch_match_options.h"

namespace urbanmvs::mvs {

struct SourceSelection {
  std::vector<int> sources;          // indices into the pose list, nearest in time first
  std::vector<int> skipped_stopped;  // neighbours skipped for a too-small baseline
};

// `poses` are T_world_camera of the frames in time order.
std::vector<SourceSelection> SelectSourceViews(const std::vector<Pose>& poses,
                                               const PatchMatchOptions& options);

}  // namespace urbanmvs::mvs
