#include "urbanmvs/io/depth_io.h"

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::io {
namespace {

using testing::TempDir;

ImageF Ramp(int w, int h, int c) {
  ImageF m(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < c; ++k) m(x, y, k) = 0.1f * x - 0.37f * y + 10.0f * k + 1.0f / 3;
    }
  }
  return m;
}

TEST(DepthIo, ColmapArrayRoundTripAndPlanarLayout) {
  const std::string dir = TempDir("colmap_array");
  const ImageF normal = Ramp(5, 3, 3);
  WriteColmapArray(dir + "/n.bin", normal);
  const std::string bytes = ReadBytes(dir + "/n.bin");
  ASSERT_EQ(bytes.substr(0, 6), "5&3&3&");
  ASSERT_EQ(bytes.size(), 6 + 5 * 3 * 3 * 4u);
  // COLMAP's Mat layout: channel planes one after another; value (x=1, y=2, c=2) at 2*15 + 2*5 + 1.
  float v = 0;
  std::memcpy(&v, bytes.data() + 6 + (2 * 15 + 2 * 5 + 1) * 4, 4);
  EXPECT_EQ(v, normal(1, 2, 2));
  const ImageF back = ReadColmapNormalMap(dir + "/n.bin");
  EXPECT_EQ(back.channels(), 3);
  EXPECT_EQ(back.vector(), normal.vector());
  const ImageF depth = Ramp(7, 4, 1);
  WriteColmapArray(dir + "/d.bin", depth);
  EXPECT_EQ(ReadColmapDepthMap(dir + "/d.bin").vector(), depth.vector());
  ExpectInputError([&] { ReadColmapDepthMap(dir + "/n.bin"); }, dir + "/n.bin", "has 1 channel");
  ExpectInputError([&] { ReadColmapNormalMap(dir + "/d.bin"); }, dir + "/d.bin", "has 3 channels");
}

TEST(DepthIo, ColmapArrayBadInput) {
  const std::string dir = TempDir("colmap_array_bad");
  ExpectInputError([&] { ReadColmapArray(dir + "/none.bin"); }, dir + "/none.bin", "No such file");
  WriteColmapArray(dir + "/d.bin", Ramp(8, 6, 1));
  const std::string bytes = ReadBytes(dir + "/d.bin");
  WriteBytes(dir + "/cut.bin", bytes.substr(0, bytes.size() - 10));
  ExpectInputError([&] { ReadColmapArray(dir + "/cut.bin"); }, dir + "/cut.bin",
                   "truncated: a 8x6x1 array needs 192 bytes of data, the file has 182");
  WriteBytes(dir + "/long.bin", bytes + "1234");
  ExpectInputError([&] { ReadColmapArray(dir + "/long.bin"); }, dir + "/long.bin", "too long");
  WriteBytes(dir + "/header.bin", "8x6x1" + bytes.substr(6));
  ExpectInputError([&] { ReadColmapArray(dir + "/header.bin"); }, dir + "/header.bin",
                   "expected a header 'WIDTH&HEIGHT&CHANNELS&'");
  WriteBytes(dir + "/zero.bin", "0&6&1&");
  ExpectInputError([&] { ReadColmapArray(dir + "/zero.bin"); }, dir + "/zero.bin",
                   "corrupt header");
  std::string nan_bytes = bytes;
  const float nan = std::nanf("");
  std::memcpy(nan_bytes.data() + 6 + (1 * 8 + 3) * 4, &nan, 4);
  WriteBytes(dir + "/nan.bin", nan_bytes);
  ExpectInputError([&] { ReadColmapArray(dir + "/nan.bin"); }, dir + "/nan.bin",
                   "pixel (3, 1), channel 0 is not finite");
  ImageF with_nan = Ramp(2, 2, 1);
  with_nan(1, 1) = nan;
  ExpectInputError([&] { WriteColmapArray(dir + "/w.bin", with_nan); }, dir + "/w.bin",
                   "not finite");
}

