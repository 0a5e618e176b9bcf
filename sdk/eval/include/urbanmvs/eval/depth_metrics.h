// Depth error metrics of one image (Eigen et al., NIPS 2014), the protocol of docs/PROTOCOL.md:
// predictions and ground truth are clamped to [min_depth, max_depth] metres, and the errors are
// taken over the ground-truth pixels that also have a prediction. Because MVS leaves holes, the
// fraction of ground-truth pixels that have a prediction (completeness) is reported with every set
// of errors: errors without completeness are meaningless (a method that predicts only its ten best
// pixels would win).
#pragma once

#include <cstddef>
#include <string>

#include "urbanmvs/core/image.h"

namespace urbanmvs::eval {

struct EvalOptions {
  // Lower clamp of predictions and ground truth, metres, > 0 (log and ratio metrics need positive
  // depths).
  double min_depth = 1e-3;
  // Upper clamp of predictions and ground truth, metres, > min_depth. 80 m is the KITTI cap.
  double max_depth = 80.0;

  bool Check(std::string* error) const;
};

// Errors of one image. The error fields are NaN when num_evaluated == 0 (nothing to average);
// completeness is NaN when num_gt == 0.
struct DepthMetrics {
  double abs_rel = 0;   // mean |d - d*| / d*
  double sq_rel = 0;    // mean (d - d*)^2 / d*, metres
  double rmse = 0;      // sqrt(mean (d - d*)^2), metres
  double rmse_log = 0;  // sqrt(mean (log d - log d*)^2)
  double delta1 = 0;    // fraction of pixels with max(d / d*, d* / d) < 1.25
  double delta2 = 0;    // ... < 1.25^2
  double delta3 = 0;    // ... < 1.25^3
  // num_evaluated / num_gt: the fraction of ground-truth pixels that have a prediction, in [0, 1].
  double completeness = 0;
  size_t num_gt = 0;  // ground-truth pixels (gt > 0, not masked)
  size_t num_evaluated =
      0;  // of those, the ones with a prediction (pred > 0): the pixels averaged over

  bool HasGroundTruth() const { return num_gt > 0; }
  bool Evaluated() const { return num_evaluated > 0; }
};

// Metrics of `pred` against `gt`, both 1-channel z-depth maps in metres of the same size; 0 (or any
// value that is not a finite positive number) means "no depth" in either. `mask`, if not empty, has
// the same size and follows the Frame::mask convention: pixels where mask == 0 are ignored
// altogether (neither ground truth nor evaluated), e.g. the seed pixels of a seeded run
// (ScanSplit::eval_mask). Throws InputError (source "depth metrics") if the sizes differ or a map
// has more than one channel, and (source "EvalOptions") if options.Check() fails.
DepthMetrics ComputeDepthMetrics(const ImageF& pred, const ImageF& gt,
                                 const EvalOptions& options = {}, const ImageU8& mask = {});

}  // namespace urbanmvs::eval
