// Source-view selection: for each reference frame, the K temporal neighbours nearest in time whose
// baseline is large enough (i-1, i+1, i-2, i+2, ...; at the ends of the sequence the window shifts
// inwards, so frame 0 uses 1, 2, 3, 4). Neighbours closer than min_baseline (a stopped car) are
// skipped and reported.
#pragma once

#include <string>
#include <utility>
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

// ---- What a frame's maps depend on (a resumed run, the shards of a distributed run)
// ----------------

// Frames on either side of a frame that PatchMatch reads to compute its maps (the dependency
// reach). With N_geom > 0 geometric passes per level at L levels: the final maps of frame i read
// the maps of the previous pass of its sources (at most max_source_offset frames away), L * N_geom
// times in a chain (photometric stages read only the sources' images, and the upsampling reads the
// frame's own coarser maps); the frames at the end of that chain need their own sources' images,
// and a frame's source selection looks at every frame within max_source_offset (near the ends of a
// sequence the search shifts inwards). So reach = max_source_offset * (L * N_geom + 1); without
// geometric passes it is max_source_offset.
int PatchMatchReach(const mvs::PatchMatchOptions& options);

// The longest chain of frames reading each other's maps: one link per geometric stage,
// num_scales * num_geom_iterations.
int PatchMatchChain(const mvs::PatchMatchOptions& options);

// What PatchMatch reads for one frame of a sequence.
struct FrameDependency {
  std::vector<int> sources;  // the frames whose maps and images it reads (positions)
  // The source search looked at frames within this distance: the selection is the same in any
  // block of frames that holds them (the distance of the last source when all num_sources were
  // found, else max_source_offset).
  int search_radius = 0;
};

// The dependencies of every frame, from the source selection PatchMatch makes on these poses
// (SelectSourceViews over the whole sequence).
std::vector<FrameDependency> PatchMatchDependencies(const std::vector<Pose>& poses,
                                                    const mvs::PatchMatchOptions& options);

// The frames [first, last) PatchMatch must run on so that the maps of the frames [begin, end) equal
// those of a run over the whole sequence: starting from the block, `chain` times the block grows to
// hold the sources of its frames, and finally to hold every frame within the search radius of its
// frames. An empty block gives itself. Throws std::invalid_argument for chain < 0, a block outside
// the sequence or a source outside it.
// (What a resumed reconstruction re-estimates, and the halo of a shard of a distributed run.)
std::pair<int, int> ComputeRange(const std::vector<FrameDependency>& dependencies, int begin,
                                 int end, int chain);

}  // namespace urbanmvs::mvs
