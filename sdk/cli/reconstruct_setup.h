// The flags and config of a reconstruct run, shared by `urbanmvs reconstruct` and the MPI launcher
// `urbanmvs-mpi` (a library both link), so that both read them the same way and reconstruct the
// same frames.
#pragma once

#include <string>

#include "args.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/export/map_export.h"  // ExportOptions only (header-only)
#include "urbanmvs/io/config.h"
#include "urbanmvs/pipeline/reconstruct_options.h"
#include "urbanmvs/pipeline/reconstructor.h"

namespace urbanmvs::cli {

struct ReconstructSetup {
  pipeline::ReconstructOptions options;
  map_export::ExportOptions export_options;  // read here, checked by the command that exports
  io::Config config;                         // --config (for errors that name its lines)
};

// Reads --config (all sections), --seeds, --backend and --frames of `args` and checks the
// pipeline's options. Throws UsageError naming the flag or "section.field" and the problem,
// InputError for a bad config file or a bad value set in it (naming the file and the line).
ReconstructSetup ReadReconstructSetup(const Args& args);

// The frames to reconstruct: the built-in synthetic street (416x128, 8 frames) without a
// positional DATASET, else pipeline::LoadSequence of the dataset with `options`. *source names
// the input. Throws InputError if no frame is left.
Sequence LoadReconstructSequence(const Args& args, const pipeline::ReconstructOptions& options,
                                 std::string* source, bool load_images = true);

// The same frames as a pipeline::Recording: a dataset read on demand (Reconstructor::Open), the
// synthetic street in memory.
pipeline::Recording OpenReconstructRecording(const Args& args,
                                             const pipeline::Reconstructor& reconstructor,
                                             std::string* source);

}  // namespace urbanmvs::cli
