# The seed providers and the seed study. The synthetic street (sensor_street.cc) is shared by the binaries.
add_library(urbanmvs_sensors_test_street STATIC sensor_street.cc)
target_link_libraries(urbanmvs_sensors_test_street PUBLIC urbanmvs::sim urbanmvs::core)

urbanmvs_add_test(sensors_test
  SOURCES densify_test.cc keypoint_io_test.cc keypoint_provider_test.cc keypoint_tracker_test.cc
          lidar_provider_test.cc registry_test.cc seed_only_test.cc seed_quality_test.cc stereo_test.cc
          triangle_planes_test.cc
  DEPS urbanmvs::sensors urbanmvs::sim urbanmvs::io urbanmvs_sensors_test_street
  TIMEOUT 600)

# PatchMatch on the synthetic street with and without LiDAR seeds (reduced schedule; CPU, and CUDA on a GPU).
urbanmvs_add_test(sensors_patch_match_test SOURCES seeded_patch_match_test.cc
  DEPS urbanmvs::sensors urbanmvs::mvs urbanmvs::gpu urbanmvs::sim urbanmvs_sensors_test_street
  TIMEOUT 900)


# Real KITTI odometry 04 and raw drive 0013 (skipped when absent): keypoints against the LiDAR, seeded runs at
# half and quarter resolution against unseeded runs and against the seeds alone.
urbanmvs_add_test(sensors_kitti_test SOURCES kitti_seeds_test.cc
  DEPS urbanmvs::sensors urbanmvs::eval urbanmvs::io
  TIMEOUT 1800)
# The seed study library and `urbanmvs seed-study` (the command function compiled with the CLI's flag parser).
urbanmvs_add_test(sensors_study_test
  SOURCES seed_study_test.cc seed_study_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/seed_study_command.cc
  DEPS urbanmvs::sensors urbanmvs::refine urbanmvs::eval urbanmvs::io urbanmvs::sim urbanmvs::pipeline urbanmvs_cli_args
       urbanmvs_sensors_test_street
  TIMEOUT 900)
