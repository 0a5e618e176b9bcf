# Evaluation: depth metrics (protocol of docs/PROTOCOL.md), LiDAR ground truth, seed/eval scan splits, previews and
# reports. Sits on core and io; nothing below the CLI and the benchmarks depends on it.
urbanmvs_add_library(eval
  SOURCES
    src/consistency_filter.cc
    src/depth_colormap.cc
    src/depth_metrics.cc
    src/depth_preview.cc
    src/evaluate_depth.cc
    src/json.cc
    src/lidar_ground_truth.cc
    src/metrics_accumulator.cc
    src/metrics_report.cc
    src/moving_objects.cc
    src/scan_split.cc
    src/sequence_evaluation.cc
  PUBLIC_DEPS urbanmvs::core
  PRIVATE_DEPS urbanmvs::io urbanmvs::gpu)
