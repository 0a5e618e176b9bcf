// LiDAR-camera refinement on the three real KITTI sets (each skipped without its data): odometry
// 04 (odometry poses, stereo partners), the drive-0009 sample (frames 0-4, OXTS poses, stereo
// partners) and drive 0013 (frames 0-59, OXTS poses, no right camera). From KITTI's extrinsic and
// from 1 degree / 5 cm perturbations of it, the refinement must keep every axis it reports as not
// observable at its starting value, and bring the observable ones near KITTI's value; where the
// images pin an axis down away from KITTI's value, the bound says by how much (measured, see
// docs/BENCHMARKS.md, "refine-lidar with observability"). The check score separates KITTI's
// extrinsic from perturbed ones on odometry 04.
//
// Odometry 04's x, which the refinement now holds (not observable): with every axis free, every
// start landed 7-8 cm from KITTI's x (sigma 0.5 cm), and so did every variant measured from
// KITTI's Tr (x in cm): the stereo partners alone, where no pose between frames enters, -5.8; the
// motion alone -5.4; full resolution -7.1; finest blur 0 or 1 pixel -7.2 / -7.8; stricter
// occlusion tests -7.5 to -7.7; 1 or 3 neighbour frames -6.5 / -8.5; depths below 20 m -6.1,
// above 8 m -6.6; quarters of the drive -13.5, -6.1, -5.3, -5.3; the Velodyne's known 0.2 degree
// elevation error corrected -5.9. x follows the scale of the poses (+0.6 cm per +0.1 %), but the
// scans' own motion (ICP between consecutive scans) matches the poses' to 0.1 +- 0.2 %. Its cost
// rises 0.26 % over 5 cm: too flat for any of these to say where it is.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "calib_test_util.h"
#include "test_data.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/io/dataset.h"

