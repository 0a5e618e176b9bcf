// Fuzz target: the three calibration files of a KITTI raw recording day (calib_cam_to_cam.txt,
// calib_velo_to_cam.txt, calib_imu_to_velo.txt: one input, split at fuzz::kFileSeparator), through
// the io layer's reader and the calibration layer's rig converter.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_input.h"
#include "urbanmvs/calib/kitti_rig.h"
#include "urbanmvs/io/kitti_raw.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::vector<std::string> files = fuzz::SplitInput(data, size, 3);
  fuzz::WriteInputFile("calib_cam_to_cam.txt", files[0]);
  fuzz::WriteInputFile("calib_velo_to_cam.txt", files[1]);
  fuzz::WriteInputFile("calib_imu_to_velo.txt", files[2]);
  fuzz::Accepts([&] {
    const io::KittiRawCalib calib = io::ReadKittiRawCalib(fuzz::WorkDir());
    for (int k = 0; k < 4; ++k) {
      calib.Camera(k);
      calib.T_camk_imu(k);
    }
  });
  fuzz::Accepts([&] {
    const calib::Rig rig = calib::ReadKittiRawRig(fuzz::WorkDir());
    for (const calib::RigSensor& sensor : rig.sensors) rig.RigFromSensor(sensor.name);
  });
  return 0;
}
