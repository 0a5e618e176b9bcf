// Rigid transforms. Naming follows the frames: T_a_b maps a point from frame b into frame a
// (X_a = T_a_b * X_b). A camera's pose is T_world_camera (camera-to-world), KITTI's convention.
#pragma once

#include <string>

#include <Eigen/Geometry>

namespace urbanmvs {

using Pose = Eigen::Isometry3d;

// Pose from a row-major 3x4 matrix [R | t] (KITTI poses.txt, calib Tr). Does not validate.
Pose PoseFromRowMajor3x4(const double* values);
// True if all entries are finite and R is a rotation (orthonormal, det +1) within `tolerance`.
bool IsValidPose(const Pose& pose, double tolerance = 1e-5);
// Nearest rotation (SVD), for matrices read from text files with few digits.
Pose Orthonormalized(const Pose& pose);
// Rotation angle of a pose in radians.
double RotationAngle(const Pose& pose);

}  // namespace urbanmvs
