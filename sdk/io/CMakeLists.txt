# The io layer: datasets (KITTI odometry/raw), COLMAP models, depth/normal maps, images, PLY, the YAML config.
# Codecs are libpng/libjpeg (small, no OpenCV or PCL) so binaries built on io stay light enough to ship.
set(io_sources
  src/file_util.cc src/png_codec.cc src/jpeg_codec.cc src/image_io.cc src/kitti_common.cc
  src/kitti_odometry.cc src/kitti_raw.cc src/colmap_model.cc src/colmap_text.cc src/colmap_binary.cc
  src/colmap_references.cc src/dataset.cc src/dataset_frames.cc src/depth_io.cc src/ply_io.cc src/config.cc)

# The GPU machines run another distribution than the build machine (there: libjpeg.so.8 and yaml-cpp 0.8;
# here: libjpeg.so.62 and yaml-cpp 0.7), so a binary linked against the shared codecs does not start there.
# URBANMVS_STATIC_DEPS links their static archives (a few hundred KB) to make binaries self-contained for them.
set(io_codec_libs PNG::PNG JPEG::JPEG yaml-cpp)
if(URBANMVS_STATIC_DEPS)
  find_library(URBANMVS_PNG_STATIC NAMES libpng16.a libpng.a)
  find_library(URBANMVS_JPEG_STATIC NAMES libjpeg.a)
  find_library(URBANMVS_ZLIB_STATIC NAMES libz.a)
  find_library(URBANMVS_YAML_CPP_STATIC NAMES libyaml-cpp.a)
  mark_as_advanced(URBANMVS_PNG_STATIC URBANMVS_JPEG_STATIC URBANMVS_ZLIB_STATIC URBANMVS_YAML_CPP_STATIC)
  if(URBANMVS_PNG_STATIC AND URBANMVS_JPEG_STATIC AND URBANMVS_ZLIB_STATIC AND URBANMVS_YAML_CPP_STATIC)
    set(io_codec_libs ${URBANMVS_PNG_STATIC} ${URBANMVS_ZLIB_STATIC} ${URBANMVS_JPEG_STATIC}
      ${URBANMVS_YAML_CPP_STATIC} m)
    message(STATUS "UrbanMVS io: libpng, libjpeg, zlib and yaml-cpp linked statically")
  else()
    message(STATUS "UrbanMVS io: static codec archives not found, linking the shared libraries")
  endif()
endif()

urbanmvs_add_library(io
  SOURCES ${io_sources}
  PUBLIC_DEPS urbanmvs::core
  PRIVATE_DEPS ${io_codec_libs})
# Headers come from the imported targets either way.
target_include_directories(urbanmvs_io SYSTEM PRIVATE
  $<TARGET_PROPERTY:PNG::PNG,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:JPEG::JPEG,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
