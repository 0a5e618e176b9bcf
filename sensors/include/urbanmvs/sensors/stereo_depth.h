// Depth from a rectified stereo pair: OpenCV's semi-global matching (cv::StereoSGBM) on the left
// and on the mirrored right image, and a left-right consistency check between the two disparity
// maps. The check keeps a left pixel when the right image's disparity at its match agrees within
// max_lr_difference; its confidence falls linearly from 1 (perfect agreement) to 0.5 at
// max_lr_difference.
#pragma once

#include <cstddef>
#include <string>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/image.h"

namespace urbanmvs::sensors {

struct StereoOptions {
  // Nearest depth searched, metres, > 0: sets the disparity range fx * baseline / min_depth
  // (rounded up to a multiple of 16, at most the image width minus 16).
  double min_depth = 2.0;
  double max_depth = 80.0;    // farther depths are dropped, metres, > min_depth
  int block_size = 5;         // SGBM matching block, pixels, odd, in [1, 11]
  int uniqueness_ratio = 10;  // percent margin of the best cost over the second best, in [0, 100]
  int speckle_window = 100;   // connected regions of fewer pixels are removed (0 = off), >= 0
  int speckle_range = 2;      // disparity variation within a region, pixels, >= 1
  double max_lr_difference = 1.0;  // pixels, > 0
  bool full_dp = false;            // SGBM's full 8-direction pass (more memory, slightly better)

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(StereoOptions& o, V& v) {
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("block_size", o.block_size);
  v("uniqueness_ratio", o.uniqueness_ratio);
  v("speckle_window", o.speckle_window);
  v("speckle_range", o.speckle_range);
  v("max_lr_difference", o.max_lr_difference);
  v("full_dp", o.full_dp);
}

struct StereoDepth {
  ImageF depth;         // z-depth of the left image, metres; 0 = none
  ImageF confidence;    // in [0.5, 1] where depth > 0, else 0
  ImageF disparity;     // left disparity, pixels; 0 where SGBM found none
  double baseline = 0;  // metres
  int num_disparities = 0;
  size_t num_lr_rejected = 0;  // pixels with a left disparity that failed the left-right check
};

// Depth of `left` from the pair. The frames must form a rectified rig: the same intrinsics and
// image size, the same orientation, and the right camera displaced along the left camera's +x axis
// (its translation off the x axis below 1% of the baseline). Throws InputError naming the right
// frame otherwise, or when an image is missing; std::invalid_argument for bad options.
StereoDepth ComputeStereoDepth(const Frame& left, const Frame& right,
                               const StereoOptions& options = {});

}  // namespace urbanmvs::sensors
