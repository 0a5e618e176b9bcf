// Image files: PNG (libpng) and JPEG (libjpeg) in, PNG out. Readers detect the format from the
// file's first bytes, not its extension. Every failure (missing, truncated or corrupt file,
// unsupported layout) throws InputError naming the file and the problem; writers replace the file
// atomically.
#pragma once

#include <string>

#include "urbanmvs/core/image.h"

namespace urbanmvs::io {

// What a file's header says, without decoding the pixels.
struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels =
      0;  // as stored: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (palette PNG: 3, or 4 with tRNS)
  int bit_depth = 0;  // bits per sample as stored (1, 2, 4, 8 or 16)
};
ImageInfo ReadImageInfo(const std::string& path);

// An 8-bit image with 1 (grey) or 3 (RGB) channels. Alpha is dropped (not composited), palettes are
// expanded, sub-8-bit grey is scaled to 0..255, 16-bit samples keep their high byte.
ImageU8 ReadImage(const std::string& path);

// A 16-bit PNG as stored (1 or 3 channels, alpha dropped); throws if the file is not a 16-bit PNG.
ImageU16 ReadPng16(const std::string& path);

// Writes a 1- or 3-channel image as an 8-bit (grey or RGB) PNG.
void WritePng(const std::string& path, const ImageU8& image);
// Writes a 1- or 3-channel image as a 16-bit PNG.
void WritePng16(const std::string& path, const ImageU16& image);

// A COLMAP-style mask (any PNG/JPEG; a pixel is ignored when all its channels are 0) of an image of
// width x height. Returns 1 channel with 0 = ignore and 255 = use; throws if the file's size
// differs.
ImageU8 ReadMask(const std::string& path, int width, int height);

}  // namespace urbanmvs::io
