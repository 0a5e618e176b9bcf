#include "urbanmvs/pipeline/reconstruct_options.h"

#include "urbanmvs/core/log.h"

namespace urbanmvs::pipeline {

bool ReconstructOptions::Check(std::string* section, std::string* error) const {
  auto fail = [&](const char* name) {
    *section = name;
    return false;
  };
  if (!dataset.Check(error)) return fail("dataset");
  if (!patch_match.Check(error)) return fail("patch_match");
  if (!refine.Check(error)) return fail("refine");
  if (!fusion.Check(error)) return fail("fusion");
  if (!map.Check(error)) return fail("map");
  if (checkpoint_every < 0) {
    *error = StrCat("checkpoint_every: must be >= 0 (is ", checkpoint_every, ")");
    return fail("pipeline");
  }
  if (!(checkpoint_seconds >= 0)) {
    *error = StrCat("checkpoint_seconds: must be >= 0 (is ", checkpoint_seconds, ")");
    return fail("pipeline");
  }
  return true;
}

std::string ToYaml(const ReconstructOptions& options) {
  io::ConfigWriter writer;
  writer.Add("", options);
  return writer.str() + "seeds:\n  provider: " + (options.seeds ? options.seeds->name() : "none") +
         "\n";
}

ReconstructOptions ReadReconstructOptions(const io::Config& config,
                                          const std::string& seed_provider) {
  ReconstructOptions o;
  config.Read("", &o);
  o.seeds = seed_provider.empty() ? sensors::CreateSeedProvider(config)
                                  : sensors::CreateSeedProvider(seed_provider, config);
  return o;
}

}  // namespace urbanmvs::pipeline
