// Fuzz target: KITTI odometry calib.txt (P0..P3, Tr), through both of its readers: the io layer's
// (datasets) and the calibration layer's (the sensor rig, numbers kept as written).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "urbanmvs/calib/kitti_rig.h"
#include "urbanmvs/io/kitti_odometry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::string path = fuzz::WriteInputFile("calib.txt", fuzz::Bytes(data, size));
  fuzz::Accepts([&] {
    const io::KittiOdometryCalib calib = io::ReadKittiOdometryCalib(path);
    for (int k = 0; k < 4; ++k) {
      calib.Camera(k, 1226, 370);
      calib.Offset(k);
    }
  });
  fuzz::Accepts([&] {
    const calib::Rig rig = calib::ReadKittiOdometryRig(path, 1226, 370);
    for (const calib::RigSensor& sensor : rig.sensors) rig.RigFromSensor(sensor.name);
  });
  return 0;
}
