// Camera rendering: a ray per (super)sample, box-filtered over the pixel; ground truth from the
// centre ray.
#include "urbanmvs/sim/render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "random.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/core/parallel.h"

namespace urbanmvs::sim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline float Luma(const Eigen::Vector3f& rgb) {
  return 0.299f * rgb.x() + 0.587f * rgb.y() + 0.114f * rgb.z();
}

// Metres of surface covered by a footprint of `angular_size` radians: the distance times the angle,
// stretched by the incidence angle (geometric mean of the two axes of the footprint ellipse; the
// cap keeps grazing views from blurring away all texture).
inline double Footprint(const SurfaceHit& hit, const Eigen::Vector3d& direction,
                        double angular_size) {
  const double cos_incidence = std::max(0.05, std::abs(hit.normal.dot(direction)));
  return hit.t * angular_size / std::sqrt(cos_incidence);
}

}  // namespace

bool RenderOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(supersampling, 1);
  URBANMVS_CHECK_OPTION_LE(supersampling, 8);
  URBANMVS_CHECK_OPTION(noise_sigma >= 0 && noise_sigma <= 100, noise_sigma, "must be in [0, 100]");
  URBANMVS_CHECK_OPTION(texture_filter_width >= 0.25 && texture_filter_width <= 8,
                        texture_filter_width, "must be in [0.25, 8]");
  return true;
}

RenderedView RenderView(const Scene& scene, const PinholeCamera& camera, const Pose& T_world_camera,
                        const RenderOptions& options) {
  std::string error;
  if (!camera.Check(&error)) throw InputError("RenderView camera", error);
  if (!options.Check(&error)) throw InputError("RenderOptions", error);
  if (!IsValidPose(T_world_camera)) {
    throw InputError("RenderView", "T_world_camera is not a valid pose");
  }

  const int width = camera.width, height = camera.height, ss = options.supersampling;
  const int channels = options.color ? 3 : 1;
  RenderedView view;
  view.image = ImageU8(width, height, channels);
  view.depth = ImageF(width, height, 1, 0.0f);
  view.normal = ImageF(width, height, 3, 0.0f);
  view.labels = ImageU8(width, height, 1, static_cast<uint8_t>(Label::kSky));

  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d C = T_world_camera.translation();
  const Eigen::Vector3d optical_axis = R.col(2);
  const double focal = std::sqrt(camera.fx * camera.fy);
  const bool centre_is_sample = ss % 2 == 1;
  // Sub-sample offsets inside the pixel; with odd ss the middle one is exactly 0 (the centre ray).
  std::vector<double> offsets(ss);
  for (int i = 0; i < ss; ++i) offsets[i] = 2 * i + 1 == ss ? 0.0 : (i + 0.5) / ss - 0.5;

  auto ray_of = [&](double u, double v, double* length) {
    const Eigen::Vector3d dc((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
    *length = dc.norm();
    return Eigen::Vector3d(R * (dc / *length));
  };
  auto record_centre = [&](int x, int y, bool found, const SurfaceHit& hit) {
    if (!found) return;
    view.depth(x, y) = static_cast<float>((hit.point - C).dot(optical_axis));
    const Eigen::Vector3d n = R.transpose() * hit.normal;
    view.normal(x, y, 0) = static_cast<float>(n.x());
    view.normal(x, y, 1) = static_cast<float>(n.y());
    view.normal(x, y, 2) = static_cast<float>(n.z());
    view.labels(x, y) = static_cast<uint8_t>(hit.label);
  };

  ParallelFor(
      0, height,
      [&](int y) {
        SurfaceHit hit;
        for (int x = 0; x < width; ++x) {
          Eigen::Vector3f sum = Eigen::Vector3f::Zero();
          for (int j = 0; j < ss; ++j) {
            for (int i = 0; i < ss; ++i) {
              double length;
              const Eigen::Vector3d d = ray_of(x + offsets[i], y + offsets[j], &length);
              const bool found = scene.Intersect(C, d, kInfinity, &hit);
              if (found) {
                const double angular_size = options.texture_filter_width / (focal * length);
                sum += scene.Radiance(hit, Footprint(hit, d, angular_size));
              } else {
                sum += scene.SkyRadiance(d);
              }
              if (centre_is_sample && offsets[i] == 0.0 && offsets[j] == 0.0) {
                record_centre(x, y, found, hit);
              }
            }
          }
          if (!centre_is_sample) {
            double length;
            const Eigen::Vector3d d = ray_of(x, y, &length);
            record_centre(x, y, scene.Intersect(C, d, kInfinity, &hit), hit);
          }
          const Eigen::Vector3f mean = sum / static_cast<float>(ss * ss);
          const uint64_t pixel_seed =
              internal::Hash(options.noise_seed, static_cast<uint64_t>(y) * width + x);
          for (int c = 0; c < channels; ++c) {
            double value = 255.0 * (channels == 1 ? Luma(mean) : mean[c]);
            if (options.noise_sigma > 0) {
              value +=
                  options.noise_sigma * internal::GaussianFromHash(internal::Hash(pixel_seed, c));
            }
            view.image(x, y, c) = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
          }
        }
      },
      options.num_threads);
  return view;
}

}  // namespace urbanmvs::sim
