urbanmvs_add_test(configs_test SOURCES configs_test.cc
  DEPS urbanmvs::io urbanmvs::mvs urbanmvs::refine urbanmvs::fusion urbanmvs::map urbanmvs::export urbanmvs::sensors)
