// urbanmvs calib refine-lidar|check DATASET: the LiDAR-to-camera extrinsic of a drive, from its own
// images, poses and scans (urbanmvs/calib/lidar_camera.h). `refine-lidar` refines it and writes the
// refined rig; `check` scores the current one and fails (exit code 3) when the images disagree,
// so that a pipeline can refuse a badly calibrated drive.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "args.h"
#include "config_sections.h"
#include "urbanmvs/calib/kitti_rig.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/calib/rig.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"

namespace urbanmvs::cli {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;
// Default --max-score: 1 - mean correlation above which `check` fails. Measured with the default
// options (stereo partners on) on KITTI odometry 04 (all 51 frames): 0.124 with KITTI's extrinsic;
// rotated by 1 degree about the camera's x axis (pitch) 0.294, about z (roll) 0.172, about y (yaw)
// with 5 cm along x 0.144, 10 cm along x alone 0.128. So the check refuses a pitch or roll error of
// a degree, but yaw and translation errors of that size only show up in `refine-lidar`. The
// synthetic street: 0.136 true, 0.196-0.292 off by 2 degrees / 10 cm. Other cameras and scenes may
// need their own value.
constexpr double kDefaultMaxScore = 0.16;
// Steps of check's per-axis profile: a quarter of the errors it is meant to show (1 degree, 10 cm),
// so that an error of that size puts the optimum at or beyond the sampled range.
constexpr double kProfileRotationStep = 0.25 * kDegree;
constexpr double kProfileTranslationStep = 0.025;
const char* const kAxisNames[6] = {"rot x (right)", "rot y (down)", "rot z (fwd)",
                                   "trans x",       "trans y",      "trans z"};
const char* const kRefineAxisNames[6] = {"rot x (right)",   "rot y (down)",   "rot z (forward)",
                                         "trans x (right)", "trans y (down)", "trans z (forward)"};
// `check` exits with this when the score is above --max-score (1 and 2 are errors and usage).
constexpr int kCheckFailed = 3;

const char kUsage[] =
    "usage: urbanmvs calib refine-lidar DATASET [--out RIG.yaml] [--config FILE] [--frames A:B]\n"
    "       urbanmvs calib check DATASET [--max-score X] [--config FILE] [--frames A:B]\n"
    "  (both: [--perturb rx,ry,rz,tx,ty,tz])\n"
    "\n"
    "The LiDAR-to-camera extrinsic of a KITTI odometry or raw folder (images, poses and scans),\n"
    "judged by the images themselves: LiDAR points projected into neighbouring frames must land "
    "on\n"
    "the same texture (photometric consistency; urbanmvs/calib/lidar_camera.h).\n"
    "\n"
    "  refine-lidar   refines T_camera_lidar with Ceres from the dataset's calibration; prints "
    "the\n"
    "                 correction per axis, its standard deviation, whether the drive shows the\n"
    "                 axis (the cost's rise 0.5 deg / 5 cm along it, alone and with the other\n"
    "                 axes free, and the pull of the held axes on it; an axis it does not show\n"
    "                 is held at its value) and the score\n"
    "                 before and after, and writes the sensor rig with the refined LiDAR pose\n"
    "                 (--out). With GPS/IMU poses (KITTI raw) and a right camera it compares\n"
    "                 the scans with their stereo partners alone (calib.gnss_neighbor_frames).\n"
    "  check          prints the score of the dataset's extrinsic: 1 - the mean correlation of "
    "the\n"
    "                 images at the LiDAR points (0 = perfect); exits with 3 if it is above\n"
    "                 --max-score. On KITTI it refuses a pitch or roll error of 1 degree;\n"
    "                 yaw and translation errors of that size need refine-lidar to show.\n"
    "                 Then, per axis, where the images put it (the optimum of the cost within\n"
    "                 +-0.5 deg / +-5 cm, or beyond), or that the drive does not show it;\n"
    "                 it also exits with 3 if an axis the drive shows lies beyond.\n"
    "                 Without a right camera it compares neighbouring frames alone.\n"
    "\n"
    "  --out RIG.yaml   rig YAML to write (refine-lidar; default: print the correction only)\n"
    "  --max-score X    check: largest accepted score, in [0, 2] (default 0.16)\n"
    "  --config FILE    YAML with a calib: section (configs/default.yaml lists its keys)\n"
    "  --frames A:B     frame numbers A to B inclusive (default all)\n"
    "  --perturb rx,ry,rz,tx,ty,tz\n"
    "                   move the dataset's extrinsic first (degrees, cm; camera axes x right,\n"
    "                   y down, z forward): what the check and the refinement make of an error\n";

struct Input {
  Sequence seq;
  calib::Rig rig;
  calib::LidarCameraOptions options;
  std::string camera;       // the rig's name of the frames' camera, "cam2"
  bool gnss_poses = false;  // the poses come from GPS/IMU (a KITTI raw drive's OXTS records)
};

// "rx,ry,rz,tx,ty,tz": degrees and centimetres, camera axes.
Eigen::Matrix<double, 6, 1> ParsePerturbation(const std::string& text) {
  Eigen::Matrix<double, 6, 1> d;
  std::stringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (n >= 6 || item.empty() || *end != '\0' || !std::isfinite(v) || std::abs(v) > 90) {
      throw UsageError(
          "--perturb: expected six numbers rx,ry,rz,tx,ty,tz (degrees, cm; each "
          "within +-90), got '" +
          text + "'");
    }
    d(n++) = v;
  }
  if (n != 6) {
    throw UsageError("--perturb: expected six numbers rx,ry,rz,tx,ty,tz (degrees, cm), got '" +
                     text + "'");
  }
  return d;
}

