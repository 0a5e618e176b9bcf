// Pinhole camera of a rectified/undistorted image. Pixel centres are at integer coordinates: the
// centre of the top-left pixel is (0, 0). Depth everywhere in UrbanMVS is z-depth along the optical
// axis.
#pragma once

#include <string>

#include <Eigen/Core>

namespace urbanmvs {

struct PinholeCamera {
  int width = 0;   // pixels
  int height = 0;  // pixels
  double fx = 0;   // focal length, pixels
  double fy = 0;
  double cx = 0;  // principal point, pixels
  double cy = 0;

  Eigen::Matrix3d K() const;
  Eigen::Matrix3d KInverse() const;
  // Pixel of a point in the camera frame (z > 0 is in front).
  Eigen::Vector2d Project(const Eigen::Vector3d& point_camera) const;
  // Point in the camera frame at pixel (u, v) with z-depth `depth`.
  Eigen::Vector3d Unproject(double u, double v, double depth) const;
  bool InImage(double u, double v) const {
    return u >= -0.5 && v >= -0.5 && u < width - 0.5 && v < height - 0.5;
  }
  // The camera of an image resized to new_width x new_height by block averaging (pixel-centre
  // aware).
  PinholeCamera Resized(int new_width, int new_height) const;
  // The camera of Downsample2x() of an image of this camera.
  PinholeCamera Downsampled() const { return Resized(width / 2, height / 2); }

  // Finite positive focal lengths, positive size.
  bool Check(std::string* error) const;
};

}  // namespace urbanmvs
