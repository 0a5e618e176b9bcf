// LiDAR-to-camera extrinsic from the data of a drive: refinement and a quick check.
//
// A LiDAR point of the scan recorded with frame s lands, through the extrinsic T_camera_lidar and
// the known camera poses, at one world point; the images of the frames around s, and the stereo
// partner of frame s when the sequence has one, see that point at its projections. With the right
// extrinsic the point lies on the surface every camera sees, so the images agree there; with a
// wrong one it floats off the surface and each camera sees another spot behind it (parallax), so
// the images disagree. RefineLidarCamera minimises that photometric disagreement over the 6
// degrees of freedom of T_camera_lidar with Ceres:
//  - points are picked where the image of frame s has texture (a flat patch constrains nothing),
//    one per grid cell drawn at random so that they cover the image and do not sit on the
//    gradient maxima of the current extrinsic (which would bias the solution towards it), within
//    a depth range (far points have too little parallax), on a surface that the scan shows flat;
//  - a point hidden in a frame (behind a nearer point of the scan, seen from that camera) is not
//    compared there, nor one the camera of frame s cannot see (the LiDAR sits higher);
//  - residual: the point's pixel in image s is held fixed while the extrinsic moves the scan's
//    surface (the plane fitted around the point): the rays of a 3 x 3 patch around that pixel
//    meet the plane, and image j is sampled where it sees those surface points; both patches have
//    their mean removed (an exposure offset does not count) and are subtracted. A fixed
//    reference pixel keeps the cost unbiased (points cannot lower it by sliding onto flat image
//    areas). Images are sampled by ceres::BiCubicInterpolator on a Gaussian scale space (coarse
//    to fine, points re-picked and visibility recomputed at each scale, the finest solved a few
//    times until the points picked for the estimate reproduce it); robust (Huber) loss against
//    outliers (moving objects, reflections, misjudged occlusion), and at the finest scale the
//    pairs whose residual stays large wherever a nearby extrinsic puts them are dropped;
//  - the unknown is the change of T_camera_lidar from a pass's start, a rotation vector (camera
//    side) and a translation, so that single camera axes can be held (ceres::SubsetManifold);
//    ceres::Covariance at the solution gives RefinementResult::sigma.
// What can be observed depends on the scene: a point moved along the surface it lies on stays
// consistent, so on a straight road lined with walls a translation along the road is weakly
// constrained (only surfaces facing the car see it, and the driving motion gives them little
// parallax: the stereo partners' sideways baseline gives them more). `sigma` is a poor guide to
// that (a lower bound: on KITTI the estimates from quarters of a drive spread several times more
// than their sigma), so the refinement measures it from the cost itself: its curvature along each
// axis at the solution, sampled at the steps of `calib check`, with the other axes free to trade
// against it (LidarCameraOptions::min_cost_rise). The axes the drive does not show keep their
// starting value and are reported as not observable.
//
// Axes are those of the camera (x right, y down, z forward): the rotation change is the rotation
// vector of R_new R_old^T, the translation change is t_new - t_old (where the LiDAR's origin sits
// in camera coordinates).
#pragma once

#include <string>

#include <Eigen/Core>

#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::calib {

struct LidarCameraOptions {
  // ---- Which data -----------------------------------------------------------------------------
  // Scans used: every scan_step-th scan of the sequence (>= 1), at most max_scans of them spread
  // evenly over it (>= 1). Every frame within neighbor_frames of a used scan needs its image.
  // Each scan adds points on other surfaces: on the synthetic street, 12 of its 16 scans leave
  // the forward translation off by 1-1.4 cm where all 16 recover it to 0.3 cm.
  int scan_step = 1;
  int max_scans = 16;
  // Frames before and after a scan's own frame into which its points are projected, >= 0 (0:
  // the stereo partners only).
  int neighbor_frames = 2;
  // Also compare each scan with the stereo partner of its own frame (Sequence::right_frames, when
  // the sequence has them; ignored otherwise): taken at the same instant, so no error of the
  // poses, of the timing or of the scan's motion compensation enters, and from a sideways
  // baseline, which gives parallax to the surfaces ahead (the driving motion gives them almost
  // none): it is what pins down the forward translation (synthetic street: 0.1-1.0 cm without,
  // 0.2-0.3 cm with).
  bool stereo = true;

