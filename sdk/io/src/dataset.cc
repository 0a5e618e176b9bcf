#include "urbanmvs/io/dataset.h"

#include <filesystem>
#include <stdexcept>

#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/io/kitti_raw.h"

namespace urbanmvs::io {

namespace fs = std::filesystem;
using internal::JoinPath;

const char* ToString(DatasetFormat format) {
  switch (format) {
    case DatasetFormat::kAuto:
      return "auto";
    case DatasetFormat::kKittiOdometry:
      return "kitti_odometry";
    case DatasetFormat::kKittiRaw:
      return "kitti_raw";
  }
  return "?";
}

bool FromString(const std::string& text, DatasetFormat* format) {
  for (DatasetFormat f :
       {DatasetFormat::kAuto, DatasetFormat::kKittiOdometry, DatasetFormat::kKittiRaw}) {
    if (text == ToString(f)) {
      *format = f;
      return true;
    }
  }
  return false;
}

bool DatasetOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(first_frame, 0);
  URBANMVS_CHECK_OPTION(last_frame == -1 || last_frame >= first_frame, last_frame,
                        "must be -1 (to the end) or >= first_frame");
  URBANMVS_CHECK_OPTION_GE(step, 1);
  URBANMVS_CHECK_OPTION(camera >= 0 && camera <= 3, camera, "must be 0, 1, 2 or 3");
  URBANMVS_CHECK_OPTION(!load_right || camera == 0 || camera == 2, camera,
                        "must be 0 or 2 with load_right (the right camera is camera + 1)");
  URBANMVS_CHECK_OPTION(poses_path.empty() || format != DatasetFormat::kKittiRaw, poses_path,
                        "applies to KITTI odometry only (raw poses come from oxts/)");
  return true;
}

DatasetFormat DetectDatasetFormat(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) throw InputError(path, "missing folder (expected a dataset)");
  auto is_dir = [&](const std::string& name) { return fs::is_directory(JoinPath(path, name), ec); };
  bool odometry_images = false, raw_images = false;
  for (int k = 0; k < 4; ++k) {
    odometry_images = odometry_images || is_dir("image_" + std::to_string(k));
    raw_images = raw_images || is_dir("image_0" + std::to_string(k));
  }
  if (fs::exists(JoinPath(path, "calib.txt"), ec) && odometry_images) {
    return DatasetFormat::kKittiOdometry;
  }
  if (raw_images && is_dir("oxts")) return DatasetFormat::kKittiRaw;
  throw InputError(path,
                   "not a known dataset layout: expected calib.txt + image_2/ (KITTI odometry) "
                   "or image_02/ + oxts/ (a KITTI raw drive folder, e.g. "
                   "2011_09_26/2011_09_26_drive_0009_sync)");
}

bool HasRightCamera(const std::string& path, const DatasetOptions& options) {
  if (options.camera != 0 && options.camera != 2) return false;
  const DatasetFormat format =
      options.format == DatasetFormat::kAuto ? DetectDatasetFormat(path) : options.format;
  const std::string k = std::to_string(options.camera + 1);
  std::error_code ec;
  return fs::is_directory(
      JoinPath(path, format == DatasetFormat::kKittiRaw ? "image_0" + k : "image_" + k), ec);
}

Sequence ReadDataset(const std::string& path, const DatasetOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("DatasetOptions: " + error);
  const DatasetFormat format =
      options.format == DatasetFormat::kAuto ? DetectDatasetFormat(path) : options.format;
  if (format == DatasetFormat::kKittiOdometry) {
    KittiOdometryOptions o;
    o.first_frame = options.first_frame;
    o.last_frame = options.last_frame;
    o.step = options.step;
    o.camera = options.camera;
    o.load_images = options.load_images;
    o.grey = options.grey;
    o.load_right = options.load_right;
    o.load_scans = options.load_scans;
    o.poses_path = options.poses_path;
    o.mask_dir = options.mask_dir;
    return ReadKittiOdometry(path, o);
  }
  if (!options.poses_path.empty()) {
    throw std::invalid_argument("DatasetOptions: poses_path applies to KITTI odometry only");
  }
  KittiRawOptions o;
  o.first_frame = options.first_frame;
  o.last_frame = options.last_frame;
  o.step = options.step;
  o.camera = options.camera;
  o.load_images = options.load_images;
  o.grey = options.grey;
  o.load_right = options.load_right;
  o.load_scans = options.load_scans;
  o.mask_dir = options.mask_dir;
  return ReadKittiRaw(path, o);
}

}  // namespace urbanmvs::io
