#include "urbanmvs/io/image_io.h"

#include <png.h>
#include <zlib.h>

#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

ImageU8 Pattern(int w, int h, int c) {
  ImageU8 image(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < c; ++k)
        image(x, y, k) = static_cast<uint8_t>((x * 7 + y * 13 + k * 101) % 256);
    }
  }
  return image;
}

TEST(ImageIo, Png8RoundTripGreyAndRgb) {
  const std::string dir = TempDir("png8");
  for (int channels : {1, 3}) {
    const ImageU8 image = Pattern(37, 21, channels);
    const std::string path = dir + "/p" + std::to_string(channels) + ".png";
    WritePng(path, image);
    const ImageU8 back = ReadImage(path);
    ASSERT_EQ(back.width(), 37);
    ASSERT_EQ(back.height(), 21);
    ASSERT_EQ(back.channels(), channels);
    EXPECT_EQ(back.vector(), image.vector());
    const ImageInfo info = ReadImageInfo(path);
    EXPECT_EQ(info.width, 37);
    EXPECT_EQ(info.height, 21);
    EXPECT_EQ(info.channels, channels);
    EXPECT_EQ(info.bit_depth, 8);
  }
  // No temporary file is left beside the written one.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(ImageIo, Png16RoundTripAndHighByteFor8Bit) {
  const std::string dir = TempDir("png16");
  ImageU16 image(19, 11, 1);
  for (size_t i = 0; i < image.size(); ++i) image.data()[i] = static_cast<uint16_t>(i * 523 + 7);
  WritePng16(dir + "/d.png", image);
  const ImageU16 back = ReadPng16(dir + "/d.png");
  ASSERT_EQ(back.channels(), 1);
  EXPECT_EQ(back.vector(), image.vector());
  EXPECT_EQ(ReadImageInfo(dir + "/d.png").bit_depth, 16);
  // Read as 8-bit: the high byte of every sample.
  const ImageU8 eight = ReadImage(dir + "/d.png");
  for (size_t i = 0; i < image.size(); ++i) ASSERT_EQ(eight.data()[i], image.data()[i] >> 8);
  // An 8-bit PNG is not a 16-bit one.
  WritePng(dir + "/e.png", Pattern(4, 4, 1));
  ExpectInputError([&] { ReadPng16(dir + "/e.png"); }, dir + "/e.png", "16-bit");
}

// Writes a PNG with a layout our writer never produces, through libpng directly.
void WriteRawPng(const std::string& path, int w, int h, int color_type, int bit_depth,
                 const std::vector<uint8_t>& rows_data, const std::vector<png_color>& palette = {},
                 const std::vector<uint8_t>& trns = {}) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!trns.empty()) png_set_tRNS(png, info, trns.data(), static_cast<int>(trns.size()), nullptr);
  png_write_info(png, info);
  const size_t row_bytes = rows_data.size() / h;
  for (int y = 0; y < h; ++y) png_write_row(png, rows_data.data() + row_bytes * y);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

