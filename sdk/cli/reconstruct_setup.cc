#include "reconstruct_setup.h"

#include "config_sections.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::cli {
namespace {

void CheckOrThrow(const io::Config& config, bool ok, const std::string& section,
                  const std::string& error) {
  if (!ok) FailOptions(config, section, error);
}

}  // namespace

ReconstructSetup ReadReconstructSetup(const Args& args) {
  ReconstructSetup s;
  io::Config config;
  if (args.Has("config")) config = io::Config::Load(args.Get("config"));
  config.Read("dataset", &s.dataset);
  config.Read("patch_match", &s.patch_match);
  config.Read("refine", &s.refine);
  config.Read("fusion", &s.fusion);
  config.Read("map", &s.map);
  config.Read("export", &s.export_options);
  s.provider = args.Has("seeds") ? sensors::CreateSeedProvider(args.Get("seeds"), config)
                                 : sensors::CreateSeedProvider(config);
  config.CheckNoUnusedKeys(ConfigSections());
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &s.patch_match.backend)) {
    throw UsageError("--backend: expected cpu or cuda, got '" + args.Get("backend") + "'");
  }
  s.refine.backend = s.patch_match.backend;  // the refiner runs where PatchMatch keeps the maps
  const auto range = args.GetRange("frames", {s.dataset.first_frame, s.dataset.last_frame});
  s.dataset.first_frame = range.first;
  s.dataset.last_frame = range.second;
  std::string error;
  CheckOrThrow(config, s.patch_match.Check(&error), "patch_match", error);
  CheckOrThrow(config, s.refine.Check(&error), "refine", error);
  CheckOrThrow(config, s.fusion.Check(&error), "fusion", error);
  CheckOrThrow(config, s.map.Check(&error), "map", error);
#ifdef URBANMVS_CLI_WITH_EXPORT
  CheckOrThrow(config, s.export_options.Check(&error), "export", error);
#endif
  return s;
}

Sequence LoadReconstructSequence(const Args& args, ReconstructSetup* setup, std::string* source,
                                 bool load_images) {
  Sequence sequence;
  if (args.Positional().empty()) {
    sim::SyntheticStreetOptions street;
    street.width = 416;
    street.height = 128;
    street.num_frames = 8;
    LogInfo(StrCat("reconstruct: rendering the synthetic street (", street.width, "x",
                   street.height, ", ", street.num_frames, " frames)"));
    sequence = sim::GenerateStreet(street).sequence;
    *source = "synthetic street";
  } else {
    *source = args.Positional()[0];
    io::DatasetOptions options = setup->dataset;
    if (setup->provider->NeedsScans()) options.load_scans = true;
    if (setup->provider->NeedsRightCamera()) options.load_right = true;
    // The stereo partner as a PatchMatch source where the recording has one.
    if (setup->patch_match.stereo_source && io::HasRightCamera(*source, options))
      options.load_right = true;
    options.load_images = options.load_images && load_images;
    if (!load_images) options.load_scans = options.load_right = false;
    sequence = io::ReadDataset(*source, options);
  }
  if (sequence.frames.empty()) throw InputError(*source, "no frames in the requested range");
  return sequence;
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

}  // namespace urbanmvs::cli
