# The confidence-based global refiner (the paper's `Ref` stage): the shared per-pixel math (src/impl,
# __host__ __device__), the CPU backend (src/cpu) and the CUDA backend (src/cuda, built when CUDA is found).
# It implements mvs::LevelRefiner, the hook PatchMatch calls after each pyramid level.
set(refine_sources src/graph_refiner.cc src/refiner_options.cc src/cpu/cpu_solver.cc)
if(URBANMVS_HAVE_CUDA)
  list(APPEND refine_sources src/cuda/cuda_solver.cc src/cuda/refine_kernels.cu)
else()
  list(APPEND refine_sources src/cuda_unavailable.cc)
endif()
urbanmvs_add_library(refine SOURCES ${refine_sources} PUBLIC_DEPS urbanmvs::core urbanmvs::mvs
  PRIVATE_DEPS urbanmvs::gpu)
# No FP contraction: the x86-64-v3 copy of the solver's row loops (core/cpu_clones.h) rounds like the
# baseline one.
set_source_files_properties(src/cpu/cpu_solver.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
