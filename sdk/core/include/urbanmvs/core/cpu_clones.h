// Function multiversioning for a CPU backend's hot loop. UMVS_CPU_CLONES before a function
// compiles it twice, with everything it calls inlined into each copy: for x86-64-v3 (AVX2 8-wide
// vector loops, F16C binary16 conversions) and for the x86-64 baseline; the loader picks the copy
// this CPU runs. The files that use it are built with -ffp-contract=off, so that the v3 copy has
// no fused multiply-adds and both copies round alike (and like the CUDA kernels built without
// FMA). Elsewhere (clang, other architectures) it is empty: one copy for the build's target.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define UMVS_CPU_CLONES __attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#else
#define UMVS_CPU_CLONES
#endif