  // ---- Points ---------------------------------------------------------------------------------
  int points_per_scan = 1500;  // points kept per scan, >= 1
  // Pixels (full resolution): at most one point per grid cell of this size, drawn at random among
  // the textured ones, >= 1. Dense points average the LiDAR's range noise over more planes (the
  // translation is only as good as the surfaces' depths): on the synthetic street 8 leaves up to
  // 1.1 cm along z, 4 at most 0.3 cm.
  int grid_cell = 4;
  double min_depth = 3.0;   // metres, depth in the scan's own camera, > 0
  double max_depth = 35.0;  // metres, > min_depth
  // Grey levels per pixel: least texture at a point's projection in its own frame, >= 0; the
  // texture is the root of the squared image gradient averaged over a Gaussian window of
  // texture_window pixels (full resolution, > 0), wider than the points move between iterations.
  double min_gradient = 6.0;
  double texture_window = 4.0;
  // Pixels from the image border within which projections do not count (finest level), >= 0.
  int border = 4;
  // The surface around a point is the plane fitted to the scan's points that project within
  // normal_radius pixels (finest level, >= 1) and lie within normal_distance times its depth
  // (> 0); points whose neighbours are too few, on one ring only or not flat are dropped (edges,
  // foliage), and so are planes seen at a cosine below min_view_cosine (in [0, 1)) from the camera.
  int normal_radius = 6;
  double normal_distance = 0.15;
  double min_view_cosine = 0.05;

  // ---- Occlusion ------------------------------------------------------------------------------
  // A point is hidden in a frame if another point of its scan projects within occlusion_radius
  // pixels (finest level, >= 0) and is nearer by more than occlusion_tolerance of its depth
  // (in (0, 1)): the LiDAR rings on the road are a few pixels apart and their depth grows fast,
  // so the tolerance must exceed that growth.
  int occlusion_radius = 3;
  double occlusion_tolerance = 0.2;

  // ---- Images ---------------------------------------------------------------------------------
  // The images are used at the resolution halved image_level times (0 = full), in [0, 4]. Pixel
  // sizes of the options are given at full resolution and scaled. 1 suits KITTI-sized images
  // (1226 x 370 -> 613 x 185, the tested setting; `calib check`'s default --max-score is measured
  // there).
  int image_level = 1;
  // Scales solved coarse to fine, in [1, 6]: scale l blurs the images by blur_sigma * 2^l pixels
  // (finest: blur_sigma, in [0, 5]) and spaces the patch by patch_spacing * 2^l. Blur widens the
  // basin of the photometric cost without shrinking the images: what the extrinsic changes is the
  // parallax between frames, a pixel or two, which a downsampled pyramid would wash out.
  int num_scales = 3;
  double blur_sigma = 0.5;

  // Pixels of the level solved: grid step of the 3 x 3 patch compared around each point, (0, 8].
  double patch_spacing = 1.5;

  // ---- Solver ---------------------------------------------------------------------------------
  // Grey levels: Huber scale on the norm of a patch's residual (9 differences of zero-mean
  // samples), > 0; pairs beyond it count linearly (moving objects, misjudged occlusion).
  double loss_scale = 30.0;
  int max_iterations = 50;  // Levenberg-Marquardt iterations per pyramid level, >= 1
  // Solves of the finest scale, in [1, 10]. Each pass re-picks the points, their reference pixels
  // and their visibility at the previous pass's estimate (the first one starts from a blurred
  // scale's estimate, a centimetre or two off); every pass but the first and the last goes only
  // half way to its solution (full steps oscillate along the weak yaw / sideways direction), and
  // they stop once one moves the extrinsic by less than 0.005 degree and 0.5 mm. On the synthetic
  // street 1 pass leaves up to 0.6 cm along x and z, the 5 starts 0.2 cm apart; 4 passes at most
  // 0.3 cm, the starts 0.06 cm apart.
  int final_passes = 4;
  int num_threads = 0;  // <= 0: DefaultNumThreads()

