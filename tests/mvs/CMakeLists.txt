urbanmvs_add_test(mvs_test SOURCES matching_cost_test.cc patch_match_options_test.cc patch_match_synthetic_test.cc
  seed_fallback_test.cc patch_match_stereo_test.cc patch_match_moving_car_test.cc
  source_views_test.cc schedule_test.cc ground_plane_test.cc
  DEPS urbanmvs::mvs urbanmvs::sim urbanmvs::eval urbanmvs::io urbanmvs::gpu TIMEOUT 1800)
# The scheduler is internal: its test sees the layer's private headers.
target_include_directories(mvs_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/mvs/src)
# GPU half of the backend tests: compiled with every build, skipped (with the reason) without a GPU.
urbanmvs_add_test(mvs_cuda_test SOURCES patch_match_cuda_test.cc DEPS urbanmvs::mvs urbanmvs::sim urbanmvs::gpu)
set_tests_properties(mvs_cuda_test PROPERTIES LABELS gpu)
# Real KITTI data on the CPU (skipped without the data).
urbanmvs_add_test(mvs_kitti_test SOURCES patch_match_kitti_test.cc patch_match_city_test.cc
  DEPS urbanmvs::mvs urbanmvs::refine urbanmvs::io urbanmvs::eval TIMEOUT 1800)
