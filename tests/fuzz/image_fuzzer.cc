// Fuzz target: an image file (PNG or JPEG, told apart by their first bytes) through every image
// reader: the header only, 8-bit pixels, 16-bit PNG samples, and a mask of the image's own size.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/io/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("000000.png", fuzz::Bytes(data, size));
  io::ImageInfo info;
  fuzz::Accepts([&] { info = io::ReadImageInfo(path); });
  fuzz::Accepts([&] { io::ReadImage(path); });
  fuzz::Accepts([&] { io::ReadPng16(path); });
  fuzz::Accepts([&] { io::ReadMask(path, info.width, info.height); });
  return 0;
}
