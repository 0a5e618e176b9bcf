#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "urbanmvs/sensors/keypoint_tracker.h"

namespace urbanmvs::sensors {

const char* ToString(TriangulationMethod method) {
  switch (method) {
    case TriangulationMethod::kDlt:
      return "dlt";
    case TriangulationMethod::kMidpoint:
      return "midpoint";
  }
  return "unknown";
}

bool FromString(const std::string& text, TriangulationMethod* method) {
  if (text == "dlt") {
    *method = TriangulationMethod::kDlt;
  } else if (text == "midpoint") {
    *method = TriangulationMethod::kMidpoint;
  } else {
    return false;
  }
  return true;
}

bool TriangulatePoint(const std::vector<PointObservation>& observations, TriangulationMethod method,
                      Eigen::Vector3d* point) {
  const int n = static_cast<int>(observations.size());
  if (n < 2) return false;
  // Work relative to the mean camera centre: world coordinates of long drives are large.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (const PointObservation& o : observations) origin += o.T_world_camera.translation();
  origin /= n;
  if (method == TriangulationMethod::kDlt) {
    Eigen::MatrixXd A(2 * n, 4);
    for (int i = 0; i < n; ++i) {
      const PointObservation& o = observations[i];
      Pose T_world_camera = o.T_world_camera;
      T_world_camera.translation() -= origin;
      const Eigen::Matrix<double, 3, 4> P = T_world_camera.inverse().matrix().topRows<3>();
      const Eigen::Vector3d x =
          o.camera.Unproject(o.pixel.x(), o.pixel.y(), 1.0);  // normalized coordinates
      Eigen::RowVector4d r0 = x.x() * P.row(2) - P.row(0);
      Eigen::RowVector4d r1 = x.y() * P.row(2) - P.row(1);
      A.row(2 * i) = r0 / std::max(r0.norm(), 1e-12);
      A.row(2 * i + 1) = r1 / std::max(r1.norm(), 1e-12);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::Vector4d X = svd.matrixV().col(3);
    if (!(std::abs(X.w()) > 1e-12)) return false;
    // A near-degenerate system has its two smallest singular values close together.
    const Eigen::VectorXd s = svd.singularValues();
    if (!(s(2) > 1e-9)) return false;
    *point = X.head<3>() / X.w() + origin;
    return point->allFinite();
  }
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const PointObservation& o : observations) {
    const Eigen::Vector3d c = o.T_world_camera.translation() - origin;
    const Eigen::Vector3d d =
        (o.T_world_camera.linear() * o.camera.Unproject(o.pixel.x(), o.pixel.y(), 1.0))
            .normalized();
    const Eigen::Matrix3d Q = Eigen::Matrix3d::Identity() - d * d.transpose();
    M += Q;
    b += Q * c;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  if (!(eig.eigenvalues()(0) > 1e-12 * n)) return false;
  *point = M.ldlt().solve(b) + origin;
  return point->allFinite();
}

double TriangulationAngleDeg(const std::vector<PointObservation>& observations,
                             const Eigen::Vector3d& point) {
  double max_angle = 0;
  for (size_t i = 0; i < observations.size(); ++i) {
    const Eigen::Vector3d a = (point - observations[i].T_world_camera.translation()).normalized();
    for (size_t j = i + 1; j < observations.size(); ++j) {
      const Eigen::Vector3d b = (point - observations[j].T_world_camera.translation()).normalized();
      max_angle = std::max(max_angle, std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
    }
  }
  return max_angle * 180.0 / 3.14159265358979323846;
}

}  // namespace urbanmvs::sensors
