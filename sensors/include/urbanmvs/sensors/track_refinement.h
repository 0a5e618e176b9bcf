// A tracked point refined over its whole track with the poses held fixed: Levenberg-Marquardt on
// the reprojection errors with a Huber loss, and the point's covariance, from which the depth
// uncertainty in each observing camera follows. Three unknowns per point: the
// 3x3 normal equations are solved directly (Eigen) rather than through Ceres, which urbanmvs-gpu
// and the libraries it links stay free of.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::sensors {

// One observation of a point: the pixel (pixel centres at integers) in a camera with a world pose.
struct PointObservation {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  PinholeCamera camera;
  Pose T_world_camera = Pose::Identity();
};

struct TrackRefinementOptions {
  int max_iterations = 10;    // Levenberg-Marquardt steps, >= 0 (0: errors and covariance only)
  double huber_pixels = 0.5;  // residuals beyond it weigh linearly, not quadratically; > 0

  bool Check(std::string* error) const;
};

struct RefinedPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world
  std::vector<double> errors;                       // reprojection error per observation, pixels
  int iterations = 0;
  bool ok = false;  // finite and in front of every camera
};

// Refines `initial` (e.g. TriangulatePoint's DLT point) over `observations` (>= 2).
RefinedPoint RefinePoint(const std::vector<PointObservation>& observations,
                         const Eigen::Vector3d& initial,
                         const TrackRefinementOptions& options = {});

// Covariance of a point triangulated from `observations` (metres^2), (J^T S^-1 J)^-1 at `point`:
// each pixel has noise of pixel_sigma pixels, and each camera centre an uncertainty of
// centre_sigma metres across the ray (pose noise: f * centre_sigma / depth pixels), which weighs
// the far observations less. Zero if the point is not in front of every camera or the normal
// matrix is singular (parallel rays).
Eigen::Matrix3d PointCovariance(const std::vector<PointObservation>& observations,
                                const Eigen::Vector3d& point, double pixel_sigma,
                                double centre_sigma = 0);

// Standard deviation of the z-depth, in a camera at T_world_camera, of a point with `covariance`.
double DepthSigma(const Eigen::Matrix3d& covariance, const Pose& T_world_camera);

}  // namespace urbanmvs::sensors
