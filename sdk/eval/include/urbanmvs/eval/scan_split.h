// A disjoint seed/evaluation split of a LiDAR scan, so that a run seeded with LiDAR is never scored
// on its own seeds. The split is made per pixel, not per point: all points that land in one pixel
// (the nearest pixel centre, as in ProjectLidarDepth) go to the same side. A per-point split would
// let a seed point and an evaluation point share a pixel, and the method would be scored there on
// the depth it was given. It is reproducible: the same scan, camera, fraction and seed give the
// same split on every platform (our own Fisher-Yates shuffle over std::mt19937_64, whose output the
// C++ standard fixes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::eval {

struct ScanSplit {
  // Every point of a seed pixel.
  LidarScan seed_points;
  // Every other point: those of evaluation pixels, and those that land in no pixel (behind the
  // camera, outside the image, non-finite), which neither side can use. seed_points + eval_points =
  // the scan.
  LidarScan eval_points;
  // camera.width x camera.height, the Frame::mask convention: 0 on seed pixels (ignore them when
  // scoring), 255 elsewhere. Pass it to ComputeDepthMetrics with ground truth from the full scan.
  ImageU8 eval_mask;
  size_t num_pixels = 0;       // pixels hit by at least one point (z > 0, any depth)
  size_t num_seed_pixels = 0;  // round(seed_fraction * num_pixels) of them
};

// Splits `scan` as seen by `camera`: exactly round(seed_fraction * num_pixels) of the hit pixels,
// drawn at random with `seed`, become seed pixels. seed_fraction in [0, 1]. Throws InputError if
// seed_fraction is out of range, or the camera or the pose is invalid.
//
// Scoring a seeded run: GroundTruthFromLidar(full scan) with eval_mask as the metrics mask. The
// occlusion filter then still sees the seed points (a ground truth built from eval_points alone
// would keep background points that only a seed point shows to be occluded); seed pixels are
// excluded either way.
ScanSplit SplitScan(const LidarScan& scan, const Pose& T_camera_lidar, const PinholeCamera& camera,
                    double seed_fraction, uint64_t seed);

}  // namespace urbanmvs::eval
