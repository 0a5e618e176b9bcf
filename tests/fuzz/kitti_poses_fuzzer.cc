// Fuzz target: a KITTI pose file (poses/NN.txt: one row-major 3x4 camera-to-world matrix a line).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/io/kitti_odometry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("00.txt", fuzz::Bytes(data, size));
  fuzz::Accepts([&] { io::ReadKittiPoses(path); });
  return 0;
}
