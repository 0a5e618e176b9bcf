// urbanmvs reconstruct [DATASET] --out MAP_DIR: the whole pipeline, seeds -> PatchMatch (with the
// refiner at every scale) -> multi-view fusion -> tile map -> exported tiles. Without DATASET it
// reconstructs the built-in synthetic street.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "args.h"
#include "reconstruct_setup.h"
#include "refiner_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/progress.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/distributed/shard_plan.h"
#include "urbanmvs/export/map_export.h"  // ExportOptions only, unless URBANMVS_CLI_WITH_EXPORT
#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/io/file_io.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs reconstruct [DATASET] --out MAP_DIR [--config FILE] [--frames A:B]\n"
    "                            [--backend cpu|cuda] [--seeds PROVIDER] [--resume] [--quiet]\n"
    "\n"
    "Reconstructs a dense 3D map: seeds (config seeds.provider) -> PatchMatch MVS with the\n"
    "refiner at every scale -> multi-view fusion -> a tile map in MAP_DIR, exported as one\n"
    "binary PCD per tile (and PLY/LAS if the config's export: section asks) in MAP_DIR/export,\n"
    "with Autoware's pointcloud_map_metadata.yaml and map_projector_info.yaml.\n"
    "Without DATASET the built-in synthetic street is reconstructed (416x128, 8 frames).\n"
    "\n"
    "  --config FILE     YAML with dataset:, patch_match:, refine:, seeds:, fusion:, map:, "
    "export:\n"
    "                    sections (configs/default.yaml documents every key)\n"
    "  --frames A:B      frame numbers A to B inclusive\n"
    "  --backend B       cpu or cuda, for PatchMatch and the refiner (overrides the config)\n"
    "  --seeds P         seed provider (overrides seeds.provider): ";

// What a map folder was made from (its run.txt): a resumed run must read the same frames, or the
// map would claim frames it never fused, or fuse some twice.
constexpr const char* kRunFile = "run.txt";

std::string RunIdentity(const std::string& source, const Sequence& sequence) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(source, ec);
  return StrCat("dataset ", ec ? source : canonical.string(), "\nframes ", sequence.size(),
                " from ", sequence.frames.front().index, " to ", sequence.frames.back().index,
                "\n");
}

