// The reconstruction pipeline as one object: seeds -> PatchMatch (with the refiner at every scale)
// -> multi-view fusion -> a tile map on disk, with checkpoints, resume, per-frame callbacks and a
// cancel flag. The CLI's `reconstruct` and the Python module are thin shells over it.
//
//   pipeline::Reconstructor reconstructor(options);
//   const pipeline::Recording recording = reconstructor.Open("kitti/dataset/sequences/04");
//   pipeline::ReconstructCallbacks callbacks;
//   callbacks.on_progress = [](int done, int total) { ... };
//   const pipeline::ReconstructReport report =
//       reconstructor.Run(recording, "map_04", "kitti/dataset/sequences/04", /*resume=*/false,
//       callbacks);
//
// The map folder holds the tiles, the manifest, the checkpointed fusion state, run.txt (what the
// map was made from) and config.yaml (the options it was made with, a config that reads back). A
// run that stops (cancel, crash, kill) leaves the map of its last checkpoint; Run(..., resume =
// true) continues it and gives the same map as an uninterrupted run.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/point_cloud.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/core/timeline.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/pipeline/reconstruct_options.h"

namespace urbanmvs::pipeline {

// Called one at a time and in frame order, from the run's map thread (fusion, the tile map and
// checkpoints run there, apart from PatchMatch's workers). `frame` is the position in the sequence.
// An exception of a callback stops the run and propagates from Run.
struct ReconstructCallbacks {
  // After each frame is fused: frames done by this run and the frames it has to do.
  std::function<void(int done, int total)> on_progress;
  // Each frame's finest depth, normal and cost maps before fusion (empty for a frame without
  // usable source views). Frames a resumed run only re-estimates (already in the map) are not
  // reported.
  std::function<void(int frame, const DepthNormalMaps& maps)> on_depth;
  // The points fusion releases, in the world frame, as they go into the map.
  std::function<void(const PointCloud& points)> on_points;
  // Read after each frame: once true, the run checkpoints the map at that frame and returns with
  // ReconstructReport::cancelled set (a resumed run continues from there).
  const std::atomic<bool>* cancel = nullptr;
  // Records the run's stages per thread (PatchMatch's, and fusion, map insert and checkpoint) and
  // the resident memory after each fused frame ("resident MiB"), for Timeline::WriteChromeTrace
  // (not owned; null: no record).
  Timeline* timeline = nullptr;
};

struct ReconstructReport {
  int frames = 0;          // frames of the sequence
  int first_fused = 0;     // the first frame this run fused (> 0 when it resumed a map)
  int fused_frames = 0;    // frames this run fused
  bool cancelled = false;  // stopped by ReconstructCallbacks::cancel
  bool complete = false;   // the map holds every frame and is finalized
  size_t points = 0;       // points fusion released in this run
  mvs::PatchMatchStats patch_match;
  double fusion_seconds = 0;  // fusion's own time
  map::TileMapStats map;
  size_t tiles = 0;  // tiles of the map
};

// A dataset as a run reads it. With `frames` set, each image is read when PatchMatch loads its
// frame (io::DatasetFrameSource) and `sensors` holds every frame's camera and pose without its
// image, with the scans where the seed provider reads them: the images held do not grow with the
// length of the drive. With `frames` null, `sensors` holds the images too (a seed provider that
// reads them all up front, SeedProvider::NeedsImages, or frames made in memory).
struct Recording {
  std::shared_ptr<const FrameSource> frames;
  Sequence sensors;
  int size() const { return sensors.size(); }
};

// The options a map was made with, in its folder.
inline constexpr const char* kConfigFile = "config.yaml";

class Reconstructor {
 public:
  // Throws std::invalid_argument "section.key: problem" (ReconstructOptions::Check) on bad options.
  // The refiner runs on PatchMatch's backend.
  explicit Reconstructor(ReconstructOptions options);

  // The frames of the dataset at `path` (options.dataset) with what the run needs besides the
  // images: the LiDAR scans or the right camera when the seed provider asks for them, and the
  // right camera as a PatchMatch source where the recording has one (patch_match.stereo_source).
  // `load_images` false reads cameras and poses only. Throws InputError (naming the file) on bad
  // input or when no frame is left.
  Sequence Load(const std::string& path, bool load_images = true) const;
  // The dataset at `path` read on demand where the seed provider allows it (Recording). Throws
  // InputError (naming the file) on bad input or when no frame is left; an image that turns bad
  // later stops Run with InputError naming it.
  Recording Open(const std::string& path) const;

  // Reconstructs `sequence` into the map folder `map_dir`. A new run (resume false) creates the
  // map and refuses a folder that already holds one; a resumed run continues the folder's last
  // checkpoint and refuses a map made from other frames (`source` and the frame numbers, kept in
  // run.txt). Throws InputError (naming `source`) when no frame could be reconstructed, and the
  // map's and the stages' errors (disk full, ...) with what was checkpointed kept.
  ReconstructReport Run(const Sequence& sequence, const std::string& map_dir,
                        const std::string& source, bool resume = false,
                        const ReconstructCallbacks& callbacks = {});
  // The same over a Recording: the same map as Run over the sequence Load reads.
  ReconstructReport Run(const Recording& recording, const std::string& map_dir,
                        const std::string& source, bool resume = false,
                        const ReconstructCallbacks& callbacks = {});

  // The depth stage alone: seeds -> PatchMatch -> refiner over `sequence`, each frame's finest
  // maps handed to `on_maps` in frame order (positions in `sequence`), for a program that fuses
  // elsewhere (a rank of a distributed run). An exception of `on_maps` stops the run and
  // propagates; `stats`, if given, then holds PatchMatch's statistics of the frames done.
  // `timeline`, if given, records the stages (PatchMatch::SetTimeline).
  void Estimate(const Sequence& sequence, const mvs::PatchMatch::ResultCallback& on_maps,
                mvs::PatchMatchStats* stats = nullptr, Timeline* timeline = nullptr) const;
  // The same over `frames`, with `sensors` (frame for frame the same cameras and poses, with what
  // the seed provider reads; images only if it NeedsImages) for the seeds.
  void Estimate(const FrameSource& frames, const Sequence& sensors,
                const mvs::PatchMatch::ResultCallback& on_maps,
                mvs::PatchMatchStats* stats = nullptr, Timeline* timeline = nullptr) const;

  const ReconstructOptions& options() const { return options_; }

 private:
  ReconstructReport RunOn(const FrameSource& frames, const Sequence& sensors,
                          const std::string& map_dir, const std::string& source, bool resume,
                          const ReconstructCallbacks& callbacks);

  ReconstructOptions options_;
};

// Reconstructor::Load with `options` (e.g. another frame range of the same run).
Sequence LoadSequence(const std::string& path, const ReconstructOptions& options,
                      bool load_images = true);

// Frames [begin, end) of `sequence` with their stereo partners and scans (a copy).
Sequence SubSequence(const Sequence& sequence, int begin, int end);

// Why a run of `frames` frames reconstructed none (every frame was skipped for want of sources).
std::string NothingReconstructed(const mvs::PatchMatchOptions& patch_match, int frames);

}  // namespace urbanmvs::pipeline
