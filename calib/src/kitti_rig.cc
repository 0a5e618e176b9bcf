#include "urbanmvs/calib/kitti_rig.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "kitti_text.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::calib {

namespace fs = std::filesystem;

namespace {

constexpr int kOdometryDigits = 12;  // calib.txt: "7.070912000000e+02"
constexpr int kRawDigits = 6;        // calib_*.txt: "7.215377e+02"
// Largest rotation (radians) of a camera relative to the rig frame still written as KITTI's
// rectified P = K [I | t]: a converted rig has exactly none, a composed one rounding noise.
constexpr double kRectifiedTolerance = 1e-9;

constexpr const char kCamToCam[] = "calib_cam_to_cam.txt";
constexpr const char kVeloToCam[] = "calib_velo_to_cam.txt";
constexpr const char kImuToVelo[] = "calib_imu_to_velo.txt";

Pose Translation(const Eigen::Vector3d& t) {
  Pose pose = Pose::Identity();
  pose.translation() = t;
  return pose;
}

// A camera of the rig from a rectified projection P = K [I | t] (checked) and its image size.
RigSensor CameraFromProjection(const internal::KittiTextFile& file, const std::string& key, int k,
                               int width, int height) {
  const Eigen::Matrix<double, 3, 4> p = file.Matrix3x4(key);
  if (!(p(0, 0) > 0 && p(1, 1) > 0) || p(0, 1) != 0 || p(1, 0) != 0 || p(2, 0) != 0 ||
      p(2, 1) != 0 || p(2, 2) != 1) {
    throw InputError(file.path(),
                     file.Where(key) +
                         ": not a rectified projection K [I | t] (expected fx, fy > 0, "
                         "no skew and a third row (0, 0, 1, tz))");
  }
  RigSensor camera;
  camera.name = KittiCameraName(k);
  camera.kind = SensorKind::kCamera;
  camera.camera.width = width;
  camera.camera.height = height;
  camera.camera.fx = p(0, 0);
  camera.camera.fy = p(1, 1);
  camera.camera.cx = p(0, 2);
  camera.camera.cy = p(1, 2);
  // t = K^-1 p by back substitution; X_k = X_rig + t, so the camera sits at -t in the rig frame.
  const double tz = p(2, 3);
  const double ty = (p(1, 3) - p(1, 2) * tz) / p(1, 1);
  const double tx = (p(0, 3) - p(0, 2) * tz) / p(0, 0);
  camera.T_parent_sensor = Translation(-Eigen::Vector3d(tx, ty, tz));
  return camera;
}

// a * x + b * y, with a result that the rounding of the products and the sum cannot tell from zero
// set to zero: K t of a t read as K^-1 p gives back p up to that rounding, and a p of 0 must be
// written as 0.
double DotSnapped(double a, double x, double b, double y) {
  const double value = a * x + b * y;
  const double bound =
      8 * std::numeric_limits<double>::epsilon() * (std::abs(a * x) + std::abs(b * y));
  return std::abs(value) <= bound ? 0.0 : value;
}

// P = K [I | t] of a camera of the rig, which must be rectified relative to the rig frame.
Eigen::Matrix<double, 3, 4> ProjectionOf(const Rig& rig, int k) {
  const std::string name = KittiCameraName(k);
  const RigSensor& camera = rig.Require(name, SensorKind::kCamera);
  const Pose T_cam_rig = rig.RigFromSensor(name).inverse();
  const double angle = Eigen::AngleAxisd(T_cam_rig.linear()).angle();
  if (!((T_cam_rig.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
        kRectifiedTolerance)) {
    throw InputError(rig.source,
                     StrCat("camera '", name, "' is rotated by ", angle * 180 / M_PI,
                            " degrees relative to the rig frame: KITTI's P = K [I | t] needs "
                            "rectified cameras"));
  }
  const PinholeCamera& c = camera.camera;
  const Eigen::Vector3d t = T_cam_rig.translation();
  Eigen::Matrix<double, 3, 4> p;
  p << c.fx, 0, c.cx, DotSnapped(c.fx, t.x(), c.cx, t.z()),  //
      0, c.fy, c.cy, DotSnapped(c.fy, t.y(), c.cy, t.z()),   //
      0, 0, 1, t.z();
  return p;
}

std::string Line(const std::string& key, const Eigen::Matrix<double, 3, 4>& m, int digits) {
  double v[12];
  for (int i = 0; i < 12; ++i) v[i] = m(i / 4, i % 4);
  return key + ": " + internal::FormatNumbers(v, 12, digits) + "\n";
}

// The only LiDAR, or the one called "velodyne" among several; nullptr if the rig has none.
const RigSensor* KittiLidarOf(const Rig& rig) {
  const std::vector<std::string> lidars = rig.Names(SensorKind::kLidar);
  if (lidars.empty()) return nullptr;
  if (lidars.size() == 1) return rig.Find(lidars[0]);
  return &rig.Require(kKittiLidar, SensorKind::kLidar);
}

RigSensor Sensor(const std::string& name, SensorKind kind, const std::string& parent,
                 const Pose& T_parent_sensor) {
  RigSensor s;
  s.name = name;
  s.kind = kind;
  s.parent = parent;
  s.T_parent_sensor = T_parent_sensor;
  return s;
}

int ImageSizeValue(const internal::KittiTextFile& file, const std::string& key, double value) {
  if (!(value >= 1 && value <= 1e6 && value == std::floor(value))) {
    throw InputError(file.path(), StrCat(file.Where(key),
                                         ": image size must be a positive "
                                         "whole number of pixels (is ",
                                         value, ")"));
  }
  return static_cast<int>(value);
}

std::string PoseLines(const Pose& pose, int digits) {
  double r[9];
  for (int i = 0; i < 9; ++i) r[i] = pose.linear()(i / 3, i % 3);
  const Eigen::Vector3d t = pose.translation();
  return "R: " + internal::FormatNumbers(r, 9, digits) +
         "\nT: " + internal::FormatNumbers(t.data(), 3, digits) + "\n";
}

}  // namespace

std::string KittiCameraName(int k) { return "cam" + std::to_string(k); }

Rig ReadKittiOdometryRig(const std::string& calib_path, int width, int height) {
  const internal::KittiTextFile file(calib_path);
  Rig rig;
  rig.source = calib_path;
  for (int k = 0; k < 4; ++k) {
    rig.sensors.push_back(CameraFromProjection(file, "P" + std::to_string(k), k, width, height));
  }
  for (const char* key : {"Tr", "Tr_velo_to_cam"}) {
    if (!file.Has(key)) continue;
    rig.sensors.push_back(Sensor(kKittiLidar, SensorKind::kLidar, kRigFrame, file.PoseKey(key)));
    break;
  }
  ValidateRig(rig);
  return rig;
}

void WriteKittiOdometryRig(const std::string& calib_path, const Rig& rig) {
  ValidateRig(rig);
  std::string text;
  for (int k = 0; k < 4; ++k)
    text += Line("P" + std::to_string(k), ProjectionOf(rig, k), kOdometryDigits);
  if (const RigSensor* lidar = KittiLidarOf(rig)) {
    const Pose T_rig_lidar = rig.RigFromSensor(lidar->name);
    text += Line("Tr", T_rig_lidar.matrix().topRows<3>(), kOdometryDigits);
  }
  internal::WriteTextFileAtomically(calib_path, text);
}

Rig ReadKittiRawRig(const std::string& calib_dir) {
  const internal::KittiTextFile cam((fs::path(calib_dir) / kCamToCam).string());
  const internal::KittiTextFile velo((fs::path(calib_dir) / kVeloToCam).string());
  const internal::KittiTextFile imu((fs::path(calib_dir) / kImuToVelo).string());
  Rig rig;
  rig.source = calib_dir;
  for (int k = 0; k < 4; ++k) {
    const std::string size_key = "S_rect_0" + std::to_string(k);
    const std::vector<double> size = cam.Numbers(size_key, 2);
    rig.sensors.push_back(CameraFromProjection(cam, "P_rect_0" + std::to_string(k), k,
                                               ImageSizeValue(cam, size_key, size[0]),
                                               ImageSizeValue(cam, size_key, size[1])));
  }
  Pose T_rect_unrect = Pose::Identity();
  T_rect_unrect.linear() = cam.Rotation("R_rect_00");
  rig.sensors.push_back(
      Sensor(kKittiLidar, SensorKind::kLidar, kKittiUnrectifiedCamera0, velo.PoseKeys("R", "T")));
  rig.sensors.push_back(Sensor(kKittiImu, SensorKind::kImu, kKittiLidar, imu.PoseKeys("R", "T")));
  rig.sensors.push_back(
      Sensor(kKittiUnrectifiedCamera0, SensorKind::kFrame, kRigFrame, T_rect_unrect));
  ValidateRig(rig);
  return rig;
}

void WriteKittiRawRig(const std::string& calib_dir, const Rig& rig) {
  ValidateRig(rig);
  std::string cam;
  for (int k = 0; k < 4; ++k) {
    const std::string suffix = "_0" + std::to_string(k);
    const PinholeCamera& c = rig.Require(KittiCameraName(k), SensorKind::kCamera).camera;
    const double size[2] = {double(c.width), double(c.height)};
    cam += "S_rect" + suffix + ": " + internal::FormatNumbers(size, 2, kRawDigits) + "\n";
    if (k == 0) {
      rig.Require(kKittiUnrectifiedCamera0, SensorKind::kFrame);
      const Pose T_rect_unrect = rig.RigFromSensor(kKittiUnrectifiedCamera0);
      if (!(T_rect_unrect.translation().cwiseAbs().maxCoeff() <= 1e-12)) {
        throw InputError(rig.source, StrCat("frame '", kKittiUnrectifiedCamera0,
                                            "' is not at the rig origin: KITTI's R_rect_00 is a "
                                            "rotation only"));
      }
      double r[9];
      for (int i = 0; i < 9; ++i) r[i] = T_rect_unrect.linear()(i / 3, i % 3);
      cam += "R_rect_00: " + internal::FormatNumbers(r, 9, kRawDigits) + "\n";
    }
    cam += Line("P_rect" + suffix, ProjectionOf(rig, k), kRawDigits);
  }
  rig.Require(kKittiLidar, SensorKind::kLidar);
  rig.Require(kKittiImu, SensorKind::kImu);
  const std::string velo =
      PoseLines(rig.Transform(kKittiUnrectifiedCamera0, kKittiLidar), kRawDigits);
  const std::string imu = PoseLines(rig.Transform(kKittiLidar, kKittiImu), kRawDigits);
  internal::WriteTextFileAtomically((fs::path(calib_dir) / kCamToCam).string(), cam);
  internal::WriteTextFileAtomically((fs::path(calib_dir) / kVeloToCam).string(), velo);
  internal::WriteTextFileAtomically((fs::path(calib_dir) / kImuToVelo).string(), imu);
}

Rig ReadDatasetRig(const std::string& dataset_path) {
  const io::DatasetFormat format = io::DetectDatasetFormat(dataset_path);
  const fs::path dir(dataset_path);
  std::error_code ec;
  if (format == io::DatasetFormat::kKittiOdometry) {
    for (int k : {2, 0, 3, 1}) {
      const fs::path images = dir / ("image_" + std::to_string(k));
      if (!fs::is_directory(images, ec)) continue;
      fs::path first;
      for (const auto& entry : fs::directory_iterator(images, ec)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".png" && ext != ".jpg") continue;
        if (first.empty() || entry.path().filename() < first.filename()) first = entry.path();
      }
      if (first.empty()) continue;
      const io::ImageInfo info = io::ReadImageInfo(first.string());
      return ReadKittiOdometryRig((dir / "calib.txt").string(), info.width, info.height);
    }
    throw InputError(dataset_path, "no images in image_0..3/: the rig's cameras need their size");
  }
  const fs::path drive = dir.has_filename() ? dir : dir.parent_path();
  for (const fs::path& calib_dir : {drive.parent_path(), drive}) {
    if (fs::exists(calib_dir / kCamToCam, ec)) return ReadKittiRawRig(calib_dir.string());
  }
  throw InputError((drive.parent_path() / kCamToCam).string(),
                   "cannot open: No such file or directory (nor in the drive folder)");
}

}  // namespace urbanmvs::calib
