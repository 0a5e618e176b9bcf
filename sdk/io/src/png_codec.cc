// libpng reports errors through longjmp. Each function that calls into libpng sets its jump point
// itself and holds no object with a destructor after it (the C++ rule for longjmp); buffers live in
// the caller.
#include "png_codec.h"

#include <png.h>

#include <csetjmp>
#include <cstring>

#include "file_util.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::io::internal {

namespace {

struct PngContext {
  const uint8_t* data = nullptr;
  size_t size = 0;
  size_t offset = 0;
  char error[256] = {0};
};

void PngError(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(context->error, sizeof(context->error), "%s", message);
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}

// Deflate expands data at most about 1032:1, so rows that would need more compressed bytes than
// the whole file has cannot be in it.
constexpr uint64_t kMaxDeflateRatio = 1032;

void PngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (context->offset + n > context->size) png_error(png, "file is truncated");
  std::memcpy(out, context->data + context->offset, n);
  context->offset += n;
}

// Reads the header, sets up the transformations and then the pixels into `out` (allocated here
// through the caller-owned vectors). Returns false with context->error set on failure.
bool DecodePngRaw(PngContext* context, bool keep_16_bits, DecodedImage* out,
                  std::vector<png_bytep>* rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, context, PngError, PngWarning);
  if (png == nullptr) {
    std::snprintf(context->error, sizeof(context->error), "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(context->error, sizeof(context->error), "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, context, PngRead);
  // Images of up to 2^16 pixels a side; anything larger in a street sequence means a corrupt
  // header.
  png_set_user_limits(png, 1 << 16, 1 << 16);
  png_read_info(png, info);
  // Both checks come before any pixel memory is allocated.
  const uint64_t width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  if (!CheckImageSize(width, height, context->error, sizeof(context->error))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const uint64_t stored_bytes = height * (png_get_rowbytes(png, info) + 1);  // + filter bytes
  if (stored_bytes / kMaxDeflateRatio > context->size) {
    std::snprintf(context->error, sizeof(context->error),
                  "truncated: a %llux%llu image needs at least %llu bytes of compressed pixels, "
                  "the file has %zu",
                  static_cast<unsigned long long>(width), static_cast<unsigned long long>(height),
                  static_cast<unsigned long long>(stored_bytes / kMaxDeflateRatio), context->size);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  // Alpha (also from a tRNS chunk, which the palette expansion turns into alpha) is dropped.
  png_set_strip_alpha(png);
  if (bit_depth == 16) {
    if (keep_16_bits) {
      png_set_swap(png);  // PNG stores big-endian samples; hand back native ones
    } else {
      png_set_strip_16(png);
    }
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out->width = static_cast<int>(png_get_image_width(png, info));
  out->height = static_cast<int>(png_get_image_height(png, info));
  out->channels = png_get_channels(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  if ((out->channels != 1 && out->channels != 3) || (out->bit_depth != 8 && out->bit_depth != 16)) {
    std::snprintf(context->error, sizeof(context->error),
                  "unsupported layout after conversion (%d channels, %d bits)", out->channels,
                  out->bit_depth);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const size_t row_bytes = png_get_rowbytes(png, info);
  out->bytes.resize(row_bytes * out->height);
  rows->resize(out->height);
  for (int y = 0; y < out->height; ++y) (*rows)[y] = out->bytes.data() + row_bytes * y;
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool EncodePngRaw(std::FILE* file, int width, int height, int channels, int bit_depth,
                  png_bytep* rows, PngContext* context) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, context, PngError, PngWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  // Level 3: close to the default's size at a fraction of its time for photographs and depth maps.
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, width, height, bit_depth,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

uint32_t BigEndian32(const std::string& b, size_t offset) {
  return (uint32_t(uint8_t(b[offset])) << 24) | (uint32_t(uint8_t(b[offset + 1])) << 16) |
         (uint32_t(uint8_t(b[offset + 2])) << 8) | uint32_t(uint8_t(b[offset + 3]));
}

}  // namespace

bool CheckImageSize(int64_t width, int64_t height, char* problem, size_t problem_size) {
  const long long w = width, h = height;
  if (w < 1 || h < 1) {
    std::snprintf(problem, problem_size, "image size %lldx%lld", w, h);
  } else if (w > kMaxImagePixels / h) {
    std::snprintf(problem, problem_size,
                  "image size %lldx%lld is beyond the %lld pixels an image may have (corrupt "
                  "header?)",
                  w, h, static_cast<long long>(kMaxImagePixels));
  } else {
    return true;
  }
  return false;
}

bool IsPng(const std::string& bytes) {
  return bytes.size() >= 8 &&
         png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0;
}

bool IsJpeg(const std::string& bytes) {
  return bytes.size() >= 3 && uint8_t(bytes[0]) == 0xFF && uint8_t(bytes[1]) == 0xD8 &&
         uint8_t(bytes[2]) == 0xFF;
}

DecodedImage DecodePng(const std::string& bytes, bool keep_16_bits, const std::string& path) {
  if (!IsPng(bytes)) throw InputError(path, "not a PNG file (bad signature)");
  PngContext context;
  context.data = reinterpret_cast<const uint8_t*>(bytes.data());
  context.size = bytes.size();
  DecodedImage out;
  std::vector<png_bytep> rows;
  if (!DecodePngRaw(&context, keep_16_bits, &out, &rows)) {
    throw InputError(path, std::string("corrupt PNG: ") + context.error);
  }
  return out;
}

ImageInfo PngInfo(const std::string& head, const std::string& path) {
  if (!IsPng(head)) throw InputError(path, "not a PNG file (bad signature)");
  if (head.size() < 29 || head.compare(12, 4, "IHDR") != 0) {
    throw InputError(path, "corrupt PNG: no IHDR chunk at the start");
  }
  char problem[128];
  if (!CheckImageSize(BigEndian32(head, 16), BigEndian32(head, 20), problem, sizeof(problem))) {
    throw InputError(path, std::string("corrupt PNG: ") + problem);
  }
  ImageInfo info;
  info.width = static_cast<int>(BigEndian32(head, 16));
  info.height = static_cast<int>(BigEndian32(head, 20));
  info.bit_depth = uint8_t(head[24]);
  const int color_type = uint8_t(head[25]);
  switch (color_type) {
    case 0:
      info.channels = 1;
      break;
    case 2:
      info.channels = 3;
      break;
    case 3:
      info.channels = 3;
      break;
    case 4:
      info.channels = 2;
      break;
    case 6:
      info.channels = 4;
      break;
    default:
      throw InputError(path, "corrupt PNG: colour type " + std::to_string(color_type));
  }
  return info;
}

void EncodePng(const std::string& path, int width, int height, int channels, int bit_depth,
               const void* samples) {
  if (channels != 1 && channels != 3) {
    throw InputError(path, "cannot write a " + std::to_string(channels) +
                               "-channel image as PNG (1 or 3 channels)");
  }
  if (width <= 0 || height <= 0) throw InputError(path, "cannot write an empty image as PNG");
  const size_t row_bytes = static_cast<size_t>(width) * channels * (bit_depth / 8);
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) {
    // libpng does not modify the rows it writes; its API just is not const-correct.
    rows[y] = const_cast<png_bytep>(static_cast<const png_byte*>(samples) + row_bytes * y);
  }
  AtomicFile file(path);
  PngContext context;
  if (!EncodePngRaw(file.file(), width, height, channels, bit_depth, rows.data(), &context)) {
    throw InputError(path, std::string("PNG encoding failed: ") + context.error);
  }
  file.Commit();
}

}  // namespace urbanmvs::io::internal
