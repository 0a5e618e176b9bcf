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
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/refine/refiner_options.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/studies/ablation.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs ablation DATASET --out RESULTS.md [--config FILE] [--keypoints PATH]\n"
    "                         [--frames A:B] [--backend cpu|cuda] [--json OUT]\n"
    "\n"
    "Runs the paper's ablation (Table II) on a KITTI dataset and scores every row against the "
    "frames'\n"
    "own LiDAR (protocol of docs/PROTOCOL.md, dense and mv-filtered). Rows: Baseline (ACMP: single "
    "scale,\n"
    "planar priors, geometric passes), Baseline + MS + Ref, + MS, + MS + KP, + MS + KP + GC, and "
    "the\n"
    "full method (+ Ref). MS = 3 scales, KP = keypoint seeds (--keypoints: a COLMAP model; "
    "default\n"
    "DATASET/colmap_sparse), GC = the depth-normal consistency term, Ref = the refiner at every "
    "scale.\n"
    "The other parameters come from the config's patch_match: and refine: sections.\n";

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

  const std::string device =
      base.backend == mvs::Backend::kCuda ? gpu::DeviceDescription(0) : "CPU";
  if (std::string error; !refiner_options.Check(&error)) FailOptions(config, "refine", error);
  std::ostringstream table;
  table << studies::AblationTableHeader();
  const std::vector<studies::AblationResult> results =
      studies::RunAblation(sequence, base, refiner_options, *keypoints,
                           studies::PaperAblationRows(), [&](const studies::AblationResult& r) {
                             const std::string line = studies::AblationTableLine(r);
                             table << line;
                             std::printf("%s", line.c_str());
                           });

  std::ofstream out(args.Get("out"));
  if (!out) throw InputError(args.Get("out"), "cannot write");
  out << "# Ablation on " << fs::path(path).filename().string() << " (" << sequence.size()
      << " frames, " << sequence.frames[0].camera.width << "x" << sequence.frames[0].camera.height
      << ", " << device << ")\n\n"
      << "Written by `urbanmvs ablation`. Ground truth: each frame's own LiDAR scan "
         "(docs/PROTOCOL.md "
         "protocol);\n"
      << "KP = keypoint seeds from " << kp.path << ".\n\n"
      << table.str();
  if (args.Has("json"))
    std::ofstream(args.Get("json")) << studies::AblationJson(results, path, device);
  return 0;
}

}  // namespace urbanmvs::cli
