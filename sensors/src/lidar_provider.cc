#include "urbanmvs/sensors/lidar_provider.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "provider_factories.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/sensors/densify.h"

namespace urbanmvs::sensors {

const char* ToString(LidarSeedMode mode) {
  switch (mode) {
    case LidarSeedMode::kTriangles:
      return "triangles";
    case LidarSeedMode::kDensify:
      return "densify";
  }
  return "unknown";
}

bool FromString(const std::string& text, LidarSeedMode* mode) {
  if (text == "triangles") {
    *mode = LidarSeedMode::kTriangles;
  } else if (text == "densify") {
    *mode = LidarSeedMode::kDensify;
  } else {
    return false;
  }
  return true;
}

bool LidarSeedOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(min_depth, 0.0);
  URBANMVS_CHECK_OPTION(std::isfinite(max_depth) && max_depth > min_depth, max_depth,
                        "must be finite and > min_depth");
  URBANMVS_CHECK_OPTION(
      occlusion_window == 0 || (occlusion_window >= 1 && occlusion_window % 2 == 1),
      occlusion_window, "must be 0 (auto) or odd and >= 1");
  URBANMVS_CHECK_OPTION(occlusion_ratio > 0 && occlusion_ratio <= 1, occlusion_ratio,
                        "must be in (0, 1]");
  URBANMVS_CHECK_OPTION(accumulate_frames >= 0 && accumulate_frames <= 50, accumulate_frames,
                        "must be in [0, 50]");
  if (!triangles.Check(error)) {
    if (error != nullptr) *error = "triangles." + *error;
    return false;
  }
  URBANMVS_CHECK_OPTION(window >= 1 && window % 2 == 1, window, "must be odd and >= 1");
  if (!fill.Check(error)) {
    if (error != nullptr) *error = "fill." + *error;
    return false;
  }
  if (!quality.Check(error)) {
    if (error != nullptr) *error = "quality." + *error;
    return false;
  }
  return true;
}

SparseDepth LidarSamples(const LidarScan& scan, const Pose& T_camera_lidar,
                         const PinholeCamera& camera, const LidarSeedOptions& options) {
  const int w = camera.width, h = camera.height;
  // Nearest point per pixel (the pixel of its nearest pixel centre), keeping its exact projection.
  ImageF depth(w, h, 1, 0.f);
  std::vector<int> owner(static_cast<size_t>(w) * h, -1);
  std::vector<Eigen::Vector2f> uv(scan.points.size());
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector3d X_lidar = scan.points[i].head<3>().cast<double>();
    if (!X_lidar.allFinite()) continue;
    const Eigen::Vector3d X = T_camera_lidar * X_lidar;
    if (!(X.z() > options.min_depth && X.z() <= options.max_depth)) continue;
    const Eigen::Vector2d p = camera.Project(X);
    const int x = static_cast<int>(std::floor(p.x() + 0.5)),
              y = static_cast<int>(std::floor(p.y() + 0.5));
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const float z = static_cast<float>(X.z());
    float& d = depth(x, y);
    if (d == 0 || z < d) {
      d = z;
      owner[static_cast<size_t>(y) * w + x] = static_cast<int>(i);
      uv[i] = p.cast<float>();
    }
  }
  const int window = options.occlusion_window > 0 ? options.occlusion_window
                                                  : eval::ScaledOcclusionWindow(camera.fx);
  const ImageF visible =
      window > 1 ? eval::OcclusionFilter(depth, window, options.occlusion_ratio) : depth;
  SparseDepth samples;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!(visible(x, y) > 0)) continue;
      const int i = owner[static_cast<size_t>(y) * w + x];
      DepthSample s;
      s.u = uv[i].x();
      s.v = uv[i].y();
      s.depth = visible(x, y);
      samples.push_back(s);
    }
  }
  return samples;
}

