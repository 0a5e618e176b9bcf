// LiDAR-camera refinement on the synthetic street, whose extrinsic is known exactly: random
// perturbations of 2 degrees and 10 cm in random directions are undone, 5 trials.
//
// Measured with the default options (5 trials, error after refinement; rotation deg, translation
// cm, camera axes x right, y down, z forward; 640 x 192 stereo images, 16 frames, ~15-20 s per
// trial on 2 cores, 2026-12-22, every axis reported observable):
//   trial |   rx      ry      rz   |  tx    ty    tz
//     0   | -0.0027 -0.0221 -0.0109 | 0.21 -0.03  0.23
//     1   | -0.0029 -0.0229 -0.0116 | 0.22 -0.03  0.23
//     2   | -0.0030 -0.0223 -0.0113 | 0.21 -0.03  0.27
//     3   | -0.0033 -0.0236 -0.0114 | 0.22 -0.04  0.33
//     4   | -0.0030 -0.0233 -0.0114 | 0.22 -0.03  0.32
//   worst |  0.0033  0.0236  0.0116 | 0.22  0.04  0.33
// Every start lands on the same estimate (within 0.001 degree and 0.1 cm). Before the stereo
// partners, the denser points, all 16 scans and the repeated finest passes the worst was 0.067
// degree and 1.20 / 0.38 / 1.45 cm. The forward axis is the weakest: its cost rises 0.6 % over
// 5 cm with the other axes free (LidarCameraOptions::min_cost_rise is 0.4 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <vector>

#include "calib_test_util.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/core/error.h"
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
    // The stereo partners pin down the forward axis (see LidarCameraOptions::stereo).
    options.render_right = true;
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
  const std::vector<Eigen::Matrix<double, 6, 1>> errors = testing::RefineFromPerturbedStarts(
      seq, truth, 2 * kDegree, 0.10, kTrials, options, &rng, [](const RefinementResult& r) {
        EXPECT_TRUE(r.covariance_valid);
        EXPECT_GT(r.after.correlation, r.before.correlation);
        // The street is built to show every axis (see Street()).
        EXPECT_EQ(testing::ObservableAxes(r), "xyzxyz");
      });
  const Eigen::Matrix<double, 6, 1> worst = testing::PrintWorst(errors);
  // The bounds on every axis: 0.1 degree and 1 cm.
  for (int a = 0; a < 3; ++a) EXPECT_LT(worst(a), 0.1 * kDegree) << "rotation axis " << a;
  for (int a = 3; a < 6; ++a) EXPECT_LT(worst(a), 0.01) << "translation axis " << a - 3;
  // The trials converge to one estimate: their spread is far below the error bounds (measured
  // 0.001 degree, 0.06 cm), so the result does not depend on where the refinement started.
  Eigen::Matrix<double, 6, 1> low = errors[0], high = errors[0];
  for (const auto& e : errors) {
    low = low.cwiseMin(e);
    high = high.cwiseMax(e);
  }
  const Eigen::Matrix<double, 6, 1> spread = high - low;
  for (int a = 0; a < 3; ++a) EXPECT_LT(spread(a), 0.01 * kDegree) << "rotation axis " << a;
  for (int a = 3; a < 6; ++a) EXPECT_LT(spread(a), 0.002) << "translation axis " << a - 3;
}

// The stereo partners alone (no other frame, so no pose between frames enters): what the
// refinement sees of a rig whose cameras are calibrated against each other. Measured: at most
// 0.005 degree and 0.1 / 0.01 / 0.3 cm (x / y / z), ~3.5 s per trial.
TEST(LidarCameraSynthetic, StereoPartnersAloneRecoverTheExtrinsic) {
  const Sequence& seq = Street().sequence;
  const Pose truth = seq.T_camera_lidar;
  std::mt19937_64 rng(17);
  LidarCameraOptions options;
  options.image_level = 0;
  options.neighbor_frames = 0;
  const std::vector<Eigen::Matrix<double, 6, 1>> errors =
      testing::RefineFromPerturbedStarts(seq, truth, 2 * kDegree, 0.10, kTrials, options, &rng);
  const Eigen::Matrix<double, 6, 1> worst = testing::PrintWorst(errors);
  for (int a = 0; a < 3; ++a) EXPECT_LT(worst(a), 0.1 * kDegree) << "rotation axis " << a;
  for (int a = 3; a < 6; ++a) EXPECT_LT(worst(a), 0.01) << "translation axis " << a - 3;
}

