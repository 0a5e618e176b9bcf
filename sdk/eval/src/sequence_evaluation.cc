#include "urbanmvs/eval/sequence_evaluation.h"

#include <numeric>

#include "urbanmvs/core/error.h"
#include "urbanmvs/eval/lidar_ground_truth.h"

namespace urbanmvs::eval {

SequenceEvaluation EvaluateSequence(const Sequence& sequence, const std::vector<ImageF>& depth,
                                    const std::vector<std::vector<int>>& sources,
                                    const std::vector<int>& scored,
                                    const std::vector<ImageU8>& eval_masks,
                                    const EvalOptions& options,
                                    const ConsistencyOptions& consistency) {
  if (!sequence.HasScans()) throw InputError(sequence.source, "no LiDAR scans to evaluate against");
  std::vector<int> frames = scored;
  if (frames.empty()) {
    frames.resize(sequence.frames.size());
    std::iota(frames.begin(), frames.end(), 0);
  }
  SequenceEvaluation out;
  for (int i : frames) {
    const Frame& f = sequence.frames[i];
    LidarDepthOptions gt_options;
    gt_options.occlusion_window = ScaledOcclusionWindow(f.camera.fx);
    const ImageF gt =
        GroundTruthFromLidar(sequence.scans[i], sequence.T_camera_lidar, f.camera, gt_options);
    const ImageF pred =
        depth[i].empty() ? ImageF(f.camera.width, f.camera.height, 1, 0.f) : depth[i];
    const ImageU8 mask = i < static_cast<int>(eval_masks.size()) ? eval_masks[i] : ImageU8();
    out.dense.Add(f.name, ComputeDepthMetrics(pred, gt, options, mask));
    std::vector<DepthView> views;
    for (int s : sources[i]) {
      if (!depth[s].empty()) {
        views.push_back({&depth[s], sequence.frames[s].camera, sequence.frames[s].T_world_camera});
      }
    }
    const ImageF kept =
        FilterConsistentDepth({&pred, f.camera, f.T_world_camera}, views, consistency);
    out.filtered.Add(f.name, ComputeDepthMetrics(kept, gt, options, mask));
  }
  return out;
}

}  // namespace urbanmvs::eval
