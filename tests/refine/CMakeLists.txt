# The refiner against synthetic scenes with exact ground truth (CPU, the reference backend), and the CUDA
# backend against the CPU (a separate binary: skipped without a GPU).
add_library(urbanmvs_refine_test_scene STATIC synthetic_scene.cc)
target_link_libraries(urbanmvs_refine_test_scene PUBLIC urbanmvs::mvs urbanmvs::core)
urbanmvs_set_warnings(urbanmvs_refine_test_scene)

urbanmvs_add_test(refine_test
  SOURCES graph_test.cc half_test.cc options_test.cc refine_street_test.cc refine_synthetic_test.cc
  DEPS urbanmvs::refine urbanmvs_refine_test_scene urbanmvs::sim urbanmvs::gpu urbanmvs::io
  TIMEOUT 900)
target_include_directories(refine_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/refine/src)

# Run on the GPU machine: CUDA against the CPU reference (skips with the reason where there is no GPU).
urbanmvs_add_test(refine_cuda_test
  SOURCES refine_cuda_test.cc
  DEPS urbanmvs::refine urbanmvs_refine_test_scene urbanmvs::gpu
  TIMEOUT 600)

# PatchMatch's `Ref` hook with the refiner behind it (CPU backend).
urbanmvs_add_test(refine_patch_match_test
  SOURCES patch_match_refine_test.cc
  DEPS urbanmvs::refine urbanmvs::mvs urbanmvs::sim
  TIMEOUT 900)
