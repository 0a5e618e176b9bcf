# The calibration layer: the rig and its KITTI converters, the LiDAR-camera refinement on the
# synthetic street (exact extrinsic) and on KITTI odometry 04 (skipped without the data).
urbanmvs_add_test(calib_lidar_synthetic_test SOURCES lidar_camera_synthetic_test.cc
  DEPS urbanmvs::calib urbanmvs::sim
  TIMEOUT 300)
urbanmvs_add_test(calib_rig_test SOURCES rig_test.cc DEPS urbanmvs::calib TIMEOUT 60)
