// LiDAR sweeps: one ray per beam and azimuth step, cast against the same scene as the cameras.
#include <algorithm>
#include <cmath>
#include <vector>

#include "random.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/sim/render.h"

namespace urbanmvs::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

int NumAzimuths(const LidarModel& model) {
  return std::max(1, static_cast<int>(std::lround(360.0 / model.azimuth_step)));
}

}  // namespace

bool LidarModel::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION(num_beams >= 1 && num_beams <= 1024, num_beams, "must be in [1, 1024]");
  URBANMVS_CHECK_OPTION(min_elevation < max_elevation, min_elevation, "must be < max_elevation");
  URBANMVS_CHECK_OPTION(min_elevation >= -90 && max_elevation <= 90, max_elevation,
                        "elevations must be in [-90, 90]");
  URBANMVS_CHECK_OPTION(azimuth_step > 0 && azimuth_step <= 10, azimuth_step, "must be in (0, 10]");
  URBANMVS_CHECK_OPTION_GE(min_range, 0.0);
  URBANMVS_CHECK_OPTION(max_range > min_range && std::isfinite(max_range), max_range,
                        "must be finite and > min_range");
  URBANMVS_CHECK_OPTION(range_noise >= 0 && range_noise <= 1, range_noise, "must be in [0, 1]");
  return true;
}

double BeamElevation(const LidarModel& model, int beam) {
  if (model.num_beams == 1) return model.max_elevation;
  return model.max_elevation -
         beam * (model.max_elevation - model.min_elevation) / (model.num_beams - 1);
}

LidarScan SimulateLidarScan(const Scene& scene, const Pose& T_world_lidar, const LidarModel& model,
                            std::vector<Label>* labels) {
  std::string error;
  if (!model.Check(&error)) throw InputError("LidarModel", error);
  if (!IsValidPose(T_world_lidar)) {
    throw InputError("SimulateLidarScan", "T_world_lidar is not a valid pose");
  }
  const int num_azimuths = NumAzimuths(model);
  const Eigen::Matrix3d R = T_world_lidar.linear();
  const Eigen::Vector3d origin = T_world_lidar.translation();
  const double azimuth_step = 360.0 / num_azimuths * kDegToRad;

  std::vector<std::vector<Eigen::Vector4f>> points(model.num_beams);
  std::vector<std::vector<Label>> beam_labels(model.num_beams);
  ParallelFor(
      0, model.num_beams,
      [&](int beam) {
        const double elevation = BeamElevation(model, beam) * kDegToRad;
        const double ce = std::cos(elevation), se = std::sin(elevation);
        SurfaceHit hit;
        for (int a = 0; a < num_azimuths; ++a) {
          const double azimuth = a * azimuth_step;  // from x (forward) towards y (left)
          const Eigen::Vector3d dir_lidar(ce * std::cos(azimuth), ce * std::sin(azimuth), se);
          const Eigen::Vector3d dir = R * dir_lidar;
          if (!scene.Intersect(origin, dir, model.max_range, &hit) || hit.t < model.min_range) {
            continue;
          }
          double range = hit.t;
          if (model.range_noise > 0) {
            const uint64_t h = internal::Hash(model.noise_seed, static_cast<uint64_t>(beam), a);
            range += model.range_noise * internal::TruncatedGaussianFromHash(h, 3.0);
          }
          const Eigen::Vector3f albedo = scene.Albedo(hit, hit.t * azimuth_step);
          const float reflectance = std::clamp(
              0.299f * albedo.x() + 0.587f * albedo.y() + 0.114f * albedo.z(), 0.0f, 1.0f);
          const Eigen::Vector3d p = range * dir_lidar;
          points[beam].emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(p.z()), reflectance);
          beam_labels[beam].push_back(hit.label);
        }
      },
      model.num_threads);

  LidarScan scan;
  size_t total = 0;
  for (const auto& beam : points) total += beam.size();
  scan.points.reserve(total);
  if (labels != nullptr) {
    labels->clear();
    labels->reserve(total);
  }
  for (int beam = 0; beam < model.num_beams; ++beam) {
    scan.points.insert(scan.points.end(), points[beam].begin(), points[beam].end());
    if (labels != nullptr) {
      labels->insert(labels->end(), beam_labels[beam].begin(), beam_labels[beam].end());
    }
  }
  return scan;
}

}  // namespace urbanmvs::sim
