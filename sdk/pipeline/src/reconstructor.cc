#include "urbanmvs/pipeline/reconstructor.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "map_worker.h"
#include "run_identity.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/frame_sources.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/memory_usage.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/dataset_frames.h"
#include "urbanmvs/io/file_io.h"
#include "urbanmvs/map/map_frame.h"
#include "urbanmvs/mvs/source_views.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace fs = std::filesystem;

namespace urbanmvs::pipeline {
namespace {

// Unwinds PatchMatch::Run from the result callback (its scheduler rethrows a callback's exception
// once every worker has stopped) when the caller cancels.
struct Cancelled {};

// Finished frames that may wait for the map side: enough to keep PatchMatch's workers going while
// a checkpoint writes, few enough to bound the memory (each holds its depth, normal and cost
// maps).
constexpr int kQueuedFrames = 4;

ReconstructOptions Checked(ReconstructOptions options) {
  options.refine.backend = options.patch_match.backend;  // the refiner works on PatchMatch's maps
  std::string section, error;
  if (!options.Check(&section, &error)) throw std::invalid_argument(section + "." + error);
  return options;
}

}  // namespace

Reconstructor::Reconstructor(ReconstructOptions options) : options_(Checked(std::move(options))) {}

Sequence Reconstructor::Load(const std::string& path, bool load_images) const {
  return LoadSequence(path, options_, load_images);
}

namespace {

// What a run reads of the dataset at `path`: the seed provider's sensors, and the stereo partner as
// a PatchMatch source where the recording has one.
io::DatasetOptions RunDatasetOptions(const std::string& path, const ReconstructOptions& options) {
  io::DatasetOptions o = options.dataset;
  if (options.seeds && options.seeds->NeedsScans()) o.load_scans = true;
  if (options.seeds && options.seeds->NeedsRightCamera()) o.load_right = true;
  if (options.patch_match.stereo_source && io::HasRightCamera(path, o)) o.load_right = true;
  return o;
}

}  // namespace

Sequence LoadSequence(const std::string& path, const ReconstructOptions& options,
                      bool load_images) {
  io::DatasetOptions o = RunDatasetOptions(path, options);
  o.load_images = o.load_images && load_images;
  if (!load_images) o.load_scans = o.load_right = false;
  Sequence sequence = io::ReadDataset(path, o);
  if (sequence.frames.empty()) throw InputError(path, "no frames in the requested range");
  return sequence;
}

Recording Reconstructor::Open(const std::string& path) const {
  Recording recording;
  const io::DatasetOptions o = RunDatasetOptions(path, options_);
  if (!o.load_images || (options_.seeds && options_.seeds->NeedsImages())) {
    recording.sensors = LoadSequence(path, options_);
    return recording;
  }
  auto frames = std::make_shared<io::DatasetFrameSource>(path, o);
  if (o.load_scans) {  // the frame source reads no scans: read them once, for the seeds
    io::DatasetOptions scans = o;
    scans.load_images = scans.load_right = false;
    recording.sensors = io::ReadDataset(path, scans);
  } else {
    recording.sensors = frames->info();
  }
  recording.frames = std::move(frames);
  return recording;
}

ReconstructReport Reconstructor::Run(const Sequence& sequence, const std::string& map_dir,
                                     const std::string& source, bool resume,
                                     const ReconstructCallbacks& callbacks) {
  return RunOn(SequenceFrameSource(sequence), sequence, map_dir, source, resume, callbacks);
}

ReconstructReport Reconstructor::Run(const Recording& recording, const std::string& map_dir,
                                     const std::string& source, bool resume,
                                     const ReconstructCallbacks& callbacks) {
  if (recording.frames == nullptr)
    return Run(recording.sensors, map_dir, source, resume, callbacks);
  if (recording.frames->size() != recording.sensors.size()) {
    throw std::invalid_argument(StrCat("Recording: ", recording.frames->size(), " frames but ",
                                       recording.sensors.size(), " in its sensors"));
  }
  return RunOn(*recording.frames, recording.sensors, map_dir, source, resume, callbacks);
}

ReconstructReport Reconstructor::RunOn(const FrameSource& frames, const Sequence& sequence,
                                       const std::string& map_dir, const std::string& source,
                                       bool resume, const ReconstructCallbacks& callbacks) {
  if (sequence.frames.empty()) throw InputError(source, "no frames to reconstruct");
  ReconstructReport report;
  const int n = sequence.size();
  report.frames = n;

  // --- Map ---------------------------------------------------------------------------------------
  const fs::path out = map_dir;
  const std::string identity = internal::RunIdentity(source, sequence);
  if (resume) internal::CheckResumedRun(map_dir, identity);
  map::TileMap tile_map(map_dir, options_.map, map::LocalMapFrame(options_.map.world_up),
                        resume ? map::OpenMode::kResume : map::OpenMode::kCreate);
  if (!resume || !fs::exists(out / internal::kRunFile))
    io::WriteFileAtomically((out / internal::kRunFile).string(), identity);
  // The options that made the map. A resumed run keeps the first run's file: its options may
  // differ only where they do not change the map (e.g. the backend).
  if (!resume || !fs::exists(out / kConfigFile))
    io::WriteFileAtomically((out / kConfigFile).string(),
                            "# The options of the run that made this map\n" + ToYaml(options_));
  const int resume_from = std::min(n, tile_map.next_frame());
  report.first_fused = resume_from;
  if (resume_from >= n && tile_map.resumed()) {
    LogInfo(StrCat("reconstruct: ", map_dir, " already holds all ", n, " frames"));
  }

  // --- Depth stage and fusion ------------------------------------------------------------------
  fusion::StreamingFusion fusion(options_.fusion);
  if (!tile_map.resume_state().empty()) fusion.RestoreState(tile_map.resume_state());

  // A resumed run re-estimates the frames whose maps the remaining ones depend on (each geometric
  // pass reads the sources' maps of the pass before; the sources come from the poses, so a stop
  // reaches further back) and fuses only the frames not yet in the map. Random numbers are keyed by
  // frame number: the maps are the same as in an uninterrupted run.
  int first = 0;
  if (resume_from > 0 && resume_from < n) {
    std::vector<Pose> poses;
    for (const Frame& f : sequence.frames) poses.push_back(f.T_world_camera);
    first = mvs::ComputeRange(mvs::PatchMatchDependencies(poses, options_.patch_match), resume_from,
                              n, mvs::PatchMatchChain(options_.patch_match))
                .first;
  }
  // PatchMatch loads each frame once and fusion again for its colours a few frames later: the
  // cache holds the frames in between (PatchMatch's window of sources, its streams, the map queue),
  // and their stereo partners, so that each image is read once.
  const SubFrameSource part_frames(frames, first, n);
  const int window = 2 * options_.patch_match.max_source_offset + options_.patch_match.gpu_streams +
                     kQueuedFrames + 2;
  const CachedFrameSource cached(part_frames, frames.HasRight() ? 2 * window : window);
  // The seeds index the frames of the part from 0, as PatchMatch does.
  const Sequence sub = first > 0 ? SubSequence(sequence, first, n) : Sequence();
  const Sequence& part = first > 0 ? sub : sequence;

  auto insert = [&](std::vector<fusion::FusedBatch>&& batches) {
    for (fusion::FusedBatch& b : batches) {
      report.points += b.cloud.size();
      if (callbacks.on_points) callbacks.on_points(b.cloud);
      const Timeline::Span span(callbacks.timeline, "map insert", b.frame);
      tile_map.Insert(b.cloud);
    }
  };
  // Test hook: URBANMVS_TEST_EXIT_AFTER_CHECKPOINT=K ends the process (exit status 75, no clean-up)
  // right after its K-th checkpoint, as a crash there would; tests resume the map and compare.
  const char* exit_hook = std::getenv("URBANMVS_TEST_EXIT_AFTER_CHECKPOINT");
  const int exit_after_checkpoint = exit_hook != nullptr ? std::atoi(exit_hook) : 0;
  int checkpoints = 0;
  Timer since_checkpoint;
  const int to_fuse = n - resume_from;
  // The map side of each frame, on the map worker's thread.
  auto fuse_frame = [&](int frame, DepthNormalMaps&& maps) {
    if (callbacks.on_depth) callbacks.on_depth(frame, maps);
    std::vector<fusion::FusedBatch> batches;
    {
      const Timeline::Span span(callbacks.timeline, "fusion", frame);
      batches = fusion.Push(frame, cached.Load(frame - first), std::move(maps));
    }
    insert(std::move(batches));
    ++report.fused_frames;
    if (callbacks.timeline) callbacks.timeline->Count("resident MiB", ResidentMiB());
    if (callbacks.on_progress) callbacks.on_progress(report.fused_frames, to_fuse);
    // Read after on_progress, so that a cancel from there takes effect at this frame.
    const bool cancel = frame + 1 < n && callbacks.cancel != nullptr && callbacks.cancel->load();
    const bool every =
        options_.checkpoint_every > 0 && (frame + 1) % options_.checkpoint_every == 0;
    const bool due = options_.checkpoint_seconds > 0 && frame + 1 < n &&
                     since_checkpoint.Seconds() >= options_.checkpoint_seconds;
    if (cancel || every || due) {
      const Timeline::Span span(callbacks.timeline, "checkpoint", frame);
      tile_map.Checkpoint(frame + 1, fusion.SaveState());
      since_checkpoint.Restart();
      if (++checkpoints == exit_after_checkpoint) std::_Exit(75);
    }
    if (cancel) throw Cancelled{};
  };
  if (first < n && resume_from < n) {
    try {
      internal::MapWorker map_worker(fuse_frame, kQueuedFrames);
      Estimate(
          cached, part,
          [&](int i, DepthNormalMaps&& maps) {
            const int frame = first + i;
            if (frame >= resume_from) map_worker.Push(frame, std::move(maps));
          },
          &report.patch_match, callbacks.timeline);
      map_worker.Finish();
    } catch (const Cancelled&) {
      report.cancelled = true;
    }
  }
  report.fusion_seconds = fusion.stats().seconds;
  if (report.cancelled) {
    LogInfo(StrCat("reconstruct: cancelled after frame ", resume_from + report.fused_frames - 1,
                   "; the map in ", map_dir, " resumes from there"));
    report.map = tile_map.stats();
    report.tiles = tile_map.Tiles().size();
    return report;
  }
  {
    std::vector<fusion::FusedBatch> batches;
    {
      const Timeline::Span span(callbacks.timeline, "fusion", n - 1);
      batches = fusion.Finish();
    }
    insert(std::move(batches));
  }
  const Timeline::Span finalize(callbacks.timeline, "finalize");
  if (resume_from < n && report.patch_match.frames == 0) {
    throw InputError(source, NothingReconstructed(options_.patch_match, n - resume_from));
  }
  if (resume_from < n && report.points == 0) {
    LogWarning(StrCat("reconstruct: 0 fused points: no pixel was seen consistently by ",
                      "fusion.min_views source views (check the poses, the depth range and the "
                      "fusion section of the config)"));
  }
  tile_map.Finalize(n);
  report.fusion_seconds = fusion.stats().seconds;
  report.complete = true;
  report.map = tile_map.stats();
  report.tiles = tile_map.Tiles().size();
  return report;
}

void Reconstructor::Estimate(const Sequence& sequence,
                             const mvs::PatchMatch::ResultCallback& on_maps,
                             mvs::PatchMatchStats* stats, Timeline* timeline) const {
  Estimate(SequenceFrameSource(sequence), sequence, on_maps, stats, timeline);
}

void Reconstructor::Estimate(const FrameSource& frames, const Sequence& sequence,
                             const mvs::PatchMatch::ResultCallback& on_maps,
                             mvs::PatchMatchStats* stats, Timeline* timeline) const {
  if (frames.size() != sequence.size()) {
    throw std::invalid_argument(StrCat("Reconstructor::Estimate: ", frames.size(), " frames but ",
                                       sequence.size(), " in the sensors"));
  }
  mvs::PatchMatch patch_match(options_.patch_match);
  patch_match.SetTimeline(timeline);
  std::unique_ptr<refine::GraphRefiner> refiner;
  if (options_.patch_match.refine) {
    refiner = std::make_unique<refine::GraphRefiner>(options_.refine);
    patch_match.SetRefiner(refiner.get());
  }
  mvs::PatchMatch::SeedFunction seeds;
  if (options_.seeds && options_.seeds->GivesSeeds())
    seeds = sensors::MakeSeedFunction(*options_.seeds, sequence);
  // Also when an exception stops the run: the statistics of the frames done.
  struct KeepStats {
    const mvs::PatchMatch& patch_match;
    mvs::PatchMatchStats* stats;
    ~KeepStats() {
      if (stats != nullptr) *stats = patch_match.stats();
    }
  } keep{patch_match, stats};
  patch_match.Run(frames, on_maps, seeds);
}

Sequence SubSequence(const Sequence& sequence, int begin, int end) {
  Sequence part;
  part.source = sequence.source;
  part.T_camera_lidar = sequence.T_camera_lidar;
  part.has_lidar_extrinsic = sequence.has_lidar_extrinsic;
  for (int i = begin; i < end; ++i) {
    part.frames.push_back(sequence.frames[i]);
    if (sequence.HasRight()) part.right_frames.push_back(sequence.right_frames[i]);
    if (sequence.HasScans()) part.scans.push_back(sequence.scans[i]);
  }
  return part;
}

std::string NothingReconstructed(const mvs::PatchMatchOptions& patch_match, int frames) {
  return StrCat("no frame could be reconstructed: none of the ", frames,
                " frame(s) has a source view at least patch_match.min_baseline ",
                patch_match.min_baseline, " m away within ", patch_match.max_source_offset,
                " frames (a single frame, or a car that does not move)");
}

}  // namespace urbanmvs::pipeline
