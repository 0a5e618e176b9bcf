// urbanmvs seed-study DATASET [--config FILE] [--frames A:B] [--downscale N] [--backend cpu|cuda]
// [--out DIR]: PatchMatch with a sweep of seed counts and noise levels per seed provider, scored
// against held-out LiDAR ground truth; writes a CSV and the paper's figure "RMSE vs number of input
// depth values".
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "args.h"
#include "config_sections.h"
#include "refiner_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/studies/seed_study.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs seed-study DATASET [--config FILE] [--frames A:B] [--downscale N] [--backend "
    "cpu|cuda]\n"
    "                           [--providers lidar,keypoints] [--counts "
    "0,100,300,1000,3000,10000,all]\n"
    "                           [--noise 0,5] [--seed-fraction 0.5] [--keypoints PATH] [--seed S] "
    "[--out DIR]\n"
    "\n"
    "How the number and the quality of seeds change PatchMatch (the paper's \"RMSE vs number of "
    "input\n"
    "depth values\"). Each frame's LiDAR scan is split pixel-aware into a seed part "
    "(--seed-fraction of its\n"
    "pixels) and an evaluation part; LiDAR seeds come from the seed part only, and every run is "
    "scored on\n"
    "the evaluation part (ground truth of the full scan, protocol of docs/PROTOCOL.md), so no run "
    "is "
    "scored on its\n"
    "own seeds. One unseeded run (count 0), then per provider, noise level and count one seeded "
    "run.\n"
    "\n"
    "Writes DIR/seed_study.csv (one row per run, rewritten after each run), DIR/seed_study.png "
    "(RMSE and\n"
    "Abs Rel against seeds per frame) and DIR/seed_study.yaml (the effective options).\n"
    "\n"
    "  --config FILE       YAML with dataset:, patch_match:, seeds: (provider options, e.g. "
    "seeds.lidar)\n"
    "                      and seed_study: (seed_fraction, seed, gt_occlusion_window, "
    "gt_max_depth) sections\n"
    "  --frames A:B        frame numbers A to B inclusive (A: = to the end)\n"
    "  --downscale N       1 (default), 2, 4 or 8: images and cameras at 1/N resolution (CPU "
    "runs)\n"
    "  --backend B         cpu or cuda (overrides the config)\n"
    "  --providers LIST    seed providers to sweep (default lidar,keypoints; see below)\n"
    "  --counts LIST       seeds per frame; 0 = the unseeded run, all = every seed (default\n"
    "                      0,100,300,1000,3000,10000,all)\n"
    "  --noise LIST        depth noise levels added to the seeds, percent of depth (default 0)\n"
    "  --seed-fraction F   share of each scan's pixels reserved for seeds, in (0, 1) (default "
    "0.5)\n"
    "  --keypoints PATH    the keypoints provider's file or folder (default: seeds.keypoints.path, "
    "else\n"
    "                      DATASET/colmap_sparse)\n"
    "  --seed S            key of the scan split and the seed subsets (default 2026)\n"
    "  --out DIR           output folder (default seed_study)\n"
    "  --quiet             warnings and errors only\n"
    "\n"
    "providers: ";

std::vector<std::string> SplitList(const std::string& flag, const std::string& text) {
  std::vector<std::string> items;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (item.empty()) throw UsageError("--" + flag + ": empty item in '" + text + "'");
    items.push_back(item);
  }
  if (items.empty()) throw UsageError("--" + flag + ": empty list");
  return items;
}

double ParseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw UsageError("--" + flag + ": not a number: '" + text + "'");
  return x;
}

std::vector<int> ParseCounts(const std::string& text) {
  std::vector<int> counts;
  for (const std::string& item : SplitList("counts", text)) {
    if (item == "all") {
      counts.push_back(-1);
      continue;
    }
    const double x = ParseNumber("counts", item);
    if (x < 0 || x != static_cast<int>(x)) {
      throw UsageError("--counts: expected whole numbers >= 0 or 'all', got '" + item + "'");
    }
    counts.push_back(static_cast<int>(x));
  }
  return counts;
}

// The seeds: section's own key (the provider a depth run uses); the study sweeps --providers
// instead.
struct SeedsSection {
  std::string provider = "none";
};
template <class V>
void VisitFields(SeedsSection& o, V& v) {
  v("provider", o.provider);
}

