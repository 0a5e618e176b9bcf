// Rendering of a Scene: camera views by ray casting every (super)sample, and LiDAR sweeps. Tests
// and the calibration use these to re-render the street from any pose.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/sim/scene.h"

namespace urbanmvs::sim {

struct RenderOptions {
  int supersampling = 3;  // samples per pixel along each axis, in [1, 8]
  // Pixels: texture detail finer than 2-4 times this is faded to its mean before sampling. 1
  // band-limits the textures to the pixel grid, so that a resampled (warped) view agrees with a
  // direct rendering; smaller values give sharper but aliased textures. In [0.25, 8].
  double texture_filter_width = 1.0;
  double noise_sigma = 0.0;  // Gaussian image noise, grey levels (0-255), >= 0
  bool color = true;         // RGB (3 channels) or grey (1 channel)
  // The noise stream: every view needs its own (the generator hashes seed, camera and frame).
  uint64_t noise_seed = 0;
  int num_threads = 0;  // <= 0: DefaultNumThreads()

  bool Check(std::string* error) const;
};

// One rendered camera view with exact ground truth of the pixel-centre rays.
struct RenderedView {
  ImageU8 image;   // 8-bit grey or RGB
  ImageF depth;    // z-depth, metres; 0 where the pixel sees the sky
  ImageF normal;   // 3 channels: unit normal, camera frame, facing the camera; 0 for sky
  ImageU8 labels;  // Label per pixel
};

// Renders the scene from T_world_camera. Throws InputError for an invalid camera or options.
RenderedView RenderView(const Scene& scene, const PinholeCamera& camera, const Pose& T_world_camera,
                        const RenderOptions& options = {});

// A LiDAR of `num_beams` beams spread linearly in elevation, spinning in azimuth.
struct LidarModel {
  int num_beams = 64;
  double max_elevation = 2.0;    // degrees
  double min_elevation = -24.8;  // degrees
  double azimuth_step = 0.18;    // degrees
  double min_range = 1.0;        // metres
  double max_range = 120.0;      // metres
  double range_noise = 0.02;     // metres, sigma of the range noise, truncated at 3 sigma
  uint64_t noise_seed = 0;       // noise stream (one per scan)
  int num_threads = 0;           // <= 0: DefaultNumThreads()

  bool Check(std::string* error) const;
};

// Elevation of beam `beam` in degrees (beam 0 is the upper one).
double BeamElevation(const LidarModel& model, int beam);

// One sweep from T_world_lidar (LiDAR frame: x forward, y left, z up, like KITTI's Velodyne).
// Points in the LiDAR frame with reflectance = the luma of the albedo where the beam hits; beams
// that hit nothing within [min_range, max_range] return nothing. Points are ordered by beam, then
// azimuth. `labels`, if not null, receives the Label of each point. Throws InputError when the
// model is invalid.
LidarScan SimulateLidarScan(const Scene& scene, const Pose& T_world_lidar, const LidarModel& model,
                            std::vector<Label>* labels = nullptr);

}  // namespace urbanmvs::sim
