// SLAM-like sparse keypoints: detected where the image has texture, tracked where visible, with
// noise.
#include <algorithm>
#include <cmath>
#include <limits>

#include "random.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

constexpr int kBorder = 3;  // pixels: no detections this close to the image border

// Sobel gradient magnitude of the grey image, normalized to grey levels per pixel.
ImageF GradientMagnitude(const ImageU8& image) {
  const ImageU8 grey = ToGrey(image);
  const int w = grey.width(), h = grey.height();
  ImageF g(w, h, 1, 0.0f);
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      auto I = [&](int dx, int dy) { return static_cast<float>(grey(x + dx, y + dy)); };
      const float gx = (I(1, -1) + 2 * I(1, 0) + I(1, 1) - I(-1, -1) - 2 * I(-1, 0) - I(-1, 1)) / 8;
      const float gy = (I(-1, 1) + 2 * I(0, 1) + I(1, 1) - I(-1, -1) - 2 * I(0, -1) - I(1, -1)) / 8;
      g(x, y) = std::sqrt(gx * gx + gy * gy);
    }
  }
  return g;
}

// Pixels whose gradient is >= threshold and a strict local maximum of its 3x3 neighbourhood (ties
// broken by the pixel index), with a valid depth.
std::vector<int> Candidates(const ImageF& gradient, const ImageF& depth, double threshold) {
  std::vector<int> out;
  const int w = gradient.width(), h = gradient.height();
  for (int y = kBorder; y < h - kBorder; ++y) {
    for (int x = kBorder; x < w - kBorder; ++x) {
      const float g = gradient(x, y);
      if (g < threshold || depth(x, y) <= 0) continue;
      bool is_max = true;
      for (int dy = -1; dy <= 1 && is_max; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const float n = gradient(x + dx, y + dy);
          if (n > g || (n == g && (dy < 0 || (dy == 0 && dx < 0)))) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max) out.push_back(y * w + x);
    }
  }
  return out;
}

}  // namespace