// Before a resume touches the map: the same dataset and frames as the run that made it.
void CheckResumedRun(const fs::path& out, const std::string& identity) {
  const fs::path path = out / kRunFile;
  std::ifstream in(path);
  if (!in) return;  // a map of an earlier version: nothing to compare
  const std::string made((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (made == identity) return;
  auto one_line = [](std::string text) {
    for (char& c : text) c = c == '\n' ? ';' : c;
    return text;
  };
  throw InputError(
      path.string(),
      StrCat("the map was made from ", one_line(made), " this run reads ", one_line(identity),
             " --resume continues the same dataset and --frames (nothing changed)"));
}

}  // namespace

int RunReconstruct(int argc, char** argv) {
  const Args args(argc, argv, {"out", "config", "frames", "backend", "seeds"}, {"resume", "quiet"});
  if (args.Help()) {
    std::cout << kUsage << sensors::SeedProviderNames()
              << "\n  --resume          continue an interrupted run in MAP_DIR (no point is added "
                 "twice)\n"
                 "  --quiet           warnings and errors only\n";
    return 0;
  }
  if (args.Positional().size() > 1) throw UsageError("expected at most one DATASET (see --help)");
  if (!args.Has("out")) throw UsageError("--out MAP_DIR is required");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);

  ReconstructSetup s = ReadReconstructSetup(args);

  // --- Input -------------------------------------------------------------------------------------
  Timer total;
  std::string source;
  const Sequence sequence = LoadReconstructSequence(args, &s, &source);
  const double input_seconds = total.Seconds();

  // --- Map ---------------------------------------------------------------------------------------
  const fs::path out = args.Get("out");
  const std::string identity = RunIdentity(source, sequence);
  if (args.Has("resume")) CheckResumedRun(out, identity);
  map::TileMap tile_map(out.string(), s.map, map::LocalMapFrame(s.map.world_up),
                        args.Has("resume") ? map::OpenMode::kResume : map::OpenMode::kCreate);
  if (!args.Has("resume") || !fs::exists(out / kRunFile))
    io::WriteFileAtomically((out / kRunFile).string(), identity);
  const int n = sequence.size();
  const int resume_from = std::min(n, tile_map.next_frame());
  if (resume_from >= n && tile_map.resumed()) {
    LogInfo(StrCat("reconstruct: ", out.string(), " already holds all ", n, " frames"));
  }

  // --- PatchMatch + refiner + fusion -------------------------------------------------------------
  mvs::PatchMatch patch_match(s.patch_match);
  const std::unique_ptr<refine::GraphRefiner> refiner =
      MakeRefiner(s.refine, s.patch_match, io::Config());
  patch_match.SetRefiner(refiner.get());
  fusion::StreamingFusion fusion(s.fusion);
  if (!tile_map.resume_state().empty()) fusion.RestoreState(tile_map.resume_state());

  // A resumed run re-estimates the frames whose maps the remaining ones depend on (each geometric
  // pass reads the sources' maps of the pass before; the sources come from the poses, so a stop
  // reaches further back) and fuses only the frames not yet in the map. Random numbers are keyed by
  // frame number: the maps are the same as in an uninterrupted run.
  int first = 0;
  if (resume_from > 0 && resume_from < n) {
    std::vector<Pose> poses;
    for (const Frame& f : sequence.frames) poses.push_back(f.T_world_camera);
    first = distributed::ComputeRange(distributed::PatchMatchDependencies(poses, s.patch_match),
                                      resume_from, n, distributed::PatchMatchChain(s.patch_match))
                .first;
  }
  const Sequence part = SubSequence(sequence, first, n);
  SequenceFrameSource frames(part);
  const auto seeds = sensors::MakeSeedFunction(*s.provider, part);
  const int checkpoint_every = 10;
  // Test hook: URBANMVS_TEST_EXIT_AFTER_CHECKPOINT=K ends the process (exit status 75, no clean-up)
  // right after its K-th checkpoint, as a crash there would; tests resume the map and compare.
  const char* exit_hook = std::getenv("URBANMVS_TEST_EXIT_AFTER_CHECKPOINT");
  const int exit_after_checkpoint = exit_hook != nullptr ? std::atoi(exit_hook) : 0;
  int checkpoints = 0;
  Progress progress("reconstruct", n - resume_from);
  size_t points = 0;
  if (first < n && resume_from < n) {
    patch_match.Run(
        frames,
        [&](int i, DepthNormalMaps&& maps) {
          const int frame = first + i;
          if (frame < resume_from) return;
          for (fusion::FusedBatch& b : fusion.Push(frame, part.frames[i], std::move(maps))) {
            points += b.cloud.size();
            tile_map.Insert(b.cloud);
          }
          if ((frame + 1) % checkpoint_every == 0) {
            tile_map.Checkpoint(frame + 1, fusion.SaveState());
            if (++checkpoints == exit_after_checkpoint) std::_Exit(75);
          }
          progress.Advance();
        },
        s.provider->GivesSeeds() ? seeds : nullptr);
  }
  for (fusion::FusedBatch& b : fusion.Finish()) {
    points += b.cloud.size();
    tile_map.Insert(b.cloud);
  }
  progress.Finish();
  if (resume_from < n && patch_match.stats().frames == 0) {
    throw InputError(source, NothingReconstructed(patch_match.options(), n - resume_from));
  }
  if (points == 0) {
    LogWarning(StrCat("reconstruct: 0 fused points: no pixel was seen consistently by ",
                      "fusion.min_views source views (check the poses, the depth range and the "
                      "fusion section of the config)"));
  }
  tile_map.Finalize(n);

  // --- Export ------------------------------------------------------------------------------------
  Timer export_timer;
#ifdef URBANMVS_CLI_WITH_EXPORT
  const size_t exported_files =
      map_export::ExportMap(out.string(), (out / "export").string(), s.export_options).files.size();
#else
  const size_t exported_files = 0;
  LogInfo(StrCat("reconstruct: this build has no PCL; export the map with `urbanmvs export ",
                 out.string(), "`"));
#endif
  const double export_seconds = export_timer.Seconds();

  const mvs::PatchMatchStats& st = patch_match.stats();
  const double frames_done = std::max(1, st.frames);
  std::printf(
      "reconstructed %s: %d frames (%d skipped), %zu fused points, %zu map voxels in %zu tiles\n",
      source.c_str(), st.frames, st.skipped_frames, points,
      static_cast<size_t>(tile_map.stats().voxels), tile_map.Tiles().size());
  // Stage times are summed over frames that run concurrently (CUDA streams), so the refiner's part
  // is given as its share of the stage time, not subtracted from the wall clock.
  const double stage_seconds =
      st.load + st.initialize + st.photometric + st.planar + st.geometric + st.refine + st.output;
  std::printf(
      "time per frame: PatchMatch %.1f ms (refiner %.0f%% of the stage time), fusion %.1f ms; "
      "input %.1f s, export %.1f s, total %.1f s\n",
      1e3 * st.total / frames_done, stage_seconds > 0 ? 100 * st.refine / stage_seconds : 0.0,
      1e3 * fusion.stats().seconds / frames_done, input_seconds, export_seconds, total.Seconds());
  std::printf("map: %s (export: %s, %zu files)\n", out.string().c_str(),
              (out / "export").string().c_str(), exported_files);
  return 0;
}

}  // namespace urbanmvs::cli
