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

// The largest image the readers decode: 2^26 pixels (8192 x 8192, eight times a 4K frame). A
// header that claims more is corrupt or hostile, and decoding it would allocate gigabytes for a
// file of a hundred bytes.
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 26;
// False, with the problem in `problem` (a buffer: the decoders run between setjmp and longjmp,
// where no object with a destructor may live), if width x height is not an image they decode.
bool CheckImageSize(int64_t width, int64_t height, char* problem, size_t problem_size);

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
