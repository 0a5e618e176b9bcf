// Internal: the residual of one LiDAR point between its reference frame s and another frame j, as
// a function of T_camera_lidar = (unit quaternion w, x, y, z; translation x, y, z).
//
// The point was picked at a pixel of image s (where it projected when the points were chosen) and
// that pixel stays fixed while the extrinsic changes: what the extrinsic moves is the LiDAR's
// surface, the plane through the point with the scan's local normal, and so the depth at which
// the rays of that pixel and of its patch (a 3 x 3 grid of `spacing` pixels around it) meet the
// surface. Those surface points are seen from camera j at their projections; the residual is the
// difference of the two patches' grey levels, each with its mean removed (an exposure offset
// between frames does not count).
//
// Keeping the reference pixel fixed is what makes the cost unbiased: if the reference samples moved
// with the extrinsic, points picked on texture would lower the cost by sliding onto flat image
// areas (where any two samples agree), and the minimum would drift away from the true extrinsic.
// With the pixel fixed, the reference patch is a constant and only the parallax of the surface
// changes the residual; a move of the surface within its own plane changes nothing, which is the
// physics of the problem (such a move cannot be seen).
#pragma once

#include <memory>

#include <ceres/rotation.h>

#include "frame_images.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::calib::internal {

// Depth (metres) below which a projection is meaningless; the residual is then held at zero (a
// point is picked at min_depth >= this far, so only a wild step gets here).
inline constexpr double kMinProjectionDepth = 0.1;
// A 3 x 3 patch.
inline constexpr int kPatchSide = 3;
inline constexpr int kPatchSize = kPatchSide * kPatchSide;
// Least cosine between a patch ray and the plane's normal (per unit ray length along z): a plane
// seen edge-on has no stable patch.
inline constexpr double kMinFacing = 1e-3;

class PhotometricPatchCost {
 public:
  // `pixel` is the point's fixed pixel in `ref` (frame s's level); T_j_s maps camera s coordinates
  // into camera j's; `ref` and `other` are the levels of frames s and j (they must outlive the
  // cost); `spacing` is the patch's grid step in pixels of `ref`.
  PhotometricPatchCost(const Eigen::Vector3d& point_lidar, const Eigen::Vector3d& normal_lidar,
                       const Eigen::Vector2d& pixel, const Pose& T_j_s, const ImageLevel& ref,
                       const ImageLevel& other, double spacing)
      : point_(point_lidar),
        normal_(normal_lidar),
        R_j_s_(T_j_s.linear()),
        t_j_s_(T_j_s.translation()),
        other_(other) {
    const PinholeCamera& c = ref.camera;
    double mean = 0;
    for (int k = 0; k < kPatchSize; ++k) {
      const double u = pixel.x() + (k % kPatchSide - (kPatchSide - 1) / 2) * spacing;
      const double v = pixel.y() + (k / kPatchSide - (kPatchSide - 1) / 2) * spacing;
      rays_[k] = Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1);
      ref.interpolator->Evaluate(v, u, &ref_samples_[k]);
      mean += ref_samples_[k] / kPatchSize;
    }
    for (double& s : ref_samples_) s -= mean;
  }

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    T other_samples[kPatchSize];
    if (!Sample(pose, other_samples)) {
      for (int k = 0; k < kPatchSize; ++k) residual[k] = T(0);
      return true;
    }
    T mean(0);
    for (int k = 0; k < kPatchSize; ++k) mean += other_samples[k];
    mean /= T(kPatchSize);
    for (int k = 0; k < kPatchSize; ++k) {
      residual[k] = other_samples[k] - mean - T(ref_samples_[k]);
    }
    return true;
  }

  // The grey levels of the patch in image j; false if the surface is behind a camera or seen
  // edge-on.
  template <typename T>
  bool Sample(const T* pose, T* other_samples) const {
    const T point[3] = {T(point_.x()), T(point_.y()), T(point_.z())};
    const T normal_lidar[3] = {T(normal_.x()), T(normal_.y()), T(normal_.z())};
    T in_ref[3], normal[3];
    ceres::UnitQuaternionRotatePoint(pose, point, in_ref);
    ceres::UnitQuaternionRotatePoint(pose, normal_lidar, normal);
    for (int i = 0; i < 3; ++i) in_ref[i] += pose[4 + i];
    if (in_ref[2] < T(kMinProjectionDepth)) return false;
    // A ray r meets the plane n . P = n . X at P = r (n . X) / (n . r).
    const T offset = normal[0] * in_ref[0] + normal[1] * in_ref[1] + normal[2] * in_ref[2];
    for (int k = 0; k < kPatchSize; ++k) {
      const Eigen::Vector3d& ray = rays_[k];
      const T facing = normal[0] * ray.x() + normal[1] * ray.y() + normal[2] * ray.z();
      if (facing > T(-kMinFacing)) return false;
      const T depth = offset / facing;
      if (depth < T(kMinProjectionDepth)) return false;
      T q[3];
      for (int r = 0; r < 3; ++r) {
        q[r] = (T(R_j_s_(r, 0)) * ray.x() + T(R_j_s_(r, 1)) * ray.y() + T(R_j_s_(r, 2))) * depth +
               T(t_j_s_(r));
      }
      if (q[2] < T(kMinProjectionDepth)) return false;
      const PinholeCamera& c = other_.camera;
      const T u = T(c.fx) * q[0] / q[2] + T(c.cx);
      const T v = T(c.fy) * q[1] / q[2] + T(c.cy);
      other_.interpolator->Evaluate(v, u, &other_samples[k]);  // (row, column)
    }
    return true;
  }

  // The reference patch, mean removed.
  const double* ref_samples() const { return ref_samples_; }

 private:
  Eigen::Vector3d point_;
  Eigen::Vector3d normal_;
  Eigen::Matrix3d R_j_s_;
  Eigen::Vector3d t_j_s_;
  const ImageLevel& other_;
  Eigen::Vector3d rays_[kPatchSize];
  double ref_samples_[kPatchSize];
};

// The residual of a PhotometricPatchCost as a function of a change of the extrinsic from `start`:
// [rotation vector (radians, camera side), translation (metres)], camera axes, so that single axes
// can be held fixed (ceres::SubsetManifold) where the drive does not show them.
class ExtrinsicChangeCost {
 public:
  ExtrinsicChangeCost(std::unique_ptr<PhotometricPatchCost> cost, const Pose& start)
      : cost_(std::move(cost)), t0_(start.translation()) {
    const Eigen::Quaterniond q(start.linear());
    q0_[0] = q.w();
    q0_[1] = q.x();
    q0_[2] = q.y();
    q0_[3] = q.z();
  }

  template <typename T>
  bool operator()(const T* change, T* residual) const {
    T dq[4], pose[7];
    ceres::AngleAxisToQuaternion(change, dq);
    const T q0[4] = {T(q0_[0]), T(q0_[1]), T(q0_[2]), T(q0_[3])};
    ceres::QuaternionProduct(dq, q0, pose);
    for (int i = 0; i < 3; ++i) pose[4 + i] = T(t0_(i)) + change[3 + i];
    return (*cost_)(pose, residual);
  }

 private:
  std::unique_ptr<PhotometricPatchCost> cost_;
  double q0_[4];
  Eigen::Vector3d t0_;
};

}  // namespace urbanmvs::calib::internal
