#include "urbanmvs/calib/lidar_camera.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include "cost_landscape.h"
#include "frame_images.h"
#include "photometric_cost.h"
#include "point_selection.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/core/timer.h"

namespace urbanmvs::calib {

namespace {

using internal::FrameImages;
using internal::PointTrack;

// Fewer points than this cannot pin down 6 degrees of freedom against outliers.
constexpr int kMinPoints = 30;
// The coarsest level must keep this many pixels along each side.
constexpr int kMinLevelSize = 16;
constexpr double kDegree = 3.14159265358979323846 / 180;
// A pass of the finest scale that moves the extrinsic less than this (radians, metres) ends them:
// a twentieth of the accuracy the synthetic test asks for (0.1 degree, 1 cm).
constexpr double kConvergedRotation = 0.005 * kDegree;
constexpr double kConvergedTranslation = 0.0005;
// Fraction of the way to its own solution that a pass of the finest scale goes when it follows
// another one. A pass's solution depends on the reference pixels it was set up with (the points'
// projections at its start), and along the weakly constrained direction (yaw traded against a
// sideways translation, on facades parallel to the drive) that dependence is as strong as the
// dependence on the extrinsic itself, with the opposite sign: full steps then jump between two
// estimates for ever (measured on the synthetic street: 0.03 degree of yaw, 0.3 cm along x and
// 0.6 cm along z back and forth at every pass). Half steps land on the estimate that reproduces
// its own reference pixels and converge geometrically.
constexpr double kPassRelaxation = 0.5;

// The steps of the cost's samples around an extrinsic, `calib check`'s: a quarter of the errors it
// is meant to show (1 degree, 10 cm).
constexpr double kProfileRotationStep = 0.25 * kDegree;
constexpr double kProfileTranslationStep = 0.025;
// Solves of the refinement at most until the observable axes settle (measured: they settle after
// the second on every set of docs/BENCHMARKS.md).
constexpr int kMaxRounds = 3;

// [qw, qx, qy, qz, tx, ty, tz], the layout of the cost's parameter block.
void ToParameters(const Pose& pose, double* x) {
  const Eigen::Quaterniond q(pose.linear());
  x[0] = q.w();
  x[1] = q.x();
  x[2] = q.y();
  x[3] = q.z();
  for (int i = 0; i < 3; ++i) x[4 + i] = pose.translation()(i);
}

void CheckInputs(const Sequence& seq, const LidarCameraOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("LidarCameraOptions: " + error);
  const bool stereo = options.stereo && seq.HasRight();
  if (seq.frames.size() < (stereo ? 1u : 2u)) {
    throw InputError(seq.source, StrCat("the LiDAR calibration needs at least 2 frames or a "
                                        "stereo pair (has ",
                                        seq.frames.size(), " frames)"));
  }
  if (options.neighbor_frames == 0 && !stereo) {
    throw InputError(seq.source,
                     "neighbor_frames 0 compares the scans with the stereo partners only, but the "
                     "sequence has no right frames (read the dataset with them)");
  }
  if (seq.HasRight() && seq.right_frames.size() != seq.frames.size()) {
    throw InputError(seq.source, StrCat(seq.right_frames.size(), " right frames for ",
                                        seq.frames.size(), " frames"));
  }
  if (seq.scans.size() != seq.frames.size()) {
    throw InputError(seq.source, StrCat("the LiDAR calibration needs one scan per frame (",
                                        seq.scans.size(), " scans for ", seq.frames.size(),
                                        " frames): read the dataset with its scans"));
  }
  const PinholeCamera& c = seq.frames[0].camera;
  const int shrink = 1 << options.image_level;
  if (c.width / shrink < kMinLevelSize || c.height / shrink < kMinLevelSize) {
    throw std::invalid_argument(StrCat("LidarCameraOptions: image_level: ", options.image_level,
                                       " halvings shrink the ", c.width, "x", c.height,
                                       " images below ", kMinLevelSize, " pixels"));
  }
}

// The scans used and the pyramids of every frame they are compared in.
struct Workspace {
  std::vector<int> scans;
  std::vector<FrameImages> images;
};

Workspace Prepare(const Sequence& seq, const LidarCameraOptions& options) {
  CheckInputs(seq, options);
  Workspace w;
  w.scans = internal::ChooseScans(seq, options);
  if (w.scans.empty()) throw InputError(seq.source, "no scan with points to calibrate against");
  std::vector<bool> needed(internal::NumViews(seq), false);
  for (int s : w.scans) {
    needed[s] = true;
    for (int j : internal::ComparedViews(seq, s, options)) needed[j] = true;
  }
  w.images = internal::BuildFrameImages(seq, needed, options);
  return w;
}

std::vector<PointTrack> PickPoints(const Sequence& seq, const Workspace& w, const Pose& T,
                                   const LidarCameraOptions& options) {
  std::vector<PointTrack> tracks = internal::SelectPoints(seq, w.scans, w.images, T, options);
  if (static_cast<int>(tracks.size()) < kMinPoints) {
    throw InputError(seq.source,
                     StrCat("only ", tracks.size(), " LiDAR points are usable (textured, within ",
                            options.min_depth, "-", options.max_depth,
                            " m, seen by two frames); at least ", kMinPoints, " are needed"));
  }
  return tracks;
}

// Zero-mean normalised cross-correlation of two patches (0 if either is perfectly flat).
double Zncc(const double* a, const double* b) {
  const int n = internal::kPatchSize;
  double ma = 0, mb = 0;
  for (int k = 0; k < n; ++k) {
    ma += a[k] / n;
    mb += b[k] / n;
  }
  double saa = 0, sbb = 0, sab = 0;
  for (int k = 0; k < n; ++k) {
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
    sab += (a[k] - ma) * (b[k] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// The cost of `track` in frame j at `level`, its reference pixel where T puts the point.
internal::PhotometricPatchCost* MakeCost(const Sequence& seq, const Workspace& w,
                                         const PointTrack& track, int j, const Pose& T, int level,
                                         double spacing) {
  const internal::ImageLevel& ref = w.images[track.scan].levels[level];
  const Eigen::Vector2d pixel = ref.camera.Project(T * track.point_lidar);
  return new internal::PhotometricPatchCost(track.point_lidar, track.normal_lidar, pixel,
                                            internal::RelativePose(seq, j, track.scan), ref,
                                            w.images[j].levels[level], spacing);
}

// The costs of every (point, frame) pair of `tracks` at `level`, reference pixels where T puts the
// points.
using Costs = std::vector<std::unique_ptr<internal::PhotometricPatchCost>>;

Costs MakeCosts(const Sequence& seq, const Workspace& w, const std::vector<PointTrack>& tracks,
                const Pose& T, int level, double spacing) {
  Costs out;
  for (const PointTrack& track : tracks) {
    for (int j : track.frames) out.emplace_back(MakeCost(seq, w, track, j, T, level, spacing));
  }
  return out;
}

ConsistencyScore Score(const Sequence& seq, const Workspace& w, const Pose& T,
                       const LidarCameraOptions& options) {
  const std::vector<PointTrack> tracks = PickPoints(seq, w, T, options);
  const int level = 0;  // the finest scale
  double x[7];
  ToParameters(T, x);
  double sum_zncc = 0, sum_difference = 0;
  int n = 0;
  for (const PointTrack& track : tracks) {
    for (int j : track.frames) {
      const std::unique_ptr<internal::PhotometricPatchCost> cost(
          MakeCost(seq, w, track, j, T, level, options.patch_spacing));
      double b[internal::kPatchSize];
      if (!cost->Sample(x, b)) continue;
      const double* a = cost->ref_samples();
      sum_zncc += Zncc(a, b);
      double mean_b = 0;
      for (double v : b) mean_b += v / internal::kPatchSize;
      for (int k = 0; k < internal::kPatchSize; ++k) {
        sum_difference += std::abs(b[k] - mean_b - a[k]) / internal::kPatchSize;
      }
      ++n;
    }
  }
  ConsistencyScore score;
  score.num_points = static_cast<int>(tracks.size());
  score.num_pairs = n;
  score.correlation = n > 0 ? sum_zncc / n : 0;
  score.mean_abs_difference = n > 0 ? sum_difference / n : 0;
  return score;
}

}  // namespace

bool LidarCameraOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(scan_step, 1);
  URBANMVS_CHECK_OPTION_GE(max_scans, 1);
  URBANMVS_CHECK_OPTION_GE(neighbor_frames, 0);
  URBANMVS_CHECK_OPTION_GE(points_per_scan, 1);
  URBANMVS_CHECK_OPTION_GE(grid_cell, 1);
  URBANMVS_CHECK_OPTION_GT(min_depth, internal::kMinProjectionDepth);
  URBANMVS_CHECK_OPTION(max_depth > min_depth, max_depth, "must be > min_depth");
  URBANMVS_CHECK_OPTION_GE(min_gradient, 0.0);
  URBANMVS_CHECK_OPTION_GT(texture_window, 0.0);
  URBANMVS_CHECK_OPTION_GE(border, 0);
  URBANMVS_CHECK_OPTION_GE(normal_radius, 1);
  URBANMVS_CHECK_OPTION_GT(normal_distance, 0.0);
  URBANMVS_CHECK_OPTION(min_view_cosine >= 0 && min_view_cosine < 1, min_view_cosine,
                        "must be in [0, 1)");
  URBANMVS_CHECK_OPTION_GE(occlusion_radius, 0);
  URBANMVS_CHECK_OPTION(occlusion_tolerance > 0 && occlusion_tolerance < 1, occlusion_tolerance,
                        "must be in (0, 1)");
  URBANMVS_CHECK_OPTION(num_scales >= 1 && num_scales <= 6, num_scales, "must be in [1, 6]");
  URBANMVS_CHECK_OPTION(image_level >= 0 && image_level <= 4, image_level, "must be in [0, 4]");
  URBANMVS_CHECK_OPTION(blur_sigma >= 0 && blur_sigma <= 5, blur_sigma, "must be in [0, 5]");
  URBANMVS_CHECK_OPTION(patch_spacing > 0 && patch_spacing <= 8, patch_spacing,
                        "must be in (0, 8]");
  URBANMVS_CHECK_OPTION_GT(loss_scale, 0.0);
  URBANMVS_CHECK_OPTION_GE(max_iterations, 1);
  URBANMVS_CHECK_OPTION(final_passes >= 1 && final_passes <= 10, final_passes,
                        "must be in [1, 10]");
  URBANMVS_CHECK_OPTION_GT(min_cost_rise, 0.0);
  URBANMVS_CHECK_OPTION_GT(max_coupling, 0.0);
  URBANMVS_CHECK_OPTION_GE(outlier_residual, 0.0);
  URBANMVS_CHECK_OPTION_GE(gnss_neighbor_frames, -1);
  return true;
}

Eigen::Matrix<double, 6, 1> ExtrinsicDifference(const Pose& a, const Pose& b) {
  const Eigen::AngleAxisd rotation(a.linear() * b.linear().transpose());
  Eigen::Matrix<double, 6, 1> d;
  d.head<3>() = rotation.angle() * rotation.axis();
  d.tail<3>() = a.translation() - b.translation();
  return d;
}

ConsistencyScore ScoreLidarCamera(const Sequence& seq, const Pose& T_camera_lidar,
                                  const LidarCameraOptions& options) {
  const Workspace w = Prepare(seq, options);
  return Score(seq, w, T_camera_lidar, options);
}

ExtrinsicProfile ProfileLidarCamera(const Sequence& seq, const Pose& T_camera_lidar,
                                    double rotation_step, double translation_step,
                                    const LidarCameraOptions& options) {
  if (!(rotation_step > 0) || !(translation_step > 0)) {
    throw std::invalid_argument("ProfileLidarCamera: the steps must be > 0");
  }
  const Workspace w = Prepare(seq, options);
  const std::vector<PointTrack> tracks = PickPoints(seq, w, T_camera_lidar, options);
  const Costs costs = MakeCosts(seq, w, tracks, T_camera_lidar, 0, options.patch_spacing);
  internal::Vector6d h;
  h << rotation_step, rotation_step, rotation_step, translation_step, translation_step,
      translation_step;
  const internal::CostLandscape l = internal::SampleLandscape(
      costs, T_camera_lidar, h, options.loss_scale, 2, -1, options.num_threads);
  ExtrinsicProfile profile;
  profile.num_points = static_cast<int>(tracks.size());
  profile.num_residuals = static_cast<int>(costs.size());
  for (int a = 0; a < 6; ++a) {
    AxisProfile& axis = profile.axes[a];
    axis.step = h(a);
    std::copy(l.profile[a], l.profile[a] + 5, axis.cost);
    // Least-squares parabola c0 + c1 k + c2 k^2 over k = -2..2 (closed form for these abscissae).
    double s0 = 0, s1 = 0, s2 = 0;
    int lowest = 0;
    for (int k = 0; k < 5; ++k) {
      const double u = k - 2;
      s0 += axis.cost[k];
      s1 += u * axis.cost[k];
      s2 += u * u * axis.cost[k];
      if (axis.cost[k] < axis.cost[lowest]) lowest = k;
    }
    const double c1 = s1 / 10, c2 = (s2 - 2 * s0) / 14;
    const double vertex = c2 > 0 ? -c1 / (2 * c2) : 0;
    const double highest = *std::max_element(axis.cost, axis.cost + 5);
    axis.relative_change = (highest - axis.cost[lowest]) / std::max(1e-12, axis.cost[2]);
    if (c2 > 0 && std::abs(vertex) <= 2) {
      axis.optimum = vertex * axis.step;
    } else {
      axis.optimum = (lowest - 2) * axis.step;
      axis.beyond = lowest == 0 || lowest == 4;
    }
  }
  return profile;
}

LidarCameraOptions ForGnssPoses(const LidarCameraOptions& options, const Sequence& seq) {
  LidarCameraOptions out = options;
  if (options.stereo && seq.HasRight() && options.gnss_neighbor_frames >= 0) {
    out.neighbor_frames = options.gnss_neighbor_frames;
  }
  return out;
}

namespace {

// The steps at which the refinement samples the cost around an extrinsic: those of `calib check`.
internal::Vector6d LandscapeSteps() {
  internal::Vector6d h;
  h << kProfileRotationStep, kProfileRotationStep, kProfileRotationStep, kProfileTranslationStep,
      kProfileTranslationStep, kProfileTranslationStep;
  return h;
}

// The cost around T with the points picked there (finest scale, the off-diagonal curvatures too).
internal::CostLandscape LandscapeAt(const Sequence& seq, const Workspace& w, const Pose& T,
                                    const LidarCameraOptions& options) {
  const Costs costs =
      MakeCosts(seq, w, PickPoints(seq, w, T, options), T, 0, options.patch_spacing);
  return internal::SampleLandscape(costs, T, LandscapeSteps(), options.loss_scale, 1,
                                   options.min_cost_rise, options.num_threads);
}

struct Solution {
  Pose T = Pose::Identity();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool covariance_valid = false;
  int num_points = 0;
  int num_residuals = 0;
  int num_outliers = 0;
  int iterations = 0;
};

// Coarse to fine from `initial` with the axes `fixed[a]` held at their starting value: the coarse
// scales once each, then the finest up to final_passes times, each pass re-picking the points at
// the previous pass's estimate (and dropping its outliers), until a pass hardly moves it.
Solution Solve(const Sequence& seq, const Workspace& w, const Pose& initial,
               const std::vector<bool>& fixed, const LidarCameraOptions& options) {
  const int threads = options.num_threads > 0 ? options.num_threads : DefaultNumThreads();
  Solution out;
  out.T = initial;
  std::vector<int> fixed_axes;
  for (int a = 0; a < 6; ++a) {
    if (fixed[a]) fixed_axes.push_back(a);
  }
  ceres::HuberLoss loss(options.loss_scale);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  std::unique_ptr<ceres::Problem> problem;
  // The change from `initial` over all stages: held axes stay exactly at 0 (rotations composed pass
  // by pass would leak into them at second order).
  double x[6] = {0, 0, 0, 0, 0, 0};
  std::vector<int> schedule;
  for (int level = options.num_scales - 1; level > 0; --level) schedule.push_back(level);
  for (int pass = 0; pass < options.final_passes; ++pass) schedule.push_back(0);
  for (size_t stage = 0; stage < schedule.size(); ++stage) {
    const int level = schedule[stage];
    const Pose start = out.T;
    const internal::Vector6d before = Eigen::Map<const internal::Vector6d>(x);
    // Points, their reference pixels and their visibility follow the current estimate.
    const std::vector<PointTrack> tracks = PickPoints(seq, w, start, options);
    const double spacing = options.patch_spacing * std::ldexp(1.0, level);
    Costs costs = MakeCosts(seq, w, tracks, start, level, spacing);
    std::vector<bool> keep(costs.size(), true);
    int outliers = 0;
    if (level == 0 && options.outlier_residual > 0) {
      const internal::CostLandscape l = internal::SampleLandscape(
          costs, start, LandscapeSteps(), options.loss_scale, 1, -1, options.num_threads);
      const double limit = options.outlier_residual * options.outlier_residual;
      for (size_t i = 0; i < keep.size(); ++i) {
        keep[i] = l.min_squared_norm[i] <= limit;
        outliers += keep[i] ? 0 : 1;
      }
    }
    problem = std::make_unique<ceres::Problem>(problem_options);
    problem->AddParameterBlock(x, 6);
    if (static_cast<int>(fixed_axes.size()) == 6) {
      problem->SetParameterBlockConstant(x);
    } else if (!fixed_axes.empty()) {
      problem->SetManifold(x, new ceres::SubsetManifold(6, fixed_axes));
    }
    int residuals = 0;
    for (size_t i = 0; i < costs.size(); ++i) {
      if (!keep[i]) continue;
      auto* cost =
          new ceres::AutoDiffCostFunction<internal::ExtrinsicChangeCost, internal::kPatchSize, 6>(
              new internal::ExtrinsicChangeCost(std::move(costs[i]), initial));
      problem->AddResidualBlock(cost, &loss, x);
      ++residuals;
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    solver.max_num_iterations = options.max_iterations;
    solver.num_threads = threads;
    solver.function_tolerance = 1e-8;
    solver.parameter_tolerance = 1e-10;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    if (static_cast<int>(fixed_axes.size()) < 6) ceres::Solve(solver, problem.get(), &summary);
    out.iterations += static_cast<int>(summary.iterations.size());
    out.num_points = static_cast<int>(tracks.size());
    out.num_residuals = residuals;
    out.num_outliers = outliers;
    const internal::Vector6d solved = Eigen::Map<const internal::Vector6d>(x);
    out.T = internal::OffsetExtrinsic(initial, solved);
    const Eigen::Matrix<double, 6, 1> change = ExtrinsicDifference(out.T, start);
    LogDebug(StrCat("calib: level ", level, ": ", tracks.size(), " points, ", residuals,
                    " residuals (", outliers, " outliers dropped), cost ", summary.initial_cost,
                    " -> ", summary.final_cost, " in ", summary.iterations.size(),
                    " iterations; moved ", change.head<3>().norm() / kDegree, " deg, ",
                    change.tail<3>().norm() * 100, " cm"));
    if (level > 0) continue;
    if (change.head<3>().norm() < kConvergedRotation &&
        change.tail<3>().norm() < kConvergedTranslation) {
      break;
    }
    // A pass that followed another one moves only part of the way to its solution when more
    // passes follow (see kPassRelaxation); the last pass keeps its solution, which the covariance
    // below describes.
    if (stage > 0 && schedule[stage - 1] == 0 && stage + 1 < schedule.size()) {
      Eigen::Map<internal::Vector6d> relaxed(x);
      relaxed = before + kPassRelaxation * (solved - before);
      out.T = internal::OffsetExtrinsic(initial, relaxed);
    }
  }
  // Uncertainty at the finest level: the parameters are the change itself (rotation vector on the
  // camera side, translation), so the ambient covariance is in the reported units; held axes get
  // zeros.
  if (static_cast<int>(fixed_axes.size()) == 6) return out;
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.num_threads = threads;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  if (covariance.Compute(blocks, problem.get())) {
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> ambient;
    covariance.GetCovarianceBlock(x, x, ambient.data());
    double cost = 0;
    problem->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    const int free_axes = 6 - static_cast<int>(fixed_axes.size());
    const double variance = 2 * cost / std::max(1, out.num_residuals - free_axes);
    out.covariance = variance * ambient;
    out.covariance_valid = true;
  }
  return out;
}

}  // namespace

RefinementResult RefineLidarCamera(const Sequence& seq, const Pose& initial,
                                   const LidarCameraOptions& options) {
  const Timer timer;
  const Workspace w = Prepare(seq, options);
  RefinementResult result;
  result.initial_T_camera_lidar = initial;
  result.num_scans = static_cast<int>(w.scans.size());
  result.before = Score(seq, w, initial, options);

  // Which axes move: every one at first (a start a degree off lies outside the basin of the
  // finest scale, where the cost's curvature says nothing), then those the cost pins down at the
  // solution, until the set settles.
  internal::Vector6d joint_rise, coupling;
  std::vector<bool> fixed(6, false);
  Solution solution;
  internal::CostLandscape landscape;
  std::vector<bool> seen;
  for (int round = 1;; ++round) {
    solution = Solve(seq, w, initial, fixed, options);
    result.rounds = round;
    landscape = LandscapeAt(seq, w, solution.T, options);
    seen = internal::ObservableAxes(landscape, options.min_cost_rise, options.max_coupling,
                                    &joint_rise, &coupling);
    const internal::Vector6d alone = internal::AxisRise(landscape);
    LogDebug(StrCat("calib: solve ", round, ": cost rise per axis alone ", alone(0), " ", alone(1),
                    " ", alone(2), " ", alone(3), " ", alone(4), " ", alone(5), ", jointly ",
                    joint_rise(0), " ", joint_rise(1), " ", joint_rise(2), " ", joint_rise(3), " ",
                    joint_rise(4), " ", joint_rise(5)));
    if (!options.fix_unobservable) break;
    std::vector<bool> next(6);
    for (int a = 0; a < 6; ++a) next[a] = !seen[a];
    if (next == fixed) break;
    // The last round holds every axis that either set held, and its solution is final.
    if (round + 1 == kMaxRounds) {
      for (int a = 0; a < 6; ++a) fixed[a] = fixed[a] || next[a];
      solution = Solve(seq, w, initial, fixed, options);
      result.rounds = round + 1;
      landscape = LandscapeAt(seq, w, solution.T, options);
      internal::ObservableAxes(landscape, options.min_cost_rise, options.max_coupling, &joint_rise,
                               &coupling);
      break;
    }
    fixed = next;
  }
  result.T_camera_lidar = solution.T;
  const Eigen::Matrix<double, 6, 1> change =
      ExtrinsicDifference(result.T_camera_lidar, result.initial_T_camera_lidar);
  result.rotation_change = change.head<3>();
  result.translation_change = change.tail<3>();
  result.covariance = solution.covariance;
  result.sigma = result.covariance.diagonal().cwiseMax(0).cwiseSqrt();
  result.covariance_valid = solution.covariance_valid;
  for (int a = 0; a < 6; ++a) {
    result.observable[a] = options.fix_unobservable ? !fixed[a] : seen[a];
    result.joint_rise(a) = result.observable[a] ? joint_rise(a) : 0.0;
    result.coupling(a) = result.observable[a] ? coupling(a) : 0.0;
  }
  result.axis_rise = internal::AxisRise(landscape);
  result.num_points = solution.num_points;
  result.num_residuals = solution.num_residuals;
  result.num_outliers = solution.num_outliers;
  result.iterations = solution.iterations;
  result.after = Score(seq, w, result.T_camera_lidar, options);
  result.seconds = timer.Seconds();
  return result;
}

}  // namespace urbanmvs::calib
