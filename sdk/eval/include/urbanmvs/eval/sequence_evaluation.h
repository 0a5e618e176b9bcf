// The protocol of docs/PROTOCOL.md over a sequence: every frame's depth map scored against the
// frame's own LiDAR scan (GroundTruthFromLidar, occlusion window scaled to the resolution), dense
// and after the multi-view consistency filter against its source frames. Seeded runs pass eval
// masks (0 = a seed pixel: not scored).
#pragma once

#include <vector>

#include "urbanmvs/core/image.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/eval/consistency_filter.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/metrics_accumulator.h"

namespace urbanmvs::eval {

struct SequenceEvaluation {
  MetricsAccumulator dense;
  MetricsAccumulator filtered;  // "mv-filtered"
};

// `depth[i]` is frame i's prediction (empty = none); `sources[i]` the frames frame i is checked
// against (BASELINES: its 4 temporal neighbours, mvs::SelectSourceViews); `scored` the frames to
// score (empty = all); `eval_masks` per frame (empty vector, or an empty image for a frame, = score
// every GT pixel). Throws InputError if the sequence has no scans.
SequenceEvaluation EvaluateSequence(const Sequence& sequence, const std::vector<ImageF>& depth,
                                    const std::vector<std::vector<int>>& sources,
                                    const std::vector<int>& scored = {},
                                    const std::vector<ImageU8>& eval_masks = {},
                                    const EvalOptions& options = {},
                                    const ConsistencyOptions& consistency = {});

}  // namespace urbanmvs::eval
