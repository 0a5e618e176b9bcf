// What a reconstruction runs with: every stage's options and the seed provider, read from the
// sections of a YAML config (configs/default.yaml documents every key) or set in code.
//
//   io::Config config = io::Config::Load("configs/kitti.yaml");
//   pipeline::ReconstructOptions options = pipeline::ReadReconstructOptions(config);
//   options.patch_match.backend = mvs::Backend::kCpu;
//   std::string section, error;
//   if (!options.Check(&section, &error)) ...  // e.g. "fusion", "min_views: must be >= 1 (is 0)"
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "urbanmvs/fusion/fusion_options.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/map/tile_map_options.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/pipeline/config_sections.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::pipeline {

struct ReconstructOptions {
  io::DatasetOptions dataset;          // config section dataset:
  mvs::PatchMatchOptions patch_match;  // patch_match:
  refine::RefinerOptions refine;       // refine: (used when patch_match.refine is on)
  fusion::FusionOptions fusion;        // fusion:
  map::TileMapOptions map;             // map:
  // The seed provider (seeds.provider and its section seeds.<name>); null = no seeds. Shared by
  // copies of the options: a provider keeps what it prepared for a sequence.
  std::shared_ptr<sensors::SeedProvider> seeds;
  // When the map is checkpointed (what an interrupted run resumes from): at the first frame that
  // ends checkpoint_seconds or more after the last checkpoint (0 = not by time), and every
  // checkpoint_every frames (0 = not by count). A checkpoint writes the fusion window and the
  // changed tiles, which on a GPU takes as long as several frames: by time, its share of a run is
  // the same at any frame rate.
  double checkpoint_seconds = 30;
  int checkpoint_every = 0;

  // Checks every stage's options. On failure *section names the stage ("patch_match", ...,
  // "pipeline" for the checkpoint interval) and *error its Check() message ("key: problem").
  bool Check(std::string* section, std::string* error) const;
};

// The config sections of the stages (io::Config::Read("", &options) reads them all,
// io::ConfigWriter::Add("", options) writes them); the seed provider and the checkpoint interval
// are not among them.
template <class V>
void VisitFields(ReconstructOptions& o, V& v) {
  v.Section("dataset", o.dataset);
  v.Section("patch_match", o.patch_match);
  v.Section("refine", o.refine);
  v.Section("fusion", o.fusion);
  v.Section("map", o.map);
}

// The effective options as a config (YAML): every stage's section and seeds.provider.
std::string ToYaml(const ReconstructOptions& options);

// Reads the sections of `config` into options; the seed provider is `seed_provider` if given,
// else the config's seeds.provider ("none" when absent), with its options from seeds.<name>. Does
// not check the values (Check()); throws InputError for a value the file cannot hold or an
// unknown provider.
ReconstructOptions ReadReconstructOptions(const io::Config& config,
                                          const std::string& seed_provider = "");

}  // namespace urbanmvs::pipeline
