// The exact kernel set: the same kernels as patch_match_kernels.cu, built with
// UMVS_EXACT_ARITHMETIC (software interpolation and the shared exp/log/acos of hd/math.h) and
// --fmad=false, so that every float they compute equals the CPU backend's.
#define UMVS_EXACT_ARITHMETIC 1
#define UMVS_KERNEL_SET_NAME ExactKernels
#include "patch_match_kernels.cu"
