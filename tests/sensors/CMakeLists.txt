# The seed providers. The synthetic street (sensor_street.cc) is shared by the binaries (and tests/studies).
add_library(urbanmvs_sensors_test_street STATIC sensor_street.cc)
target_link_libraries(urbanmvs_sensors_test_street PUBLIC urbanmvs::sim urbanmvs::core)
target_include_directories(urbanmvs_sensors_test_street PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

urbanmvs_add_test(sensors_test
  SOURCES densify_test.cc edge_aware_fill_test.cc keypoint_io_test.cc keypoint_provider_test.cc
          keypoint_tracker_test.cc track_refinement_test.cc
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
urbanmvs_add_test(sensors_kitti_test SOURCES kitti_seeds_test.cc kitti_keypoints_test.cc
  DEPS urbanmvs::sensors urbanmvs::studies urbanmvs::eval urbanmvs::io
  TIMEOUT 1800)
