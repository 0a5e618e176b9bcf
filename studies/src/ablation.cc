#include "urbanmvs/studies/ablation.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "urbanmvs/core/log.h"
#include "urbanmvs/eval/metrics_report.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/mvs/source_views.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace urbanmvs::studies {
namespace {

std::string Mark(bool on) { return on ? "yes" : "-"; }

}  // namespace

const std::vector<AblationRow>& PaperAblationRows() {
  static const std::vector<AblationRow> rows = {
      {"Baseline (ACMP)", false, false, false, false},
      {"Baseline + MS + Ref", true, false, false, true},
      {"+ MS", true, false, false, false},
      {"+ MS + KP", true, true, false, false},
      {"+ MS + KP + GC", true, true, true, false},
      {"Full (MS + KP + GC + Ref)", true, true, true, true}};
  return rows;
}

std::vector<AblationResult> RunAblation(const Sequence& sequence,
                                        const mvs::PatchMatchOptions& base,
                                        const refine::RefinerOptions& refine,
                                        sensors::SeedProvider& keypoints,
                                        const std::vector<AblationRow>& rows,
                                        const std::function<void(const AblationResult&)>& on_row) {
  std::vector<Pose> poses;
  for (const Frame& f : sequence.frames) poses.push_back(f.T_world_camera);
  mvs::PatchMatchOptions protocol = base;
  protocol.num_sources = 4;  // the protocol's mv-filter: the 4 temporal neighbours
  std::vector<std::vector<int>> sources;
  for (const auto& s : mvs::SelectSourceViews(poses, protocol)) sources.push_back(s.sources);
  const auto seed_function = sensors::MakeSeedFunction(keypoints, sequence);

  std::vector<AblationResult> results;
  for (const AblationRow& row : rows) {
    mvs::PatchMatchOptions o = base;
    o.num_scales = row.ms ? base.num_scales : 1;
    o.depth_normal_consistency = row.gc;
    o.refine = row.ref;
    refine::RefinerOptions r = refine;
    r.backend = o.backend;  // the refiner runs where PatchMatch keeps the maps
    if (std::string error; !r.Check(&error)) throw std::invalid_argument("refine." + error);
    mvs::PatchMatch patch_match(o);
    std::unique_ptr<refine::GraphRefiner> refiner;
    if (o.refine) {
      refiner = std::make_unique<refine::GraphRefiner>(r);
      patch_match.SetRefiner(refiner.get());
    }
    LogInfo(StrCat("ablation: ", row.name));
    std::vector<DepthNormalMaps> maps = patch_match.Run(sequence, row.kp ? seed_function : nullptr);
    std::vector<ImageF> depth;
    for (DepthNormalMaps& m : maps) depth.push_back(std::move(m.depth));
    AblationResult result;
    result.row = row;
    result.quality = eval::EvaluateSequence(sequence, depth, sources);
    result.ms_per_frame = 1e3 * patch_match.stats().total / std::max(1, patch_match.stats().frames);
    if (on_row) on_row(result);
    results.push_back(std::move(result));
  }
  return results;
}

std::string AblationTableHeader() {
  return "| method | MS | KP | GC | Ref | compl | AbsRel | SqRel | RMSE | RMSE log | d<1.25 | "
         "d<1.25^2 | d<1.25^3 | mv compl | mv AbsRel | mv RMSE | ms/frame |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string AblationTableLine(const AblationResult& result) {
  const AblationRow& row = result.row;
  const eval::DepthMetrics d = result.quality.dense.Mean(), m = result.quality.filtered.Mean();
  char line[512];
  std::snprintf(
      line, sizeof(line),
      "| %s | %s | %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | "
      "%.3f | %.3f | %.1f |\n",
      row.name.c_str(), Mark(row.ms).c_str(), Mark(row.kp).c_str(), Mark(row.gc).c_str(),
      Mark(row.ref).c_str(), d.completeness, d.abs_rel, d.sq_rel, d.rmse, d.rmse_log, d.delta1,
      d.delta2, d.delta3, m.completeness, m.abs_rel, m.rmse, result.ms_per_frame);
  return line;
}

std::string AblationJson(const std::vector<AblationResult>& results, const std::string& dataset,
                         const std::string& device) {
  std::ostringstream json;
  json << "{\n  \"dataset\": \"" << dataset << "\",\n  \"device\": \"" << device
       << "\",\n  \"rows\": [";
  const eval::EvalReportInfo info;
  for (size_t r = 0; r < results.size(); ++r) {
    json << (r ? "," : "") << "\n    {\"name\": \"" << results[r].row.name
         << "\", \"ms_per_frame\": " << results[r].ms_per_frame
         << ", \"dense\": " << eval::MetricsToJson(results[r].quality.dense, info)
         << ", \"mv_filtered\": " << eval::MetricsToJson(results[r].quality.filtered, info) << "}";
  }
  json << "\n  ]\n}\n";
  return json.str();
}

}  // namespace urbanmvs::studies
