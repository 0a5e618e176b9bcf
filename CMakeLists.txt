cmake_minimum_required(VERSION 3.24)
project(urbanmvs VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------------------------
set(URBANMVS_WITH_CUDA AUTO CACHE STRING "Build the CUDA backend: AUTO (when nvcc is found), ON, OFF")
set_property(CACHE URBANMVS_WITH_CUDA PROPERTY STRINGS AUTO ON OFF)
option(URBANMVS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(URBANMVS_BUILD_EXPORT "Build the PCL-based map export (PCD/PLY through pcl_io)" ON)
# Binaries that travel to machines of another distribution (the GPU machines: other libjpeg, yaml-cpp, no OpenCV)
# link the third-party archives (libpng, libjpeg, zlib, yaml-cpp, OpenCV with LAPACK/BLAS) where they exist.
# Off by default, as a distribution package links; that build has no Python module (Debian's static archives are
# not position-independent).
option(URBANMVS_STATIC_DEPS "Link third-party libraries statically where their archives exist (binaries for other machines)" OFF)
option(URBANMVS_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; instruments every target)" OFF)
set(URBANMVS_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (see cmake/UrbanMVSSanitizers.cmake)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # A multi-view stereo library is unusable at -O0; Release is the default only when nothing was asked.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(UrbanMVSHelpers)
include(GNUInstallDirs)

# ---------------------------------------------------------------------------------------------
# CUDA
# ---------------------------------------------------------------------------------------------
set(URBANMVS_HAVE_CUDA OFF)
if(NOT URBANMVS_WITH_CUDA STREQUAL "OFF")
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    enable_language(CUDA)
    find_package(CUDAToolkit REQUIRED)
    set(URBANMVS_HAVE_CUDA ON)
  elseif(URBANMVS_WITH_CUDA STREQUAL "ON")
    message(FATAL_ERROR "URBANMVS_WITH_CUDA=ON but no CUDA compiler was found")
  endif()
endif()
message(STATUS "UrbanMVS: CUDA backend ${URBANMVS_HAVE_CUDA}")
include(UrbanMVSSanitizers)

# ---------------------------------------------------------------------------------------------
# Dependencies (see README: what each one is for)
# ---------------------------------------------------------------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(JPEG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc video calib3d ximgproc)
find_package(Ceres REQUIRED)
if(URBANMVS_BUILD_EXPORT)
  find_package(PCL REQUIRED COMPONENTS common io)
endif()

# ---------------------------------------------------------------------------------------------
# Layers, bottom to top (README: "Layers")
# ---------------------------------------------------------------------------------------------
if(URBANMVS_BUILD_TESTS)
  enable_testing()  # before the layers: python/ registers its pytest suite with ctest
endif()
add_subdirectory(sdk)       # core -> io -> sim/eval -> mvs -> refine -> fusion -> map, export (leaf)
foreach(dir sensors calib studies examples python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(URBANMVS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(URBANMVS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# ---------------------------------------------------------------------------------------------
# Install + package config, so that find_package(urbanmvs) works downstream
# ---------------------------------------------------------------------------------------------
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/urbanmvsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/urbanmvsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/urbanmvs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/urbanmvsConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(EXPORT urbanmvsTargets NAMESPACE urbanmvs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/urbanmvs)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/urbanmvsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/urbanmvsConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/urbanmvs)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/urbanmvs/configs)
