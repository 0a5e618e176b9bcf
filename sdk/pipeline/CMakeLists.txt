# The reconstruction pipeline as a library: ReconstructOptions (every stage's options and the seed provider,
# read from a config) and the Reconstructor (seeds -> PatchMatch -> refiner -> fusion -> tile map, with
# checkpoints, resume, per-frame callbacks and a cancel flag). The CLI's `reconstruct`, `urbanmvs-mpi` and the
# Python module are shells over it. sensors is added after sdk/ and linked by name.
urbanmvs_add_library(pipeline
  SOURCES src/map_worker.cc src/reconstruct_options.cc src/reconstructor.cc src/run_identity.cc
  PUBLIC_DEPS urbanmvs::core urbanmvs::io urbanmvs::mvs urbanmvs::refine urbanmvs::fusion urbanmvs::map
    urbanmvs::sensors)