LidarScan AccumulatedScan(const Sequence& sequence, int frame, int k,
                          const LidarSeedOptions& options) {
  const LidarScan& own = sequence.scans.at(frame);
  if (k <= 0) return own;
  // A neighbour's point is in frame i's free space where an own point within this many pixels lies
  // farther than (1 + kFreeSpaceMargin) times its depth along (nearly) the same ray.
  constexpr double kFreeSpaceMargin = 0.1;
  constexpr int kFreeSpaceRadius = 1;
  const PinholeCamera& camera = sequence.frames[frame].camera;
  const Pose& T_cl = sequence.T_camera_lidar;
  const int w = camera.width, h = camera.height;
  ImageF own_depth(w, h, 1, 0.f);  // the farthest own point per pixel: what the laser saw through
  for (const Eigen::Vector4f& p : own.points) {
    const Eigen::Vector3d X = T_cl * p.head<3>().cast<double>();
    if (!X.allFinite() || !(X.z() > options.min_depth)) continue;
    const Eigen::Vector2d uv = camera.Project(X);
    const int x = static_cast<int>(std::floor(uv.x() + 0.5)),
              y = static_cast<int>(std::floor(uv.y() + 0.5));
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    own_depth(x, y) = std::max(own_depth(x, y), static_cast<float>(X.z()));
  }
  LidarScan out = own;
  const Pose T_world_lidar = sequence.frames[frame].T_world_camera * T_cl;
  const int first = std::max(0, frame - k), last = std::min(sequence.size() - 1, frame + k);
  for (int j = first; j <= last; ++j) {
    if (j == frame) continue;
    const Pose T_i_j = T_world_lidar.inverse() * sequence.frames[j].T_world_camera * T_cl;
    for (const Eigen::Vector4f& p : sequence.scans[j].points) {
      const Eigen::Vector3d X_lidar = T_i_j * p.head<3>().cast<double>();
      const Eigen::Vector3d X = T_cl * X_lidar;
      if (!X.allFinite() || !(X.z() > options.min_depth)) continue;
      const Eigen::Vector2d uv = camera.Project(X);
      const int x = static_cast<int>(std::floor(uv.x() + 0.5)),
                y = static_cast<int>(std::floor(uv.y() + 0.5));
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      bool free_space = false;
      for (int dy = -kFreeSpaceRadius; dy <= kFreeSpaceRadius && !free_space; ++dy) {
        for (int dx = -kFreeSpaceRadius; dx <= kFreeSpaceRadius; ++dx) {
          if (!own_depth.InBounds(x + dx, y + dy)) continue;
          if (own_depth(x + dx, y + dy) > (1 + kFreeSpaceMargin) * X.z()) {
            free_space = true;
            break;
          }
        }
      }
      if (!free_space) out.points.emplace_back(X_lidar.x(), X_lidar.y(), X_lidar.z(), p.w());
    }
  }
  return out;
}

namespace {

class LidarSeedProvider : public SeedProvider {
 public:
  explicit LidarSeedProvider(const LidarSeedOptions& options)
      : SeedProvider(options.quality), options_(options) {}

  std::string name() const override { return "lidar"; }
  bool NeedsScans() const override { return true; }

  void Prepare(const Sequence& sequence) override {
    if (!sequence.HasScans() || sequence.scans.size() != sequence.frames.size()) {
      throw InputError(
          sequence.source,
          StrCat("the lidar seed provider needs one LiDAR scan per frame (", sequence.scans.size(),
                 " scans, ", sequence.size(), " frames): read the dataset with load_scans"));
    }
    if (!sequence.has_lidar_extrinsic) {
      throw InputError(sequence.source,
                       "the lidar seed provider needs the LiDAR extrinsic (T_camera_lidar)");
    }
  }

  SparseDepth Samples(const Sequence& sequence, int frame) const override {
    if (static_cast<size_t>(frame) >= sequence.scans.size()) {
      throw InputError(sequence.source,
                       StrCat("no LiDAR scan for frame ", sequence.frames[frame].name));
    }
    if (options_.accumulate_frames > 0) {
      return LidarSamples(AccumulatedScan(sequence, frame, options_.accumulate_frames, options_),
                          sequence.T_camera_lidar, sequence.frames[frame].camera, options_);
    }
    return LidarSamples(sequence.scans[frame], sequence.T_camera_lidar,
                        sequence.frames[frame].camera, options_);
  }

  SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const override {
    if (options_.mode == LidarSeedMode::kDensify)
      return DensifySamples(samples, frame.camera, options_.window);
    return TriangulateSamples(samples, frame.camera, options_.triangles);
  }

  // A LiDAR scan interpolated is accurate to a few percent (docs/BENCHMARKS.md).
  bool FallBackToSeeds() const override { return true; }
  ImageF FallbackDepth(const SeedResult& result, const Frame& frame) const override {
    return EdgeAwareFill(result.map, result.samples, frame.image, frame.camera,
                         SeedOnlyDepth(result.samples, frame), options_.fill);
  }

 private:
  LidarSeedOptions options_;
};

}  // namespace

std::unique_ptr<SeedProvider> MakeLidarSeedProvider(const LidarSeedOptions& options) {
  if (std::string error; !options.Check(&error))
    throw std::invalid_argument("LidarSeedOptions: " + error);
  return std::make_unique<LidarSeedProvider>(options);
}

std::unique_ptr<SeedProvider> CreateLidarSeedProvider(const io::Config& config,
                                                      const std::string& section) {
  LidarSeedOptions options;
  config.Read(section, &options);
  return MakeLidarSeedProvider(options);
}

}  // namespace urbanmvs::sensors
