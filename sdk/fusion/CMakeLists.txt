# Multi-view fusion: the per-pixel check (src/impl, __host__ __device__, built on the shared
# reprojection of urbanmvs::gpu's hd/ headers) and the streaming CPU loop over a sliding window.
urbanmvs_add_library(fusion
  SOURCES src/frame_check.cc src/fusion_options.cc src/streaming_fusion.cc
  PUBLIC_DEPS urbanmvs::core
  PRIVATE_DEPS urbanmvs::gpu)