  // ---- What the drive shows -------------------------------------------------------------------
  // An axis is observable where the cost, sampled as `calib check` samples it (steps of 0.25 deg /
  // 2.5 cm, points fixed), rises by at least min_cost_rise of itself two steps along the axis once
  // the other observable axes re-adjust (the curvature matrix's 1 / (H^-1)_aa, so an axis the
  // drive trades against another one, yaw against a sideways shift, does not count as seen), > 0.
  // A flat axis lets any small bias of the cost move the optimum far. 0.004 lies between the
  // synthetic street's forward axis (0.56 %, recovered to 0.3 cm) and KITTI odometry 04's x and z
  // (0.26 % and 0.06 %: x lands 7 cm from KITTI's value from every start, z anywhere in -3 ..
  // +8 cm). With fix_unobservable the refinement holds the other axes at their starting value
  // (ceres::SubsetManifold) and reports them as not observable: a first solve frees every axis
  // (a start a degree off lies outside the finest scale's basin), then the set measured at each
  // solution is held from the start until it settles.
  double min_cost_rise = 0.004;
  // An axis that a flat (held) one pulls by more than this many steps per step (the shift of its
  // optimum when the held axis is off, from the curvature matrix) is held too: it would follow
  // the held axis's error, whatever its own curvature, > 0. Measured pulls: the yaw's from x 0.37
  // on KITTI 04 (frames 0-20; x held 5 cm off moved the yaw by 0.54 deg) and 0.33 on the drive
  // 0009 sample, the other axes at most 0.07. 0.25 would hold both yaws, and on drive 0009 move
  // y by 4.8 cm instead (the images put that yaw a degree from KITTI's, and y follows it), so
  // the pull is reported (RefinementResult::coupling) and only a stronger one holds an axis.
  double max_coupling = 0.5;
  bool fix_unobservable = true;
  // Grey levels: a (point, frame) pair whose residual norm stays above this at every sample of
  // the cost around a finest pass's start (there and one step either way along each axis) is
  // dropped from that pass: no extrinsic nearby explains it (a moving object, an occlusion the scan
  // misjudged), and the Huber loss alone still lets many of them pull; 0 keeps every pair.
  double outlier_residual = 60.0;
  // neighbor_frames for poses from GPS/IMU (KITTI raw's OXTS records; see ForGnssPoses) where the
  // stereo partners are loaded: such poses err by centimetres and tenths of a degree between
  // frames, which enter the comparisons with neighbouring frames but not those with the stereo
  // partner, taken at the same instant; -1 keeps neighbor_frames.
  int gnss_neighbor_frames = 0;

  bool Check(std::string* error) const;
};

// The config's `calib:` section mirrors LidarCameraOptions key for key (see io/config.h).
template <class V>
void VisitFields(LidarCameraOptions& o, V& v) {
  v("scan_step", o.scan_step);
  v("max_scans", o.max_scans);
  v("neighbor_frames", o.neighbor_frames);
  v("stereo", o.stereo);
  v("points_per_scan", o.points_per_scan);
  v("grid_cell", o.grid_cell);
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("min_gradient", o.min_gradient);
  v("texture_window", o.texture_window);
  v("border", o.border);
  v("normal_radius", o.normal_radius);
  v("normal_distance", o.normal_distance);
  v("min_view_cosine", o.min_view_cosine);
  v("occlusion_radius", o.occlusion_radius);
  v("occlusion_tolerance", o.occlusion_tolerance);
  v("image_level", o.image_level);
  v("num_scales", o.num_scales);
  v("blur_sigma", o.blur_sigma);
  v("patch_spacing", o.patch_spacing);
  v("loss_scale", o.loss_scale);
  v("max_iterations", o.max_iterations);
  v("final_passes", o.final_passes);
  v("num_threads", o.num_threads);
  v("min_cost_rise", o.min_cost_rise);
  v("max_coupling", o.max_coupling);
  v("fix_unobservable", o.fix_unobservable);
  v("outlier_residual", o.outlier_residual);
  v("gnss_neighbor_frames", o.gnss_neighbor_frames);
}

// `options` for a sequence whose poses come from GPS/IMU: neighbor_frames becomes
// gnss_neighbor_frames (unless -1) when the sequence has stereo partners and options.stereo.
LidarCameraOptions ForGnssPoses(const LidarCameraOptions& options, const Sequence& seq);

// How well the images agree at the projections of the LiDAR points, for one extrinsic: the points
// are picked (gradient, occlusion) for that extrinsic at the finest level, as the refinement does.
struct ConsistencyScore {
  // Mean over every (point, frame) pair of the zero-mean normalised cross-correlation of the 3 x 3
  // patches around the point's projections in its own frame and in the other frame: 1 = they
  // agree; a wrong extrinsic samples unrelated texture and lowers it. Insensitive to a change of
  // exposure between frames.
  double correlation = 0;
  double mean_abs_difference = 0;  // grey levels, mean |I_j - I_s| at the points' projections
  int num_points = 0;
  int num_pairs = 0;
};

