#include "urbanmvs/sim/street_options.h"

#include <cmath>

#include "urbanmvs/core/options.h"

namespace urbanmvs::sim {

bool SyntheticStreetOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION(width >= 16 && width <= 16384, width, "must be in [16, 16384]");
  URBANMVS_CHECK_OPTION(height >= 16 && height <= 16384, height, "must be in [16, 16384]");
  URBANMVS_CHECK_OPTION(std::isfinite(reference_fx) && reference_fx > 0, reference_fx,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(reference_fy) && reference_fy > 0, reference_fy,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(reference_cx >= 0 && reference_cx < 1242, reference_cx,
                        "must be in [0, 1242)");
  URBANMVS_CHECK_OPTION(reference_cy >= 0 && reference_cy < 375, reference_cy,
                        "must be in [0, 375)");
  URBANMVS_CHECK_OPTION_GE(supersampling, 1);
  URBANMVS_CHECK_OPTION_LE(supersampling, 8);
  URBANMVS_CHECK_OPTION(texture_filter_width >= 0.25 && texture_filter_width <= 8,
                        texture_filter_width, "must be in [0.25, 8]");
  URBANMVS_CHECK_OPTION(image_noise_sigma >= 0 && image_noise_sigma <= 100, image_noise_sigma,
                        "must be in [0, 100]");

  URBANMVS_CHECK_OPTION(num_frames >= 1 && num_frames <= 100000, num_frames,
                        "must be in [1, 100000]");
  URBANMVS_CHECK_OPTION(frame_spacing > 0 && frame_spacing <= 10, frame_spacing,
                        "must be in (0, 10]");
  URBANMVS_CHECK_OPTION(std::isfinite(frame_period) && frame_period > 0, frame_period,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(camera_height >= 0.5 && camera_height <= 5, camera_height,
                        "must be in [0.5, 5]");
  URBANMVS_CHECK_OPTION(lateral_amplitude >= 0 && lateral_amplitude <= 1, lateral_amplitude,
                        "must be in [0, 1]");
  URBANMVS_CHECK_OPTION(yaw_amplitude >= 0 && yaw_amplitude <= 10, yaw_amplitude,
                        "must be in [0, 10]");
  URBANMVS_CHECK_OPTION(std::isfinite(motion_period) && motion_period > 0, motion_period,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(stereo_baseline > 0 && stereo_baseline <= 10, stereo_baseline,
                        "must be in (0, 10]");

  URBANMVS_CHECK_OPTION(road_width > 0 && road_width <= 50, road_width, "must be in (0, 50]");
  URBANMVS_CHECK_OPTION(std::abs(road_offset) <= 0.5 * road_width, road_offset,
                        "must put the camera path on the road (|road_offset| <= road_width / 2)");
  URBANMVS_CHECK_OPTION(sidewalk_width >= 0.5 && sidewalk_width <= 20, sidewalk_width,
                        "must be in [0.5, 20]");
  URBANMVS_CHECK_OPTION(max_setback >= 0 && max_setback <= 20, max_setback, "must be in [0, 20]");
  URBANMVS_CHECK_OPTION(min_building_length >= 1 && min_building_length <= 1000,
                        min_building_length, "must be in [1, 1000]");
  URBANMVS_CHECK_OPTION(max_building_length >= min_building_length && max_building_length <= 1000,
                        max_building_length, "must be in [min_building_length, 1000]");
  URBANMVS_CHECK_OPTION(min_building_height > 0 && min_building_height <= 500, min_building_height,
                        "must be in (0, 500]");
  URBANMVS_CHECK_OPTION(max_building_height >= min_building_height && max_building_height <= 500,
                        max_building_height, "must be in [min_building_height, 500]");
  URBANMVS_CHECK_OPTION(gap_probability >= 0 && gap_probability < 1, gap_probability,
                        "must be in [0, 1)");
  URBANMVS_CHECK_OPTION(pole_spacing >= 1 && pole_spacing <= 1000, pole_spacing,
                        "must be in [1, 1000]");
  URBANMVS_CHECK_OPTION(sign_fraction >= 0 && sign_fraction <= 1, sign_fraction,
                        "must be in [0, 1]");
  URBANMVS_CHECK_OPTION(end_wall_distance > 5 && end_wall_distance <= 500, end_wall_distance,
                        "must be in (5, 500]");
  URBANMVS_CHECK_OPTION(std::isfinite(textureless_road_start), textureless_road_start,
                        "must be finite");
  URBANMVS_CHECK_OPTION(textureless_road_length >= 0 && std::isfinite(textureless_road_length),
                        textureless_road_length, "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(textureless_wall_z), textureless_wall_z, "must be finite");
  URBANMVS_CHECK_OPTION(car_distance == 0.0 || (car_distance >= 3.0 && car_distance <= 100.0),
                        car_distance, "must be 0 (no car) or in [3, 100]");
  URBANMVS_CHECK_OPTION(car_speed >= 0.0 && car_speed <= 5.0, car_speed, "must be in [0, 5]");

  URBANMVS_CHECK_OPTION(lidar_num_beams >= 1 && lidar_num_beams <= 1024, lidar_num_beams,
                        "must be in [1, 1024]");
  URBANMVS_CHECK_OPTION(lidar_min_elevation < lidar_max_elevation, lidar_min_elevation,
                        "must be < lidar_max_elevation");
  URBANMVS_CHECK_OPTION(lidar_min_elevation >= -90 && lidar_max_elevation <= 90,
                        lidar_max_elevation, "elevations must be in [-90, 90]");
  URBANMVS_CHECK_OPTION(lidar_azimuth_step > 0 && lidar_azimuth_step <= 10, lidar_azimuth_step,
                        "must be in (0, 10]");
  URBANMVS_CHECK_OPTION_GE(lidar_min_range, 0.0);
  URBANMVS_CHECK_OPTION(lidar_max_range > lidar_min_range && std::isfinite(lidar_max_range),
                        lidar_max_range, "must be finite and > lidar_min_range");
  URBANMVS_CHECK_OPTION(lidar_range_noise >= 0 && lidar_range_noise <= 1, lidar_range_noise,
                        "must be in [0, 1]");
  URBANMVS_CHECK_OPTION(lidar_height_above_camera >= 0 && lidar_height_above_camera <= 5,
                        lidar_height_above_camera, "must be in [0, 5]");
  URBANMVS_CHECK_OPTION(lidar_behind_camera >= 0 && lidar_behind_camera <= 5, lidar_behind_camera,
                        "must be in [0, 5]");

  URBANMVS_CHECK_OPTION_GE(keypoints_per_frame, 0);
  URBANMVS_CHECK_OPTION(std::isfinite(keypoint_min_gradient) && keypoint_min_gradient > 0,
                        keypoint_min_gradient, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(keypoint_pixel_noise >= 0 && keypoint_pixel_noise <= 10,
                        keypoint_pixel_noise, "must be in [0, 10]");
  URBANMVS_CHECK_OPTION(keypoint_depth_noise >= 0 && keypoint_depth_noise < 0.5,
                        keypoint_depth_noise, "must be in [0, 0.5)");
  URBANMVS_CHECK_OPTION(keypoint_outlier_fraction >= 0 && keypoint_outlier_fraction <= 1,
                        keypoint_outlier_fraction, "must be in [0, 1]");
  URBANMVS_CHECK_OPTION_GE(keypoint_track_frames, 0);
  URBANMVS_CHECK_OPTION_GE(keypoint_min_observations, 1);
  return true;
}

}  // namespace urbanmvs::sim
