// IEEE 754 binary16 storage for the refiner's per-edge state (weights and dual variables):
// conversions that give bit-identical results on the host and on the device (round to nearest
// even), so the CPU reference and the CUDA kernels store exactly the same values. On the host
// they are the compiler's _Float16 where it has one (GCC on x86-64: one F16C instruction in code
// built for it, such as the CPU solver's cloned row loops, a library call elsewhere), else bit
// arithmetic and a table.
#pragma once

#include <cstdint>
#include <cstring>

#include "urbanmvs/hd/hd.h"

#if defined(__CUDACC__)
#include <cuda_fp16.h>
#endif

#if !defined(__CUDACC__) && defined(__FLT16_MAX__) && defined(__x86_64__)
#define UMVS_HOST_FLOAT16 1
#endif

namespace urbanmvs::refine::impl {

UMVS_HD uint16_t FloatToHalf(float f) {
#if defined(__CUDA_ARCH__)
  return __half_as_ushort(__float2half_rn(f));
#elif defined(UMVS_HOST_FLOAT16)
  const _Float16 h = static_cast<_Float16>(f);
  uint16_t bits;
  std::memcpy(&bits, &h, sizeof(bits));
  return bits;
#else
  uint32_t x;
  std::memcpy(&x, &f, sizeof(x));
  const uint32_t sign = (x >> 16) & 0x8000u;
  const uint32_t abs = x & 0x7fffffffu;
  if (abs >= 0x7f800000u)
    return static_cast<uint16_t>(sign | 0x7c00u | (abs > 0x7f800000u ? 0x200u : 0u));
  if (abs >= 0x477ff000u)
    return static_cast<uint16_t>(sign | 0x7c00u);               // >= 65520 rounds to infinity
  if (abs < 0x38800000u) {                                      // below 2^-14: subnormal or 0
    if (abs < 0x33000000u) return static_cast<uint16_t>(sign);  // below 2^-25: 0
    const uint32_t mantissa = (abs & 0x7fffffu) | 0x800000u;
    const uint32_t shift = 126u - (abs >> 23);  // 14..24: mantissa * 2^(e - 150) in units of 2^-24
    uint32_t h = mantissa >> shift;
    const uint32_t rest = mantissa & ((1u << shift) - 1u);
    const uint32_t half = 1u << (shift - 1u);
    if (rest > half || (rest == half && (h & 1u))) ++h;
    return static_cast<uint16_t>(sign | h);
  }
  const uint32_t rounded = abs + 0xfffu + ((abs >> 13) & 1u);
  return static_cast<uint16_t>(sign | ((rounded - 0x38000000u) >> 13));
#endif
}

// Bit-exact binary16 -> float decoding (host).
inline float HalfToFloatBits(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16;
  const uint32_t exponent = (h >> 10) & 0x1fu;
  const uint32_t mantissa = h & 0x3ffu;
  uint32_t bits;
  if (exponent == 0) {
    const float magnitude = static_cast<float>(mantissa) * 5.9604644775390625e-8f;  // 2^-24, exact
    std::memcpy(&bits, &magnitude, sizeof(bits));
    bits |= sign;
  } else if (exponent == 31) {
    bits = sign | 0x7f800000u | (mantissa << 13);
  } else {
    bits = sign | ((exponent + 112u) << 23) | (mantissa << 13);
  }
  float f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

// All 65536 values, so that the CPU backend's hot loops decode with one load.
struct HalfTable {
  float value[65536];
  HalfTable() {
    for (uint32_t h = 0; h < 65536; ++h) value[h] = HalfToFloatBits(static_cast<uint16_t>(h));
  }
};

UMVS_HD float HalfToFloat(uint16_t h) {
#if defined(__CUDA_ARCH__)
  return __half2float(__ushort_as_half(h));
#elif defined(UMVS_HOST_FLOAT16)
  _Float16 value;
  std::memcpy(&value, &h, sizeof(value));
  return static_cast<float>(value);
#else
  static const HalfTable table;
  return table.value[h];
#endif
}

// The value a float becomes once stored.
UMVS_HD float RoundToHalf(float f) { return HalfToFloat(FloatToHalf(f)); }

}  // namespace urbanmvs::refine::impl
