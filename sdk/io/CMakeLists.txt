# The io layer: datasets (KITTI odometry/raw), COLMAP models, depth/normal maps, images, PLY, the YAML config.
# Codecs are libpng/libjpeg (small, no OpenCV or PCL) so binaries built on io stay light enough to ship.
urbanmvs_add_library(io
  SOURCES src/file_util.cc src/png_codec.cc src/jpeg_codec.cc src/image_io.cc src/kitti_common.cc
    src/kitti_odometry.cc src/kitti_raw.cc src/colmap_model.cc src/colmap_text.cc src/colmap_binary.cc
    src/colmap_references.cc src/dataset.cc src/depth_io.cc src/ply_io.cc
    src/config.cc
  PUBLIC_DEPS urbanmvs::core
  PRIVATE_DEPS PNG::PNG JPEG::JPEG yaml-cpp)
