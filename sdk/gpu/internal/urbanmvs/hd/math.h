// Elementary functions of the per-pixel code. PatchMatch is chaotic: a one-ulp difference flips a
// comparison and the flip propagates, so the CPU's libm and CUDA's expf/logf would make the
// backends diverge. These use only +, -, *, / and sqrt, which IEEE single precision rounds
// identically everywhere (x86-64 without -mfma never fuses; CUDA kernels built with
// UMVS_EXACT_ARITHMETIC also get --fmad=false): the CPU and those kernels compute bit-identical
// results. The default CUDA kernels use the hardware's fast approximations instead. Accuracy:
// relative error below 2e-7 (Exp, Log) and 2e-7 rad (Acos) over the ranges used.
#pragma once

#include <cstring>

#include "urbanmvs/hd/hd.h"

namespace urbanmvs::hd {

UMVS_HD float BitsToFloat(uint32_t bits) {
#if defined(__CUDA_ARCH__)
  return __uint_as_float(bits);
#else
  float f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
#endif
}

UMVS_HD uint32_t FloatToBits(float f) {
#if defined(__CUDA_ARCH__)
  return __float_as_uint(f);
#else
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof(bits));
  return bits;
#endif
}

// e^x: x = n ln2 + r with |r| <= ln2 / 2 (Cody-Waite split of ln2), e^r by its Taylor polynomial of
// degree 7, times 2^n built from the exponent bits. 0 below -87 (denormals are not needed here).
UMVS_HD float Exp(float x) {
#if defined(__CUDA_ARCH__) && !defined(UMVS_EXACT_ARITHMETIC)
  return __expf(x);
#endif
  if (!(x > -87.f)) return 0.f;
  if (x > 88.f) x = 88.f;
  const float n = floorf(x * 1.44269504f + 0.5f);
  const float r = (x - n * 0.693145752f) - n * 1.42860677e-6f;
  float p = 1.f / 5040.f;
  p = p * r + 1.f / 720.f;
  p = p * r + 1.f / 120.f;
  p = p * r + 1.f / 24.f;
  p = p * r + 1.f / 6.f;
  p = p * r + 0.5f;
  p = p * r + 1.f;
  p = p * r + 1.f;
  return p * BitsToFloat(static_cast<uint32_t>(static_cast<int>(n) + 127) << 23);
}

// ln x for x > 0 (-inf-like -1e30 for x <= 0): x = m 2^e with m in [sqrt(1/2), sqrt(2)), and
// ln m = 2 atanh(s), s = (m - 1) / (m + 1), by its series up to s^11.
UMVS_HD float Log(float x) {
#if defined(__CUDA_ARCH__) && !defined(UMVS_EXACT_ARITHMETIC)
  return x > 0.f ? __logf(x) : -1e30f;
#endif
  if (!(x > 0.f)) return -1e30f;
  const uint32_t bits = FloatToBits(x);
  int e = static_cast<int>((bits >> 23) & 0xffu) - 127;
  float m = BitsToFloat((bits & 0x7fffffu) | 0x3f800000u);
  if (m > 1.41421356f) {
    m *= 0.5f;
    ++e;
  }
  const float s = (m - 1.f) / (m + 1.f);
  const float s2 = s * s;
  float p = 1.f / 11.f;
  p = p * s2 + 1.f / 9.f;
  p = p * s2 + 1.f / 7.f;
  p = p * s2 + 1.f / 5.f;
  p = p * s2 + 1.f / 3.f;
  p = p * s2 + 1.f;
  return static_cast<float>(e) * 0.693147181f + 2.f * s * p;
}

// arccos x, x clamped to [-1, 1]: Abramowitz & Stegun 4.4.46, sqrt(1 - x) times a degree-7
// polynomial on [0, 1] (|error| <= 2e-8), mirrored for x < 0.
UMVS_HD float Acos(float x) {
#if defined(__CUDA_ARCH__) && !defined(UMVS_EXACT_ARITHMETIC)
  return acosf(fminf(1.f, fmaxf(-1.f, x)));
#endif
  const bool negative = x < 0.f;
  float a = negative ? -x : x;
  if (a > 1.f) a = 1.f;
  float p = -0.0012624911f;
  p = p * a + 0.0066700901f;
  p = p * a - 0.0170881256f;
  p = p * a + 0.0308918810f;
  p = p * a - 0.0501743046f;
  p = p * a + 0.0889789874f;
  p = p * a - 0.2145988016f;
  p = p * a + 1.5707963050f;
  const float r = sqrtf(1.f - a) * p;
  return negative ? 3.14159265f - r : r;
}

}  // namespace urbanmvs::hd