TEST(DepthIo, DepthPngQuantizationAndRange) {
  const std::string dir = TempDir("depth_png");
  ImageF depth(6, 2, 1, 0.0f);
  const float values[6] = {0.0f, 1.0f, 12.3456f, 79.99f, 255.99f, 0.001f};
  for (int x = 0; x < 6; ++x) depth(x, 0) = values[x];
  depth(0, 1) = -3;
  depth(1, 1) = std::nanf("");
  depth(2, 1) = 300;  // beyond 65535 / 256 m
  depth(3, 1) = 1e-4f;
  WriteDepthPng(dir + "/d.png", depth);
  const ImageU16 raw = ReadPng16(dir + "/d.png");
  EXPECT_EQ(raw(1, 0), 256);
  EXPECT_EQ(raw(2, 0), 3160);  // round(12.3456 * 256)
  const ImageF back = ReadDepthPng(dir + "/d.png");
  for (int x = 1; x < 5; ++x) EXPECT_NEAR(back(x, 0), values[x], 0.5 / 256 + 1e-6) << x;
  EXPECT_EQ(back(5, 0), 1.0f / 256);  // 1 mm rounds to 0 but stays valid
  EXPECT_EQ(back(0, 0), 0);
  EXPECT_EQ(back(0, 1), 0);
  EXPECT_EQ(back(1, 1), 0);
  EXPECT_EQ(back(2, 1), 0);
  EXPECT_EQ(back(3, 1), 1.0f / 256);  // tiny but valid stays valid
  // Over a dense ramp the error is at most half a step.
  ImageF ramp(200, 1, 1);
  double worst = 0;
  for (int x = 0; x < 200; ++x) ramp(x, 0) = 0.5f + x * 0.3917f;
  WriteDepthPng(dir + "/r.png", ramp);
  const ImageF ramp_back = ReadDepthPng(dir + "/r.png");
  for (int x = 0; x < 200; ++x)
    worst = std::max(worst, double(std::abs(ramp_back(x, 0) - ramp(x, 0))));
  EXPECT_LE(worst, 0.5 / 256 + 1e-5);
  // An 8-bit PNG or an RGB 16-bit PNG is not a depth PNG.
  WritePng(dir + "/eight.png", ImageU8(3, 3, 1));
  ExpectInputError([&] { ReadDepthPng(dir + "/eight.png"); }, dir + "/eight.png", "16-bit");
  WritePng16(dir + "/rgb16.png", ImageU16(3, 3, 3));
  ExpectInputError([&] { ReadDepthPng(dir + "/rgb16.png"); }, dir + "/rgb16.png", "has 1 channel");
  const std::string bytes = ReadBytes(dir + "/r.png");
  WriteBytes(dir + "/cut.png", bytes.substr(0, bytes.size() - 20));
  ExpectInputError([&] { ReadDepthPng(dir + "/cut.png"); }, dir + "/cut.png", "truncated");
}

TEST(DepthIo, PfmRoundTripOrientationAndBadInput) {
  const std::string dir = TempDir("pfm");
  for (int c : {1, 3}) {
    ImageF image = Ramp(4, 3, c);
    image(0, 0, 0) = INFINITY;  // PFM keeps "unknown"
    const std::string path = dir + "/p" + std::to_string(c) + ".pfm";
    WritePfm(path, image);
    const ImageF back = ReadPfm(path);
    ASSERT_EQ(back.channels(), c);
    EXPECT_EQ(back.vector(), image.vector());
    // Bottom-to-top rows: the first stored row is our last.
    const std::string bytes = ReadBytes(path);
    const size_t data = bytes.size() - image.size() * 4;
    float first = 0;
    std::memcpy(&first, bytes.data() + data, 4);
    EXPECT_EQ(first, image(0, 2, 0));
  }
  // Big-endian data (positive scale) is byte-swapped.
  std::string big = "Pf\n2 1\n1.0\n";
  for (float v : {1.5f, -2.25f}) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    u = __builtin_bswap32(u);
    big.append(reinterpret_cast<const char*>(&u), 4);
  }
  WriteBytes(dir + "/big.pfm", big);
  const ImageF b = ReadPfm(dir + "/big.pfm");
  EXPECT_EQ(b(0, 0), 1.5f);
  EXPECT_EQ(b(1, 0), -2.25f);
  const std::string bytes = ReadBytes(dir + "/p3.pfm");
  WriteBytes(dir + "/cut.pfm", bytes.substr(0, bytes.size() - 4));
  ExpectInputError([&] { ReadPfm(dir + "/cut.pfm"); }, dir + "/cut.pfm", "truncated");
  WriteBytes(dir + "/magic.pfm", "P6\n4 3\n255\n");
  ExpectInputError([&] { ReadPfm(dir + "/magic.pfm"); }, dir + "/magic.pfm", "not a PFM file");
  WriteBytes(dir + "/header.pfm", "PF\n4 x\n-1\n");
  ExpectInputError([&] { ReadPfm(dir + "/header.pfm"); }, dir + "/header.pfm",
                   "corrupt PFM header");
  ExpectInputError([&] { ReadPfm(dir + "/none.pfm"); }, dir + "/none.pfm", "No such file");
  ExpectInputError([&] { WritePfm(dir + "/two.pfm", ImageF(2, 2, 2)); }, dir + "/two.pfm",
                   "2-channel");
}

}  // namespace
}  // namespace urbanmvs::io
