# PatchMatch MVS: the shared per-pixel math (src/impl, __host__ __device__), the CPU backend (src/cpu), the
# CUDA backend (src/cuda, built when CUDA is found), and the backend-independent schedule.
set(mvs_sources
  src/frame_view_builder.cc src/ground_plane.cc src/patch_match.cc src/patch_match_options.cc src/planar_prior.cc src/seed_fallback.cc
  src/schedule.cc src/source_views.cc src/cpu/cpu_backend.cc)
if(URBANMVS_HAVE_CUDA)
  list(APPEND mvs_sources src/cuda/cuda_backend.cc src/cuda/patch_match_kernels.cu
    src/cuda/patch_match_kernels_exact.cu)
else()
  list(APPEND mvs_sources src/cuda_unavailable.cc)
endif()
# The CPU backend's window loops hold comparisons that could raise FP exceptions on a NaN; without
# trap semantics the compiler turns them into vector selects (the results are the same). No FP
# contraction: the x86-64-v3 copy of its row loop (core/cpu_clones.h) rounds like the baseline one.
set_source_files_properties(src/cpu/cpu_backend.cc PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;-ffp-contract=off")
urbanmvs_add_library(mvs SOURCES ${mvs_sources} PUBLIC_DEPS urbanmvs::core PRIVATE_DEPS urbanmvs::gpu)
if(URBANMVS_HAVE_CUDA)
  # The exact kernel set: no fused multiply-adds, so it rounds exactly like the CPU reference (hd/math.h).
  set_source_files_properties(src/cuda/patch_match_kernels_exact.cu PROPERTIES COMPILE_OPTIONS --fmad=false)
endif()
