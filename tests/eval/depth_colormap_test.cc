#include "urbanmvs/eval/depth_colormap.h"

#include <array>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"

namespace urbanmvs::eval {
namespace {

using Rgb = std::array<uint8_t, 3>;

Rgb At(const ImageU8& image, int x, int y) {
  return {image(x, y, 0), image(x, y, 1), image(x, y, 2)};
}

// Turbo's polynomial at 0, 0.5 and 1, times 255, rounded: (34.61, 23.31, 27.20), (150.07,
// 250.38, 79.86), (144.29, 12.85, -6.5 -> 0).
const Rgb kTurbo0 = {35, 23, 27};
const Rgb kTurboHalf = {150, 250, 80};
const Rgb kTurbo1 = {144, 13, 0};
const Rgb kBlack = {0, 0, 0};

TEST(TurboColor, EndsAndMiddle) {
  EXPECT_EQ(TurboColor(0.0), kTurbo0);
  EXPECT_EQ(TurboColor(0.5), kTurboHalf);
  EXPECT_EQ(TurboColor(1.0), kTurbo1);
  EXPECT_EQ(TurboColor(-3.0), kTurbo0);  // clamped
  EXPECT_EQ(TurboColor(7.0), kTurbo1);
}

TEST(ColorizeDepth, NearIsRedFarIsBlueInvalidIsBlack) {
  ImageF depth(7, 1);
  depth(0, 0) = 1;     // min: Turbo 1
  depth(1, 0) = 80;    // max: Turbo 0
  depth(2, 0) = 40.5;  // the middle of [1, 80]: Turbo 0.5
  depth(3, 0) = 0;     // no depth
  depth(4, 0) = std::numeric_limits<float>::quiet_NaN();
  depth(5, 0) = 300;  // beyond max: clamped to Turbo 0
  depth(6, 0) = 0.5;  // nearer than min: clamped to Turbo 1
  const ImageU8 rgb = ColorizeDepth(depth, 1, 80);
  ASSERT_EQ(rgb.channels(), 3);
  ASSERT_TRUE(rgb.SameShape(depth));
  EXPECT_EQ(At(rgb, 0, 0), kTurbo1);
  EXPECT_EQ(At(rgb, 1, 0), kTurbo0);
  EXPECT_EQ(At(rgb, 2, 0), kTurboHalf);
  EXPECT_EQ(At(rgb, 3, 0), kBlack);
  EXPECT_EQ(At(rgb, 4, 0), kBlack);
  EXPECT_EQ(At(rgb, 5, 0), kTurbo0);
  EXPECT_EQ(At(rgb, 6, 0), kTurbo1);
  EXPECT_THROW(ColorizeDepth(depth, 80, 1), InputError);
  EXPECT_THROW(ColorizeDepth(ImageF(2, 2, 3), 1, 80), InputError);
}

TEST(ColorizeRelativeError, ZeroIsBlueMaxIsRedMissingIsBlack) {
  ImageF gt(4, 1, 1, 10.0f), pred(4, 1);
  pred(0, 0) = 10;  // 0 error
  pred(1, 0) = 12;  // 20% = max_error
  pred(2, 0) = 11;  // 10% = half
  pred(3, 0) = 0;   // no prediction
  const ImageU8 rgb = ColorizeRelativeError(pred, gt, 0.2);
  EXPECT_EQ(At(rgb, 0, 0), kTurbo0);
  EXPECT_EQ(At(rgb, 1, 0), kTurbo1);
  // 11 - 10 in float is exact, so the error is exactly 0.1 / 0.2 = 0.5 of the scale.
  EXPECT_EQ(At(rgb, 2, 0), kTurboHalf);
  EXPECT_EQ(At(rgb, 3, 0), kBlack);
  EXPECT_THROW(ColorizeRelativeError(pred, ImageF(3, 1), 0.2), InputError);
  EXPECT_THROW(ColorizeRelativeError(pred, gt, 0.0), InputError);
}

}  // namespace
}  // namespace urbanmvs::eval