TEST(ImageIo, RgbaPaletteGreyAlphaAndOneBit) {
  const std::string dir = TempDir("layouts");
  // RGBA 2x1: alpha dropped, colour kept (not composited).
  WriteRawPng(dir + "/rgba.png", 2, 1, PNG_COLOR_TYPE_RGBA, 8, {10, 20, 30, 0, 40, 50, 60, 255});
  ImageU8 rgba = ReadImage(dir + "/rgba.png");
  ASSERT_EQ(rgba.channels(), 3);
  EXPECT_EQ(rgba(0, 0, 0), 10);
  EXPECT_EQ(rgba(0, 0, 2), 30);
  EXPECT_EQ(rgba(1, 0, 1), 50);
  EXPECT_EQ(ReadImageInfo(dir + "/rgba.png").channels, 4);
  // Palette with transparency: RGB from the palette.
  WriteRawPng(dir + "/pal.png", 3, 1, PNG_COLOR_TYPE_PALETTE, 8, {2, 0, 1},
              {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, {0, 128});
  ImageU8 pal = ReadImage(dir + "/pal.png");
  ASSERT_EQ(pal.channels(), 3);
  EXPECT_EQ(pal(0, 0, 0), 7);
  EXPECT_EQ(pal(1, 0, 1), 2);
  EXPECT_EQ(pal(2, 0, 2), 6);
  // Grey + alpha -> grey.
  WriteRawPng(dir + "/ga.png", 2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {77, 0, 200, 255});
  ImageU8 ga = ReadImage(dir + "/ga.png");
  ASSERT_EQ(ga.channels(), 1);
  EXPECT_EQ(ga(0, 0), 77);
  EXPECT_EQ(ga(1, 0), 200);
  // 1-bit grey -> 0/255.
  WriteRawPng(dir + "/bits.png", 8, 1, PNG_COLOR_TYPE_GRAY, 1, {0xA0});
  ImageU8 bits = ReadImage(dir + "/bits.png");
  ASSERT_EQ(bits.channels(), 1);
  EXPECT_EQ(bits(0, 0), 255);
  EXPECT_EQ(bits(1, 0), 0);
  EXPECT_EQ(bits(2, 0), 255);
  EXPECT_EQ(bits(7, 0), 0);
}

// Encodes a JPEG through libjpeg directly (our library reads JPEG but only writes PNG).
std::string EncodeJpeg(const ImageU8& image, int quality) {
  jpeg_compress_struct info;
  jpeg_error_mgr errors;
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = image.width();
  info.image_height = image.height();
  info.input_components = image.channels();
  info.in_color_space = image.channels() == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.row(info.next_scanline));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::string bytes(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  return bytes;
}

TEST(ImageIo, JpegGreyAndRgb) {
  const std::string dir = TempDir("jpeg");
  for (int channels : {1, 3}) {
    const int w = 160, h = 96;
    ImageU8 image(w, h, channels);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < channels; ++c) {
          image(x, y, c) =
              static_cast<uint8_t>(60 + 50 * std::sin(x * 0.05 + c) * std::cos(y * 0.07));
        }
      }
    }
    const std::string path = dir + "/g" + std::to_string(channels) + ".jpg";
    const std::string bytes = EncodeJpeg(image, 95);
    WriteBytes(path, bytes);
    const ImageInfo info = ReadImageInfo(path);
    EXPECT_EQ(info.width, w);
    EXPECT_EQ(info.height, h);
    EXPECT_EQ(info.channels, channels);
    const ImageU8 back = ReadImage(path);
    ASSERT_EQ(back.width(), w);
    ASSERT_EQ(back.height(), h);
    ASSERT_EQ(back.channels(), channels);
    double max_error = 0;
    for (size_t i = 0; i < image.size(); ++i) {
      max_error = std::max(max_error, std::abs(double(back.data()[i]) - image.data()[i]));
    }
    EXPECT_LT(max_error, 8) << channels << " channels";
    // Truncated inside the image data: libjpeg only warns and pads with grey; we refuse the file.
    WriteBytes(dir + "/cut.jpg", bytes.substr(0, bytes.size() * 4 / 5));
    ExpectInputError([&] { ReadImage(dir + "/cut.jpg"); }, dir + "/cut.jpg",
                     "corrupt JPEG: Premature end of JPEG file");
    // Corrupt header: the SOI marker followed by garbage.
    WriteBytes(dir + "/bad.jpg", std::string("\xFF\xD8\xFF\x01garbage garbage garbage", 24));
    ExpectInputError([&] { ReadImage(dir + "/bad.jpg"); }, dir + "/bad.jpg", "corrupt JPEG");
    ExpectInputError([&] { ReadImageInfo(dir + "/bad.jpg"); }, dir + "/bad.jpg", "corrupt JPEG");
  }
}

TEST(ImageIo, BadInput) {
  const std::string dir = TempDir("bad_png");
  ExpectInputError([&] { ReadImage(dir + "/missing.png"); }, dir + "/missing.png", "No such file");
  ExpectInputError([&] { ReadImageInfo(dir + "/missing.png"); }, dir + "/missing.png",
                   "No such file");
  WriteBytes(dir + "/empty.png", "");
  ExpectInputError([&] { ReadImage(dir + "/empty.png"); }, dir + "/empty.png", "empty file");
  WriteBytes(dir + "/text.png", "hello, this is not an image at all");
  ExpectInputError([&] { ReadImage(dir + "/text.png"); }, dir + "/text.png", "not a PNG or JPEG");
  // Truncated: the first half of a valid PNG.
  const ImageU8 image = Pattern(64, 48, 3);
  WritePng(dir + "/full.png", image);
  const std::string bytes = ReadBytes(dir + "/full.png");
  WriteBytes(dir + "/cut.png", bytes.substr(0, bytes.size() / 2));
  ExpectInputError([&] { ReadImage(dir + "/cut.png"); }, dir + "/cut.png", "truncated");
  // Corrupt: a flipped byte inside the image data fails the CRC.
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5A;
  WriteBytes(dir + "/crc.png", flipped);
  ExpectInputError([&] { ReadImage(dir + "/crc.png"); }, dir + "/crc.png", "corrupt PNG");
  // Corrupt header: a width of zero.
  std::string zero_width = bytes;
  for (int i = 16; i < 20; ++i) zero_width[i] = 0;
  WriteBytes(dir + "/zero.png", zero_width);
  ExpectInputError([&] { ReadImage(dir + "/zero.png"); }, dir + "/zero.png", "corrupt PNG");
  // A folder is not a file.
  ExpectInputError([&] { ReadImage(dir); }, dir, "folder");
  // Unwritable: 2-channel images and missing folders.
  ExpectInputError([&] { WritePng(dir + "/two.png", ImageU8(4, 4, 2)); }, dir + "/two.png",
                   "2-channel");
  ExpectInputError([&] { WritePng(dir + "/no/such/dir.png", image); }, dir + "/no/such/dir.png",
                   "cannot write");
}

