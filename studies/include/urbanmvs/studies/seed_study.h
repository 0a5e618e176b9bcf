// The seed study (the paper's figure "RMSE vs number of input depth values"): PatchMatch runs with
// a sweep of seed counts and noise levels per provider, each scored against LiDAR ground truth that
// no seed came from.
//
// Every frame's scan is split once, pixel-aware (eval::SplitScan): a fraction of its pixels is
// reserved for seeding, the rest is the evaluation set. LiDAR seeds are drawn from the reserved
// part only (the provider sees a sequence whose scans hold the seed points), and every run,
// whatever its provider, is scored with the ground truth of the full scan
// (eval::GroundTruthFromLidar) masked to the evaluation pixels, so all runs share one evaluation
// set and no method is ever scored on its own seeds.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "urbanmvs/core/image.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/mvs/level_refiner.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::studies {

// What a study frame hands to SeedStudyOptions::on_frame (diagnostics, e.g. a benchmark that tries
// other treatments of the same maps). Pointers are valid during the call only.
struct SeedStudyFrame {
  const std::string* provider = nullptr;
  int requested_count = 0;
  double noise_percent = 0;
  int frame = 0;                          // index into the sequence
  const DepthNormalMaps* maps = nullptr;  // PatchMatch's result
  // The frame's seeds as PatchMatch had them (planes, fallback); null unseeded.
  const SeedMap* seeds = nullptr;
  // The seeds alone, no image used (SeedProvider::SeedOnlyDepth); null unseeded.
  const ImageF* seeds_only = nullptr;
  const ImageF* ground_truth = nullptr;
  const ImageU8* eval_mask = nullptr;  // 0 = not scored
};

struct SeedStudyOptions {
  mvs::PatchMatchOptions patch_match;
  // The Ref stage of every run when patch_match.refine is on (not owned; null = no refinement).
  mvs::LevelRefiner* refiner = nullptr;
  // Seed counts per frame; -1 = all the provider has. 0 is the unseeded baseline, run once for all
  // providers.
  std::vector<int> counts = {0, 100, 300, 1000, 3000, 10000, -1};
  // Depth noise levels, percent of the depth (SeedQualityOptions::depth_noise_percent), each >= 0.
  std::vector<double> noise_percent = {0.0};
  // Fraction of each scan's pixels reserved for seeding, in (0, 1); the rest is the evaluation set.
  double seed_fraction = 0.5;
  uint64_t seed = 2026;  // key of the scan split and of the seed subsets
  // Frames at each end of the sequence that are reconstructed (they serve as sources) but not
  // scored, >= 0. With forward motion the first frame's near road is seen by none of its sources
  // (they are all ahead), so short windows are best scored without their ends. 0 scores every frame
  // (docs/PROTOCOL.md).
  int unscored_edge_frames = 0;
  // Called for every scored frame of every PatchMatch run, from PatchMatch's result callback.
  std::function<void(const SeedStudyFrame&)> on_frame;
  // The ground-truth protocol (docs/PROTOCOL.md). occlusion_window 0 = ScaledOcclusionWindow(fx) of
  // each frame's camera: 7 pixels at KITTI's full resolution, 3 at half resolution (the same
  // angle).
  eval::LidarDepthOptions ground_truth = [] {
    eval::LidarDepthOptions o;
    o.occlusion_window = 0;
    return o;
  }();
  eval::EvalOptions metrics;

  bool Check(std::string* error) const;
};

// The scalar options as the config's `seed_study:` section (the lists come from the command line).
template <class V>
void VisitFields(SeedStudyOptions& o, V& v) {
  v("seed_fraction", o.seed_fraction);
  v("seed", o.seed);
  v("unscored_edge_frames", o.unscored_edge_frames);
  v("gt_occlusion_window", o.ground_truth.occlusion_window);
  v("gt_max_depth", o.ground_truth.max_depth);
}