struct RefinementResult {
  Pose initial_T_camera_lidar = Pose::Identity();
  Pose T_camera_lidar = Pose::Identity();  // refined
  // The change, camera axes: rotation vector of R_new R_initial^T (radians) and t_new - t_initial
  // (metres).
  Eigen::Vector3d rotation_change = Eigen::Vector3d::Zero();
  Eigen::Vector3d translation_change = Eigen::Vector3d::Zero();
  // Covariance of [rotation (radians, a small rotation applied on the camera side), translation
  // (metres)] at the solution, from ceres::Covariance scaled by the residuals' variance. It treats
  // the residuals as independent, so it is a lower bound on the real uncertainty.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> sigma = Eigen::Matrix<double, 6, 1>::Zero();  // sqrt(diagonal)
  bool covariance_valid = false;  // false if ceres::Covariance found the problem rank deficient
  // Per axis (rotation x, y, z, translation x, y, z): whether the drive pins it down at the
  // solution (LidarCameraOptions::min_cost_rise); with fix_unobservable an axis that is not stays
  // at its starting value. The rise of the cost two steps (0.25 deg / 2.5 cm each) along the axis
  // relative to the cost, that axis alone and with the other observable axes re-adjusted (0 where
  // not observable): the curvature of the problem itself, where `sigma` is the local
  // linearisation at the optimum.
  bool observable[6] = {true, true, true, true, true, true};
  Eigen::Matrix<double, 6, 1> axis_rise = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> joint_rise = Eigen::Matrix<double, 6, 1>::Zero();
  // Per observable axis, the most a held axis pulls it (steps per step; 0 where none is held or
  // the axis is not observable), at the solution.
  Eigen::Matrix<double, 6, 1> coupling = Eigen::Matrix<double, 6, 1>::Zero();
  int num_outliers = 0;     // pairs dropped from the last finest pass (outlier_residual)
  int rounds = 0;           // solves until the observable axes settled
  ConsistencyScore before;  // at initial_T_camera_lidar
  ConsistencyScore after;   // at T_camera_lidar
  int num_scans = 0;
  int num_points = 0;     // points of the finest level's problem
  int num_residuals = 0;  // (point, frame) pairs of the finest level's problem
  int iterations = 0;     // over all levels
  double seconds = 0;     // wall time of the whole refinement
};

// Refines T_camera_lidar (LiDAR -> the frames' camera) from `initial`. The sequence needs poses,
// images and one scan per frame; its right frames (with images), when present, add the stereo
// comparisons (LidarCameraOptions::stereo). Throws std::invalid_argument for bad options and
// InputError (naming seq.source) for a sequence without scans or images, with too few usable
// points, or without right frames when neighbor_frames is 0.
RefinementResult RefineLidarCamera(const Sequence& seq, const Pose& initial,
                                   const LidarCameraOptions& options = {});

// The consistency of the images for T_camera_lidar (the same points and measure as the
// refinement's before/after scores). Same requirements and errors as RefineLidarCamera.
ConsistencyScore ScoreLidarCamera(const Sequence& seq, const Pose& T_camera_lidar,
                                  const LidarCameraOptions& options = {});

// The photometric cost along one axis of the extrinsic around a given value: the mean robust cost
// of the refinement's residuals (points, reference pixels and visibility picked once, at the given
// extrinsic, finest scale) at offsets -2h, -h, 0, h, 2h along the axis. Where the images put the
// axis: the vertex of the parabola through the five costs when it is a minimum within the sampled
// range, else the lowest sample (at an end of the range: the optimum lies beyond it). An axis whose
// cost changes by less than kMinRelativeChange over the range is not observable in this drive (a
// move along it slides the points along the surfaces they lie on).
struct AxisProfile {
  static constexpr double kMinRelativeChange = 0.01;
  double step = 0;  // h: radians (rotation axes) or metres (translation axes)
  double cost[5] = {0, 0, 0, 0, 0};
  double relative_change = 0;  // (max - min) / cost at 0
  double optimum = 0;          // radians or metres from the given value
  bool beyond = false;         // the optimum lies beyond the sampled range (sign of `optimum`)
  bool Observable() const { return relative_change >= kMinRelativeChange; }
};

// The six profiles (rotation x, y, z, then translation x, y, z; camera axes as above).
struct ExtrinsicProfile {
  AxisProfile axes[6];
  int num_points = 0;
  int num_residuals = 0;
};

// Profiles of the cost around T_camera_lidar with steps of `rotation_step` radians and
// `translation_step` metres (> 0). Same requirements and errors as RefineLidarCamera.
ExtrinsicProfile ProfileLidarCamera(const Sequence& seq, const Pose& T_camera_lidar,
                                    double rotation_step, double translation_step,
                                    const LidarCameraOptions& options = {});

// Rotation vector of R_a R_b^T (radians) and t_a - t_b, camera axes: the per-axis difference of two
// extrinsics as RefinementResult reports changes.
Eigen::Matrix<double, 6, 1> ExtrinsicDifference(const Pose& a, const Pose& b);

}  // namespace urbanmvs::calib
