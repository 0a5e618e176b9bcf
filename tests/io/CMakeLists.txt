# Format readers/writers on made-up data (plus real files where present). The tests write odd PNG/JPEG
# layouts through libpng/libjpeg directly; the libraries come with urbanmvs::io, the headers from here.
urbanmvs_add_test(io_formats_test SOURCES image_io_test.cc colmap_model_test.cc depth_io_test.cc
  ply_io_test.cc config_test.cc
  DEPS urbanmvs::io)
target_include_directories(io_formats_test SYSTEM PRIVATE
  $<TARGET_PROPERTY:PNG::PNG,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:JPEG::JPEG,INTERFACE_INCLUDE_DIRECTORIES>)
# KITTI readers, the pose conventions and datasets; real-data cases skip when the samples are absent.
urbanmvs_add_test(io_kitti_test SOURCES kitti_odometry_test.cc kitti_raw_test.cc pose_convention_test.cc
  dataset_test.cc dataset_frames_test.cc
  DEPS urbanmvs::io)
