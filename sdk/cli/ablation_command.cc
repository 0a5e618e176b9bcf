// urbanmvs ablation DATASET --out RESULTS.md: the paper's ablation table (Table II) on a KITTI
// sequence with LiDAR ground truth: baseline (ACMP), baseline + MS + Ref, + MS, + MS + KP, + MS +
// KP + GC, full.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "args.h"
#include "config_sections.h"
#include "refiner_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/eval/metrics_report.h"
#include "urbanmvs/eval/sequence_evaluation.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/mvs/source_views.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs ablation DATASET --out RESULTS.md [--config FILE] [--keypoints PATH]\n"
    "                         [--frames A:B] [--backend cpu|cuda] [--json OUT]\n"
    "\n"
    "Runs the paper's ablation (Table II) on a KITTI dataset and scores every row against the "
    "frames'\n"
    "own LiDAR (BASELINES.md protocol, dense and mv-filtered). Rows: Baseline (ACMP: single "
    "scale,\n"
    "planar priors, geometric passes), Baseline + MS + Ref, + MS, + MS + KP, + MS + KP + GC, and "
    "the\n"
    "full method (+ Ref). MS = 3 scales, KP = keypoint seeds (--keypoints: a COLMAP model; "
    "default\n"
    "DATASET/colmap_sparse), GC = the depth-normal consistency term, Ref = the refiner at every "
    "scale.\n"
    "The other parameters come from the config's patch_match: and refine: sections.\n";

struct Row {
  const char* name;
  bool ms, kp, gc, ref;
};

const Row kRows[] = {{"Baseline (ACMP)", false, false, false, false},
                     {"Baseline + MS + Ref", true, false, false, true},
                     {"+ MS", true, false, false, false},
                     {"+ MS + KP", true, true, false, false},
                     {"+ MS + KP + GC", true, true, true, false},
                     {"Full (MS + KP + GC + Ref)", true, true, true, true}};

std::string Mark(bool on) { return on ? "yes" : "-"; }

// Throws InputError(path, ...) if `path` cannot be opened for writing; leaves an existing file as
// it is and no file where there was none.
void CheckWritable(const std::string& path) {
  std::error_code ec;
  const bool existed = fs::exists(path, ec);
  errno = 0;
  if (!std::ofstream(path, std::ios::app)) {
    throw InputError(path, StrCat("cannot write: ", errno != 0 ? std::strerror(errno) : "failed"));
  }
  if (!existed) fs::remove(path, ec);
}

}  // namespace