// Poses degraded as GPS/IMU degrades them (KITTI's OXTS: 2 cm per axis, 0.03 degree of roll and
// pitch, 0.1 degree of heading, independent per frame): with ForGnssPoses the scans are compared
// with their stereo partners alone, which no pose enters, and the extrinsic is recovered as from
// exact poses. The neighbouring frames with those poses are measured too, for comparison
// (docs/BENCHMARKS.md), without a bound.
TEST(LidarCameraSynthetic, GnssPoseNoisePrefersTheStereoPartners) {
  std::mt19937_64 noise(23);
  const Sequence seq =
      testing::WithGnssPoseNoise(Street().sequence, 0.02, 0.03 * kDegree, 0.1 * kDegree, &noise);
  const Pose truth = seq.T_camera_lidar;
  LidarCameraOptions defaults;
  defaults.image_level = 0;
  const LidarCameraOptions options = ForGnssPoses(defaults, seq);
  EXPECT_EQ(options.neighbor_frames, 0);
  std::mt19937_64 rng(29);
  const std::vector<Eigen::Matrix<double, 6, 1>> errors = testing::RefineFromPerturbedStarts(
      seq, truth, 2 * kDegree, 0.10, 3, options, &rng,
      [](const RefinementResult& r) { EXPECT_EQ(testing::ObservableAxes(r), "xyzxyz"); });
  const Eigen::Matrix<double, 6, 1> worst = testing::PrintWorst(errors);
  for (int a = 0; a < 3; ++a) EXPECT_LT(worst(a), 0.1 * kDegree) << "rotation axis " << a;
  for (int a = 3; a < 6; ++a) EXPECT_LT(worst(a), 0.01) << "translation axis " << a - 3;
  std::printf("the same poses, neighbouring frames and stereo partners (defaults):\n");
  std::mt19937_64 rng2(29);
  testing::PrintWorst(
      testing::RefineFromPerturbedStarts(seq, truth, 2 * kDegree, 0.10, 3, defaults, &rng2));
}

// Stereo partners only (neighbor_frames 0) in a sequence without them: an error naming the
// sequence and what it lacks, not an empty problem.
TEST(LidarCameraSynthetic, StereoOnlyWithoutRightFramesIsAnInputError) {
  Sequence seq = Street().sequence;
  seq.right_frames.clear();
  LidarCameraOptions options;
  options.image_level = 0;
  options.neighbor_frames = 0;
  try {
    ScoreLidarCamera(seq, seq.T_camera_lidar, options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "synthetic");
    EXPECT_NE(e.problem().find("no right frames"), std::string::npos) << e.what();
  }
}

// The check score (1 - correlation) of the true extrinsic against perturbed ones.
TEST(LidarCameraSynthetic, CheckScoreSeparatesTrueFromPerturbed) {
  const Sequence& seq = Street().sequence;
  LidarCameraOptions options;
  options.image_level = 0;  // the 640 x 192 street at full resolution
  const double truth = 1 - ScoreLidarCamera(seq, seq.T_camera_lidar, options).correlation;
  std::mt19937_64 rng(9);
  double best_perturbed = 2;
  for (int trial = 0; trial < 5; ++trial) {
    const Pose wrong = testing::Perturb(seq.T_camera_lidar, 1 * kDegree, 0.05, &rng);
    const double score = 1 - ScoreLidarCamera(seq, wrong, options).correlation;
    std::printf("score: true extrinsic %.4f, perturbed %d: %.4f\n", truth, trial, score);
    best_perturbed = std::min(best_perturbed, score);
  }
  // Measured: true 0.136, perturbed 0.196-0.292.
  EXPECT_GT(best_perturbed, 1.3 * truth);
}

// The per-axis profile: at the true extrinsic every observable axis has its optimum at the truth;
// a degree about x (pitch) or 10 cm along y (down) puts that axis's optimum back towards the truth.
TEST(LidarCameraSynthetic, ProfilePointsBackToTheTruth) {
  const Sequence& seq = Street().sequence;
  LidarCameraOptions options;
  options.image_level = 0;
  const double h_rot = 0.25 * kDegree, h_trans = 0.025;
  const ExtrinsicProfile truth =
      ProfileLidarCamera(seq, seq.T_camera_lidar, h_rot, h_trans, options);
  for (int a = 0; a < 6; ++a) {
    const AxisProfile& axis = truth.axes[a];
    std::printf("axis %d: optimum %+.4f (%s), change %.1f %%\n", a,
                axis.optimum / (a < 3 ? kDegree : 0.01), a < 3 ? "deg" : "cm",
                100 * axis.relative_change);
    if (!axis.Observable()) continue;
    EXPECT_FALSE(axis.beyond) << "axis " << a;
    EXPECT_LT(std::abs(axis.optimum), a < 3 ? 0.1 * kDegree : 0.01) << "axis " << a;
  }
  EXPECT_TRUE(truth.axes[0].Observable());
  EXPECT_TRUE(truth.axes[4].Observable());

  Pose pitched = seq.T_camera_lidar;
  pitched.linear() = Eigen::AngleAxisd(kDegree, Eigen::Vector3d::UnitX()) * pitched.linear();
  const AxisProfile pitch = ProfileLidarCamera(seq, pitched, h_rot, h_trans, options).axes[0];
  EXPECT_TRUE(pitch.Observable());
  EXPECT_LE(pitch.optimum, -0.5 * kDegree);

  Pose lowered = seq.T_camera_lidar;
  lowered.translation().y() += 0.10;
  const AxisProfile down = ProfileLidarCamera(seq, lowered, h_rot, h_trans, options).axes[4];
  EXPECT_TRUE(down.Observable());
  EXPECT_LE(down.optimum, -0.05);
}

}  // namespace
}  // namespace urbanmvs::calib
