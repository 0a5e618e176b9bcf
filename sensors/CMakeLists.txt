# Seed providers (SLAM keypoints, the built-in KLT tracker, LiDAR Delaunay planes, stereo SGBM, samples the caller
# holds) and the seed-quality controls. Sits on core, io (COLMAP/PLY readers, config) and eval (occlusion filter,
# metrics); OpenCV does the corner tracking, the stereo matching and the edge-aware fill. The seed study is in studies/.
urbanmvs_add_library(sensors
  SOURCES
    src/densify.cc
    src/edge_aware_fill.cc
    src/keypoint_provider.cc
    src/keypoint_projection.cc
    src/keypoint_readers.cc
    src/keypoint_tracker.cc
    src/lidar_provider.cc
    src/none_provider.cc
    src/random.cc
    src/sample_provider.cc
    src/registry.cc
    src/seed_provider.cc
    src/seed_only.cc
    src/seed_quality.cc
    src/stereo_depth.cc
    src/stereo_provider.cc
    src/track_refinement.cc
    src/tracked_keypoint_provider.cc
    src/triangle_planes.cc
    src/triangulation.cc
  PUBLIC_DEPS urbanmvs::core urbanmvs::io urbanmvs::eval)

# OpenCV: Debian's shared libraries by default. The GPU machines run another distribution without OpenCV:
# URBANMVS_STATIC_DEPS links its static archives instead (with the reference LAPACK/BLAS and the Fortran runtime
# they need); what stays shared is libtbb and libGLX (no static archives exist), which
# ../shared/tools/bundle-for-device packs with the binaries (see sensors/README.md, "Running on another machine").
set(sensors_opencv_modules ximgproc calib3d video features2d flann imgproc core)
set(sensors_opencv_libs ${OpenCV_LIBS})
if(URBANMVS_STATIC_DEPS)
  set(static_ok ON)
  set(static_archives)
  foreach(module ${sensors_opencv_modules})
    find_library(URBANMVS_OPENCV_${module}_STATIC NAMES libopencv_${module}.a)
    mark_as_advanced(URBANMVS_OPENCV_${module}_STATIC)
    if(NOT URBANMVS_OPENCV_${module}_STATIC)
      set(static_ok OFF)
    endif()
    list(APPEND static_archives ${URBANMVS_OPENCV_${module}_STATIC})
  endforeach()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgfortran.a OUTPUT_VARIABLE gfortran_a
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libquadmath.a OUTPUT_VARIABLE quadmath_a
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  # The reference LAPACK/BLAS (Debian keeps them in lapack/ and blas/; the top-level symlinks may be ATLAS).
  find_library(URBANMVS_LAPACK_STATIC NAMES liblapack.a PATH_SUFFIXES lapack NO_DEFAULT_PATH
    PATHS /usr/lib/x86_64-linux-gnu/lapack /usr/lib/lapack /usr/lib64 /usr/lib)
  find_library(URBANMVS_BLAS_STATIC NAMES libblas.a NO_DEFAULT_PATH
    PATHS /usr/lib/x86_64-linux-gnu/blas /usr/lib/blas /usr/lib64 /usr/lib)
  find_library(URBANMVS_TBB_SHARED NAMES tbb)
  find_library(URBANMVS_GLX_SHARED NAMES GLX)
  find_library(URBANMVS_SENSORS_ZLIB_STATIC NAMES libz.a)
  mark_as_advanced(URBANMVS_LAPACK_STATIC URBANMVS_BLAS_STATIC URBANMVS_TBB_SHARED URBANMVS_GLX_SHARED
    URBANMVS_SENSORS_ZLIB_STATIC)
  foreach(lib URBANMVS_LAPACK_STATIC URBANMVS_BLAS_STATIC URBANMVS_TBB_SHARED URBANMVS_GLX_SHARED
              URBANMVS_SENSORS_ZLIB_STATIC)
    if(NOT ${lib})
      set(static_ok OFF)
    endif()
  endforeach()
  if(NOT EXISTS "${gfortran_a}" OR NOT EXISTS "${quadmath_a}")
    set(static_ok OFF)
  endif()
  if(static_ok)
    set(sensors_opencv_libs
      "-Wl,--start-group" ${static_archives} "-Wl,--end-group"
      ${URBANMVS_LAPACK_STATIC} ${URBANMVS_BLAS_STATIC} ${gfortran_a} ${quadmath_a}
      ${URBANMVS_TBB_SHARED} ${URBANMVS_GLX_SHARED} ${URBANMVS_SENSORS_ZLIB_STATIC} ${CMAKE_DL_LIBS})
    message(STATUS "UrbanMVS sensors: OpenCV, LAPACK and BLAS linked statically (libtbb, libGLX shared)")
  else()
    message(STATUS "UrbanMVS sensors: static OpenCV archives not found, linking the shared libraries")
  endif()
endif()
target_link_libraries(urbanmvs_sensors PRIVATE ${sensors_opencv_libs})
target_include_directories(urbanmvs_sensors SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
