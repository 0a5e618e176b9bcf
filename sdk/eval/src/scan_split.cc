#include "urbanmvs/eval/scan_split.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "lidar_pixel.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::eval {

namespace {

// Uniform integer in [0, n), n > 0, by rejection (std::uniform_int_distribution is not specified
// bit for bit, so it would make the split depend on the standard library).
uint64_t UniformBelow(std::mt19937_64& rng, uint64_t n) {
  const uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % n;
  uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return x % n;
}

}  // namespace

ScanSplit SplitScan(const LidarScan& scan, const Pose& T_camera_lidar, const PinholeCamera& camera,
                    double seed_fraction, uint64_t seed) {
  if (!(seed_fraction >= 0 && seed_fraction <= 1)) {
    throw InputError("SplitScan",
                     StrCat("seed_fraction: must be in [0, 1] (is ", seed_fraction, ")"));
  }
  if (std::string error; !camera.Check(&error)) throw InputError("camera", error);
  if (!T_camera_lidar.matrix().allFinite()) {
    throw InputError("T_camera_lidar", "the LiDAR extrinsic has non-finite entries");
  }

  // Pixel index of every point (-1: none), and the hit pixels in row-major order, so that the
  // shuffle's input does not depend on the order of the points.
  const size_t num_image_pixels = static_cast<size_t>(camera.width) * camera.height;
  std::vector<int64_t> point_pixel(scan.points.size(), -1);
  std::vector<uint8_t> hit(num_image_pixels, 0);
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const internal::LidarPixel p =
        internal::ProjectLidarPoint(scan.points[i], T_camera_lidar, camera);
    if (!p.in_image) continue;
    point_pixel[i] = static_cast<int64_t>(p.y) * camera.width + p.x;
    hit[point_pixel[i]] = 1;
  }
  std::vector<int64_t> pixels;
  for (size_t i = 0; i < num_image_pixels; ++i) {
    if (hit[i]) pixels.push_back(static_cast<int64_t>(i));
  }

  ScanSplit split;
  split.num_pixels = pixels.size();
  split.num_seed_pixels = static_cast<size_t>(std::llround(seed_fraction * pixels.size()));
  // Partial Fisher-Yates: the first num_seed_pixels entries become a uniform random subset.
  std::mt19937_64 rng(seed);
  for (size_t i = 0; i < split.num_seed_pixels; ++i) {
    const size_t j = i + static_cast<size_t>(UniformBelow(rng, pixels.size() - i));
    std::swap(pixels[i], pixels[j]);
  }
  split.eval_mask = ImageU8(camera.width, camera.height, 1, 255);
  for (size_t i = 0; i < split.num_seed_pixels; ++i) split.eval_mask.data()[pixels[i]] = 0;

  for (size_t i = 0; i < scan.points.size(); ++i) {
    const bool is_seed = point_pixel[i] >= 0 && split.eval_mask.data()[point_pixel[i]] == 0;
    (is_seed ? split.seed_points : split.eval_points).points.push_back(scan.points[i]);
  }
  return split;
}

}  // namespace urbanmvs::eval
