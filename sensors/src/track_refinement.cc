#include "urbanmvs/sensors/track_refinement.h"

#include <cmath>

#include <Eigen/Dense>

#include "urbanmvs/core/options.h"

namespace urbanmvs::sensors {

bool TrackRefinementOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(max_iterations, 0);
  URBANMVS_CHECK_OPTION_GT(huber_pixels, 0.0);
  return true;
}

namespace {

// Residual (projection - pixel) of one observation and its 2x3 Jacobian in the point; false if
// the point is not in front of the camera.
bool Residual(const PointObservation& o, const Eigen::Vector3d& X, Eigen::Vector2d* r,
              Eigen::Matrix<double, 2, 3>* J) {
  const Eigen::Matrix3d R_cw = o.T_world_camera.linear().transpose();
  const Eigen::Vector3d Xc = R_cw * (X - o.T_world_camera.translation());
  if (!(Xc.z() > 1e-6)) return false;
  const double iz = 1.0 / Xc.z();
  const PinholeCamera& c = o.camera;
  *r = Eigen::Vector2d(c.fx * Xc.x() * iz + c.cx, c.fy * Xc.y() * iz + c.cy) - o.pixel;
  if (J != nullptr) {
    Eigen::Matrix<double, 2, 3> dp;
    dp << c.fx * iz, 0, -c.fx * Xc.x() * iz * iz, 0, c.fy * iz, -c.fy * Xc.y() * iz * iz;
    *J = dp * R_cw;
  }
  return true;
}

double HuberWeight(double e, double k) { return e <= k ? 1.0 : k / e; }

// Robust cost (Huber) of `X` and its normal equations; false if behind a camera.
bool Evaluate(const std::vector<PointObservation>& obs, const Eigen::Vector3d& X, double k,
              double* cost, Eigen::Matrix3d* H, Eigen::Vector3d* g) {
  *cost = 0;
  if (H != nullptr) H->setZero();
  if (g != nullptr) g->setZero();
  for (const PointObservation& o : obs) {
    Eigen::Vector2d r;
    Eigen::Matrix<double, 2, 3> J;
    if (!Residual(o, X, &r, H != nullptr ? &J : nullptr)) return false;
    const double e = r.norm();
    *cost += e <= k ? 0.5 * e * e : k * (e - 0.5 * k);
    if (H != nullptr) {
      const double w = HuberWeight(e, k);
      *H += w * J.transpose() * J;
      *g += w * J.transpose() * r;
    }
  }
  return true;
}

}  // namespace

RefinedPoint RefinePoint(const std::vector<PointObservation>& observations,
                         const Eigen::Vector3d& initial, const TrackRefinementOptions& options) {
  RefinedPoint out;
  out.point = initial;
  if (observations.size() < 2 || !initial.allFinite()) return out;
  const double k = options.huber_pixels;
  Eigen::Vector3d X = initial;
  double cost;
  Eigen::Matrix3d H;
  Eigen::Vector3d g;
  if (!Evaluate(observations, X, k, &cost, &H, &g)) return out;
  double lambda = 1e-4;
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix3d A = H;
      A.diagonal() *= 1.0 + lambda;
      const Eigen::Vector3d step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Eigen::Vector3d Y = X + step;
      double new_cost;
      if (Evaluate(observations, Y, k, &new_cost, nullptr, nullptr) && new_cost < cost) {
        const bool converged = step.norm() < 1e-9 * (1.0 + X.norm()) || cost - new_cost < 1e-12;
        X = Y;
        cost = new_cost;
        Evaluate(observations, X, k, &cost, &H, &g);
        lambda = std::max(lambda / 10, 1e-9);
        improved = true;
        if (converged) it = options.max_iterations;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;  // at a minimum (no step lowers the cost)
  }
  out.point = X;
  out.errors.reserve(observations.size());
  for (const PointObservation& o : observations) {
    Eigen::Vector2d r;
    if (!Residual(o, X, &r, nullptr)) return out;
    out.errors.push_back(r.norm());
  }
  out.ok = X.allFinite();
  return out;
}

Eigen::Matrix3d PointCovariance(const std::vector<PointObservation>& observations,
                                const Eigen::Vector3d& point, double pixel_sigma,
                                double centre_sigma) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (const PointObservation& o : observations) {
    Eigen::Vector2d r;
    Eigen::Matrix<double, 2, 3> J;
    if (!Residual(o, point, &r, &J)) return Eigen::Matrix3d::Zero();
    const double z = o.T_world_camera.linear().col(2).dot(point - o.T_world_camera.translation());
    const double pose_pixels = o.camera.fx * centre_sigma / z;
    H += J.transpose() * J / (pixel_sigma * pixel_sigma + pose_pixels * pose_pixels);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
  if (!(eig.eigenvalues()(0) > 1e-12 * eig.eigenvalues()(2))) return Eigen::Matrix3d::Zero();
  return eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
         eig.eigenvectors().transpose();
}

double DepthSigma(const Eigen::Matrix3d& covariance, const Pose& T_world_camera) {
  // z-depth = axis . (X - centre), axis the camera's optical axis in the world.
  const Eigen::Vector3d axis = T_world_camera.linear().col(2);
  return std::sqrt(std::max(0.0, axis.dot(covariance * axis)));
}

}  // namespace urbanmvs::sensors
