# Synthetic street generator: analytic scene, ray-cast cameras and LiDAR, SLAM-like keypoints, and writing
# it all in the KITTI layout (through io).
urbanmvs_add_library(sim
  SOURCES src/appearance.cc src/keypoints.cc src/lidar.cc src/render.cc src/scene.cc src/street_io.cc
          src/street_layout.cc src/street_options.cc src/synthetic_street.cc src/texture.cc
  PUBLIC_DEPS urbanmvs::core urbanmvs::io)
