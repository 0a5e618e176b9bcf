// Options of the synthetic street generator: the built-in input of the SDK and the exact ground
// truth of the unit tests. Everything the generator produces (scene layout, textures, image noise,
// LiDAR and keypoint noise) is a deterministic function of these options, the seed included: the
// same options give byte-identical output on any number of threads.
//
// World frame: x right, y down, z forward (the first camera's frame, KITTI's camera convention).
// The road is the plane y = camera_height; the car drives along +z.
#pragma once

#include <cstdint>
#include <string>

namespace urbanmvs::sim {

struct SyntheticStreetOptions {
  // ---- Images ---------------------------------------------------------------------------------
  int width = 1242;  // pixels, in [16, 16384]
  int height = 375;  // pixels, in [16, 16384]
  // Intrinsics at the reference size 1242 x 375 (KITTI raw 2011_09_26, camera 2), pixels. Other
  // sizes scale both focal lengths by width / 1242 (square pixels, the same horizontal field of
  // view of about 81 deg) and keep the principal point's relative position, so e.g. 320 x 96 sees
  // the same street (its vertical field of view is 0.7 % smaller: its aspect ratio is wider).
  double reference_fx = 721.5377;  // > 0
  double reference_fy = 721.5377;  // > 0
  double reference_cx = 609.5593;  // in [0, 1242)
  double reference_cy = 172.854;   // in [0, 375)
  // Samples per pixel along each axis (box filter over the pixel): 1 = no anti-aliasing, 3 = 3 x 3.
  // In [1, 8]. Depth, normal and label always come from the ray through the pixel centre.
  int supersampling = 3;
  // Pixels: procedural texture detail finer than 2-4 times this is faded out (band-limited to the
  // pixel grid, so views from different distances agree after warping; see RenderOptions).
  // In [0.25, 8].
  double texture_filter_width = 1.0;
  // Standard deviation of the Gaussian noise added to every pixel and channel, grey levels
  // (0-255), in [0, 100].
  double image_noise_sigma = 1.0;
  // true: 3-channel RGB images (like KITTI image_2); false: 1-channel grey.
  bool color = true;

  // ---- Motion ---------------------------------------------------------------------------------
  int num_frames = 10;          // in [1, 100000]
  double frame_spacing = 1.0;   // metres driven forward (+z) per frame, in (0, 10]
  double frame_period = 0.1;    // seconds between frames (timestamps), > 0
  double camera_height = 1.65;  // metres above the road, in [0.5, 5]
  // Optional weave: x_k = lateral_amplitude * sin(2 pi k / motion_period) and
  // yaw_k = yaw_amplitude * cos(2 pi k / motion_period) (about the down axis; positive turns the
  // optical axis to the right).
  double lateral_amplitude = 0.0;  // metres, in [0, 1] (the car stays in its lane)
  double yaw_amplitude = 0.0;      // degrees, in [0, 10]
  double motion_period = 20.0;     // frames, > 0
  // The second camera of the stereo rig (Sequence::right_frames), stereo_baseline to the right.
  bool render_right = true;
  double stereo_baseline = 0.54;  // metres, in (0, 10]

  // ---- Scene ----------------------------------------------------------------------------------
  // Seed of everything random: the layout, the textures and all noise.
  uint64_t seed = 1;
  // Metres (two 3.5 m lanes), in (0, 50].
  double road_width = 7.0;
  // Metres: x of the road centre relative to the camera path (the camera drives in the right
  // lane); |road_offset| <= road_width / 2.
  double road_offset = -1.75;
  // Metres between the road edge and the building line, in [0.5, 20].
  double sidewalk_width = 3.0;
  // Metres: each building is set back from the building line by U[0, max_setback]; in [0, 20].
  double max_setback = 3.0;
  double min_building_length = 8.0;   // metres along the street, in [1, 1000]
  double max_building_length = 20.0;  // metres, in [min_building_length, 1000]
  double min_building_height = 6.0;   // metres, in (0, 500]
  double max_building_height = 18.0;  // metres, in [min_building_height, 500]
  double gap_probability = 0.3;       // of a gap (2-6 m) after a building, in [0, 1)
  double pole_spacing = 14.0;         // mean metres between poles on each sidewalk, in [1, 1000]
  double sign_fraction = 0.5;         // fraction of the poles that carry a sign, in [0, 1]
  // Metres beyond the last camera to the facade across the end of the street, in (5, 500]. It
  // bounds every depth the cameras see.
  double end_wall_distance = 60.0;
  // Deliberately textureless patches (for region-specific tests): a stretch of plain asphalt (no
  // texture, no markings) from z = textureless_road_start over textureless_road_length metres
  // (0 = none), and a plain white facade: the left building that covers z = textureless_wall_z.
  double textureless_road_start = 10.0;  // metres (world z), finite
  double textureless_road_length = 6.0;  // metres, >= 0
  bool textureless_wall = true;
  double textureless_wall_z = 15.0;  // metres (world z), finite
  // A car in the camera's lane that drives ahead of it (a textured box 1.8 m wide, 1.5 m high,
  // 4.5 m long): its rear is car_distance metres ahead of the camera at frame 0 (0 = no car,
  // else in [3, 100]) and it covers car_speed times the camera's distance per frame (in [0, 5]; 1 =
  // the camera's own speed: no parallax at all, the failure mode of temporal stereo). Labelled
  // kCar. Keypoints are static points: none lies on the car.
  double car_distance = 0.0;
  double car_speed = 1.0;

  // ---- LiDAR (Velodyne HDL-64E-like) ----------------------------------------------------------
  bool render_lidar = true;
  int lidar_num_beams = 64;            // in [1, 1024], spread linearly in elevation
  double lidar_max_elevation = 2.0;    // degrees, upper beam, <= 90
  double lidar_min_elevation = -24.8;  // degrees, lower beam, in [-90, lidar_max_elevation)
  double lidar_azimuth_step = 0.18;    // degrees between firings of one beam, in (0, 10]
  double lidar_min_range = 1.0;        // metres, >= 0
  double lidar_max_range = 120.0;      // metres, finite, > lidar_min_range
  // Metres: sigma of the Gaussian range noise, truncated at 3 sigma; in [0, 1].
  double lidar_range_noise = 0.02;
  // Metres: mounted above (it sees over poles and signs) and behind the camera; each in [0, 5].
  double lidar_height_above_camera = 0.3;
  double lidar_behind_camera = 0.27;

  // ---- SLAM-like keypoints --------------------------------------------------------------------
  // New points detected per frame (local gradient maxima, randomly chosen), >= 0 (0 = none).
  int keypoints_per_frame = 300;
  // Detection threshold on the Sobel gradient magnitude, grey levels per pixel, > 0.
  double keypoint_min_gradient = 12.0;
  // Pixels: sigma of the Gaussian noise of every 2D observation, in [0, 10].
  double keypoint_pixel_noise = 0.5;
  // Relative sigma of the depth of an inlier (in its detection frame), in [0, 0.5).
  double keypoint_depth_noise = 0.01;
  // Fraction of points whose depth is scaled by a factor in [1.25, 3] or its inverse, in [0, 1].
  double keypoint_outlier_fraction = 0.05;
  // Frames before and after the detection frame in which a visible point is observed, >= 0.
  int keypoint_track_frames = 3;
  // Points observed in fewer frames are dropped (a SLAM system cannot triangulate them), >= 1.
  int keypoint_min_observations = 2;

  // Returns false and names the field in *error when an option is out of range.
  bool Check(std::string* error) const;
};

}  // namespace urbanmvs::sim