// One run of the sweep: PatchMatch with the seeds, or the seeds alone.
struct SeedStudyRun {
  std::string provider;  // "none" for the unseeded baseline
  // "patchmatch", or "seeds_only": the provider's seeds without any image
  // (SeedProvider::SeedOnlyDepth, e.g. LiDAR interpolated over its Delaunay triangles), scored on
  // the same pixels of the same frames as the PatchMatch run with the same seeds.
  std::string method = "patchmatch";
  int requested_count = 0;  // -1 = all
  double noise_percent = 0;
  double mean_samples = 0;          // seeds per frame actually used (after the quality controls)
  double mean_seeded_fraction = 0;  // of the pixels, seeded in the SeedMap
  eval::DepthMetrics metrics;       // mean over frames (eval::MetricsAccumulator)
  // Where the error lies, over the same evaluation pixels split by the seed map (seeded runs; zero
  // for the baseline): Abs Rel of the result inside the seeded pixels, of the seed map itself
  // there (what the seeds alone would give), and of the result outside them. Means over frames.
  // A result far worse than its seeds inside means PatchMatch overrules good seeds.
  double abs_rel_seeded = 0;
  double seed_abs_rel = 0;
  double abs_rel_unseeded = 0;
  int frames = 0;      // frames scored
  double seconds = 0;  // wall clock of the run
};

// A provider named in the sweep, prepared by the caller (options from the config). Its quality
// options are the base that each run's count and noise override.
struct StudyProvider {
  std::string name;
  std::unique_ptr<sensors::SeedProvider> provider;
};

// Runs the sweep on `sequence` (frames with images, one scan per frame, the LiDAR extrinsic).
// Every seeded run is followed by the "seeds_only" run of the same seeds.
// `on_run`, if set, is called after each run (progress, partial CSV). Throws std::invalid_argument
// for bad options (also when 2 * unscored_edge_frames >= the number of frames), InputError for
// missing sensor data, UnsupportedError if the backend cannot run.
std::vector<SeedStudyRun> RunSeedStudy(
    const Sequence& sequence, std::vector<StudyProvider>& providers,
    const SeedStudyOptions& options,
    const std::function<void(const SeedStudyRun&)>& on_run = nullptr);

// The sequence at 1 / factor resolution (factor 1, 2, 4, 8): images, masks and right frames
// downsampled by repeated Downsample2x with cameras PinholeCamera::Downsampled(); poses and scans
// kept. A mask pixel is kept when all four of its source pixels are (as PatchMatch's own mask
// pyramid). Throws std::invalid_argument for another factor.
Sequence DownsampleSequence(const Sequence& sequence, int factor);

// CSV, one row per run, written atomically:
// provider,method,requested_count,noise_percent,mean_samples,
// mean_seeded_fraction,abs_rel,sq_rel,rmse,rmse_log,delta1,delta2,delta3,completeness,num_gt,num_evaluated,
// frames,seconds,abs_rel_seeded,seed_abs_rel,abs_rel_unseeded.
std::string SeedStudyCsv(const std::vector<SeedStudyRun>& runs);
void WriteSeedStudyCsv(const std::string& path, const std::vector<SeedStudyRun>& runs);
// The effective options of a study (YAML text, e.g. from io::ConfigWriter), written atomically.
void WriteSeedStudyConfig(const std::string& path, const std::string& yaml);

// The figure: RMSE (left) and Abs Rel (right) against seeds per frame (log axis, the unseeded
// baseline at "0"), one line per provider (colour) and noise level (line style; the seeds-only
// runs dashed, thin, in the provider's colour), with a legend and
// `caption` (the data source and its attribution) at the bottom. RGB, width x height pixels (at
// least 640 x 360).
ImageU8 DrawSeedStudyPlot(const std::vector<SeedStudyRun>& runs, const std::string& caption = "",
                          int width = 1280, int height = 560);
// DrawSeedStudyPlot written through io::WritePng (atomically).
void WriteSeedStudyPlot(const std::string& path, const std::vector<SeedStudyRun>& runs,
                        const std::string& caption = "");

}  // namespace urbanmvs::studies
