// Moving-object pixels from the LiDAR alone, against the synthetic street's exact labels: a car
// that drives ahead at the camera's speed is found, the static street is not.
#include "urbanmvs/eval/moving_objects.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::eval {
namespace {

TEST(MovingObjects, TheCarIsFoundAndTheStreetIsNot) {
  sim::SyntheticStreetOptions o;
  o.width = 320;
  o.height = 96;
  o.num_frames = 8;
  o.supersampling = 1;
  o.render_right = false;
  o.car_distance = 9.0;
  const sim::SyntheticStreet street = sim::GenerateStreet(o);
  const Sequence& seq = street.sequence;
  size_t car = 0, car_found = 0, still = 0, still_flagged = 0;
  for (int i = 3; i <= 4; ++i) {  // both neighbours (i - 3, i + 3) exist
    const Frame& f = seq.frames[i];
    LidarDepthOptions gt_options;
    gt_options.occlusion_window = ScaledOcclusionWindow(f.camera.fx);
    const ImageF gt = GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar, f.camera, gt_options);
    const ImageU8 moving = MovingObjectMask(seq, i, gt);
    ASSERT_TRUE(moving.SameShape(gt));
    for (int y = 0; y < gt.height(); ++y) {
      for (int x = 0; x < gt.width(); ++x) {
        if (!(gt(x, y) > 0.f)) {
          EXPECT_EQ(moving(x, y), 0);
          continue;
        }
        if (street.labels[i](x, y) == static_cast<uint8_t>(sim::Label::kCar)) {
          ++car;
          car_found += moving(x, y);
        } else {
          ++still;
          still_flagged += moving(x, y);
        }
      }
    }
  }
  ASSERT_GT(car, 50u);
  std::printf("car: %zu of %zu ground-truth pixels found; static: %zu of %zu flagged\n", car_found,
              car, still_flagged, still);
  EXPECT_GT(car_found, 0.6 * car);
  EXPECT_LT(still_flagged, 0.02 * still);
}

TEST(MovingObjects, BadOptionsAndNoScansAreErrors) {
  Sequence seq;
  seq.frames.resize(1);
  EXPECT_THROW(MovingObjectMask(seq, 0, ImageF(4, 4, 1, 0.f)), InputError);
  MovingObjectOptions o;
  o.window = 4;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  o = MovingObjectOptions();
  o.through_relative = o.agree_relative;
  EXPECT_FALSE(o.Check(&error));
}

}  // namespace
}  // namespace urbanmvs::eval
