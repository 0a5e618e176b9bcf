urbanmvs_add_test(core_test SOURCES camera_test.cc image_test.cc pose_test.cc parallel_test.cc timeline_test.cc
  frame_sources_test.cc
  DEPS urbanmvs::core)
