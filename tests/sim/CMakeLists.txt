urbanmvs_add_test(sim_test
  SOURCES street_fixture.cc options_test.cc photometric_test.cc
  DEPS urbanmvs::sim)
