# The Reconstructor (CPU, a small synthetic street): callbacks, cancel and resume, bad options.
urbanmvs_add_test(pipeline_test SOURCES reconstructor_test.cc
  DEPS urbanmvs::pipeline urbanmvs::sim TIMEOUT 600)
