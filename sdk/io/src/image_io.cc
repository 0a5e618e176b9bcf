#include "urbanmvs/io/image_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "file_util.h"
#include "png_codec.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::io {

namespace {

std::string ReadHead(const std::string& path, size_t n) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, "cannot open: is a folder, not a file");
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path, internal::OpenErrorProblem());
  std::string head(n, '\0');
  head.resize(std::fread(head.data(), 1, n, f));
  std::fclose(f);
  return head;
}

template <typename T>
Image<T> ToImage(internal::DecodedImage&& decoded) {
  Image<T> image(decoded.width, decoded.height, decoded.channels);
  std::memcpy(image.data(), decoded.bytes.data(), image.size() * sizeof(T));
  return image;
}

}  // namespace

ImageInfo ReadImageInfo(const std::string& path) {
  const std::string head = ReadHead(path, 64);
  if (head.empty()) throw InputError(path, "empty file");
  if (internal::IsPng(head)) return internal::PngInfo(head, path);
  if (internal::IsJpeg(head)) return internal::JpegInfo(path);
  throw InputError(path, "not a PNG or JPEG file");
}

ImageU8 ReadImage(const std::string& path) {
  const std::string bytes = internal::ReadFileBytes(path);
  if (bytes.empty()) throw InputError(path, "empty file");
  if (internal::IsPng(bytes)) return ToImage<uint8_t>(internal::DecodePng(bytes, false, path));
  if (internal::IsJpeg(bytes)) return ToImage<uint8_t>(internal::DecodeJpeg(bytes, path));
  throw InputError(path, "not a PNG or JPEG file");
}

ImageU16 ReadPng16(const std::string& path) {
  const std::string bytes = internal::ReadFileBytes(path);
  if (bytes.empty()) throw InputError(path, "empty file");
  if (!internal::IsPng(bytes)) throw InputError(path, "not a PNG file (bad signature)");
  internal::DecodedImage decoded = internal::DecodePng(bytes, true, path);
  if (decoded.bit_depth != 16) {
    throw InputError(path, "expected a 16-bit PNG, the file has " +
                               std::to_string(decoded.bit_depth) + "-bit samples");
  }
  return ToImage<uint16_t>(std::move(decoded));
}

void WritePng(const std::string& path, const ImageU8& image) {
  internal::EncodePng(path, image.width(), image.height(), image.channels(), 8, image.data());
}

void WritePng16(const std::string& path, const ImageU16& image) {
  internal::EncodePng(path, image.width(), image.height(), image.channels(), 16, image.data());
}

ImageU8 ReadMask(const std::string& path, int width, int height) {
  const ImageU8 image = ReadImage(path);
  if (!image.SameShape(width, height)) {
    throw InputError(path, StrCat("mask is ", image.width(), "x", image.height(), ", expected ",
                                  width, "x", height, " (the image's size)"));
  }
  ImageU8 mask(width, height, 1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      bool any = false;
      for (int c = 0; c < image.channels(); ++c) any = any || image(x, y, c) != 0;
      mask(x, y) = any ? 255 : 0;
    }
  }
  return mask;
}

}  // namespace urbanmvs::io
