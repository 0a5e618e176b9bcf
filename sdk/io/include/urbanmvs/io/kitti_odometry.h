// KITTI odometry layout (http://www.cvlibs.net/datasets/kitti/eval_odometry.php):
//   <dir>/calib.txt       P0..P3 (3x4 rectified projections P_k = K_k [I | t_k]) and Tr (LiDAR ->
//   camera 0) <dir>/poses/NN.txt    camera-0 poses, one row-major 3x4 camera-to-world matrix per
//   line (line n = frame n) <dir>/times.txt       one timestamp in seconds per line
//   <dir>/image_0..3/     NNNNNN.png (0, 1 grey; 2, 3 colour)
//   <dir>/velodyne/       NNNNNN.bin, float32 x, y, z, reflectance per point
// Camera k sits at X_k = X_0 + t_k with t_k = K_k^-1 P_k[:, 3] (the full column, not only P_k[0, 3]
// / fx): T_world_camk = T_world_cam0 * [I | -t_k] and T_camk_lidar = [I | t_k] * Tr.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::io {

struct KittiOdometryCalib {
  Eigen::Matrix<double, 3, 4> P[4];     // rectified projection of camera k: K_k [I | t_k]
  Pose T_cam0_velo = Pose::Identity();  // calib.txt's Tr
  bool has_T_cam0_velo = false;         // false if calib.txt has no Tr line

  // K_k (the left 3x3 block of P_k) and t_k = K_k^-1 P_k[:, 3].
  Eigen::Matrix3d K(int k) const;
  Eigen::Vector3d Offset(int k) const;
  // Intrinsics of camera k for an image of width x height.
  PinholeCamera Camera(int k, int width, int height) const;
};

// calib.txt: lines "P0: 12 numbers" .. "P3: ...", optionally "Tr: 12 numbers" (or
// "Tr_velo_to_cam:"). Throws InputError on a missing/duplicated P line, a NaN, a wrong count or a P
// that is not K [I | t].
KittiOdometryCalib ReadKittiOdometryCalib(const std::string& path);
void WriteKittiOdometryCalib(const std::string& path, const KittiOdometryCalib& calib);

// Row-major 3x4 poses, one per non-empty line; rotations are re-orthonormalized (the files have 7
// digits). Throws InputError on a wrong count, a NaN or a matrix that is not a rotation.
std::vector<Pose> ReadKittiPoses(const std::string& path);
void WriteKittiPoses(const std::string& path, const std::vector<Pose>& poses);

// One number (seconds) per non-empty line.
std::vector<double> ReadTimes(const std::string& path);
void WriteTimes(const std::string& path, const std::vector<double>& times);

// Velodyne scan: float32 little-endian x, y, z, reflectance per point (16 bytes). Throws InputError
// if the size is not a multiple of 16, the file is empty or a point is not finite.
LidarScan ReadVelodyneBin(const std::string& path);
void WriteVelodyneBin(const std::string& path, const LidarScan& scan);

struct KittiOdometryOptions {
  int first_frame = 0;  // first frame number to read, >= 0
  int last_frame = -1;  // last frame number, inclusive; -1 = the last image present
  int step = 1;         // take every step-th frame of the range, >= 1
  int camera = 2;       // reference camera, 0..3 (image_<camera>/)
  bool load_images =
      true;           // false: frames get their camera (size from the file header) but no pixels
  bool grey = false;  // convert colour images to grey
  bool load_right = false;  // also read the stereo partner (camera + 1; needs camera 0 or 2)
  bool load_scans = false;  // read velodyne/NNNNNN.bin for every frame
  std::string poses_path;   // "" = auto: the one poses/*.txt, else poses.txt
  std::string mask_dir;  // "" = no masks; else <mask_dir>/<image name>.png (COLMAP) or <image name>

  bool Check(std::string* error) const;
};

// Reads a sequence: the frames are the images present in image_<camera>/ within the range; their
// poses are the pose file's lines of the same numbers (the file may hold more lines, not fewer).
// Frame.index is the file number, Frame.name the image file name. T_camera_lidar maps LiDAR points
// into the reference camera.
Sequence ReadKittiOdometry(const std::string& dir, const KittiOdometryOptions& options);

// Writes `seq` in the layout above: calib.txt, poses/00.txt, times.txt, image_2/ (+ image_3/ with
// right frames), velodyne/ (with scans). Frames are numbered 0..N-1 in order. Camera 0 is placed at
// camera 2 (P0 = P2 = K [I | 0], P1 = P3 = K_3 [I | t_3] with t_3 from the right frames' poses), so
// poses/00.txt holds the frames' own poses and Tr = T_camera_lidar. Every frame needs an image, all
// frames the same camera; the right frames must be a rectified rig (same rotation, constant
// offset). Reading the folder back with camera 2 gives the same poses, intrinsics, images and
// scans.
void WriteKittiOdometry(const std::string& dir, const Sequence& seq);

}  // namespace urbanmvs::io
