# Calibration: the sensor rig (YAML, KITTI converters, validation) and the LiDAR-camera extrinsic
# from the data of a drive (photometric refinement and check with Ceres). Sits on core and io
# (KITTI image sizes, dataset detection); yaml-cpp parses the rig, Ceres solves.
urbanmvs_add_library(calib
  SOURCES
    src/cost_landscape.cc
    src/frame_images.cc
    src/kitti_rig.cc
    src/kitti_text.cc
    src/lidar_camera.cc
    src/point_selection.cc
    src/rig.cc
    src/rig_yaml.cc
  PUBLIC_DEPS urbanmvs::core
  PRIVATE_DEPS urbanmvs::io Ceres::ceres)

# The same yaml-cpp as io: its static archive where io links it (the GPU machines have another
# yaml-cpp), else the shared library.
if(URBANMVS_STATIC_DEPS AND URBANMVS_YAML_CPP_STATIC)
  target_link_libraries(urbanmvs_calib PRIVATE ${URBANMVS_YAML_CPP_STATIC})
else()
  target_link_libraries(urbanmvs_calib PRIVATE yaml-cpp)
endif()
target_include_directories(urbanmvs_calib SYSTEM PRIVATE
  $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
