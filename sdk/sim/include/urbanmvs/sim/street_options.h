// Options of the synthetic street generator: the built-in input of the SDK and the exact ground truth of the
// unit tests. Everything the generator produces (scene layout, textures, image noise, LiDAR and keypoint noise)
// is a deterministic function of these options, the seed included: the same options give byte-identical output
// on any number of threads.
//
// World frame: x right, y down, z forward (the first camera's frame, KITTI's camera convention). The road is the
// plane y = camera_height; the car drives along +z.
#pragma once

#include <cstdint>
#include <string>

namespace urbanmvs::sim {

struct SyntheticStreetOptions {
  // ---- Images ------------------------------------------------------------------------------------------
  int width = 1242;  // pixels, >= 16
  int height = 375;  // pixels, >= 16
  // Intrinsics at the reference size 1242 x 375 (KITTI raw 2011_09_26, camera 2), in pixels. Other sizes
  // scale both focal lengths by width / 1242 (square pixels, the same horizontal field of view of about
  // 81 deg) and keep the principal point's relative position, so e.g. 320 x 96 sees the same street (its
  // vertical field of view is 0.7 % smaller, as its aspect ratio is 0.7 % wider).
  double reference_fx = 721.5377;  // > 0
  double reference_fy = 721.5377;  // > 0
  double reference_cx = 609.5593;  // in [0, 1242)
  double reference_cy = 172.854;   // in [0, 375)
  // Samples per pixel along each axis (box filter over the pixel): 1 = no anti-aliasing, 3 = 3 x 3. In [1, 8].
  // Depth, normal and label always come from the ray through the pixel centre.
  int supersampling = 3;
  // Pixels: procedural texture detail finer than 2-4 times this is faded out (band-limited to the pixel grid,
  // so views from different distances agree after warping; see RenderOptions). In [0.25, 8].
  double texture_filter_width = 1.0;
  // Standard deviation of the Gaussian noise added to every pixel, grey levels (0-255); >= 0.
  double image_noise_sigma = 1.0;
  // true: 3-channel RGB images (like KITTI image_2); false: 1-channel grey.
  bool color = true;

  // ---- Motion ------------------------------------------------------------------------------------------
  int num_frames = 10;          // >= 1
  double frame_spacing = 1.0;   // metres driven forward (+z) per frame, > 0
  double frame_period = 0.1;    // seconds between frames (timestamps), > 0
  double camera_height = 1.65;  // metres above the road, in [0.5, 5]
  // Optional weave: x_k = lateral_amplitude * sin(2 pi k / motion_period) and
  // yaw_k = yaw_amplitude * cos(2 pi k / motion_period) (rotation about the down axis, positive turns right).
  double lateral_amplitude = 0.0;  // metres, in [0, 2]
  double yaw_amplitude = 0.0;      // degrees, in [0, 10]
  double motion_period = 20.0;     // frames, > 0
  // The second camera of the stereo rig (Sequence::right_frames), `stereo_baseline` to the right of the first.
  bool render_right = true;
  double stereo_baseline = 0.54;  // metres, > 0

  // ---- Scene -------------------------------------------------------------------------------------------
  // Seed of everything random: the layout, the textures and all noise. Different seeds give different streets.
  uint64_t seed = 1;
  double road_width = 7.0;         // metres (two 3.5 m lanes), > 0
  double road_offset = -1.75;      // x of the road centre relative to the camera path (right lane), metres
  double sidewalk_width = 3.0;     // metres between the road edge and the building line, >= 0.5
  double max_setback = 3.0;        // metres; each building is set back by U[0, max_setback] from the line, >= 0
  double min_building_length = 8.0;   // metres along the street, > 0
  double max_building_length = 20.0;  // metres, >= min_building_length
  double min_building_height = 6.0;   // metres, > 0
  double max_building_height = 18.0;  // metres, >= min_building_height
  double gap_probability = 0.3;  // probability of a gap (2-6 m) after a building, in [0, 1)
  double pole_spacing = 14.0;    // mean metres between poles on each sidewalk, > 0
  double sign_fraction = 0.5;    // fraction of the poles that carry a sign, in [0, 1]
  // Distance of the cross street's facade (the end of the street) beyond the last camera, metres, > 5. It
  // bounds every depth seen by the cameras.
  double end_wall_distance = 60.0;
  // Deliberately textureless patches (for region-specific tests): a stretch of plain road (no texture, no
  // markings) from z = textureless_road_start over textureless_road_length metres (0 = none), and a plain white
  // facade: the left building that covers z = textureless_wall_z (enable with textureless_wall).
  double textureless_road_start = 10.0;  // metres (world z)
  double textureless_road_length = 6.0;  // metres, >= 0
  bool textureless_wall = true;
  double textureless_wall_z = 15.0;  // metres (world z)

  // ---- LiDAR (Velodyne HDL-64E-like) --------------------------------------------------------------------
  bool render_lidar = true;
  int lidar_num_beams = 64;                // >= 1
  double lidar_max_elevation = 2.0;        // degrees, upper beam
  double lidar_min_elevation = -24.8;      // degrees, lower beam, < lidar_max_elevation
  double lidar_azimuth_step = 0.18;        // degrees between firings of one beam, in (0, 10]
  double lidar_min_range = 1.0;            // metres, >= 0
  double lidar_max_range = 120.0;          // metres, > lidar_min_range
  double lidar_range_noise = 0.02;         // metres, sigma of Gaussian range noise truncated at 3 sigma, >= 0
  double lidar_height_above_camera = 0.3;  // metres: mounted above the camera (sees over poles), >= 0
  double lidar_behind_camera = 0.27;       // metres: and behind it, >= 0

  // ---- SLAM-like keypoints ------------------------------------------------------------------------------
  int keypoints_per_frame = 300;          // new points detected per frame, >= 0 (0 = none)
  double keypoint_min_gradient = 12.0;    // grey levels per pixel (Sobel / 8); detection threshold, > 0
  double keypoint_pixel_noise = 0.5;      // pixels, sigma of the Gaussian noise of every 2D observation, >= 0
  double keypoint_depth_noise = 0.01;     // relative sigma of the depth of an inlier, in [0, 0.5)
  double keypoint_outlier_fraction = 0.05;  // fraction of points with a wrong depth (off by 25-200 %), in [0, 1]
  int keypoint_track_frames = 3;          // frames before and after the detection where it is observed, >= 0
  int keypoint_min_observations = 2;      // points seen in fewer frames are dropped (not triangulable), >= 1

  // Returns false and names the field in *error when an option is out of range.
  bool Check(std::string* error) const;
};

}  // namespace urbanmvs::sim