namespace urbanmvs::calib {
namespace {

using testing::kDegree;

// One real set and what the refinement may do on it.
struct RealSet {
  const char* name;
  const char* path;  // under the data root
  int first_frame, last_frame;
  bool right;  // has a right camera (image_03 / image_3)
  bool gnss;   // poses from GPS/IMU (OXTS): ForGnssPoses applies
  int trials;  // perturbed starts (~1-2.5 min each on two busy cores)
  // Axes (rx ry rz tx ty tz) that must be reported observable: the test cannot pass by holding
  // everything.
  const char* observed;
  // Largest |value - KITTI's| per observable axis (rotation deg, translation cm): the 0.2
  // deg / 3 cm from KITTI's extrinsic and 0.3 deg / 3 cm from the perturbed starts, unless the
  // images pin that axis elsewhere (then the measured value with a margin, and why, in Sets()).
  double from_kitti[6];
  double from_perturbed[6];
};

// Measured 2026-12-22 (docs/BENCHMARKS.md, "refine-lidar with observability"; error against KITTI's
// extrinsic, observable axes):
//  - odometry 04: rx ry rz y observable, x and z not (their cost rises 0.26 % and 0.06 % over
//    5 cm); from KITTI's 0.08 / -0.14 / -0.15 deg, -0.42 cm; from the starts at most 0.08 / 0.10 /
//    0.15 deg, 0.44 cm. Within the bounds.
//  - drive 0009 (stereo partners alone, which no pose enters): rx ry rz y observable; the yaw
//    (ry) sits at -0.95 .. -1.04 deg from KITTI's from every start, its cost rising 16 % over
//    0.5 deg: the images pin it there, as `calib check` found (issue 19), and the neighbouring
//    frames with the OXTS poses put it at -0.73 deg too; bounded at 1.2 deg, not tuned away. The
//    other axes: within 0.22 deg and 1.9 cm.
//  - drive 0013 (no right camera, neighbouring frames with OXTS poses): rx and rz observable, ry
//    and y at the edge (held in some runs); rx at -0.26 deg from KITTI's extrinsic and -0.20 ..
//    -0.48 deg from the starts (those that hold y or ry at a perturbed value move rx most), its
//    cost rising 2-8 %: bounded at 0.35 / 0.6 deg. rz within 0.21 deg.
const std::vector<RealSet>& Sets() {
  static const std::vector<RealSet> sets = {
      {"odometry 04",
       "kitti_odometry_04",
       0,
       50,
       true,
       false,
       3,
       "xyz-y-",
       {0.2, 0.2, 0.2, 3, 3, 3},
       {0.3, 0.3, 0.3, 3, 3, 3}},
      {"drive 0009",
       "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26/2011_09_26_drive_0009_sync",
       0,
       4,
       true,
       true,
       3,
       "xyz-y-",
       {0.2, 1.2, 0.2, 3, 3, 3},
       {0.3, 1.2, 0.3, 3, 3, 3}},
      {"drive 0013",
       "kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync",
       0,
       59,
       false,
       true,
       2,
       "x-z---",
       {0.35, 0.2, 0.2, 3, 3, 3},
       {0.6, 0.3, 0.3, 3, 3, 3}},
  };
  return sets;
}

const Sequence& Load(const RealSet& set) {
  static std::map<std::string, Sequence> loaded;
  auto it = loaded.find(set.name);
  if (it == loaded.end()) {
    io::DatasetOptions options;
    options.first_frame = set.first_frame;
    options.last_frame = set.last_frame;
    options.grey = true;
    options.load_scans = true;
    options.load_right = set.right;  // the stereo partners (LidarCameraOptions::stereo)
    it = loaded.emplace(set.name, io::ReadDataset(::urbanmvs::testing::DataPath(set.path), options))
             .first;
  }
  return it->second;
}

// The defaults, as `urbanmvs calib refine-lidar` applies them to the set.
LidarCameraOptions OptionsFor(const RealSet& set, const Sequence& seq) {
  const LidarCameraOptions options;
  return set.gnss ? ForGnssPoses(options, seq) : options;
}

// Every axis reported as not observable kept its starting value; every observable one lies within
// `bound` (deg, cm) of KITTI's.
void ExpectObservableWithin(const RealSet& set, const RefinementResult& r, const Pose& kitti,
                            const double* bound) {
  for (int a = 0; a < 6; ++a) {
    if (set.observed[a] != '-') EXPECT_TRUE(r.observable[a]) << set.name << ": axis " << a;
  }
  const Eigen::Matrix<double, 6, 1> error = ExtrinsicDifference(r.T_camera_lidar, kitti);
  const Eigen::Matrix<double, 6, 1> moved =
      ExtrinsicDifference(r.T_camera_lidar, r.initial_T_camera_lidar);
  for (int a = 0; a < 6; ++a) {
    const double unit = a < 3 ? kDegree : 0.01;
    if (r.observable[a]) {
      EXPECT_LT(std::abs(error(a)), bound[a] * unit) << set.name << ": axis " << a;
    } else {
      EXPECT_LT(std::abs(moved(a)), 1e-9) << set.name << ": axis " << a << " moved";
    }
  }
}

class RealSets : public ::testing::TestWithParam<int> {};

TEST_P(RealSets, FromKittisExtrinsicObservableAxesStay) {
  const RealSet& set = Sets()[GetParam()];
  URBANMVS_REQUIRE_DATA(dir, set.path);
  const Sequence& seq = Load(set);
  const LidarCameraOptions options = OptionsFor(set, seq);
  const RefinementResult r = RefineLidarCamera(seq, seq.T_camera_lidar, options);
  std::printf("%s, frames %d-%d, from KITTI's extrinsic:\n", set.name, set.first_frame,
              set.last_frame);
  testing::PrintTrial(0, ExtrinsicDifference(r.T_camera_lidar, seq.T_camera_lidar), r);
  ExpectObservableWithin(set, r, seq.T_camera_lidar, set.from_kitti);
}

TEST_P(RealSets, FromPerturbedStartsObservableAxesReturn) {
  const RealSet& set = Sets()[GetParam()];
  URBANMVS_REQUIRE_DATA(dir, set.path);
  const Sequence& seq = Load(set);
  const LidarCameraOptions options = OptionsFor(set, seq);
  std::mt19937_64 rng(11);
  std::printf("%s, frames %d-%d, from 1 deg / 5 cm perturbations (error against KITTI's):\n",
              set.name, set.first_frame, set.last_frame);
  testing::RefineFromPerturbedStarts(seq, seq.T_camera_lidar, 1 * kDegree, 0.05, set.trials,
                                     options, &rng, [&](const RefinementResult& r) {
                                       ExpectObservableWithin(set, r, seq.T_camera_lidar,
                                                              set.from_perturbed);
                                     });
}

std::string SetName(const ::testing::TestParamInfo<int>& info) {
  static const char* const names[] = {"Odometry04", "Drive0009", "Drive0013"};
  return names[info.param];
}

INSTANTIATE_TEST_SUITE_P(Kitti, RealSets, ::testing::Values(0, 1, 2), SetName);

const Sequence& Drive() { return Load(Sets()[0]); }

LidarCameraOptions Options() {
  LidarCameraOptions options;
  options.image_level = 1;  // 613 x 185: the test stays within a few minutes on two cores
  return options;
}

// 1 - correlation of KITTI's extrinsic against five perturbed ones: the perturbed ones must all
// score clearly worse.
TEST(LidarCameraKitti, CheckScoreSeparatesTrueFromPerturbed) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence& seq = Drive();
  const LidarCameraOptions options = Options();
  const double truth = 1 - ScoreLidarCamera(seq, seq.T_camera_lidar, options).correlation;
  std::mt19937_64 rng(13);
  double best_perturbed = 2;
  for (int trial = 0; trial < 5; ++trial) {
    const Pose wrong = testing::Perturb(seq.T_camera_lidar, 1 * kDegree, 0.05, &rng);
    const double score = 1 - ScoreLidarCamera(seq, wrong, options).correlation;
    std::printf("score: KITTI's extrinsic %.4f, perturbed %d: %.4f\n", truth, trial, score);
    best_perturbed = std::min(best_perturbed, score);
  }
  // Measured: KITTI's 0.124, perturbed 0.136-0.279 (the refined extrinsic scores 0.112-0.115).
  // Every perturbed one scores worse, but the margin of the weakest (a perturbation mostly along
  // the weak axes) is only 0.012.
  EXPECT_GT(best_perturbed, truth + 0.01);
}

}  // namespace
}  // namespace urbanmvs::calib
