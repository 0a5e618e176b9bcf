// The small synthetic street the sensors tests share (generated once per process): 320 x 96, with
// LiDAR scans, right frames and SLAM-like keypoints with exact ground truth.
#pragma once

#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sensors::testing {

// 320 x 96, 8 frames 1 m apart, grey images; the textureless road stretch is z in [10, 16) m.
sim::SyntheticStreetOptions SensorStreetOptions();
const sim::SyntheticStreet& SensorStreet();

// Depth error of a prediction on the pixels of one label that have ground truth.
struct RegionError {
  double mean_abs_rel =
      0;  // mean over the region's pixels of min(|pred - gt| / gt, 1) (no prediction = 1)
  int pixels = 0;
};
RegionError ErrorOnLabel(const ImageF& pred, const ImageF& gt, const ImageU8& labels,
                         sim::Label label);

}  // namespace urbanmvs::sensors::testing
