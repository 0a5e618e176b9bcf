urbanmvs_add_test(mvs_test SOURCES matching_cost_test.cc patch_match_synthetic_test.cc source_views_test.cc schedule_test.cc
  DEPS urbanmvs::mvs urbanmvs::sim urbanmvs::eval urbanmvs::io urbanmvs::gpu TIMEOUT 1800)
# The scheduler is internal: its test sees the layer's private headers.
target_include_directories(mvs_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/mvs/src)