std::string RunTable(const std::vector<studies::SeedStudyRun>& runs) {
  std::string table =
      "provider           method       count  noise%  seeds/frame  seeded%    RMSE  AbsRel  compl"
      "  frames   AbsRel in seeds (seeds' own) / outside\n";
  char line[360];
  for (const studies::SeedStudyRun& r : runs) {
    const bool split = r.method == "patchmatch" && r.provider != "none";
    std::snprintf(line, sizeof(line), "%-18s %-10s %7s %7.2f %12.0f %8.2f %7.3f %7.4f %6.3f %7d   ",
                  r.provider.c_str(), r.method == "seeds_only" ? "seeds only" : "patchmatch",
                  r.requested_count < 0 ? "all" : std::to_string(r.requested_count).c_str(),
                  r.noise_percent, r.mean_samples, 100 * r.mean_seeded_fraction, r.metrics.rmse,
                  r.metrics.abs_rel, r.metrics.completeness, r.frames);
    table += line;
    if (split) {
      std::snprintf(line, sizeof(line), "%.4f (%.4f) / %.4f", r.abs_rel_seeded, r.seed_abs_rel,
                    r.abs_rel_unseeded);
      table += line;
    }
    table += "\n";
  }
  return table;
}

}  // namespace

int RunSeedStudy(int argc, char** argv) {
  const Args args(argc, argv,
                  {"config", "frames", "downscale", "backend", "providers", "counts", "noise",
                   "seed-fraction", "keypoints", "seed", "out"},
                  {"quiet"});
  if (args.Help()) {
    std::cout << kUsage << sensors::SeedProviderNames() << "\n";
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one DATASET (see --help)");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  const std::string path = args.Positional()[0];
  if (std::error_code ec; !fs::exists(path, ec))
    throw InputError(path, "dataset folder does not exist");

  const io::Config config =
      args.Has("config") ? io::Config::Load(args.Get("config")) : io::Config();
  io::DatasetOptions dataset;
  studies::SeedStudyOptions study;
  config.Read("dataset", &dataset);
  config.Read("patch_match", &study.patch_match);
  config.Read("seed_study", &study);
  refine::RefinerOptions refiner_options;
  config.Read("refine", &refiner_options);

  const auto range = args.GetRange("frames", {dataset.first_frame, dataset.last_frame});
  dataset.first_frame = range.first;
  dataset.last_frame = range.second;
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &study.patch_match.backend)) {
    throw UsageError("--backend: expected cpu or cuda, got '" + args.Get("backend") + "'");
  }
  const int downscale = args.GetInt("downscale", 1);
  if (downscale != 1 && downscale != 2 && downscale != 4 && downscale != 8) {
    throw UsageError("--downscale: expected 1, 2, 4 or 8, got " + std::to_string(downscale));
  }
  study.counts = ParseCounts(args.Get("counts", "0,100,300,1000,3000,10000,all"));
  study.noise_percent.clear();
  for (const std::string& n : SplitList("noise", args.Get("noise", "0"))) {
    study.noise_percent.push_back(ParseNumber("noise", n));
  }
  study.seed_fraction = args.GetDouble("seed-fraction", study.seed_fraction);
  if (args.Has("seed")) {
    const int seed = args.GetInt("seed", 0);
    if (seed < 0) throw UsageError("--seed: must be >= 0");
    study.seed = static_cast<uint64_t>(seed);
  }
  if (std::string error; !study.Check(&error)) {
    const std::string section = "patch_match.";
    if (error.rfind(section, 0) == 0)
      FailOptions(config, "patch_match", error.substr(section.size()));
    throw UsageError(error);
  }
  // Every run goes through the whole schedule, Ref included when patch_match.refine is on.
  const std::unique_ptr<refine::GraphRefiner> refiner =
      MakeRefiner(refiner_options, study.patch_match, config);
  study.refiner = refiner.get();

  // Providers, with their options from the config's seeds.<name> sections.
  const std::vector<std::string> names =
      SplitList("providers", args.Get("providers", "lidar,keypoints"));
  std::vector<studies::StudyProvider> providers;
  bool needs_right = false;
  for (const std::string& name : names) {
    if (name == "none")
      throw UsageError("--providers: 'none' is the count-0 run; list seeded providers only");
    // A name typed on the command line is the command line's error, not the config's.
    const auto& known = sensors::SeedProviders();
    if (std::none_of(known.begin(), known.end(), [&](const auto& e) { return name == e.name; })) {
      throw UsageError("--providers: unknown seed provider '" + name +
                       "' (known: " + sensors::SeedProviderNames() + ")");
    }
    if (name == "keypoints") {
      sensors::KeypointSeedOptions k;
      config.Read("seeds.keypoints", &k);
      if (args.Has("keypoints")) k.path = args.Get("keypoints");
      if (k.path.empty()) {
        const fs::path colmap = fs::path(path) / "colmap_sparse";
        if (!fs::is_directory(colmap)) {
          throw UsageError(
              "the keypoints provider needs --keypoints PATH or seeds.keypoints.path (" + path +
              " has no colmap_sparse/; tracked_keypoints needs no file)");
        }
        k.path = colmap.string();
      }
      providers.push_back({name, sensors::MakeKeypointSeedProvider(k)});
    } else {
      providers.push_back({name, sensors::CreateSeedProvider(name, config)});
    }
    needs_right |= providers.back().provider->NeedsRightCamera();
  }
  // Sections of providers not swept (one config serves several runs) and seeds.provider are still
  // checked.
  for (const sensors::SeedProviderEntry& e : sensors::SeedProviders()) {
    const std::string name = e.name;
    if (std::find(names.begin(), names.end(), name) != names.end() || !config.Has("seeds." + name))
      continue;
    if (name == "keypoints") {
      sensors::KeypointSeedOptions unused;
      config.Read("seeds.keypoints", &unused);
    } else {
      sensors::CreateSeedProvider(name, config);
    }
  }
  SeedsSection seeds_section;
  config.Read("seeds", &seeds_section);
  config.CheckNoUnusedKeys(ConfigSections());

  dataset.load_scans = true;
  // The stereo partner: for the stereo provider, and as a PatchMatch source where the recording
  // has one.
  dataset.load_right = dataset.load_right || needs_right ||
                       (study.patch_match.stereo_source && io::HasRightCamera(path, dataset));
  Sequence sequence = io::ReadDataset(path, dataset);
  if (sequence.frames.empty()) throw InputError(path, "no frames in the requested range");
  if (downscale > 1) sequence = studies::DownsampleSequence(sequence, downscale);

  const fs::path out = args.Get("out", "seed_study");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out.string(), "cannot create the folder: " + ec.message());
  const std::string csv = (out / "seed_study.csv").string();
  const std::string png = (out / "seed_study.png").string();
  {
    io::ConfigWriter writer;
    writer.Add("dataset", dataset);
    writer.Add("patch_match", study.patch_match);
    writer.Add("seed_study", study);
    studies::WriteSeedStudyConfig(
        (out / "seed_study.yaml").string(),
        StrCat("# urbanmvs seed-study ", path, " --downscale ", downscale, "\n", writer.str()));
  }

  const PinholeCamera& camera = sequence.frames[0].camera;
  LogInfo(StrCat("seed-study: ", sequence.size(), " frames of ", camera.width, "x", camera.height,
                 " from ", path, ", backend ", mvs::ToString(study.patch_match.backend), ", ",
                 providers.size(), " provider(s), seed fraction ", study.seed_fraction));
  std::string caption = "data: " + path;
  if (path.find("kitti") != std::string::npos || path.find("KITTI") != std::string::npos) {
    caption += " - KITTI (Geiger et al., IJRR 2013), CC BY-NC-SA 3.0";
  }
  std::vector<studies::SeedStudyRun> done;
  const std::vector<studies::SeedStudyRun> runs =
      studies::RunSeedStudy(sequence, providers, study, [&](const studies::SeedStudyRun& run) {
        done.push_back(run);
        studies::WriteSeedStudyCsv(csv, done);
      });
  studies::WriteSeedStudyPlot(png, runs, caption);
  std::cout << RunTable(runs);
  std::printf("wrote %s, %s\n", csv.c_str(), png.c_str());
  return 0;
}

}  // namespace urbanmvs::cli
