// Averages depth metrics the way docs/PROTOCOL.md does: per image first (ComputeDepthMetrics), then
// over images, so every frame weighs the same whatever its number of ground-truth pixels.
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/eval/depth_metrics.h"

namespace urbanmvs::eval {

class MetricsAccumulator {
 public:
  struct FrameMetrics {
    std::string name;  // e.g. the file stem "000010"
    DepthMetrics metrics;
  };

  // Records one frame. Frames without a single evaluated pixel are kept (and listed by the two
  // functions below), never dropped silently.
  void Add(const std::string& name, const DepthMetrics& metrics);

  // Every frame, in the order added.
  const std::vector<FrameMetrics>& frames() const { return frames_; }
  int num_frames() const { return static_cast<int>(frames_.size()); }
  // Frames with at least one evaluated pixel: the ones the error means average over.
  int NumScoredFrames() const;
  // Frames whose ground truth is empty (after the mask): they count nowhere.
  std::vector<std::string> FramesWithoutGroundTruth() const;
  // Frames with ground truth but no prediction on any of it: they count in the mean completeness
  // (as 0), not in the error means (there is no error to average).
  std::vector<std::string> FramesWithoutPrediction() const;

  // The mean over frames. Error fields (abs_rel ... delta3): mean over the scored frames, NaN if
  // there are none. completeness: mean over the frames that have ground truth, NaN if there are
  // none. num_gt and num_evaluated: totals over all frames.
  DepthMetrics Mean() const;

 private:
  std::vector<FrameMetrics> frames_;
};

}  // namespace urbanmvs::eval
