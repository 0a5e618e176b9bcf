#include "urbanmvs/eval/metrics_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "json.h"
#include "urbanmvs/io/file_io.h"

namespace urbanmvs::eval {

namespace {

using internal::JsonNumber;
using internal::JsonString;

std::string MetricsFields(const DepthMetrics& m) {
  std::ostringstream s;
  s << "\"completeness\": " << JsonNumber(m.completeness)
    << ", \"abs_rel\": " << JsonNumber(m.abs_rel) << ", \"sq_rel\": " << JsonNumber(m.sq_rel)
    << ", \"rmse\": " << JsonNumber(m.rmse) << ", \"rmse_log\": " << JsonNumber(m.rmse_log)
    << ", \"delta1\": " << JsonNumber(m.delta1) << ", \"delta2\": " << JsonNumber(m.delta2)
    << ", \"delta3\": " << JsonNumber(m.delta3) << ", \"num_gt\": " << m.num_gt
    << ", \"num_evaluated\": " << m.num_evaluated;
  return s.str();
}

std::string NameList(const std::vector<std::string>& names) {
  std::string s = "[";
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + JsonString(names[i]);
  return s + "]";
}

std::string Cell(double x, int width, int precision) {
  char buf[64];
  if (std::isfinite(x)) {
    std::snprintf(buf, sizeof(buf), "%*.*f", width, precision, x);
  } else {
    std::snprintf(buf, sizeof(buf), "%*s", width, "-");
  }
  return buf;
}

std::string Row(const std::string& name, const DepthMetrics& m, size_t name_width) {
  std::string row = name + std::string(name_width - std::min(name_width, name.size()), ' ');
  row += Cell(m.completeness, 7, 3) + Cell(m.abs_rel, 8, 3) + Cell(m.sq_rel, 8, 3) +
         Cell(m.rmse, 8, 3) + Cell(m.rmse_log, 9, 3) + Cell(m.delta1, 7, 3) + Cell(m.delta2, 7, 3) +
         Cell(m.delta3, 7, 3);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%10zu", m.num_gt);
  return row + buf + "\n";
}

}  // namespace

std::string MetricsToJson(const MetricsAccumulator& metrics, const EvalReportInfo& info) {
  std::ostringstream s;
  s << "{\n";
  s << "  \"prediction\": " << JsonString(info.prediction) << ",\n";
  s << "  \"ground_truth\": " << JsonString(info.ground_truth) << ",\n";
  s << "  \"min_depth\": " << JsonNumber(info.options.min_depth) << ",\n";
  s << "  \"max_depth\": " << JsonNumber(info.options.max_depth) << ",\n";
  s << "  \"num_frames\": " << metrics.num_frames() << ",\n";
  s << "  \"num_scored_frames\": " << metrics.NumScoredFrames() << ",\n";
  s << "  \"frames_without_ground_truth\": " << NameList(metrics.FramesWithoutGroundTruth())
    << ",\n";
  s << "  \"frames_without_prediction\": " << NameList(metrics.FramesWithoutPrediction()) << ",\n";
  s << "  \"mean\": {" << MetricsFields(metrics.Mean()) << "},\n";
  s << "  \"frames\": [";
  const auto& frames = metrics.frames();
  for (size_t i = 0; i < frames.size(); ++i) {
    s << (i ? ",\n" : "\n") << "    {\"name\": " << JsonString(frames[i].name) << ", "
      << MetricsFields(frames[i].metrics) << "}";
  }
  s << (frames.empty() ? "]\n" : "\n  ]\n") << "}\n";
  return s.str();
}

void WriteMetricsJson(const std::string& path, const MetricsAccumulator& metrics,
                      const EvalReportInfo& info) {
  io::WriteFileAtomically(path, MetricsToJson(metrics, info));
}

std::string FormatMetricsTable(const MetricsAccumulator& metrics) {
  size_t name_width = 6;  // "frame" and "mean" plus a space
  for (const auto& f : metrics.frames()) name_width = std::max(name_width, f.name.size() + 2);
  std::string header = "frame" + std::string(name_width - 5, ' ');
  header += "  compl  AbsRel   SqRel    RMSE  RMSElog     d1     d2     d3     GT px\n";
  std::string table = header;
  for (const auto& f : metrics.frames()) table += Row(f.name, f.metrics, name_width);
  table += Row("mean", metrics.Mean(), name_width);
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%d frames, %d scored\n", metrics.num_frames(),
                metrics.NumScoredFrames());
  table += buf;
  for (const auto& name : metrics.FramesWithoutGroundTruth()) {
    table += "not scored: " + name + " (no ground truth)\n";
  }
  for (const auto& name : metrics.FramesWithoutPrediction()) {
    table += "not scored: " + name + " (no prediction on any ground-truth pixel; completeness 0)\n";
  }
  return table;
}

}  // namespace urbanmvs::eval
