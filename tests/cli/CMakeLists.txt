urbanmvs_add_test(configs_test SOURCES configs_test.cc
  DEPS urbanmvs::io urbanmvs::mvs urbanmvs::refine urbanmvs::fusion urbanmvs::map urbanmvs::export urbanmvs::sensors
    urbanmvs::pipeline)
# `urbanmvs depth` (the command function compiled with the CLI's flag parser) on a small synthetic street.
urbanmvs_add_test(depth_command_test
  SOURCES depth_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/depth_command.cc
  DEPS urbanmvs::mvs urbanmvs::refine urbanmvs::eval urbanmvs::io urbanmvs::sim urbanmvs::pipeline
    urbanmvs_cli_args
  TIMEOUT 600)
target_include_directories(configs_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/cli)
# `urbanmvs ablation`'s checks of its arguments (no reconstruction runs).
urbanmvs_add_test(ablation_command_test
  SOURCES ablation_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/ablation_command.cc
  DEPS urbanmvs::mvs urbanmvs::refine urbanmvs::eval urbanmvs::io urbanmvs::sensors urbanmvs::studies
    urbanmvs::gpu urbanmvs::pipeline urbanmvs_cli_args)
# `urbanmvs reconstruct` (without the export, as in urbanmvs-gpu) on a small synthetic street: --previews.
urbanmvs_add_test(reconstruct_command_test
  SOURCES reconstruct_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/reconstruct_command.cc
  DEPS urbanmvs_cli_setup urbanmvs::eval urbanmvs::io urbanmvs::sim urbanmvs::pipeline urbanmvs_cli_args
  TIMEOUT 600)
