// Shared by the calib tests: random extrinsic perturbations and per-axis error reports.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "urbanmvs/core/pose.h"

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

}  // namespace urbanmvs::calib::testing
