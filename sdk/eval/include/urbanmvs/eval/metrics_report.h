// Reports of an evaluation: a JSON file for scripts and plots, and a text table for people. Both
// list the columns in docs/PROTOCOL.md's order: compl, AbsRel, SqRel, RMSE, RMSE log, d<1.25,
// d<1.25^2, d<1.25^3.
#pragma once

#include <string>

#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/metrics_accumulator.h"

namespace urbanmvs::eval {

// What was compared, recorded in the JSON next to the numbers.
struct EvalReportInfo {
  std::string prediction;    // path of the predictions (file or folder)
  std::string ground_truth;  // path of the ground truth (file, folder or dataset)
  EvalOptions options;
};

// The JSON document: {"prediction", "ground_truth", "min_depth", "max_depth", "num_frames",
// "num_scored_frames", "frames_without_ground_truth": [names], "frames_without_prediction":
// [names], "mean": {metrics}, "frames": [{"name", metrics}]}, where {metrics} holds "completeness",
// "abs_rel", "sq_rel", "rmse", "rmse_log", "delta1", "delta2", "delta3", "num_gt", "num_evaluated".
// NaN (no pixel to average) is written as null.
std::string MetricsToJson(const MetricsAccumulator& metrics, const EvalReportInfo& info);

// Writes MetricsToJson to `path` atomically (a temporary file in the same folder, then a rename),
// so a crash never leaves half a report. Throws InputError naming the path if it cannot be written.
void WriteMetricsJson(const std::string& path, const MetricsAccumulator& metrics,
                      const EvalReportInfo& info);

// A fixed-width table: one row per frame, then the mean row, then a line per frame that was not
// scored (no ground truth, or no prediction on its ground truth). "-" marks a value that does not
// exist (NaN).
std::string FormatMetricsTable(const MetricsAccumulator& metrics);

}  // namespace urbanmvs::eval