int RunAblation(int argc, char** argv) {
  const Args args(argc, argv, {"out", "config", "keypoints", "frames", "backend", "json"},
                  {"quiet"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one DATASET (see --help)");
  if (!args.Has("out")) throw UsageError("--out RESULTS.md is required");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  const std::string path = args.Positional()[0];
  // The outputs must be writable before the work, not after it.
  CheckWritable(args.Get("out"));
  if (args.Has("json")) CheckWritable(args.Get("json"));

  io::DatasetOptions dataset;
  mvs::PatchMatchOptions base;
  refine::RefinerOptions refiner_options;
  io::Config config;
  if (args.Has("config")) config = io::Config::Load(args.Get("config"));
  config.Read("dataset", &dataset);
  config.Read("patch_match", &base);
  config.Read("refine", &refiner_options);
  config.CheckNoUnusedKeys(ConfigSections());
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &base.backend)) {
    throw UsageError("--backend: expected cpu or cuda, got '" + args.Get("backend") + "'");
  }
  const auto range = args.GetRange("frames", {dataset.first_frame, dataset.last_frame});
  dataset.first_frame = range.first;
  dataset.last_frame = range.second;
  dataset.load_scans = true;
  dataset.grey = true;
  const Sequence sequence = io::ReadDataset(path, dataset);
  if (sequence.frames.empty()) throw InputError(path, "no frames in the requested range");

  sensors::KeypointSeedOptions kp;
  kp.path = args.Get("keypoints", (fs::path(path) / "colmap_sparse").string());
  std::unique_ptr<sensors::SeedProvider> keypoints = sensors::MakeKeypointSeedProvider(kp);
  const auto seed_function = sensors::MakeSeedFunction(*keypoints, sequence);

  std::vector<Pose> poses;
  for (const Frame& f : sequence.frames) poses.push_back(f.T_world_camera);
  mvs::PatchMatchOptions protocol = base;
  protocol.num_sources = 4;
  std::vector<std::vector<int>> sources;
  for (const auto& s : mvs::SelectSourceViews(poses, protocol)) sources.push_back(s.sources);

  const std::string device =
      base.backend == mvs::Backend::kCuda ? gpu::DeviceDescription(0) : "CPU";
  std::ostringstream table;
  table << "| method | MS | KP | GC | Ref | compl | AbsRel | SqRel | RMSE | RMSE log | d<1.25 | "
           "d<1.25^2 "
           "| d<1.25^3 | mv compl | mv AbsRel | mv RMSE | ms/frame |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream json;
  json << "{\n  \"dataset\": \"" << path << "\",\n  \"device\": \"" << device
       << "\",\n  \"rows\": [";
  for (size_t r = 0; r < std::size(kRows); ++r) {
    const Row& row = kRows[r];
    mvs::PatchMatchOptions o = base;
    o.num_scales = row.ms ? base.num_scales : 1;
    o.depth_normal_consistency = row.gc;
    o.refine = row.ref;
    mvs::PatchMatch pm(o);
    const std::unique_ptr<refine::GraphRefiner> refiner = MakeRefiner(refiner_options, o, config);
    pm.SetRefiner(refiner.get());
    LogInfo(StrCat("ablation: ", row.name));
    std::vector<DepthNormalMaps> maps = pm.Run(sequence, row.kp ? seed_function : nullptr);
    std::vector<ImageF> depth;
    for (DepthNormalMaps& m : maps) depth.push_back(std::move(m.depth));
    const eval::SequenceEvaluation q = eval::EvaluateSequence(sequence, depth, sources);
    const eval::DepthMetrics d = q.dense.Mean(), m = q.filtered.Mean();
    const double ms = 1e3 * pm.stats().total / std::max(1, pm.stats().frames);
    char line[512];
    std::snprintf(
        line, sizeof(line),
        "| %s | %s | %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | "
        "%.3f | %.3f | %.1f |\n",
        row.name, Mark(row.ms).c_str(), Mark(row.kp).c_str(), Mark(row.gc).c_str(),
        Mark(row.ref).c_str(), d.completeness, d.abs_rel, d.sq_rel, d.rmse, d.rmse_log, d.delta1,
        d.delta2, d.delta3, m.completeness, m.abs_rel, m.rmse, ms);
    table << line;
    std::printf("%s", line);
    eval::EvalReportInfo info;
    json << (r ? "," : "") << "\n    {\"name\": \"" << row.name << "\", \"ms_per_frame\": " << ms
         << ", \"dense\": " << eval::MetricsToJson(q.dense, info)
         << ", \"mv_filtered\": " << eval::MetricsToJson(q.filtered, info) << "}";
  }
  json << "\n  ]\n}\n";

  std::ofstream out(args.Get("out"));
  if (!out) throw InputError(args.Get("out"), "cannot write");
  out << "# Ablation on " << fs::path(path).filename().string() << " (" << sequence.size()
      << " frames, " << sequence.frames[0].camera.width << "x" << sequence.frames[0].camera.height
      << ", " << device << ")\n\n"
      << "Written by `urbanmvs ablation`. Ground truth: each frame's own LiDAR scan (BASELINES.md "
         "protocol);\n"
      << "KP = keypoint seeds from " << kp.path << ".\n\n"
      << table.str();
  if (args.Has("json")) std::ofstream(args.Get("json")) << json.str();
  return 0;
}

}  // namespace urbanmvs::cli
