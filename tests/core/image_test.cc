#include "urbanmvs/core/image.h"

#include <gtest/gtest.h>

#include "urbanmvs/core/point_cloud.h"

namespace urbanmvs {
namespace {

TEST(Image, InterleavedLayout) {
  ImageF img(4, 3, 3, 0.f);
  img(2, 1, 1) = 5.f;
  EXPECT_EQ(img.data()[(1 * 4 + 2) * 3 + 1], 5.f);
  EXPECT_EQ(img.num_pixels(), 12u);
  EXPECT_EQ(img.size(), 36u);
  EXPECT_TRUE(img.InBounds(3, 2));
  EXPECT_FALSE(img.InBounds(4, 0));
}

TEST(Image, GreyUsesLumaWeights) {
  ImageU8 rgb(1, 1, 3);
  rgb(0, 0, 0) = 255;
  rgb(0, 0, 1) = 0;
  rgb(0, 0, 2) = 0;
  EXPECT_EQ(ToGrey(rgb)(0, 0), 76);  // 0.299 * 255 = 76.2
}

TEST(Image, Downsample2xAveragesBlocks) {
  ImageU8 img(5, 3, 1);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) img(x, y) = static_cast<uint8_t>(10 * x + y);
  const ImageU8 half = Downsample2x(img);
  ASSERT_EQ(half.width(), 2);
  ASSERT_EQ(half.height(), 1);
  EXPECT_EQ(half(0, 0), 6);   // (0 + 10 + 1 + 11) / 4 = 5.5 -> 6
  EXPECT_EQ(half(1, 0), 26);  // (20 + 30 + 21 + 31) / 4 = 25.5 -> 26
}

TEST(PointCloud, AppendKeepsAttributesAligned) {
  PointCloud a, b;
  a.points = {{0, 0, 0}};
  a.normals = {{0, 0, 1}};
  b.points = {{1, 0, 0}, {2, 0, 0}};
  b.colors = {Color(1, 2, 3), Color(4, 5, 6)};
  a.Append(b);
  EXPECT_EQ(a.size(), 3u);
  EXPECT_EQ(a.normals.size(), 3u);
  EXPECT_FALSE(a.HasColors());
  EXPECT_TRUE(a.IsConsistent());
}

}  // namespace
}  // namespace urbanmvs
