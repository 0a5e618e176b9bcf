urbanmvs_add_test(sim_test
  SOURCES options_test.cc
  DEPS urbanmvs::sim)
