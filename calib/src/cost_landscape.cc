#include "cost_landscape.h"

#include <algorithm>
#include <limits>

#include <ceres/loss_function.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "urbanmvs/core/parallel.h"

namespace urbanmvs::calib::internal {

Pose OffsetExtrinsic(const Pose& T, const Vector6d& d) {
  Pose out = T;
  const Eigen::Vector3d r = d.head<3>();
  if (r.norm() > 0) {
    out.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix() * T.linear();
  }
  out.translation() += d.tail<3>();
  return out;
}

CostLandscape SampleLandscape(const std::vector<std::unique_ptr<PhotometricPatchCost>>& costs,
                              const Pose& T, const Vector6d& h, double loss_scale, int reach,
                              double pair_min_rise, int num_threads) {
  const int n = static_cast<int>(costs.size());
  CostLandscape l;
  l.min_squared_norm.assign(n, std::numeric_limits<double>::infinity());
  const ceres::HuberLoss loss(loss_scale);
  std::vector<double> rho(n);
  // The mean robust cost at T offset by `steps` (units of h); every residual's lowest squared norm
  // is updated on the way.
  const auto mean_cost = [&](const Vector6d& steps) {
    const Pose P = OffsetExtrinsic(T, steps.cwiseProduct(h));
    const Eigen::Quaterniond q(P.linear());
    const double x[7] = {
        q.w(), q.x(), q.y(), q.z(), P.translation().x(), P.translation().y(), P.translation().z()};
    ParallelFor(
        0, n,
        [&](int i) {
          double r[kPatchSize];
          (*costs[i])(x, r);
          double sq = 0;
          for (double v : r) sq += v * v;
          double out[3];
          loss.Evaluate(sq, out);
          rho[i] = out[0];
          l.min_squared_norm[i] = std::min(l.min_squared_norm[i], sq);
        },
        num_threads);
    double total = 0;
    for (double v : rho) total += v;
    return total / std::max(1, n);
  };
  l.cost0 = mean_cost(Vector6d::Zero());
  for (int a = 0; a < 6; ++a) {
    for (int k = 2 - reach; k <= 2 + reach; ++k) {
      l.profile[a][k] = k == 2 ? l.cost0 : mean_cost((k - 2.0) * Vector6d::Unit(a));
    }
    // The same stencil as the mixed terms (one step): the cost is not quadratic over two steps
    // (it flattens out of the basin), and curvatures of two scales make a false matrix.
    l.hessian(a, a) = l.profile[a][1] - 2 * l.cost0 + l.profile[a][3];
  }
  if (!(pair_min_rise >= 0)) return l;
  const Vector6d alone = AxisRise(l);
  for (int a = 0; a < 6; ++a) {
    for (int b = a + 1; b < 6; ++b) {
      if (alone(a) < pair_min_rise && alone(b) < pair_min_rise) continue;
      const Vector6d ua = Vector6d::Unit(a), ub = Vector6d::Unit(b);
      const double mixed =
          (mean_cost(ua + ub) - mean_cost(ua - ub) - mean_cost(ub - ua) + mean_cost(-ua - ub)) / 4;
      l.hessian(a, b) = l.hessian(b, a) = mixed;
    }
  }
  return l;
}

Vector6d AxisRise(const CostLandscape& l) {
  const double scale = std::max(1e-12, l.cost0);
  return 2 * l.hessian.diagonal() / scale;
}

std::vector<bool> ObservableAxes(const CostLandscape& l, double min_rise, double max_coupling,
                                 Vector6d* joint_rise, Vector6d* coupling) {
  const double scale = std::max(1e-12, l.cost0);
  const Vector6d alone = AxisRise(l);
  std::vector<int> kept;
  for (int a = 0; a < 6; ++a) {
    if (alone(a) >= min_rise) kept.push_back(a);
  }
  // Axes dropped for their pull are held but not flat: what they pull in turn is not counted
  // (else one coupled pair would hold every axis).
  std::vector<bool> pulled(6, false);
  Vector6d rise = Vector6d::Zero(), pull = Vector6d::Zero();
  while (!kept.empty()) {
    const int m = static_cast<int>(kept.size());
    std::vector<int> held;  // the flat ones
    for (int a = 0; a < 6; ++a) {
      if (!pulled[a] && std::find(kept.begin(), kept.end(), a) == kept.end()) held.push_back(a);
    }
    Eigen::MatrixXd H(m, m), C(m, static_cast<int>(held.size()));
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) H(i, j) = l.hessian(kept[i], kept[j]);
      for (size_t j = 0; j < held.size(); ++j) C(i, j) = l.hessian(kept[i], held[j]);
    }
    rise.setZero();
    pull.setZero();
    int weakest = 0;
    const Eigen::LLT<Eigen::MatrixXd> llt(H);
    if (llt.info() != Eigen::Success) {
      // Not positive definite: drop the axis that weighs most in the lowest curvature's direction.
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(H);
      eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&weakest);
      kept.erase(kept.begin() + weakest);
      continue;
    }
    const Eigen::MatrixXd inverse = llt.solve(Eigen::MatrixXd::Identity(m, m));
    // Steps each kept axis moves per step of a held one at the optimum (H_kk^-1 H_kh).
    const Eigen::MatrixXd shift = held.empty() ? Eigen::MatrixXd() : Eigen::MatrixXd(inverse * C);
    double weakest_rise = std::numeric_limits<double>::infinity();
    int most_pulled = 0;
    double most_pull = 0;
    for (int i = 0; i < m; ++i) {
      rise(kept[i]) = 2 / (inverse(i, i) * scale);
      if (rise(kept[i]) < weakest_rise) {
        weakest_rise = rise(kept[i]);
        weakest = i;
      }
      if (!held.empty()) pull(kept[i]) = shift.row(i).cwiseAbs().maxCoeff();
      if (pull(kept[i]) > most_pull) {
        most_pull = pull(kept[i]);
        most_pulled = i;
      }
    }
    if (weakest_rise < min_rise) {
      kept.erase(kept.begin() + weakest);
    } else if (most_pull > max_coupling) {
      pulled[kept[most_pulled]] = true;
      kept.erase(kept.begin() + most_pulled);
    } else {
      break;
    }
  }
  if (kept.empty()) rise.setZero();
  std::vector<bool> observable(6, false);
  for (int a : kept) observable[a] = true;
  if (joint_rise != nullptr) *joint_rise = rise;
  if (coupling != nullptr) *coupling = pull;
  return observable;
}

}  // namespace urbanmvs::calib::internal
