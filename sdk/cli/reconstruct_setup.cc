#include "reconstruct_setup.h"

#include "config_sections.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/pipeline/reconstructor.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::cli {

ReconstructSetup ReadReconstructSetup(const Args& args) {
  ReconstructSetup s;
  if (args.Has("config")) s.config = io::Config::Load(args.Get("config"));
  s.options =
      pipeline::ReadReconstructOptions(s.config, args.Has("seeds") ? args.Get("seeds") : "");
  s.config.Read("export", &s.export_options);
  s.config.CheckNoUnusedKeys(ConfigSections());
  pipeline::ReconstructOptions& o = s.options;
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &o.patch_match.backend)) {
    throw UsageError("--backend: expected cpu or cuda, got '" + args.Get("backend") + "'");
  }
  const auto range = args.GetRange("frames", {o.dataset.first_frame, o.dataset.last_frame});
  o.dataset.first_frame = range.first;
  o.dataset.last_frame = range.second;
  std::string section, error;
  if (!o.Check(&section, &error)) FailOptions(s.config, section, error);
  return s;
}

Sequence LoadReconstructSequence(const Args& args, const pipeline::ReconstructOptions& options,
                                 std::string* source, bool load_images) {
  if (!args.Positional().empty()) {
    *source = args.Positional()[0];
    return pipeline::LoadSequence(*source, options, load_images);
  }
  sim::SyntheticStreetOptions street;
  street.width = 416;
  street.height = 128;
  street.num_frames = 8;
  LogInfo(StrCat("reconstruct: rendering the synthetic street (", street.width, "x", street.height,
                 ", ", street.num_frames, " frames)"));
  *source = "synthetic street";
  return sim::GenerateStreet(street).sequence;
}

pipeline::Recording OpenReconstructRecording(const Args& args,
                                             const pipeline::Reconstructor& reconstructor,
                                             std::string* source) {
  if (!args.Positional().empty()) {
    *source = args.Positional()[0];
    return reconstructor.Open(*source);
  }
  pipeline::Recording recording;
  recording.sensors = LoadReconstructSequence(args, reconstructor.options(), source);
  return recording;
}

}  // namespace urbanmvs::cli
