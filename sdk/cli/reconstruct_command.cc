// urbanmvs reconstruct [DATASET] --out MAP_DIR: the whole pipeline, seeds -> PatchMatch (with the
// refiner at every scale) -> multi-view fusion -> tile map -> exported tiles. Without DATASET it
// reconstructs the built-in synthetic street.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "args.h"
#include "config_sections.h"
#include "reconstruct_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/memory_usage.h"
#include "urbanmvs/core/progress.h"
#include "urbanmvs/core/timeline.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/export/map_export.h"  // ExportOptions only, unless URBANMVS_CLI_WITH_EXPORT
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/pipeline/reconstructor.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs reconstruct [DATASET] --out MAP_DIR [--config FILE] [--frames A:B]\n"
    "                            [--backend cpu|cuda] [--seeds PROVIDER] [--previews] [--resume]\n"
    "                            [--checkpoint-seconds S] [--checkpoint-every N]\n"
    "                            [--timeline FILE] [--quiet]\n"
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

}  // namespace

int RunReconstruct(int argc, char** argv) {
  const Args args(argc, argv,
                  {"out", "config", "frames", "backend", "seeds", "timeline", "checkpoint-seconds",
                   "checkpoint-every"},
                  {"previews", "resume", "quiet"});
  if (args.Help()) {
    std::cout
        << kUsage << sensors::SeedProviderNames()
        << "\n  --previews        also write each frame's depth preview (MAP_DIR/preview/NAME.png,"
           "\n                    1-80 m) and matching cost (MAP_DIR/cost/NAME.cost.bin, 4 bytes a"
           "\n                    pixel), as `urbanmvs depth` does, for `urbanmvs view`\n"
           "  --resume          continue an interrupted run in MAP_DIR (no point is added "
           "twice)\n"
           "  --checkpoint-seconds S  checkpoint the map (what --resume continues) at the first\n"
           "                    frame S seconds or more after the last checkpoint (default 30;\n"
           "                    0 = not by time)\n"
           "  --checkpoint-every N  and every N frames (default 0 = not by count)\n"
           "  --timeline FILE   write what each thread did when (every stage of every frame,\n"
           "                    fusion, map inserts, checkpoints) as a Chrome trace for Perfetto\n"
           "                    or chrome://tracing, and print the time per stage\n"
           "  --quiet           warnings and errors only\n";
    return 0;
  }
  if (args.Positional().size() > 1) throw UsageError("expected at most one DATASET (see --help)");
  if (!args.Has("out")) throw UsageError("--out MAP_DIR is required");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);

  ReconstructSetup s = ReadReconstructSetup(args);
#ifdef URBANMVS_CLI_WITH_EXPORT
  if (std::string error; !s.export_options.Check(&error)) FailOptions(s.config, "export", error);
#endif
  s.options.checkpoint_seconds = args.GetDouble("checkpoint-seconds", s.options.checkpoint_seconds);
  s.options.checkpoint_every = args.GetInt("checkpoint-every", s.options.checkpoint_every);
  pipeline::Reconstructor reconstructor(s.options);

  Timer total;
  std::string source;
  const pipeline::Recording recording = OpenReconstructRecording(args, reconstructor, &source);
  const Sequence& sequence = recording.sensors;
  const double input_seconds = total.Seconds();

  const fs::path out = args.Get("out");
  std::unique_ptr<Progress> progress;
  pipeline::ReconstructCallbacks callbacks;
  callbacks.on_progress = [&](int done, int to_do) {
    if (!progress) progress = std::make_unique<Progress>("reconstruct", to_do);
    progress->Advance();
    if (done == to_do) progress->Finish();
  };
  if (args.Has("previews")) {
    for (const char* sub : {"preview", "cost"}) fs::create_directories(out / sub);
    callbacks.on_depth = [&](int frame, const DepthNormalMaps& maps) {
      if (maps.empty()) return;
      const std::string name = fs::path(sequence.frames[frame].name).stem().string();
      eval::WriteDepthPreview((out / "preview" / (name + ".png")).string(), maps.depth, 1.0, 80.0);
      io::WriteColmapArray((out / "cost" / (name + ".cost.bin")).string(), maps.cost);
    };
  }
  std::unique_ptr<Timeline> timeline;
  if (args.Has("timeline")) {
    // Refused before the run rather than after it.
    if (!std::ofstream(args.Get("timeline"), std::ios::app))
      throw InputError(args.Get("timeline"), "cannot open the timeline file for writing");
    timeline = std::make_unique<Timeline>();
    callbacks.timeline = timeline.get();
  }
  const pipeline::ReconstructReport report =
      reconstructor.Run(recording, out.string(), source, args.Has("resume"), callbacks);
  if (timeline) {
    timeline->WriteChromeTrace(args.Get("timeline"));
    std::printf("%stimeline: %s\n", timeline->Summary().c_str(), args.Get("timeline").c_str());
  }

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

  const mvs::PatchMatchStats& st = report.patch_match;
  const double frames_done = std::max(1, st.frames);
  std::printf(
      "reconstructed %s: %d frames (%d skipped), %zu fused points, %zu map voxels in %zu tiles\n",
      source.c_str(), st.frames, st.skipped_frames, report.points,
      static_cast<size_t>(report.map.voxels), report.tiles);
  // Stage times are summed over frames that run concurrently (CUDA streams), so the refiner's part
  // is given as its share of the stage time, not subtracted from the wall clock.
  const double stage_seconds =
      st.load + st.initialize + st.photometric + st.planar + st.geometric + st.refine + st.output;
  std::printf(
      "time per frame: PatchMatch %.1f ms (refiner %.0f%% of the stage time), fusion %.1f ms; "
      "input %.1f s, export %.1f s, total %.1f s\n",
      1e3 * st.total / frames_done, stage_seconds > 0 ? 100 * st.refine / stage_seconds : 0.0,
      1e3 * report.fusion_seconds / frames_done, input_seconds, export_seconds, total.Seconds());
  std::printf("map: %s (export: %s, %zu files); peak resident memory %.0f MiB\n",
              out.string().c_str(), (out / "export").string().c_str(), exported_files,
              PeakResidentMiB());
  return 0;
}

}  // namespace urbanmvs::cli
