# The synthetic street against its own analytic scene: geometry, photometry, LiDAR, keypoints, determinism,
# and its files read back through the io layer.
urbanmvs_add_test(sim_test
  SOURCES street_fixture.cc determinism_test.cc geometry_test.cc keypoints_test.cc lidar_test.cc
          options_test.cc photometric_test.cc street_io_test.cc
  DEPS urbanmvs::sim urbanmvs::io
  TIMEOUT 300)
# `urbanmvs simulate`: the command function itself, compiled with the CLI's flag parser.
urbanmvs_add_test(simulate_command_test
  SOURCES simulate_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/simulate_command.cc
          ${PROJECT_SOURCE_DIR}/sdk/cli/args.cc
  DEPS urbanmvs::sim urbanmvs::io)
target_include_directories(simulate_command_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/cli)
