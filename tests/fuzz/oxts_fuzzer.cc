// Fuzz target: one KITTI raw OXTS record (oxts/data/NNNNNNNNNN.txt: 30 GPS/IMU values), read and
// turned into the devkit's Mercator pose as the raw reader does.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/io/kitti_raw.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("0000000000.txt", fuzz::Bytes(data, size));
  fuzz::Accepts([&] {
    const io::OxtsRecord record = io::ReadOxtsRecord(path);
    io::OxtsToWorldPose(record, std::cos(record.lat * M_PI / 180.0));
  });
  return 0;
}
