// Shared by the calib tests: random extrinsic perturbations and per-axis error tables.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::calib::testing {

inline constexpr double kDegree = 3.14159265358979323846 / 180;

// `pose` moved by a rotation of exactly `angle` radians about a random axis (camera side) and a
// translation of exactly `distance` metres in a random direction.
inline Pose Perturb(const Pose& pose, double angle, double distance, std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis =
      Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng)).normalized();
  const Eigen::Vector3d direction =
      Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng)).normalized();
  Pose out = pose;
  out.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * pose.linear();
  out.translation() = pose.translation() + distance * direction;
  return out;
}

// "xyzxyz" with '-' for the axes the refinement reports as not observable (rotations, then
// translations).
inline std::string ObservableAxes(const RefinementResult& r) {
  std::string s = "xyzxyz";
  for (int a = 0; a < 6; ++a) {
    if (!r.observable[a]) s[a] = '-';
  }
  return s;
}

// One row of the per-axis table: the error after refinement (rotation x, y, z in degrees,
// translation x, y, z in centimetres, camera axes), its sigma, the axes observed, the joint rise
// of the cost per axis (%), the scores and the effort.
inline void PrintTrial(int trial, const Eigen::Matrix<double, 6, 1>& e, const RefinementResult& r) {
  if (trial == 0) {
    std::printf(
        "%5s | %7s %7s %7s deg | %6s %6s %6s cm | %6s %6s %6s deg | %5s %5s %5s cm | %6s | "
        "%29s | %5s %5s | %5s %4s %4s %5s\n",
        "trial", "rx", "ry", "rz", "tx", "ty", "tz", "sd_rx", "sd_ry", "sd_rz", "sd_tx", "sd_ty",
        "sd_tz", "obs", "joint rise % (rx..tz)", "corr0", "corr1", "pts", "out", "it", "s");
  }
  std::printf(
      "%5d | %7.4f %7.4f %7.4f     | %6.2f %6.2f %6.2f    | %6.4f %6.4f %6.4f     | %5.2f "
      "%5.2f %5.2f    | %6s | %4.1f %4.1f %4.1f %4.1f %4.1f %4.1f | %5.3f %5.3f | %5d %4d %4d "
      "%5.1f\n",
      trial, e(0) / kDegree, e(1) / kDegree, e(2) / kDegree, e(3) * 100, e(4) * 100, e(5) * 100,
      r.sigma(0) / kDegree, r.sigma(1) / kDegree, r.sigma(2) / kDegree, r.sigma(3) * 100,
      r.sigma(4) * 100, r.sigma(5) * 100, ObservableAxes(r).c_str(), 100 * r.joint_rise(0),
      100 * r.joint_rise(1), 100 * r.joint_rise(2), 100 * r.joint_rise(3), 100 * r.joint_rise(4),
      100 * r.joint_rise(5), r.before.correlation, r.after.correlation, r.num_points,
      r.num_outliers, r.iterations, r.seconds);
  std::fflush(stdout);
}

// The poses of `seq` degraded as a GPS/IMU (KITTI's OXTS RT3003) degrades them: every frame's
// camera moved by independent errors of `position` metres per axis and of `roll_pitch` (about the
// camera's x and z axes) and `heading` (about y) radians, standard deviations; the stereo partner
// moves with its frame (the rig stays rigid, as on the car).
inline Sequence WithGnssPoseNoise(Sequence seq, double position, double roll_pitch, double heading,
                                  std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  for (size_t i = 0; i < seq.frames.size(); ++i) {
    Pose error = Pose::Identity();
    const Eigen::Vector3d r(roll_pitch * normal(*rng), heading * normal(*rng),
                            roll_pitch * normal(*rng));
    error.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    error.translation() = position * Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng));
    const Pose before = seq.frames[i].T_world_camera;
    seq.frames[i].T_world_camera = before * error;
    if (seq.HasRight()) {
      const Pose left_right = before.inverse() * seq.right_frames[i].T_world_camera;
      seq.right_frames[i].T_world_camera = seq.frames[i].T_world_camera * left_right;
    }
  }
  return seq;
}

// Prints and returns the largest |error| per axis over the trials.
inline Eigen::Matrix<double, 6, 1> PrintWorst(const std::vector<Eigen::Matrix<double, 6, 1>>& e) {
  Eigen::Matrix<double, 6, 1> worst = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& x : e) worst = worst.cwiseMax(x.cwiseAbs());
  std::printf("worst | %7.4f %7.4f %7.4f deg | %6.2f %6.2f %6.2f cm\n", worst(0) / kDegree,
              worst(1) / kDegree, worst(2) / kDegree, worst(3) * 100, worst(4) * 100,
              worst(5) * 100);
  return worst;
}

// `trials` refinements of `seq` with `options`, each from `truth` perturbed by `angle` radians and
// `distance` metres (random directions drawn from `rng`): the error of each result against
// `truth`, each printed as a row of the per-axis table. `check`, if set, sees every result.
inline std::vector<Eigen::Matrix<double, 6, 1>> RefineFromPerturbedStarts(
    const Sequence& seq, const Pose& truth, double angle, double distance, int trials,
    const LidarCameraOptions& options, std::mt19937_64* rng,
    const std::function<void(const RefinementResult&)>& check = nullptr) {
  std::vector<Eigen::Matrix<double, 6, 1>> errors;
  for (int trial = 0; trial < trials; ++trial) {
    const Pose start = Perturb(truth, angle, distance, rng);
    const RefinementResult r = RefineLidarCamera(seq, start, options);
    errors.push_back(ExtrinsicDifference(r.T_camera_lidar, truth));
    PrintTrial(trial, errors.back(), r);
    if (check) check(r);
  }
  return errors;
}

}  // namespace urbanmvs::calib::testing
