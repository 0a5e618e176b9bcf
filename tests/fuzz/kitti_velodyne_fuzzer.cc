// Fuzz target: a Velodyne scan (velodyne/NNNNNN.bin: float32 x, y, z, reflectance per point).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/io/kitti_odometry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("000000.bin", fuzz::Bytes(data, size));
  fuzz::Accepts([&] { io::ReadVelodyneBin(path); });
  return 0;
}
