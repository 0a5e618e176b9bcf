// KITTI raw layout (http://www.cvlibs.net/datasets/kitti/raw_data.php), synced + rectified:
//   <date>/calib_cam_to_cam.txt   R_rect_00, P_rect_0k, S_rect_0k (rectified size)
//   <date>/calib_velo_to_cam.txt  R, T: Velodyne -> unrectified camera 0
//   <date>/calib_imu_to_velo.txt  R, T: IMU (OXTS) -> Velodyne
//   <date>/<drive>_sync/image_0k/data/NNNNNNNNNN.png + timestamps.txt, velodyne_points/data/*.bin,
//   oxts/data/*.txt (one GPS/IMU record per frame, see oxts/dataformat.txt)
// Poses follow the devkit (convertOxtsToPose.m): Mercator with the scale of the first record's
// latitude, R = Rz(yaw) Ry(pitch) Rx(roll), the IMU pose in that world; cameras through T_camk_imu
// = [I | t_k] * R_rect_00 * T_cam0_velo * T_velo_imu with t_k = K^-1 P_rect_0k[:, 3]. The world
// frame is the reference camera at the drive's first frame (its pose is the identity), whatever
// frame range is read, so a frame gets the same pose in every read.
#pragma once

#include <string>

#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::io {

// The pose-relevant fields of one OXTS record (the file holds 30 values).
struct OxtsRecord {
  double lat = 0;    // degrees
  double lon = 0;    // degrees
  double alt = 0;    // metres
  double roll = 0;   // radians
  double pitch = 0;  // radians
  double yaw = 0;    // radians, 0 = east, counter-clockwise
};
// Throws InputError on a wrong count (30 values expected) or a NaN.
OxtsRecord ReadOxtsRecord(const std::string& path);
// The IMU pose in the Mercator world of the devkit; `scale` = cos(first record's latitude).
Pose OxtsToWorldPose(const OxtsRecord& record, double scale);

// Calibration of a recording day, all maps into rectified cameras.
struct KittiRawCalib {
  Eigen::Matrix<double, 3, 4> P_rect[4];  // P_rect_0k = K_k [I | t_k]
  int width[4] = {0, 0, 0, 0};            // S_rect_0k: rectified image size
  int height[4] = {0, 0, 0, 0};
  Eigen::Matrix3d R_rect_00 = Eigen::Matrix3d::Identity();
  Pose T_cam0_velo = Pose::Identity();  // unrectified camera 0 <- Velodyne (calib_velo_to_cam)
  Pose T_velo_imu = Pose::Identity();   // Velodyne <- IMU (calib_imu_to_velo)

  // [I | t_k] * R_rect_00 * T_cam0_velo: Velodyne -> rectified camera k.
  Pose T_camk_velo(int k) const;
  Pose T_camk_imu(int k) const { return T_camk_velo(k) * T_velo_imu; }
  PinholeCamera Camera(int k) const;
};
// Reads the three files of `calib_dir` (the date folder).
KittiRawCalib ReadKittiRawCalib(const std::string& calib_dir);

struct KittiRawOptions {
  int first_frame = 0;      // first frame number, >= 0
  int last_frame = -1;      // last frame number, inclusive; -1 = the last image present
  int step = 1;             // every step-th frame of the range, >= 1
  int camera = 2;           // reference camera, 0..3 (image_0<camera>/)
  bool load_images = true;  // false: camera and pose only (size from S_rect)
  bool grey = false;        // convert colour images to grey
  bool load_right = false;  // also read camera + 1 (needs camera 0 or 2)
  bool load_scans = false;  // read velodyne_points/data/*.bin
  std::string mask_dir;     // "" = none; else <mask_dir>/<image name>.png (COLMAP) or <image name>

  bool Check(std::string* error) const;
};

// Reads a synced drive folder (…/2011_09_26_drive_0009_sync); the calibration files are looked up
// in its parent folder, then in the drive folder itself. Frame.timestamp is seconds since the
// drive's first image.
Sequence ReadKittiRaw(const std::string& drive_dir, const KittiRawOptions& options);

}  // namespace urbanmvs::io
