#include "urbanmvs/io/kitti_raw.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "file_util.h"
#include "kitti_common.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace urbanmvs::io {

namespace fs = std::filesystem;
using internal::JoinPath;

namespace {

constexpr double kEarthRadius = 6378137.0;  // metres, WGS84 equator (the devkit's value)
constexpr double kPi = 3.14159265358979323846;
constexpr double kRotationTolerance = 1e-3;
constexpr double kMaxImageSide = 1 << 16;  // pixels
// Fastest plausible motion between two frames (m/s), and the interval assumed for two frames with
// the same timestamp (s).
constexpr double kMaxSpeed = 100;
constexpr double kMinFrameInterval = 0.01;

Eigen::Matrix3d CheckedRotation(const std::vector<double>& v, const std::string& path,
                                const std::string& key) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = v[i];
  const double error = internal::OrthonormalityError(r);
  if (error > kRotationTolerance || r.determinant() < 0) {
    throw InputError(path, StrCat(key, ": not a rotation (|R R^T - I| = ", error,
                                  ", det = ", r.determinant(), ")"));
  }
  Pose pose = Pose::Identity();
  pose.linear() = r;
  return Orthonormalized(pose).linear();
}

Pose ReadRigidCalib(const std::string& path) {
  const internal::CalibFile file(path);
  Pose pose = Pose::Identity();
  pose.linear() = CheckedRotation(file.Numbers("R", 9), path, "R");
  const std::vector<double> t = file.Numbers("T", 3);
  pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return pose;
}

// Days since 1970-01-01 of a civil date (proleptic Gregorian), for timestamps that cross midnight.
int64_t DaysFromCivil(int64_t y, int m, int d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const int64_t yoe = y - era * 400;
  const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

// "2011-09-26 13:08:24.967930880" -> whole seconds since the epoch and the fraction.
void ParseTimestamp(const std::string& line, const std::string& path, int line_number,
                    int64_t* seconds, double* fraction) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, consumed = 0;
  double second = 0;
  // Field widths keep every number within int (sscanf's overflow is undefined); each field is then
  // checked for its range (a negative hour once overflowed hour * 3600).
  if (std::sscanf(line.c_str(), "%4d-%2d-%2d %2d:%2d:%lf%n", &year, &month, &day, &hour, &minute,
                  &second, &consumed) != 6 ||
      year < 1 || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 ||
      minute < 0 || minute > 59 || !(second >= 0 && second < 61) ||
      line.find_first_not_of(" \t\r", consumed) != std::string::npos) {
    throw InputError(
        path, StrCat("line ", line_number,
                     ": expected a timestamp 'YYYY-MM-DD hh:mm:ss.fraction', found '", line, "'"));
  }
  const double whole = std::floor(second);
  *seconds = DaysFromCivil(year, month, day) * 86400 + hour * 3600 + minute * 60 +
             static_cast<int64_t>(whole);
  *fraction = second - whole;
}

// Seconds since the first line, one per line.
std::vector<double> ReadRawTimestamps(const std::string& path) {
  const std::vector<std::string> lines = internal::SplitLines(internal::ReadFileBytes(path));
  std::vector<double> times;
  int64_t first_seconds = 0;
  double first_fraction = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (internal::SplitWords(lines[i]).empty()) continue;
    int64_t seconds = 0;
    double fraction = 0;
    ParseTimestamp(lines[i], path, static_cast<int>(i) + 1, &seconds, &fraction);
    if (times.empty()) {
      first_seconds = seconds;
      first_fraction = fraction;
    }
    const double t = static_cast<double>(seconds - first_seconds) + (fraction - first_fraction);
    if (!times.empty() && t < times.back()) {
      throw InputError(path, StrCat("line ", i + 1, ": time goes backwards (", lines[i],
                                    " is before the line above)"));
    }
    times.push_back(t);
  }
  if (times.empty()) throw InputError(path, "no timestamps in the file");
  return times;
}

std::string FindCalibDir(const std::string& drive_dir) {
  std::error_code ec;
  const fs::path drive = fs::path(drive_dir);
  const fs::path parent = (drive.has_filename() ? drive : drive.parent_path()).parent_path();
  for (const fs::path& dir : {parent, drive}) {
    if (fs::exists(dir / "calib_cam_to_cam.txt", ec)) return dir.string();
  }
  throw InputError((parent / "calib_cam_to_cam.txt").string(),
                   "cannot open: No such file or directory (nor in the drive folder)");
}

}  // namespace

