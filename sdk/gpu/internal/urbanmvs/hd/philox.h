// Counter-based random numbers (Philox4x32-10, Salmon et al., SC'11): a pure function of (key,
// counter), so the CPU and CUDA backends draw identical numbers for the same pixel, iteration and
// draw, in any order and on any number of threads, and every run is reproducible.
#pragma once

#include "urbanmvs/hd/hd.h"
#include "urbanmvs/hd/math.h"

namespace urbanmvs::hd {

struct Philox4 {
  uint32_t v[4];
};

UMVS_HD uint32_t MulHi32(uint32_t a, uint32_t b) {
#if defined(__CUDA_ARCH__)
  return __umulhi(a, b);
#else
  return static_cast<uint32_t>((static_cast<uint64_t>(a) * b) >> 32);
#endif
}

// Philox4x32 with 10 rounds. key: 2 words, counter: 4 words.
UMVS_HD Philox4 Philox4x32(uint32_t k0, uint32_t k1, uint32_t c0, uint32_t c1, uint32_t c2,
                           uint32_t c3) {
  constexpr uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int round = 0; round < 10; ++round) {
    const uint32_t hi0 = MulHi32(kM0, c0), lo0 = kM0 * c0;
    const uint32_t hi1 = MulHi32(kM1, c2), lo1 = kM1 * c2;
    const uint32_t n0 = hi1 ^ c1 ^ k0, n2 = hi0 ^ c3 ^ k1;
    c0 = n0;
    c1 = lo1;
    c2 = n2;
    c3 = lo0;
    k0 += kW0;
    k1 += kW1;
  }
  return {{c0, c1, c2, c3}};
}

// Uniform in [0, 1) from 24 random bits (exactly representable, identical on both backends).
UMVS_HD float ToUnitFloat(uint32_t x) { return static_cast<float>(x >> 8) * (1.f / 16777216.f); }

// A stream of uniform numbers for one (key, pixel, step): Next() draws 4 at a time from successive
// counters.
class RandomStream {
 public:
  UMVS_HD RandomStream(uint32_t key0, uint32_t key1, uint32_t pixel, uint32_t step)
      : k0_(key0), k1_(key1), pixel_(pixel), step_(step) {}

  UMVS_HD float Uniform() {
    if (used_ == 4) {
      block_ = Philox4x32(k0_, k1_, pixel_, step_, counter_++, 0x5EED5EEDu);
      used_ = 0;
    }
    return ToUnitFloat(block_.v[used_++]);
  }
  // Standard normal: Marsaglia's polar method (no trigonometry: identical on both backends).
  UMVS_HD float Normal() {
    for (int attempt = 0; attempt < 16; ++attempt) {
      const float u = 2.f * Uniform() - 1.f, v = 2.f * Uniform() - 1.f;
      const float s = u * u + v * v;
      if (s > 0.f && s < 1.f) return u * sqrtf(-2.f * Log(s) / s);
    }
    return 0.f;
  }
  // A uniformly distributed unit vector: Marsaglia's method on the unit disc.
  UMVS_HD Vec3f UnitVector() {
    for (int attempt = 0; attempt < 16; ++attempt) {
      const float a = 2.f * Uniform() - 1.f, b = 2.f * Uniform() - 1.f;
      const float s = a * a + b * b;
      if (s < 1.f) {
        const float r = 2.f * sqrtf(1.f - s);
        return {a * r, b * r, 1.f - 2.f * s};
      }
    }
    return {0.f, 0.f, 1.f};
  }

 private:
  uint32_t k0_, k1_, pixel_, step_;
  uint32_t counter_ = 0;
  int used_ = 4;
  Philox4 block_{{0, 0, 0, 0}};
};

}  // namespace urbanmvs::hd