Input Load(const Args& args) {
  if (args.Positional().size() != 2) throw UsageError("expected one DATASET folder (see --help)");
  const std::string path = args.Positional()[1];
  Input in;
  const io::Config config =
      args.Has("config") ? io::Config::Load(args.Get("config")) : io::Config();
  config.Read("calib", &in.options);
  config.CheckNoUnusedKeys(ConfigSections());
  std::string error;
  if (!in.options.Check(&error)) FailOptions(config, "calib", error);
  io::DatasetOptions dataset;
  dataset.format = io::DetectDatasetFormat(path);
  in.gnss_poses = dataset.format == io::DatasetFormat::kKittiRaw;
  const auto [first, last] = args.GetRange("frames", {0, -1});
  dataset.first_frame = first;
  dataset.last_frame = last;
  dataset.grey = true;
  dataset.load_scans = true;
  // The same-instant stereo partners of the scans, where the recording has a second camera.
  dataset.load_right = in.options.stereo && io::HasRightCamera(path, dataset);
  std::printf("reading the rig of %s\n", path.c_str());
  std::fflush(stdout);
  in.rig = calib::ReadDatasetRig(path);
  in.camera = calib::KittiCameraName(dataset.camera);
  in.rig.Require(in.camera, calib::SensorKind::kCamera);
  in.rig.Require(calib::kKittiLidar, calib::SensorKind::kLidar);
  std::printf("reading frames, poses and scans\n");
  std::fflush(stdout);
  in.seq = io::ReadDataset(path, dataset);
  if (!in.seq.has_lidar_extrinsic) throw InputError(path, "no LiDAR-to-camera extrinsic");
  std::printf("%d frames, %zu scans\n", in.seq.size(), in.seq.scans.size());
  if (args.Has("perturb")) {
    const Eigen::Matrix<double, 6, 1> d = ParsePerturbation(args.Get("perturb"));
    Pose& T = in.seq.T_camera_lidar;
    const Eigen::Vector3d r = d.head<3>() * kDegree;
    if (r.norm() > 0) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()) * T.linear();
    T.translation() += d.tail<3>() / 100;
    std::printf("extrinsic perturbed by rotation (%g, %g, %g) deg, translation (%g, %g, %g) cm\n",
                d(0), d(1), d(2), d(3), d(4), d(5));
  }
  return in;
}