OxtsRecord ReadOxtsRecord(const std::string& path) {
  const std::vector<std::string> lines = internal::SplitLines(internal::ReadFileBytes(path));
  std::vector<std::string> words;
  int line_number = 0;
  for (size_t i = 0; i < lines.size() && words.empty(); ++i) {
    words = internal::SplitWords(lines[i]);
    line_number = static_cast<int>(i) + 1;
  }
  if (words.empty()) throw InputError(path, "empty OXTS record");
  if (words.size() != 30) {
    throw InputError(
        path, StrCat("line ", line_number, ": expected 30 OXTS values, found ", words.size()));
  }
  // Only the pose fields must be finite; the accuracy and mode fields are not used.
  const std::vector<double> v =
      internal::ParseDoubles(std::vector<std::string>(words.begin(), words.begin() + 6), path,
                             StrCat("line ", line_number));
  OxtsRecord record;
  record.lat = v[0];
  record.lon = v[1];
  record.alt = v[2];
  record.roll = v[3];
  record.pitch = v[4];
  record.yaw = v[5];
  if (std::abs(record.lat) >= 90 || std::abs(record.lon) > 180) {
    throw InputError(path, StrCat("line ", line_number, ": latitude/longitude out of range (",
                                  record.lat, ", ", record.lon, ")"));
  }
  return record;
}

