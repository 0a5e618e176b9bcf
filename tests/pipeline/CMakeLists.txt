# The Reconstructor (CPU, a small synthetic street): callbacks, cancel and resume, bad options; and its
# map worker (the map side's thread).
urbanmvs_add_test(pipeline_test SOURCES map_worker_test.cc reconstructor_test.cc
  DEPS urbanmvs::pipeline urbanmvs::sim TIMEOUT 600)
target_include_directories(pipeline_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/pipeline/src)
