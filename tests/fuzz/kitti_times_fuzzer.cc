// Fuzz target: the timestamp files of both KITTI layouts from the same bytes: odometry's times.txt
// (seconds, one a line) and raw's image_02/timestamps.txt ("2011-09-26 13:02:25.964389445"), the
// latter through the raw reader on a two-frame drive whose other files are fixed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/io/kitti_raw.h"

namespace {

using urbanmvs::fuzz::InputPath;
using urbanmvs::fuzz::WriteInputFile;

// A rectified rig of four 2x2 cameras with identity extrinsics, and two frames with a PNG and an
// OXTS record each; returns the drive folder.
std::string WriteFixedDrive() {
  std::string cam_to_cam = "R_rect_00: 1 0 0 0 1 0 0 0 1\n";
  for (int k = 0; k < 4; ++k) {
    const std::string n = std::to_string(k);
    cam_to_cam += "P_rect_0" + n + ": 2 0 1 " + std::to_string(-0.5 * k) + " 0 2 1 0 0 0 1 0\n";
    cam_to_cam += "S_rect_0" + n + ": 2 2\n";
  }
  const std::string rigid = "R: 1 0 0 0 1 0 0 0 1\nT: 0 0 0\n";
  WriteInputFile("day/calib_cam_to_cam.txt", cam_to_cam);
  WriteInputFile("day/calib_velo_to_cam.txt", rigid);
  WriteInputFile("day/calib_imu_to_velo.txt", rigid);
  const urbanmvs::ImageU8 image(2, 2, 3);
  for (const std::string frame : {"0000000000", "0000000001"}) {
    WriteInputFile(
        "day/drive_sync/oxts/data/" + frame + ".txt",
        "49.01 8.43 116.4 0.03 0.01 1.57 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n");
    urbanmvs::io::WritePng(InputPath("day/drive_sync/image_02/data/" + frame + ".png"), image);
  }
  return InputPath("day/drive_sync");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  static const std::string drive = WriteFixedDrive();
  const std::string bytes = fuzz::Bytes(data, size);
  fuzz::Accepts([&] { io::ReadTimes(WriteInputFile("times.txt", bytes)); });
  WriteInputFile("day/drive_sync/image_02/timestamps.txt", bytes);
  io::KittiRawOptions options;
  options.load_images = false;
  fuzz::Accepts([&] { io::ReadKittiRaw(drive, options); });
  return 0;
}
