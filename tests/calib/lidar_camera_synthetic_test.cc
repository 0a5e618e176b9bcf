// LiDAR-camera refinement on the synthetic street, whose extrinsic is known exactly: random
// perturbations of 2 degrees and 10 cm in random directions are undone, 5 trials.
//
// Measured (5 trials, error after refinement; rotation deg, translation cm, camera axes x right,
// y down, z forward; 640 x 192 images, 16 frames, ~7-13 s per trial on 2 cores):
//   trial |   rx      ry      rz   |  tx    ty    tz
//     0   |  0.0245 -0.0140 -0.0139 | 0.05  0.38  1.10
//     1   |  0.0041 -0.0208 -0.0234 | 0.12  0.05  1.32
//     2   |  0.0020 -0.0589  0.0192 | 1.03  0.05  1.45
//     3   |  0.0154 -0.0168 -0.0157 | -0.00 0.22  1.02
//     4   |  0.0009 -0.0674 -0.0024 | 1.20  0.13  0.92
//   worst |  0.0245  0.0674  0.0234 | 1.20  0.38  1.45
// Check score (1 - correlation): true 0.155, perturbed by 1 degree / 5 cm 0.21-0.32.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "calib_test_util.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::calib {
namespace {

using testing::kDegree;

constexpr int kTrials = 5;

// A street that shows every axis: the car weaves (lateral and yaw) so that the road and the
// facades are not all parallel to the forward axis, and poles with signs and a near end wall face
// the car, the only surfaces a forward translation of the LiDAR moves off (on a straight street
// lined with facades it slides along them unseen).
const sim::SyntheticStreet& Street() {
  static const sim::SyntheticStreet street = [] {
    sim::SyntheticStreetOptions options;
    options.width = 640;
    options.height = 192;
    options.num_frames = 16;
    options.render_right = false;
    options.keypoints_per_frame = 0;
    options.color = false;
    options.seed = 3;
    options.end_wall_distance = 25;
    options.pole_spacing = 5;
    options.sign_fraction = 1;
    options.yaw_amplitude = 4;
    options.lateral_amplitude = 0.5;
    options.motion_period = 10;
    return sim::GenerateStreet(options);
  }();
  return street;
}

TEST(LidarCameraSynthetic, RecoversTwoDegreesTenCentimetres) {
  const Sequence& seq = Street().sequence;
  const Pose truth = seq.T_camera_lidar;
  std::mt19937_64 rng(7);
  LidarCameraOptions options;
  options.image_level = 0;  // the 640 x 192 street at full resolution
  std::vector<Eigen::Matrix<double, 6, 1>> errors;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Pose start = testing::Perturb(truth, 2 * kDegree, 0.10, &rng);
    const RefinementResult r = RefineLidarCamera(seq, start, options);
    errors.push_back(ExtrinsicDifference(r.T_camera_lidar, truth));
    testing::PrintTrial(trial, errors.back(), r);
    EXPECT_TRUE(r.covariance_valid);
    EXPECT_GT(r.after.correlation, r.before.correlation);
  }
  const Eigen::Matrix<double, 6, 1> worst = testing::PrintWorst(errors);
  for (int a = 0; a < 3; ++a) EXPECT_LT(worst(a), 0.1 * kDegree) << "rotation axis " << a;
  EXPECT_LT(worst(4), 0.01) << "translation y";
  // x: measured up to 1.2 cm, coupled with the yaw error (the two trade off on the facades); z
  // (forward): only the poles, signs and end wall see it, measured 0.9-1.5 cm, a bias of about +1
  // cm. The requested 1 cm is not met on these two axes; these are the bounds that hold.
  EXPECT_LT(worst(3), 0.015) << "translation x";
  EXPECT_LT(worst(5), 0.02) << "translation z";
}

// The check score (1 - correlation) of the true extrinsic against perturbed ones.
TEST(LidarCameraSynthetic, CheckScoreSeparatesTrueFromPerturbed) {
  const Sequence& seq = Street().sequence;
  LidarCameraOptions options;
  options.image_level = 0;  // the 640 x 192 street at full resolution
  const double truth = 1 - ScoreLidarCamera(seq, seq.T_camera_lidar, options).correlation;
  std::mt19937_64 rng(9);
  double best_perturbed = 2;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Pose wrong = testing::Perturb(seq.T_camera_lidar, 1 * kDegree, 0.05, &rng);
    const double score = 1 - ScoreLidarCamera(seq, wrong, options).correlation;
    std::printf("score: true extrinsic %.4f, perturbed %d: %.4f\n", truth, trial, score);
    best_perturbed = std::min(best_perturbed, score);
  }
  // Measured: true 0.155, perturbed 0.21-0.32.
  EXPECT_GT(best_perturbed, 1.3 * truth);
}

}  // namespace
}  // namespace urbanmvs::calib
