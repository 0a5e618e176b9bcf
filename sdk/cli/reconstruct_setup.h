// The configuration and input of a reconstruct run, shared by `urbanmvs reconstruct` and the MPI
// launcher `urbanmvs-mpi` (sdk/distributed/mpi), so that both read the same flags and config the
// same way and reconstruct the same frames.
#pragma once

#include <memory>
#include <string>

#include "args.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/export/map_export.h"  // ExportOptions only (header-only)
#include "urbanmvs/fusion/fusion_options.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/map/tile_map_options.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::cli {

struct ReconstructSetup {
  io::DatasetOptions dataset;
  mvs::PatchMatchOptions patch_match;
  refine::RefinerOptions refine;
  fusion::FusionOptions fusion;
  map::TileMapOptions map;
  map_export::ExportOptions export_options;
  std::unique_ptr<sensors::SeedProvider> provider;
};

// Reads --config (all sections), --seeds, --backend and --frames of `args` and checks every
// section's options. Throws UsageError naming the flag or "section.field" and the problem,
// InputError for a bad config file.
ReconstructSetup ReadReconstructSetup(const Args& args);

// The frames to reconstruct: the built-in synthetic street (416x128, 8 frames) without a
// positional DATASET, else the dataset's frames of setup->dataset (the scans or the stereo
// partner too when the seed provider needs them; with `load_images` false, cameras and poses
// only). *source names the input. Throws InputError if no frame is left.
Sequence LoadReconstructSequence(const Args& args, ReconstructSetup* setup, std::string* source,
                                 bool load_images = true);

// Frames [begin, end) of `sequence` with their stereo partners and scans (a copy).
Sequence SubSequence(const Sequence& sequence, int begin, int end);

}  // namespace urbanmvs::cli
