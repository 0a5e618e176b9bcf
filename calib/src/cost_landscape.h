// Internal: the photometric cost around one extrinsic, sampled on a grid of steps along the six
// axes and their pairs, with the points, reference pixels and visibility held fixed: the per-axis
// profiles of `calib check`, the curvature matrix that says which axes the drive shows once the
// others are free to trade against them, and per residual the lowest cost any sample reached (a
// pair that no nearby extrinsic explains is an outlier: a moving object, an occlusion the scan
// misjudged).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "photometric_cost.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::calib::internal {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// T moved by d = [rotation vector (radians, camera side), translation (metres)].
Pose OffsetExtrinsic(const Pose& T, const Vector6d& d);

struct CostLandscape {
  double cost0 = 0;        // mean robust cost at the extrinsic itself
  double profile[6][5]{};  // mean cost at -2, -1, 0, +1, +2 steps along each axis (see reach)
  // Curvature of the mean cost in units of the steps, central differences of one step: diagonal
  // from the profiles, off-diagonal from the mixed samples at (+-1, +-1) steps.
  Matrix6d hessian = Matrix6d::Zero();
  // Per residual, the lowest squared norm over every sample.
  std::vector<double> min_squared_norm;
};

// Samples the mean cost of `costs` (Huber loss of `loss_scale`) around T with steps h (radians for
// the rotation axes, metres for the translations): the profiles up to `reach` (1 or 2) steps each
// way, and unless pair_min_rise is negative the mixed samples of the off-diagonal curvatures
// between pairs of which at least one axis's own AxisRise reaches it (4 per pair; the others stay
// 0: ObservableAxes never reads them).
CostLandscape SampleLandscape(const std::vector<std::unique_ptr<PhotometricPatchCost>>& costs,
                              const Pose& T, const Vector6d& h, double loss_scale, int reach,
                              double pair_min_rise, int num_threads);

// Relative rise of the cost two steps along each axis, all others held, from its curvature
// (2 H_aa / cost0).
Vector6d AxisRise(const CostLandscape& l);

// The axes the cost pins down jointly: starting from those whose own rise reaches min_rise, the
// axis whose rise is lowest once the other kept axes re-adjust (1 / (H^-1)_aa of the kept block:
// a move it can trade against another axis costs less) is dropped while it is below min_rise or
// the kept block is not positive definite; then the axis that a held one pulls most is dropped
// while that pull exceeds max_coupling (steps it moves per step of the held axis, H_kk^-1 H_kh:
// a held axis keeps its start, right or wrong, and an axis tied to it follows that error). Only
// the flat axes pull: an axis held for its pull does not drop others in turn.
// `joint_rise` and `coupling` get each kept axis's rise and largest pull (0 for dropped axes).
std::vector<bool> ObservableAxes(const CostLandscape& l, double min_rise, double max_coupling,
                                 Vector6d* joint_rise, Vector6d* coupling);

}  // namespace urbanmvs::calib::internal
