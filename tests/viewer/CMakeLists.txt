# `urbanmvs view` end to end: the binary serves a small map it did not make itself (the test
# reconstructs the synthetic street, and an interrupted run of it), an HTTP client checks the
# index, a level-of-detail tile, the frame images and the refusals of paths outside the folder, and
# headless Chromium (Debian's chromium) draws the page. Without the viewer (no libcpp-httplib-dev)
# or without Chromium the test says so and skips.
urbanmvs_add_test(viewer_test SOURCES viewer_test.cc
  DEPS urbanmvs::pipeline urbanmvs::sim urbanmvs::io urbanmvs::eval urbanmvs::map TIMEOUT 300)
if(TARGET urbanmvs_viewer)
  add_dependencies(viewer_test urbanmvs)
  target_compile_definitions(viewer_test PRIVATE URBANMVS_HAVE_VIEWER=1
    URBANMVS_CLI="$<TARGET_FILE:urbanmvs>")
else()
  target_compile_definitions(viewer_test PRIVATE URBANMVS_HAVE_VIEWER=0 URBANMVS_CLI="")
endif()