Pose OxtsToWorldPose(const OxtsRecord& r, double scale) {
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(
      scale * r.lon * kPi * kEarthRadius / 180.0,
      scale * kEarthRadius * std::log(std::tan((90.0 + r.lat) * kPi / 360.0)), r.alt);
  pose.linear() = (Eigen::AngleAxisd(r.yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(r.pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(r.roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

Pose KittiRawCalib::T_camk_velo(int k) const {
  Pose rect = Pose::Identity();
  rect.linear() = R_rect_00;
  Pose offset = Pose::Identity();
  offset.translation() = P_rect[k].leftCols<3>().inverse() * P_rect[k].col(3);
  return offset * rect * T_cam0_velo;
}

PinholeCamera KittiRawCalib::Camera(int k) const {
  PinholeCamera camera;
  camera.width = width[k];
  camera.height = height[k];
  camera.fx = P_rect[k](0, 0);
  camera.fy = P_rect[k](1, 1);
  camera.cx = P_rect[k](0, 2);
  camera.cy = P_rect[k](1, 2);
  return camera;
}

KittiRawCalib ReadKittiRawCalib(const std::string& calib_dir) {
  KittiRawCalib calib;
  const std::string cam_path = JoinPath(calib_dir, "calib_cam_to_cam.txt");
  const internal::CalibFile cam(cam_path);
  calib.R_rect_00 = CheckedRotation(cam.Numbers("R_rect_00", 9), cam_path, "R_rect_00");
  for (int k = 0; k < 4; ++k) {
    const std::string key = "P_rect_0" + std::to_string(k);
    const std::vector<double> p = cam.Numbers(key, 12);
    for (int i = 0; i < 12; ++i) calib.P_rect[k](i / 4, i % 4) = p[i];
    const auto& m = calib.P_rect[k];
    if (!(m(0, 0) > 0 && m(1, 1) > 0) || m(0, 1) != 0 || m(1, 0) != 0 || m(2, 0) != 0 ||
        m(2, 1) != 0 || std::abs(m(2, 2) - 1) > 1e-9) {
      throw InputError(cam_path, key + ": not a rectified projection K [I | t]");
    }
    const std::string size_key = "S_rect_0" + std::to_string(k);
    const std::vector<double> s = cam.Numbers(size_key, 2);
    // Bounded before the cast to int: the image readers' largest side (1 << 16) is far beyond it.
    if (!(s[0] >= 1 && s[1] >= 1 && s[0] <= kMaxImageSide && s[1] <= kMaxImageSide) ||
        s[0] != std::floor(s[0]) || s[1] != std::floor(s[1])) {
      throw InputError(cam_path, StrCat(size_key,
                                        ": not an image size in pixels (whole numbers "
                                        "from 1 to ",
                                        kMaxImageSide, "), found ", s[0], " ", s[1]));
    }
    calib.width[k] = static_cast<int>(s[0]);
    calib.height[k] = static_cast<int>(s[1]);
  }
  calib.T_cam0_velo = ReadRigidCalib(JoinPath(calib_dir, "calib_velo_to_cam.txt"));
  calib.T_velo_imu = ReadRigidCalib(JoinPath(calib_dir, "calib_imu_to_velo.txt"));
  return calib;
}

bool KittiRawOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(first_frame, 0);
  URBANMVS_CHECK_OPTION(last_frame == -1 || last_frame >= first_frame, last_frame,
                        "must be -1 (to the end) or >= first_frame");
  URBANMVS_CHECK_OPTION_GE(step, 1);
  URBANMVS_CHECK_OPTION(camera >= 0 && camera <= 3, camera, "must be 0, 1, 2 or 3");
  URBANMVS_CHECK_OPTION(!load_right || camera == 0 || camera == 2, camera,
                        "must be 0 or 2 with load_right (the right camera is camera + 1)");
  return true;
}

Sequence ReadKittiRaw(const std::string& drive_dir, const KittiRawOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("KittiRawOptions: " + error);
  const KittiRawCalib calib = ReadKittiRawCalib(FindCalibDir(drive_dir));
  const int cam = options.camera;
  const int right_cam = cam + 1;
  const std::string image_dir = JoinPath(drive_dir, "image_0" + std::to_string(cam));
  const std::string right_dir = JoinPath(drive_dir, "image_0" + std::to_string(right_cam));
  const std::vector<internal::NumberedFile> files =
      internal::ListNumberedFiles(JoinPath(image_dir, "data"), {".png", ".jpg", ".jpeg"});
  const std::vector<internal::NumberedFile> selected = internal::SelectRange(
      files, options.first_frame, options.last_frame, options.step, JoinPath(image_dir, "data"));

  const std::string times_path = JoinPath(image_dir, "timestamps.txt");
  const std::vector<double> times = ReadRawTimestamps(times_path);
  if (static_cast<int>(times.size()) <= files.back().number) {
    throw InputError(times_path, StrCat("has ", times.size(), " timestamps, but ", image_dir,
                                        "/data holds frames up to ", files.back().number));
  }

  // The world: the reference camera at the drive's first OXTS record, which also sets the Mercator
  // scale.
  const std::string oxts_dir = JoinPath(drive_dir, "oxts/data");
  const std::vector<internal::NumberedFile> oxts_files =
      internal::ListNumberedFiles(oxts_dir, {".txt"});
  const OxtsRecord origin = ReadOxtsRecord(JoinPath(oxts_dir, oxts_files.front().name));
  const double scale = std::cos(origin.lat * kPi / 180.0);
  const Pose T_imu0_world = OxtsToWorldPose(origin, scale).inverse();
  const Pose T_cam_imu = calib.T_camk_imu(cam);
  const Pose T_imu_cam = T_cam_imu.inverse();
  const Pose T_imu_right = calib.T_camk_imu(right_cam).inverse();

  Sequence seq;
  seq.source = drive_dir;
  const int n = static_cast<int>(selected.size());
  seq.frames.resize(n);
  if (options.load_right) seq.right_frames.resize(n);
  if (options.load_scans) seq.scans.resize(n);
  ParallelFor(0, n, [&](int i) {
    const internal::NumberedFile& file = selected[i];
    const std::string stem = fs::path(file.name).stem().string();
    const OxtsRecord record = ReadOxtsRecord(JoinPath(oxts_dir, stem + ".txt"));
    const Pose T_imu0_imu = T_imu0_world * OxtsToWorldPose(record, scale);
    const Pose T_world_imu =
        T_cam_imu * T_imu0_imu;  // world = reference camera at the first record
    Frame& frame = seq.frames[i];
    frame.index = file.number;
    frame.name = file.name;
    frame.timestamp = times[file.number];
    frame.camera = calib.Camera(cam);
    frame.T_world_camera = Orthonormalized(T_world_imu * T_imu_cam);
    int width = 0, height = 0;
    const std::string path = JoinPath(image_dir, "data/" + file.name);
    internal::LoadImageInto(path, options.load_images, options.grey, &frame, &width, &height);
    if (width != frame.camera.width || height != frame.camera.height) {
      throw InputError(path, StrCat("image is ", width, "x", height, ", but S_rect_0", cam,
                                    " says ", frame.camera.width, "x", frame.camera.height));
    }
    if (!options.mask_dir.empty()) {
      frame.mask = internal::LoadMaskFor(options.mask_dir, file.name, width, height);
    }
    if (options.load_right) {
      Frame& right = seq.right_frames[i];
      right.index = frame.index;
      right.name = frame.name;
      right.timestamp = frame.timestamp;
      right.camera = calib.Camera(right_cam);
      right.T_world_camera = Orthonormalized(T_world_imu * T_imu_right);
      const std::string right_path = JoinPath(right_dir, "data/" + file.name);
      internal::LoadImageInto(right_path, options.load_images, options.grey, &right, &width,
                              &height);
      if (width != right.camera.width || height != right.camera.height) {
        throw InputError(right_path,
                         StrCat("image is ", width, "x", height, ", but S_rect_0", right_cam,
                                " says ", right.camera.width, "x", right.camera.height));
      }
    }
    if (options.load_scans) {
      seq.scans[i] = ReadVelodyneBin(JoinPath(drive_dir, "velodyne_points/data/" + stem + ".bin"));
    }
  });
  // A GPS/IMU record that jumps (a corrupt fix) would put its frame kilometres away.
  for (int i = 1; i < n; ++i) {
    const Frame& a = seq.frames[i - 1];
    const Frame& b = seq.frames[i];
    const double metres = (b.T_world_camera.translation() - a.T_world_camera.translation()).norm();
    const double seconds = b.timestamp - a.timestamp;
    if (metres > kMaxSpeed * std::max(seconds, kMinFrameInterval)) {
      throw InputError(
          JoinPath(oxts_dir, fs::path(b.name).stem().string() + ".txt"),
          StrCat("the position jumps ", metres, " m from frame ", a.index, " in ", seconds,
                 " s (more than ", kMaxSpeed * 3.6, " km/h): a corrupt GPS/IMU record?"));
    }
  }
  internal::CheckSameImageSize(seq.frames, JoinPath(image_dir, "data"));
  internal::CheckSameImageSize(seq.right_frames, JoinPath(right_dir, "data"));
  seq.T_camera_lidar = calib.T_camk_velo(cam);
  seq.has_lidar_extrinsic = true;
  return seq;
}

}  // namespace urbanmvs::io
