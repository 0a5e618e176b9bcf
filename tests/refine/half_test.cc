// The binary16 storage of the refiner's edge state: exact on every half, round to nearest even for
// floats (what the CUDA conversion does), so the CPU and the GPU store the same values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "impl/half_impl.h"

namespace urbanmvs::refine::impl {
namespace {

float FromBits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof(f));
  return f;
}

TEST(Half, EveryHalfRoundTrips) {
  int finite = 0;
  for (uint32_t h = 0; h < 65536; ++h) {
    const float f = HalfToFloat(static_cast<uint16_t>(h));
    if (std::isnan(f)) {
      EXPECT_EQ((h >> 10) & 31u, 31u);
      EXPECT_NE(h & 0x3ffu, 0u);
      EXPECT_TRUE(std::isnan(HalfToFloat(FloatToHalf(f))));
      continue;
    }
    ++finite;
    EXPECT_EQ(FloatToHalf(f), h) << h;
  }
  EXPECT_EQ(finite, 65536 - 2 * 1023);
  EXPECT_EQ(HalfToFloat(0x3c00), 1.f);
  EXPECT_EQ(HalfToFloat(0x7bff), 65504.f);
  EXPECT_EQ(HalfToFloat(0x0001), std::ldexp(1.f, -24));
  EXPECT_EQ(HalfToFloat(0xc000), -2.f);
}

uint32_t ToBits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof(b));
  return b;
}

// Every half decodes to the value its fields define, bit for bit; a NaN to a NaN of its sign (the
// hardware conversions quiet a signalling one).
TEST(Half, EveryHalfDecodesToItsDefinition) {
  for (uint32_t h = 0; h < 65536; ++h) {
    const uint32_t e = (h >> 10) & 31u, m = h & 0x3ffu;
    const float sign = (h & 0x8000u) ? -1.f : 1.f;
    float expected;
    if (e == 0) {
      expected = sign * std::ldexp(static_cast<float>(m), -24);
    } else if (e == 31 && m != 0) {
      const float f = HalfToFloat(static_cast<uint16_t>(h));
      EXPECT_TRUE(std::isnan(f)) << h;
      EXPECT_EQ(std::signbit(f), (h & 0x8000u) != 0) << h;
      continue;
    } else if (e == 31) {
      expected = sign * std::numeric_limits<float>::infinity();
    } else {
      expected = sign * std::ldexp(1.f + static_cast<float>(m) / 1024.f, static_cast<int>(e) - 15);
    }
    ASSERT_EQ(ToBits(HalfToFloat(static_cast<uint16_t>(h))), ToBits(expected)) << h;
  }
}

// The nearest half by brute force among the two halves around f (ties: even mantissa).
uint16_t NearestHalf(float f) {
  const float a = std::fabs(f);
  uint16_t best = 0;
  for (uint32_t h = 0; h < 0x7c00; ++h) {  // finite non-negative halves, increasing
    if (HalfToFloat(static_cast<uint16_t>(h)) >= a) {
      best = static_cast<uint16_t>(h);
      break;
    }
    best = 0x7c00;
  }
  if (best > 0 && best < 0x7c00) {
    const float hi = HalfToFloat(best), lo = HalfToFloat(best - 1);
    if (a - lo < hi - a || (a - lo == hi - a && ((best - 1) & 1u) == 0)) best = best - 1;
  } else if (best == 0x7c00) {
    best = a < 65520.f ? 0x7bff : 0x7c00;
  }
  return static_cast<uint16_t>(best | (std::signbit(f) ? 0x8000u : 0u));
}

TEST(Half, FloatsRoundToNearestEven) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<uint32_t> bits(0, 0xffffffffu);
  for (int k = 0; k < 3000; ++k) {
    // Exponents spread over the half range and beyond (subnormals, overflow).
    uint32_t b = bits(rng);
    b = (b & 0x807fffffu) | ((100u + (b >> 23) % 60u) << 23);
    const float f = FromBits(b);
    ASSERT_EQ(FloatToHalf(f), NearestHalf(f)) << f;
  }
  // Ties.
  EXPECT_EQ(FloatToHalf(1.f + std::ldexp(1.f, -11)), 0x3c00);  // halfway 1 .. 1+2^-10: even = 1
  EXPECT_EQ(FloatToHalf(1.f + 3.f * std::ldexp(1.f, -11)), 0x3c02);  // halfway up to the even one
  EXPECT_EQ(FloatToHalf(65519.f), 0x7bff);
  EXPECT_EQ(FloatToHalf(65520.f), 0x7c00);
  EXPECT_EQ(FloatToHalf(std::numeric_limits<float>::infinity()), 0x7c00);
  EXPECT_EQ(FloatToHalf(-std::numeric_limits<float>::infinity()), 0xfc00);
  EXPECT_EQ(FloatToHalf(std::ldexp(1.f, -25)), 0x0000);  // halfway to the smallest subnormal
  EXPECT_EQ(FloatToHalf(std::ldexp(1.5f, -25)), 0x0001);
  EXPECT_EQ(FloatToHalf(-0.f), 0x8000);
}

}  // namespace
}  // namespace urbanmvs::refine::impl