void PrintScore(const char* label, const calib::ConsistencyScore& s) {
  std::printf(
      "%-8s score %.4f (correlation %.4f, mean |difference| %.2f grey levels; %d points, "
      "%d pairs)\n",
      label, 1 - s.correlation, s.correlation, s.mean_abs_difference, s.num_points, s.num_pairs);
}

// Where the photometric cost puts each axis around the extrinsic (calib::ProfileLidarCamera).
void PrintProfile(const calib::ExtrinsicProfile& p) {
  std::printf(
      "\nper axis, where the images put it (cost sampled at -2, -1, 0, +1, +2 steps of %.2f deg / "
      "%.1f cm):\n",
      kProfileRotationStep / kDegree, kProfileTranslationStep * 100);
  std::printf("%-14s %16s %14s\n", "axis", "optimum", "cost change");
  for (int a = 0; a < 6; ++a) {
    const calib::AxisProfile& axis = p.axes[a];
    const double unit = a < 3 ? kDegree : 0.01;
    const char* unit_name = a < 3 ? "deg" : "cm";
    char optimum[64];
    if (!axis.Observable()) {
      std::snprintf(optimum, sizeof(optimum), "not observable");
    } else if (axis.beyond) {
      std::snprintf(optimum, sizeof(optimum), "%s %+.2f %s", axis.optimum < 0 ? "<" : ">",
                    axis.optimum / unit, unit_name);
    } else {
      std::snprintf(optimum, sizeof(optimum), "%+.2f %s", axis.optimum / unit, unit_name);
    }
    std::printf("%-14s %16s %13.1f%%\n", kAxisNames[a], optimum, 100 * axis.relative_change);
  }
}

int RefineLidar(const Args& args) {
  const Input in = Load(args);
  calib::LidarCameraOptions options = in.options;
  if (in.gnss_poses) {
    options = calib::ForGnssPoses(in.options, in.seq);
    if (options.neighbor_frames != in.options.neighbor_frames) {
      std::printf(
          "poses from GPS/IMU and a right camera: the scans are compared with %d neighbouring "
          "frames and their stereo partners (calib.gnss_neighbor_frames)\n",
          options.neighbor_frames);
    }
  }
  if (options.stereo && !in.seq.HasRight()) {
    std::printf(
        "no right camera: the scans are compared with the neighbouring frames alone (their "
        "poses' errors enter)\n");
  }
  std::printf("refining T_camera_lidar (Ceres; coarse to fine over %d scales)\n",
              options.num_scales);
  std::fflush(stdout);
  const calib::RefinementResult r =
      calib::RefineLidarCamera(in.seq, in.seq.T_camera_lidar, options);
  std::printf(
      "%d scans, %d points, %d residuals (%d outliers dropped), %d iterations, %d solves, "
      "%.1f s\n",
      r.num_scans, r.num_points, r.num_residuals, r.num_outliers, r.iterations, r.rounds,
      r.seconds);
  // The cost's rise two steps (0.25 deg / 2.5 cm) along each axis at the solution: alone, and
  // with the other observable axes re-adjusted; and the most a held axis pulls it (steps per
  // step): what decides observability.
  std::printf("\n%-18s %10s %8s %5s  %-16s %7s %7s %6s\n", "axis", "change", "sigma", "unit",
              "observable", "rise", "joint", "pull");
  for (int a = 0; a < 6; ++a) {
    const bool rotation = a < 3;
    const double change =
        rotation ? r.rotation_change(a) / kDegree : r.translation_change(a - 3) * 100;
    const double sigma = r.sigma(a) / (rotation ? kDegree : 0.01);
    const char* held = options.fix_unobservable ? "no (held)" : "no";
    char joint[16] = "-", pull[16] = "-";
    if (r.observable[a]) {
      std::snprintf(joint, sizeof(joint), "%6.1f%%", 100 * r.joint_rise(a));
      std::snprintf(pull, sizeof(pull), "%6.2f", r.coupling(a));
    }
    std::printf("%-18s %10.*f %8.*f %5s  %-16s %6.1f%% %7s %6s\n", kRefineAxisNames[a],
                rotation ? 4 : 2, change, rotation ? 4 : 2, sigma, rotation ? "deg" : "cm",
                r.observable[a] ? "yes" : held, 100 * r.axis_rise(a), joint, pull);
  }
  if (!r.covariance_valid) std::printf("(covariance not available: rank deficient)\n");
  std::printf("\n");
  PrintScore("before:", r.before);
  PrintScore("after:", r.after);
  if (args.Has("out")) {
    calib::Rig rig = in.rig;
    rig.SetTransform(in.camera, calib::kKittiLidar, r.T_camera_lidar);
    calib::WriteRig(args.Get("out"), rig);
    std::printf("wrote %s\n", args.Get("out").c_str());
  }
  return 0;
}

