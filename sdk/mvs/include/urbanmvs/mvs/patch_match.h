// PatchMatch multi-view stereo over a sequence: the schedule of ../shared/reference/ALGORITHM.md
// ("Multi-scale and the order within a scale") on the CPU or the GPU.
//
//   for each pyramid level, coarsest first, for every frame:
//     (1) initialize: seeds or random at the coarsest level; joint bilateral upsampling at finer
//     levels (2) N_photo photometric iterations (+ the detail restorer at finer levels) (3) planar
//     priors (support points, Delaunay, planes), N_planar iterations (4) N_geom geometric passes,
//     each reading the source frames' depth from the previous pass (5) the refiner, if one is set
//     and options.refine is on
//
// Frames stream through a sliding window: a frame is loaded when it is needed as a reference or
// source, and released (after its result is handed to the callback) once no other frame needs it,
// so memory does not grow with the length of the sequence. Results come out in frame order.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/core/timeline.h"
#include "urbanmvs/mvs/level_refiner.h"
#include "urbanmvs/mvs/patch_match_options.h"

namespace urbanmvs::mvs {

// Wall-clock seconds per stage, summed over frames (stages of different frames may overlap on the
// GPU).
struct PatchMatchStats {
  double load = 0;        // reading images, building pyramids, upload
  double initialize = 0;  // random/seeded initialization or upsampling
  double photometric = 0;
  double planar = 0;  // support points, triangulation, prior iterations
  double geometric = 0;
  double refine = 0;
  double output = 0;                  // download and conversion of the results
  double total = 0;                   // wall clock of Run()
  std::vector<double> frame_seconds;  // per frame: the sum of its own stage times
  int frames = 0;
  int skipped_frames = 0;  // frames without usable source views
};

class PatchMatch {
 public:
  // Seeds of one frame at full resolution (an empty SeedMap = random initialization).
  using SeedFunction = std::function<SeedMap(int frame, const Frame& frame_data)>;
  // Called once per frame, in frame order, with the finest-level maps (empty maps for skipped
  // frames).
  using ResultCallback = std::function<void(int frame, DepthNormalMaps&& maps)>;

  // Throws std::invalid_argument with Check()'s message on bad options, UnsupportedError if the
  // backend cannot run here.
  explicit PatchMatch(const PatchMatchOptions& options);
  ~PatchMatch();
  PatchMatch(const PatchMatch&) = delete;
  PatchMatch& operator=(const PatchMatch&) = delete;

  // The refiner of the `Ref` stage (not owned). Without one, options.refine is ignored.
  void SetRefiner(LevelRefiner* refiner);
  // Records every stage of every frame (load, seeds, initialize, photometric, planar, geometric,
  // refine, output, retire) on the thread that ran it (not owned; null: no record).
  void SetTimeline(Timeline* timeline);

  // Reconstructs every frame of `frames`. Source views come from the same FrameSource.
  void Run(const FrameSource& frames, const ResultCallback& on_result,
           const SeedFunction& seeds = nullptr);
  // Convenience: the whole sequence, results in memory.
  std::vector<DepthNormalMaps> Run(const Sequence& sequence, const SeedFunction& seeds = nullptr);

  const PatchMatchStats& stats() const;
  const PatchMatchOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace urbanmvs::mvs
