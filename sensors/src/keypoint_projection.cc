#include "urbanmvs/sensors/keypoint_projection.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "urbanmvs/core/options.h"

namespace urbanmvs::sensors {

const char* ToString(KeypointNormals normals) {
  switch (normals) {
    case KeypointNormals::kFacing:
      return "facing";
    case KeypointNormals::kLocalFit:
      return "local_fit";
  }
  return "unknown";
}

bool FromString(const std::string& text, KeypointNormals* normals) {
  if (text == "facing") {
    *normals = KeypointNormals::kFacing;
  } else if (text == "local_fit") {
    *normals = KeypointNormals::kLocalFit;
  } else {
    return false;
  }
  return true;
}

bool KeypointProjectionOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GT(min_depth, 0.0);
  URBANMVS_CHECK_OPTION(max_depth > min_depth, max_depth, "must be > min_depth");
  URBANMVS_CHECK_OPTION_GE(window, 1);
  URBANMVS_CHECK_OPTION(window % 2 == 1, window, "must be odd");
  URBANMVS_CHECK_OPTION_GT(fit_radius, 0.0);
  URBANMVS_CHECK_OPTION_GT(fit_depth_tolerance, 0.0);
  URBANMVS_CHECK_OPTION_GE(fit_min_points, 3);
  URBANMVS_CHECK_OPTION_GT(fit_max_residual, 0.0);
  return true;
}

SparseDepth ProjectKeypoints(const WorldKeypoints& keypoints, const Pose& T_world_model,
                             const Frame& frame, const KeypointProjectionOptions& options) {
  const Pose T_camera_model = frame.T_world_camera.inverse() * T_world_model;
  const PinholeCamera& camera = frame.camera;
  SparseDepth samples;
  auto add = [&](const Eigen::Vector3d& X_model) {
    const Eigen::Vector3d X = T_camera_model * X_model;
    if (!(X.z() > options.min_depth && X.z() <= options.max_depth)) return;
    const Eigen::Vector2d p = camera.Project(X);
    if (!camera.InImage(p.x(), p.y())) return;
    DepthSample s;
    s.u = static_cast<float>(p.x());
    s.v = static_cast<float>(p.y());
    s.depth = static_cast<float>(X.z());
    samples.push_back(s);
  };
  if (options.observed_only && keypoints.has_tracks) {
    const auto it = keypoints.points_by_image.find(frame.name);
    if (it != keypoints.points_by_image.end()) {
      for (int i : it->second) add(keypoints.points[i]);
    }
  } else {
    for (const Eigen::Vector3d& X : keypoints.points) add(X);
  }
  if (options.normals == KeypointNormals::kLocalFit) FitNormals(camera, options, &samples);
  return samples;
}

void FitNormals(const PinholeCamera& camera, const KeypointProjectionOptions& options,
                SparseDepth* samples) {
  const size_t n = samples->size();
  std::vector<Eigen::Vector3d> X(n);
  for (size_t i = 0; i < n; ++i) {
    const DepthSample& s = (*samples)[i];
    X[i] = camera.Unproject(s.u, s.v, s.depth);
  }
  // Bucket the samples on a grid of fit_radius cells so each fit looks at the 3x3 cells around it
  // only.
  const double cell = options.fit_radius;
  const int gw = static_cast<int>(std::ceil(camera.width / cell)) + 1;
  const int gh = static_cast<int>(std::ceil(camera.height / cell)) + 1;
  std::vector<std::vector<int>> grid(static_cast<size_t>(gw) * gh);
  auto cell_of = [&](double u, double v, int* cx, int* cy) {
    *cx = std::clamp(static_cast<int>((u + 0.5) / cell), 0, gw - 1);
    *cy = std::clamp(static_cast<int>((v + 0.5) / cell), 0, gh - 1);
  };
  for (size_t i = 0; i < n; ++i) {
    int cx, cy;
    cell_of((*samples)[i].u, (*samples)[i].v, &cx, &cy);
    grid[static_cast<size_t>(cy) * gw + cx].push_back(static_cast<int>(i));
  }
  const double r2 = options.fit_radius * options.fit_radius;
  const double cos_max = std::cos(80.0 * 3.14159265358979323846 / 180.0);
  std::vector<Eigen::Vector3f> normals(n, Eigen::Vector3f::Zero());
  for (size_t i = 0; i < n; ++i) {
    const DepthSample& s = (*samples)[i];
    int cx, cy;
    cell_of(s.u, s.v, &cx, &cy);
    std::vector<int> near;
    for (int gy = std::max(0, cy - 1); gy <= std::min(gh - 1, cy + 1); ++gy) {
      for (int gx = std::max(0, cx - 1); gx <= std::min(gw - 1, cx + 1); ++gx) {
        for (int j : grid[static_cast<size_t>(gy) * gw + gx]) {
          const DepthSample& t = (*samples)[j];
          const double du = t.u - s.u, dv = t.v - s.v;
          if (du * du + dv * dv > r2) continue;
          if (std::abs(t.depth - s.depth) > options.fit_depth_tolerance * s.depth) continue;
          near.push_back(j);
        }
      }
    }
    if (static_cast<int>(near.size()) < options.fit_min_points) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : near) mean += X[j];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j : near) cov += (X[j] - mean) * (X[j] - mean).transpose();
    cov /= static_cast<double>(near.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    // Coplanar, but not collinear: the middle eigenvalue must carry real spread.
    const Eigen::Vector3d lambda = eig.eigenvalues();
    if (!(lambda(1) > 4 * lambda(0))) continue;
    const double depth = s.depth;
    if (std::sqrt(std::max(0.0, lambda(0))) > options.fit_max_residual * depth) continue;
    Eigen::Vector3d normal = eig.eigenvectors().col(0).normalized();
    if (normal.dot(X[i]) > 0) normal = -normal;
    if (-normal.dot(X[i].normalized()) < cos_max) continue;  // seen nearly edge-on
    normals[i] = normal.cast<float>();
  }
  for (size_t i = 0; i < n; ++i) (*samples)[i].normal = normals[i];
}

}  // namespace urbanmvs::sensors