int Check(const Args& args) {
  const double max_score = args.GetDouble("max-score", kDefaultMaxScore);
  if (!(max_score >= 0 && max_score <= 2)) throw UsageError("--max-score must be in [0, 2]");
  const Input in = Load(args);
  if (in.options.stereo && !in.seq.HasRight()) {
    std::printf(
        "no right camera: scoring against the neighbouring frames alone (their poses' errors "
        "enter the score)\n");
  }
  std::printf("scoring T_camera_lidar\n");
  std::fflush(stdout);
  const calib::ConsistencyScore s =
      calib::ScoreLidarCamera(in.seq, in.seq.T_camera_lidar, in.options);
  PrintScore("extrinsic:", s);
  const calib::ExtrinsicProfile profile = calib::ProfileLidarCamera(
      in.seq, in.seq.T_camera_lidar, kProfileRotationStep, kProfileTranslationStep, in.options);
  PrintProfile(profile);
  const double score = 1 - s.correlation;
  if (score > max_score) {
    std::printf(
        "FAIL: score %.4f > --max-score %.4f: the LiDAR extrinsic disagrees with the "
        "images (urbanmvs calib refine-lidar refines it)\n",
        score, max_score);
    return kCheckFailed;
  }
  // An axis the drive shows whose optimum lies beyond the sampled range: the extrinsic is off by
  // about twice the step or more along it, whatever the score (a degree of yaw scores 0.141 on
  // KITTI odometry 04, under the default --max-score).
  std::string off;
  for (int a = 0; a < 6; ++a) {
    if (profile.axes[a].Observable() && profile.axes[a].beyond)
      off += (off.empty() ? "" : ", ") + std::string(kAxisNames[a]);
  }
  if (!off.empty()) {
    std::printf(
        "FAIL: the images put %s beyond the sampled range (+-0.5 deg / +-5 cm): the LiDAR "
        "extrinsic is off along it (urbanmvs calib refine-lidar refines it)\n",
        off.c_str());
    return kCheckFailed;
  }
  std::printf(
      "OK: score %.4f <= --max-score %.4f, every axis the drive shows within +-0.5 deg / "
      "+-5 cm\n",
      score, max_score);
  return 0;
}

}  // namespace

int RunCalib(int argc, char** argv) {
  const Args args(argc, argv, {"out", "config", "frames", "max-score", "perturb"});
  if (args.Help() || args.Positional().empty()) {
    std::cout << kUsage;
    return args.Help() ? 0 : 2;
  }
  const std::string& sub = args.Positional()[0];
  if (sub == "refine-lidar") {
    if (args.Has("max-score")) throw UsageError("--max-score is for `calib check`");
    return RefineLidar(args);
  }
  if (sub == "check") {
    if (args.Has("out")) throw UsageError("--out is for `calib refine-lidar`");
    return Check(args);
  }
  throw UsageError("unknown subcommand '" + sub + "' (refine-lidar or check; see --help)");
}

}  // namespace urbanmvs::cli
