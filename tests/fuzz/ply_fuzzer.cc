// Fuzz target: a PLY point cloud (ASCII or binary little-endian, any elements and properties).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/io/ply_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("cloud.ply", fuzz::Bytes(data, size));
  fuzz::Accepts([&] { io::ReadPly(path); });
  return 0;
}
