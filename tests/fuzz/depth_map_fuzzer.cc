// Fuzz target: a depth or normal map file through each of its readers: COLMAP's dense array
// (stereo/depth_maps/*.bin), KITTI's 16-bit depth PNG and PFM. Each reader checks the header of its
// own format, so the same bytes go to all three.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/io/depth_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("000000.depth", fuzz::Bytes(data, size));
  fuzz::Accepts([&] { io::ReadColmapArray(path); });
  fuzz::Accepts([&] { io::ReadColmapDepthMap(path); });
  fuzz::Accepts([&] { io::ReadColmapNormalMap(path); });
  fuzz::Accepts([&] { io::ReadDepthPng(path); });
  fuzz::Accepts([&] { io::ReadPfm(path); });
  return 0;
}
