#include "urbanmvs/core/pose.h"

#include <cmath>

#include <Eigen/SVD>

namespace urbanmvs {

Pose PoseFromRowMajor3x4(const double* v) {
  Pose pose = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = v[r * 4 + c];
  }
  return pose;
}

bool IsValidPose(const Pose& pose, double tolerance) {
  if (!pose.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = pose.linear();
  if (!(r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), tolerance) &&
      ((r * r.transpose()) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > tolerance) {
    return false;
  }
  return std::abs(r.determinant() - 1.0) < 10 * tolerance;
}

Pose Orthonormalized(const Pose& pose) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(pose.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1;
    r = u * svd.matrixV().transpose();
  }
  Pose out = pose;
  out.linear() = r;
  return out;
}

double RotationAngle(const Pose& pose) {
  return Eigen::AngleAxisd(Orthonormalized(pose).linear()).angle();
}

}  // namespace urbanmvs
