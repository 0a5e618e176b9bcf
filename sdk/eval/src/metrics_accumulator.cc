#include "urbanmvs/eval/metrics_accumulator.h"

#include <limits>

namespace urbanmvs::eval {

void MetricsAccumulator::Add(const std::string& name, const DepthMetrics& metrics) {
  frames_.push_back({name, metrics});
}

int MetricsAccumulator::NumScoredFrames() const {
  int n = 0;
  for (const auto& f : frames_) n += f.metrics.Evaluated();
  return n;
}

std::vector<std::string> MetricsAccumulator::FramesWithoutGroundTruth() const {
  std::vector<std::string> names;
  for (const auto& f : frames_) {
    if (!f.metrics.HasGroundTruth()) names.push_back(f.name);
  }
  return names;
}

std::vector<std::string> MetricsAccumulator::FramesWithoutPrediction() const {
  std::vector<std::string> names;
  for (const auto& f : frames_) {
    if (f.metrics.HasGroundTruth() && !f.metrics.Evaluated()) names.push_back(f.name);
  }
  return names;
}

DepthMetrics MetricsAccumulator::Mean() const {
  DepthMetrics mean;
  int num_scored = 0, num_with_gt = 0;
  for (const auto& f : frames_) {
    const DepthMetrics& m = f.metrics;
    mean.num_gt += m.num_gt;
    mean.num_evaluated += m.num_evaluated;
    if (m.HasGroundTruth()) {
      ++num_with_gt;
      mean.completeness += m.completeness;
    }
    if (!m.Evaluated()) continue;
    ++num_scored;
    mean.abs_rel += m.abs_rel;
    mean.sq_rel += m.sq_rel;
    mean.rmse += m.rmse;
    mean.rmse_log += m.rmse_log;
    mean.delta1 += m.delta1;
    mean.delta2 += m.delta2;
    mean.delta3 += m.delta3;
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  mean.completeness = num_with_gt > 0 ? mean.completeness / num_with_gt : kNaN;
  for (double* field : {&mean.abs_rel, &mean.sq_rel, &mean.rmse, &mean.rmse_log, &mean.delta1,
                        &mean.delta2, &mean.delta3}) {
    *field = num_scored > 0 ? *field / num_scored : kNaN;
  }
  return mean;
}

}  // namespace urbanmvs::eval
