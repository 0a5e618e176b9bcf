// KITTI's calibration files as a Rig, and back. The rig keeps the numbers of the files as they are
// (no re-orthonormalisation), so writing a converted rig gives the same numbers, digit for digit,
// in KITTI's own format.
//
// Odometry (calib.txt): the rig frame is KITTI's rectified camera-0 frame. Cameras "cam0".."cam3"
// have the intrinsics of P0..P3 and T_rig_camk = [I | -t_k] with t_k = K_k^-1 P_k[:, 3]; the LiDAR
// "velodyne" has T_rig_velodyne = Tr.
//
// Raw (calib_cam_to_cam.txt, calib_velo_to_cam.txt, calib_imu_to_velo.txt): the rig frame is the
// rectified camera-0 frame; cameras "cam0".."cam3" come from P_rect_0k and S_rect_0k as above; the
// frame "cam0_unrectified" has T_rig_cam0_unrectified = [R_rect_00 | 0]; "velodyne" hangs from it
// with calib_velo_to_cam's [R | T], and the IMU "oxts" from "velodyne" with calib_imu_to_velo's.
// The unrectified intrinsics (K_xx, D_xx, S_xx, R_xx, T_xx) describe the raw, distorted images that
// UrbanMVS does not read: they are not part of the rig and not written back.
#pragma once

#include <string>

#include "urbanmvs/calib/rig.h"

namespace urbanmvs::calib {

// Names the converters give the KITTI sensors.
inline constexpr const char kKittiLidar[] = "velodyne";
inline constexpr const char kKittiImu[] = "oxts";
inline constexpr const char kKittiUnrectifiedCamera0[] = "cam0_unrectified";
// "cam0".."cam3".
std::string KittiCameraName(int k);

// calib.txt of KITTI odometry (which has no image sizes: all four cameras get width x height).
// Throws InputError(path, ...) naming the field: a missing P0..P3, a wrong count of numbers, a
// value that is not a number, a P that is not K [I | t], a Tr whose rotation is not orthonormal.
Rig ReadKittiOdometryRig(const std::string& calib_path, int width, int height);
// Writes calib.txt (atomically) from the rig's cam0..cam3 (each must be rectified: its rotation
// relative to the rig frame the identity) and, if the rig has one, the LiDAR "velodyne" (or the
// only LiDAR) as Tr. Throws InputError(rig.source, ...) for a missing camera or a rotated one.
void WriteKittiOdometryRig(const std::string& calib_path, const Rig& rig);

// The three calibration files in `calib_dir` (the date folder of KITTI raw). Errors name the file
// and the field.
Rig ReadKittiRawRig(const std::string& calib_dir);
// Writes the three files into `calib_dir` (atomically): S_rect_0k, R_rect_00 and P_rect_0k in
// calib_cam_to_cam.txt, R and T in calib_velo_to_cam.txt and calib_imu_to_velo.txt. Needs
// cam0..cam3 (rectified), the frame "cam0_unrectified" (rotation only), the LiDAR "velodyne" and
// the IMU "oxts"; throws InputError(rig.source, ...) naming the one that is missing.
void WriteKittiRawRig(const std::string& calib_dir, const Rig& rig);

// The rig of a dataset folder read by io::ReadDataset: KITTI odometry (calib.txt, with the image
// size of the first image of image_2/ or, failing that, of any image_k/) or a KITTI raw drive
// (calibration files in its parent folder, else the drive folder).
Rig ReadDatasetRig(const std::string& dataset_path);

}  // namespace urbanmvs::calib
