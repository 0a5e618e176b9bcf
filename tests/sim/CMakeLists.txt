# The synthetic street against its own analytic scene: geometry, photometry, LiDAR, keypoints, determinism,
# and its files read back through the io layer.
urbanmvs_add_test(sim_test
  SOURCES street_fixture.cc determinism_test.cc geometry_test.cc keypoints_test.cc lidar_test.cc
          options_test.cc photometric_test.cc street_io_test.cc
  DEPS urbanmvs::sim urbanmvs::io
  TIMEOUT 300)
