urbanmvs_add_test(eval_test
  SOURCES depth_metrics_test.cc metrics_accumulator_test.cc lidar_ground_truth_test.cc scan_split_test.cc
          depth_colormap_test.cc metrics_report_test.cc consistency_filter_test.cc moving_objects_test.cc
  DEPS urbanmvs::eval urbanmvs::io urbanmvs::sim)
# Real KITTI data (skipped when absent): the ground-truth protocol and the seed/eval split on frame 0.
urbanmvs_add_test(eval_kitti_test SOURCES kitti_ground_truth_test.cc DEPS urbanmvs::eval urbanmvs::io)
# `urbanmvs eval`: the command function itself, compiled with the CLI's flag parser.
urbanmvs_add_test(eval_command_test
  SOURCES eval_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/eval_command.cc
          ${PROJECT_SOURCE_DIR}/sdk/cli/args.cc
  DEPS urbanmvs::eval urbanmvs::io)
target_include_directories(eval_command_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/cli)
