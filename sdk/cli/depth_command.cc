// urbanmvs depth DATASET --out DIR [--config FILE] [--frames A:B] [--backend cpu|cuda]: PatchMatch
// depth and normal maps of every frame, written as COLMAP .bin arrays, 16-bit depth PNG and a
// colour preview.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "args.h"
#include "config_sections.h"
#include "refiner_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/progress.h"
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/mvs/patch_match.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs depth DATASET --out DIR [--config FILE] [--frames A:B] [--backend cpu|cuda]\n"
    "\n"
    "Runs PatchMatch MVS (the schedule of the config's patch_match: section, with the refiner\n"
    "of its refine: section after every level when patch_match.refine is on) over the frames\n"
    "of a KITTI odometry or raw dataset and writes per frame, named after the image:\n"
    "  DIR/depth/NAME.depth.bin, DIR/normal/NAME.normal.bin  COLMAP dense arrays (float32)\n"
    "  DIR/depth/NAME.png                                  16-bit PNG, depth * 256 (KITTI)\n"
    "  DIR/cost/NAME.cost.bin                              matching cost, 1 - NCC\n"
    "  DIR/preview/NAME.png                                colourized depth (1-80 m)\n"
    "\n"
    "  --config FILE     YAML with dataset:, patch_match: and refine: sections\n"
    "                    (configs/default.yaml)\n"
    "  --frames A:B      frame numbers A to B inclusive (A: = to the end)\n"
    "  --backend B       cpu or cuda (overrides the config)\n"
    "  --quiet           warnings and errors only\n";

}  // namespace

int RunDepth(int argc, char** argv) {
  const Args args(argc, argv, {"out", "config", "frames", "backend"}, {"quiet"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one DATASET (see --help)");
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);

  io::DatasetOptions dataset;
  mvs::PatchMatchOptions options;
  refine::RefinerOptions refiner_options;
  const io::Config config =
      args.Has("config") ? io::Config::Load(args.Get("config")) : io::Config();
  config.Read("dataset", &dataset);
  config.Read("patch_match", &options);
  config.Read("refine", &refiner_options);
  config.CheckNoUnusedKeys(ConfigSections());

  const auto range = args.GetRange("frames", {dataset.first_frame, dataset.last_frame});
  dataset.first_frame = range.first;
  dataset.last_frame = range.second;
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &options.backend)) {
    throw UsageError("--backend: expected cpu or cuda, got '" + args.Get("backend") + "'");
  }
  std::string error;
  if (!options.Check(&error)) FailOptions(config, "patch_match", error);
  const std::unique_ptr<refine::GraphRefiner> refiner =
      MakeRefiner(refiner_options, options, config);

  const std::string path = args.Positional()[0];
  // The stereo partner as a source where the recording has one.
  if (options.stereo_source && io::HasRightCamera(path, dataset)) dataset.load_right = true;
  const Sequence sequence = io::ReadDataset(path, dataset);
  if (sequence.frames.empty()) throw InputError(path, "no frames in the requested range");
  const fs::path out = args.Get("out");
  for (const char* sub : {"depth", "normal", "cost", "preview"}) fs::create_directories(out / sub);

  LogInfo(StrCat("depth: ", sequence.size(), " frames of ", sequence.frames[0].camera.width, "x",
                 sequence.frames[0].camera.height, " from ", path, ", backend ",
                 mvs::ToString(options.backend)));
  mvs::PatchMatch patch_match(options);
  patch_match.SetRefiner(refiner.get());  // the Ref stage after every level (null: off)
  Progress progress("depth", sequence.size());
  SequenceFrameSource source(sequence);
  patch_match.Run(source, [&](int frame, DepthNormalMaps&& maps) {
    const std::string name = fs::path(sequence.frames[frame].name).stem().string();
    if (!maps.empty()) {
      io::WriteColmapArray((out / "depth" / (name + ".depth.bin")).string(), maps.depth);
      io::WriteColmapArray((out / "normal" / (name + ".normal.bin")).string(), maps.normal);
      io::WriteColmapArray((out / "cost" / (name + ".cost.bin")).string(), maps.cost);
      io::WriteDepthPng((out / "depth" / (name + ".png")).string(), maps.depth);
      eval::WriteDepthPreview((out / "preview" / (name + ".png")).string(), maps.depth, 1.0, 80.0);
    }
    progress.Advance();
  });
  progress.Finish();
  const mvs::PatchMatchStats& st = patch_match.stats();
  if (st.frames == 0) throw InputError(path, NothingReconstructed(options, sequence.size()));
  std::printf("depth maps of %d frames in %s (%d skipped), %.1f ms per frame\n", st.frames,
              out.string().c_str(), st.skipped_frames, 1e3 * st.total / std::max(1, st.frames));
  return 0;
}

}  // namespace urbanmvs::cli