// A small valid PNG whose IHDR claims width x height (its CRC made right again).
std::string PngClaiming(const std::string& png, uint32_t width, uint32_t height) {
  std::string bytes = png;
  for (int i = 0; i < 4; ++i) {
    bytes[16 + i] = static_cast<char>(width >> (24 - 8 * i));
    bytes[20 + i] = static_cast<char>(height >> (24 - 8 * i));
  }
  const uint32_t crc = crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
  for (int i = 0; i < 4; ++i) bytes[29 + i] = static_cast<char>(crc >> (24 - 8 * i));
  return bytes;
}

// Found with image_fuzzer: a header of a few bytes claiming 65536 x 65536 pixels made the readers
// allocate 12 GB (an out-of-memory kill or std::bad_alloc instead of an error naming the file).
TEST(ImageIo, HeaderClaimingHugeImage) {
  const std::string dir = TempDir("huge_header");
  WritePng(dir + "/small.png", Pattern(64, 48, 3));
  const std::string png = ReadBytes(dir + "/small.png");
  WriteBytes(dir + "/huge.png", PngClaiming(png, 65536, 65536));
  const std::string beyond = "image size 65536x65536 is beyond the 67108864 pixels";
  ExpectInputError([&] { ReadImage(dir + "/huge.png"); }, dir + "/huge.png", beyond);
  ExpectInputError([&] { ReadPng16(dir + "/huge.png"); }, dir + "/huge.png", beyond);
  ExpectInputError([&] { ReadImageInfo(dir + "/huge.png"); }, dir + "/huge.png", beyond);
  // Within the limit, but deflate cannot make 8000 rows of pixels out of a few hundred bytes.
  WriteBytes(dir + "/big.png", PngClaiming(png, 8000, 8000));
  ExpectInputError([&] { ReadImage(dir + "/big.png"); }, dir + "/big.png",
                   "truncated: a 8000x8000 image needs at least 186054 bytes of compressed pixels");
  std::string jpeg = EncodeJpeg(Pattern(64, 48, 3), 90);
  const size_t sof = jpeg.find("\xFF\xC0");
  ASSERT_NE(sof, std::string::npos);
  for (size_t i : {sof + 5, sof + 7}) jpeg.replace(i, 2, "\xFF\xDC");  // 65500
  WriteBytes(dir + "/huge.jpg", jpeg);
  ExpectInputError([&] { ReadImage(dir + "/huge.jpg"); }, dir + "/huge.jpg",
                   "corrupt JPEG: image size 65500x65500 is beyond the 67108864 pixels");
  ExpectInputError([&] { ReadImageInfo(dir + "/huge.jpg"); }, dir + "/huge.jpg",
                   "corrupt JPEG: image size 65500x65500");
}

TEST(ImageIo, MaskSizeAndZeroMeansIgnore) {
  const std::string dir = TempDir("mask");
  ImageU8 rgb(4, 3, 3, 0);
  rgb(1, 1, 2) = 1;  // any non-zero channel means "use"
  rgb(3, 2, 0) = 255;
  WritePng(dir + "/m.png", rgb);
  const ImageU8 mask = ReadMask(dir + "/m.png", 4, 3);
  ASSERT_EQ(mask.channels(), 1);
  EXPECT_EQ(mask(1, 1), 255);
  EXPECT_EQ(mask(3, 2), 255);
  EXPECT_EQ(mask(0, 0), 0);
  int used = 0;
  for (uint8_t v : mask.vector()) used += v != 0;
  EXPECT_EQ(used, 2);
  ExpectInputError([&] { ReadMask(dir + "/m.png", 5, 3); }, dir + "/m.png",
                   "mask is 4x3, expected 5x3");
}

TEST(ImageIo, RealKittiImage) {
  URBANMVS_REQUIRE_DATA(odometry, "kitti_odometry_04");
  const std::string path = odometry + "/image_2/000000.png";
  const ImageU8 image = ReadImage(path);
  EXPECT_EQ(image.width(), 1226);
  EXPECT_EQ(image.height(), 370);
  EXPECT_EQ(image.channels(), 3);
  double mean = 0;
  for (uint8_t v : image.vector()) mean += v;
  mean /= image.size();
  EXPECT_GT(mean, 30);
  EXPECT_LT(mean, 200);
  const std::string dir = TempDir("kitti_png");
  const std::string bytes = ReadBytes(path);
  WriteBytes(dir + "/cut.png", bytes.substr(0, bytes.size() - 1000));
  ExpectInputError([&] { ReadImage(dir + "/cut.png"); }, dir + "/cut.png", "truncated");
}

}  // namespace
}  // namespace urbanmvs::io
