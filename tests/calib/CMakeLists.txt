# The calibration layer: the rig and its KITTI converters, the LiDAR-camera refinement on the
# synthetic street (exact extrinsic) and on the three real KITTI sets (skipped without the data;
# the real sets take ~6 minutes on two idle cores, ~13 on busy ones).
# Timeouts leave room for a neighbour that keeps both of CI's cores busy (ctest --parallel 2).
urbanmvs_add_test(calib_lidar_synthetic_test SOURCES lidar_camera_synthetic_test.cc
  DEPS urbanmvs::calib urbanmvs::sim
  TIMEOUT 900)
urbanmvs_add_test(calib_rig_test SOURCES rig_test.cc DEPS urbanmvs::calib TIMEOUT 60)
urbanmvs_add_test(calib_lidar_kitti_test SOURCES lidar_camera_kitti_test.cc
  DEPS urbanmvs::calib urbanmvs::io
  TIMEOUT 1500)
# `urbanmvs calib`: the built executable (the one binary that links calib and Ceres).
if(TARGET urbanmvs)
  urbanmvs_add_test(calib_cli_test SOURCES calib_cli_test.cc DEPS urbanmvs::calib TIMEOUT 300)
  target_compile_definitions(calib_cli_test PRIVATE URBANMVS_BINARY="$<TARGET_FILE:urbanmvs>")
  add_dependencies(calib_cli_test urbanmvs)
endif()
# tests/cli/configs_test checks the config's calib: section against LidarCameraOptions.
if(TARGET configs_test)
  target_link_libraries(configs_test PRIVATE urbanmvs::calib)
endif()
