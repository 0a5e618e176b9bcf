// Internal: PNG and JPEG codecs on memory buffers / files (libpng, libjpeg). The public API is
// image_io.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "urbanmvs/io/image_io.h"

namespace urbanmvs::io::internal {

// Decoded samples: width * height * channels values of bit_depth (8 or 16, native byte order) bits.
struct DecodedImage {
  int width = 0;
  int height = 0;
  int channels = 0;  // 1 or 3
  int bit_depth = 0;
  std::vector<uint8_t> bytes;
};

bool IsPng(const std::string& bytes);
bool IsJpeg(const std::string& bytes);

// Decodes a PNG to 1 or 3 channels. keep_16_bits: 16-bit files stay 16-bit (8-bit files stay
// 8-bit); otherwise everything becomes 8-bit. Throws InputError(path, ...).
DecodedImage DecodePng(const std::string& bytes, bool keep_16_bits, const std::string& path);
DecodedImage DecodeJpeg(const std::string& bytes, const std::string& path);

// Header of a PNG from its first bytes (>= 33), or throws.
ImageInfo PngInfo(const std::string& head, const std::string& path);
ImageInfo JpegInfo(const std::string& path);

// Writes rows of 8- or 16-bit (native byte order) samples with 1 or 3 channels, atomically.
void EncodePng(const std::string& path, int width, int height, int channels, int bit_depth,
               const void* samples);

}  // namespace urbanmvs::io::internal
