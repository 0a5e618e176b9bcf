# The seed study library and `urbanmvs seed-study` (the command function compiled with the CLI's flag parser),
# and the ablation library on the synthetic street.
urbanmvs_add_test(studies_test
  SOURCES seed_study_test.cc seed_study_command_test.cc ablation_test.cc
    ${PROJECT_SOURCE_DIR}/sdk/cli/seed_study_command.cc
  DEPS urbanmvs::studies urbanmvs::sensors urbanmvs::refine urbanmvs::eval urbanmvs::io urbanmvs::sim
    urbanmvs::pipeline urbanmvs_cli_args urbanmvs_sensors_test_street
  TIMEOUT 900)