std::vector<SimKeypoint> DetectKeypoints(const SyntheticStreetOptions& options, const Scene& scene,
                                         const Sequence& sequence,
                                         const std::vector<ImageF>& depth) {
  const int num_frames = sequence.size();
  if (options.keypoints_per_frame <= 0 || num_frames == 0) return {};
  if (static_cast<int>(depth.size()) != num_frames) {
    throw InputError("DetectKeypoints",
                     StrCat(depth.size(), " depth maps for ", num_frames, " frames"));
  }
  for (int k = 0; k < num_frames; ++k) {
    const Frame& frame = sequence.frames[k];
    if (frame.image.empty() || !frame.image.SameShape(frame.camera.width, frame.camera.height) ||
        !depth[k].SameShape(frame.image)) {
      throw InputError("DetectKeypoints",
                       StrCat("frame ", k, ": image, camera and depth map differ in size"));
    }
  }
  std::vector<std::vector<SimKeypoint>> per_frame(num_frames);
  ParallelFor(0, num_frames, [&](int k) {
    const Frame& frame = sequence.frames[k];
    const PinholeCamera& camera = frame.camera;
    const ImageF gradient = GradientMagnitude(frame.image);
    std::vector<int> candidates = Candidates(gradient, depth[k], options.keypoint_min_gradient);
    // A deterministic shuffle spreads the chosen points over all textured regions.
    const uint64_t frame_seed = internal::Hash(options.seed, 0x6b70, k);
    std::vector<std::pair<uint64_t, int>> order;
    order.reserve(candidates.size());
    for (int c : candidates) order.emplace_back(internal::Hash(frame_seed, c), c);
    std::sort(order.begin(), order.end());
    const int count = std::min<int>(options.keypoints_per_frame, static_cast<int>(order.size()));

    const Pose& T_wc = frame.T_world_camera;
    const int first = std::max(0, k - options.keypoint_track_frames);
    const int last = std::min(num_frames - 1, k + options.keypoint_track_frames);
    for (int i = 0; i < count; ++i) {
      const int index = order[i].second;
      const int x = index % camera.width, y = index / camera.width;
      // The exact surface point of the pixel centre (the float depth map is only the detector's
      // mask).
      const Eigen::Vector3d ray_camera = camera.Unproject(x, y, 1.0).normalized();
      const Eigen::Vector3d ray = T_wc.linear() * ray_camera;
      SurfaceHit hit;
      if (!scene.Intersect(T_wc.translation(), ray, std::numeric_limits<double>::infinity(),
                           &hit)) {
        continue;
      }
      const double true_depth = (T_wc.inverse() * hit.point).z();
      // The rendered surface is not the static street's (the moving car): no static point.
      if (std::abs(true_depth - depth[k](x, y)) > 1e-3 * true_depth + 1e-3) continue;
      const uint64_t h = internal::Hash(frame_seed, 0x9e37, index);

      SimKeypoint kp;
      kp.anchor_frame = k;
      kp.true_position = hit.point;
      kp.outlier = internal::ToUnit(internal::Hash(h, 1)) < options.keypoint_outlier_fraction;
      double factor;
      if (kp.outlier) {
        // Off by a factor in [1.25, 3] or its inverse (log-uniform): an outright wrong
        // triangulation.
        const double magnitude = std::log(1.25) + (std::log(3.0) - std::log(1.25)) *
                                                      internal::ToUnit(internal::Hash(h, 2));
        factor = std::exp(internal::ToUnit(internal::Hash(h, 3)) < 0.5 ? -magnitude : magnitude);
      } else {
        factor = std::max(0.05, 1.0 + options.keypoint_depth_noise *
                                          internal::GaussianFromHash(internal::Hash(h, 4)));
      }
      const Eigen::Vector2d anchor_pixel(
          x + options.keypoint_pixel_noise * internal::GaussianFromHash(internal::Hash(h, 5)),
          y + options.keypoint_pixel_noise * internal::GaussianFromHash(internal::Hash(h, 6)));
      kp.position =
          T_wc * camera.Unproject(anchor_pixel.x(), anchor_pixel.y(), true_depth * factor);

      for (int j = first; j <= last; ++j) {
        if (j == k) {
          kp.observations.push_back({k, anchor_pixel});
          continue;
        }
        const Frame& other = sequence.frames[j];
        const Eigen::Vector3d p = other.T_world_camera.inverse() * hit.point;
        if (p.z() < 0.1) continue;
        const Eigen::Vector2d uv = other.camera.Project(p);
        if (uv.x() < kBorder || uv.y() < kBorder || uv.x() > other.camera.width - 1 - kBorder ||
            uv.y() > other.camera.height - 1 - kBorder) {
          continue;
        }
        // Visible if nothing is hit between the camera and the point.
        const Eigen::Vector3d origin = other.T_world_camera.translation();
        const Eigen::Vector3d to_point = hit.point - origin;
        const double distance = to_point.norm();
        SurfaceHit blocker;
        if (scene.Intersect(origin, to_point / distance, distance * (1.0 - 1e-6) - 1e-4,
                            &blocker)) {
          continue;
        }
        const uint64_t hj = internal::Hash(h, 100 + j);
        const Eigen::Vector2d noise(internal::GaussianFromHash(internal::Hash(hj, 1)),
                                    internal::GaussianFromHash(internal::Hash(hj, 2)));
        kp.observations.push_back({j, uv + options.keypoint_pixel_noise * noise});
      }
      if (static_cast<int>(kp.observations.size()) >= options.keypoint_min_observations) {
        per_frame[k].push_back(std::move(kp));
      }
    }
  });
  std::vector<SimKeypoint> keypoints;
  for (auto& v : per_frame) {
    for (auto& kp : v) keypoints.push_back(std::move(kp));
  }
  return keypoints;
}

}  // namespace urbanmvs::sim
