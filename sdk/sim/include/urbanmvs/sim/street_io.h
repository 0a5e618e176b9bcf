// Writing a synthetic street to disk through the io layer, in the layout of the real KITTI
// samples, so every reader and command that takes a KITTI odometry folder takes a street too:
//  - calib.txt, poses/00.txt, times.txt, image_2/, image_3/, velodyne/ (io::WriteKittiOdometry);
//  - depth_gt/NNNNNN.png: the exact depth as a KITTI 16-bit PNG (depth * 256, 0 = sky);
//  - normal_gt/NNNNNN.pfm: unit normals in the camera frame (3-channel PFM), if asked for;
//  - labels_gt/NNNNNN.png: the Label of each pixel (8-bit, 0 = sky ... 6 = sign);
//  - colmap_sparse/: the keypoints as a COLMAP text model (world = frame 0's camera, image names =
//    the image_2 names), like the real samples' SLAM stand-in.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "urbanmvs/io/colmap_model.h"
#include "urbanmvs/sim/scene.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {

struct StreetWriteOptions {
  bool depth = true;      // depth_gt/
  bool normals = false;   // normal_gt/ (12 bytes per pixel: off by default)
  bool labels = true;     // labels_gt/
  bool keypoints = true;  // colmap_sparse/ (when the street has keypoints)
};

// Writes `street` into `dir` (created if missing; io::WriteKittiOdometry refuses a folder that
// holds a longer sequence). Every file is written atomically. Throws InputError naming the file.
void WriteStreet(const std::string& dir, const SyntheticStreet& street,
                 const StreetWriteOptions& options = {});

// The keypoints as a COLMAP sparse model: one PINHOLE camera, one image per frame with its pose
// and observations (COLMAP pixel convention: +0.5), one 3D point per keypoint (the noisy position,
// the colour of its anchor pixel, the mean reprojection error of its track).
io::ColmapModel KeypointModel(const SyntheticStreet& street);

// What a generated street holds, for `urbanmvs simulate` and logs.
struct StreetSummary {
  int num_frames = 0;
  int width = 0, height = 0;
  bool has_right = false;
  size_t min_points_per_scan = 0, max_points_per_scan = 0;
  double mean_points_per_scan = 0;
  size_t num_keypoints = 0;
  size_t num_outlier_keypoints = 0;
  double mean_observations = 0;         // frames per keypoint
  double min_depth = 0, max_depth = 0;  // metres, over pixels with ground truth
  // Fraction of all pixels of all frames with each Label; textureless: road_textureless and
  // wall_textureless together.
  std::array<double, kNumLabels> label_fraction{};
  double textureless_fraction = 0;
};
StreetSummary Summarize(const SyntheticStreet& street);

}  // namespace urbanmvs::sim
