// libjpeg reports fatal errors through error_exit, which must not return: it longjmps back here.
// Warnings ("Premature end of JPEG file", "Corrupt JPEG data") would otherwise pass silently with
// grey-filled pixels, so the first warning ends the read the same way (a truncated file stops at
// its first missing row instead of being decoded to the end in grey).
#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include <jpeglib.h>  // needs size_t and FILE declared first

#include "png_codec.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::io::internal {

namespace {

struct JpegErrorManager {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {0};
};

void JpegErrorExit(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrorManager*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

void JpegEmitMessage(j_common_ptr info, int level) {
  if (level >= 0) return;  // trace messages
  JpegErrorExit(info);
}

// Decodes into out->bytes (caller-owned). Returns false with errors->message set.
bool DecodeJpegRaw(const std::string& bytes, DecodedImage* out, JpegErrorManager* errors) {
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&errors->manager);
  errors->manager.error_exit = JpegErrorExit;
  errors->manager.emit_message = JpegEmitMessage;
  if (setjmp(errors->jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    std::snprintf(errors->message, sizeof(errors->message), "CMYK JPEG is not supported");
    jpeg_destroy_decompress(&info);
    return false;
  }
  // Before jpeg_start_decompress, which allocates the whole image for a progressive file.
  if (!CheckImageSize(info.image_width, info.image_height, errors->message,
                      sizeof(errors->message))) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  out->width = static_cast<int>(info.output_width);
  out->height = static_cast<int>(info.output_height);
  out->channels = info.output_components;
  out->bit_depth = 8;
  const size_t row_bytes = static_cast<size_t>(out->width) * out->channels;
  const size_t total = row_bytes * out->height;
  while (info.output_scanline < info.output_height) {
    // Grown with the rows decoded, so that a file which ends early allocates what it holds.
    const size_t end = row_bytes * (info.output_scanline + 1);
    if (end > out->bytes.size()) {
      out->bytes.resize(std::min(total, std::max(end, 2 * out->bytes.size())));
    }
    JSAMPROW row = out->bytes.data() + row_bytes * info.output_scanline;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

bool JpegHeaderRaw(std::FILE* file, ImageInfo* out, JpegErrorManager* errors) {
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&errors->manager);
  errors->manager.error_exit = JpegErrorExit;
  errors->manager.emit_message = JpegEmitMessage;
  if (setjmp(errors->jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file);
  jpeg_read_header(&info, TRUE);
  if (!CheckImageSize(info.image_width, info.image_height, errors->message,
                      sizeof(errors->message))) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  out->width = static_cast<int>(info.image_width);
  out->height = static_cast<int>(info.image_height);
  out->channels = info.num_components;
  out->bit_depth = info.data_precision;
  jpeg_destroy_decompress(&info);
  return true;
}

}  // namespace

DecodedImage DecodeJpeg(const std::string& bytes, const std::string& path) {
  if (!IsJpeg(bytes)) throw InputError(path, "not a JPEG file (bad signature)");
  DecodedImage out;
  JpegErrorManager errors;
  if (!DecodeJpegRaw(bytes, &out, &errors)) {
    throw InputError(path, std::string("corrupt JPEG: ") + errors.message);
  }
  return out;
}

ImageInfo JpegInfo(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  ImageInfo info;
  JpegErrorManager errors;
  const bool ok = JpegHeaderRaw(file, &info, &errors);
  std::fclose(file);
  if (!ok) throw InputError(path, std::string("corrupt JPEG: ") + errors.message);
  return info;
}

}  // namespace urbanmvs::io::internal
