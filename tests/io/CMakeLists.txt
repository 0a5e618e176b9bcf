# Format readers/writers on made-up data (plus real files where present).
urbanmvs_add_test(io_formats_test SOURCES image_io_test.cc colmap_model_test.cc depth_io_test.cc ply_io_test.cc
  config_test.cc
  DEPS urbanmvs::io PNG::PNG JPEG::JPEG)
# KITTI readers, the pose conventions and datasets; real-data cases skip when the samples are absent.
urbanmvs_add_test(io_kitti_test SOURCES kitti_odometry_test.cc kitti_raw_test.cc pose_convention_test.cc
  dataset_test.cc
  DEPS urbanmvs::io)
