// Function multiversioning for a CPU backend's hot loop. UMVS_CPU_CLONES before a function
// compiles it twice, with everything it calls inlined into each copy: for AVX2 (8-wide vector
// loops) and for the x86-64 baseline; the loader picks the copy this CPU runs. AVX2 brings no
// fused multiply-add, so both copies round alike (and like the CUDA kernels built without FMA).
// Elsewhere (clang, other architectures) it is empty: one copy for the build's target.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define UMVS_CPU_CLONES __attribute__((target_clones("avx2", "default"), flatten))
#else
#define UMVS_CPU_CLONES
#endif
