// Fuzz target: a COLMAP text model (cameras.txt, images.txt, points3D.txt: one input, split at
// fuzz::kFileSeparator), read and converted as the keypoint seeds use it (pinhole cameras, poses,
// the point cloud).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_input.h"
#include "urbanmvs/io/colmap_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  const std::vector<std::string> files = fuzz::SplitInput(data, size, 3);
  fuzz::WriteInputFile("model/cameras.txt", files[0]);
  fuzz::WriteInputFile("model/images.txt", files[1]);
  fuzz::WriteInputFile("model/points3D.txt", files[2]);
  io::ColmapModel model;
  if (!fuzz::Accepts([&] { model = io::ReadColmapModelText(fuzz::InputPath("model")); })) return 0;
  for (const auto& camera : model.cameras) {
    fuzz::Accepts([&] { io::PinholeFromColmap(camera.second); });
  }
  for (const auto& image : model.images) io::ColmapTWorldCamera(image.second);
  io::ColmapPointCloud(model);
  return 0;
}
