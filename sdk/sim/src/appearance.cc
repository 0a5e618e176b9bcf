// Scene appearance: procedural materials (asphalt, pavement, facades, poles, signs), the light and
// the sky.
#include <algorithm>
#include <cmath>

#include "random.h"
#include "texture.h"
#include "urbanmvs/sim/scene.h"

namespace urbanmvs::sim {
namespace {

using internal::DetailWeight;
using internal::Fbm;
using internal::Hash;
using internal::Interval;
using internal::PulseTrain;
using internal::Tint;
using internal::ToUnit;

constexpr double kAmbient = 0.55;
constexpr double kSun = 0.5;

// Per-object random numbers in [-1, 1], detail that changes in steps (one value per brick, tile,
// window): faded with the footprint like any other detail.
inline double StepValue(uint64_t seed, double i, double j) {
  return 2.0 * ToUnit(Hash(seed, static_cast<uint64_t>(static_cast<int64_t>(i)),
                           static_cast<uint64_t>(static_cast<int64_t>(j)))) -
         1.0;
}

Eigen::Vector3f Grey(double level) { return Eigen::Vector3f::Constant(static_cast<float>(level)); }

Eigen::Vector3f Mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double t) {
  return a + static_cast<float>(t) * (b - a);
}

Eigen::Vector3f Ground(const StreetLayout& layout, const Eigen::Vector2d& uv, double fp) {
  const double x = uv.x(), z = uv.y();
  const uint64_t seed = Hash(layout.texture_seed, 101);
  const bool asphalt = x >= layout.road_x_min && x <= layout.road_x_max;
  if (asphalt && z >= layout.plain_road_z_min && z < layout.plain_road_z_max) {
    return Grey(0.36);  // the textureless stretch: no grain, no markings
  }
  if (asphalt) {
    double level =
        0.34 + 0.16 * Fbm(uv, 2.0, 7, 0.7, fp, seed) + 0.05 * Fbm(uv, 12.0, 2, 0.5, fp, seed + 50);
    double paint = 0;
    for (double cx : layout.solid_lines_x) {
      paint = std::max(paint, Interval(x, cx - 0.075, cx + 0.075, fp));
    }
    for (double cx : layout.dashed_lines_x) {
      paint =
          std::max(paint, Interval(x, cx - 0.075, cx + 0.075, fp) * PulseTrain(z, 9.0, 3.0, fp));
    }
    level = level + paint * (0.8 - level);
    return Grey(level);
  }
  // Sidewalk: 0.5 m slabs with joints, each slab slightly different.
  constexpr double kTile = 0.5, kJoint = 0.02;
  const double joint_x = PulseTrain(x + 0.5 * kJoint, kTile, kJoint, fp);
  const double joint_z = PulseTrain(z + 0.5 * kJoint, kTile, kJoint, fp);
  const double joint = 1.0 - (1.0 - joint_x) * (1.0 - joint_z);
  const double slab = 0.06 * DetailWeight(kTile, fp) *
                      StepValue(seed + 7, std::floor(x / kTile), std::floor(z / kTile));
  const double level = 0.5 + slab + 0.08 * Fbm(uv, 1.0, 6, 0.6, fp, seed + 9);
  return Tint(1.0f, 0.97f, 0.92f) * static_cast<float>(level + joint * (0.3 - level));
}

// Texture of a wall material at wall coordinates (u along the wall from its start, h above the
// road).
double WallLevel(Material material, double u, double h, double fp, uint64_t seed) {
  const Eigen::Vector2d p(u, h);
  switch (material) {
    case Material::kBrick: {
      constexpr double kLength = 0.25, kHeight = 0.08, kMortar = 0.012;
      const double row = std::floor(h / kHeight);
      const double shifted = u + (static_cast<int64_t>(row) % 2 ? 0.5 * kLength : 0.0);
      const double mortar_h = PulseTrain(h + 0.5 * kMortar, kHeight, kMortar, fp);
      const double mortar_v = PulseTrain(shifted + 0.5 * kMortar, kLength, kMortar, fp);
      const double mortar = 1.0 - (1.0 - mortar_h) * (1.0 - mortar_v);
      const double brick =
          0.42 +
          0.07 * DetailWeight(kHeight, fp) * StepValue(seed, std::floor(shifted / kLength), row) +
          0.10 * Fbm(p, 1.5, 6, 0.6, fp, seed + 1);
      return brick + mortar * (0.62 - brick);
    }
    case Material::kPlaster:
      return 0.58 + 0.16 * Fbm(p, 1.5, 7, 0.7, fp, seed + 2) +
             0.05 * Fbm(p, 6.0, 2, 0.5, fp, seed + 3);
    case Material::kStone: {
      constexpr double kLength = 0.6, kHeight = 0.3, kJoint = 0.015;
      const double row = std::floor(h / kHeight);
      const double shifted = u + (static_cast<int64_t>(row) % 2 ? 0.3 : 0.0);
      const double joint =
          1.0 - (1.0 - PulseTrain(h + 0.5 * kJoint, kHeight, kJoint, fp)) *
                    (1.0 - PulseTrain(shifted + 0.5 * kJoint, kLength, kJoint, fp));
      const double block = 0.55 +
                           0.08 * DetailWeight(kHeight, fp) *
                               StepValue(seed + 4, std::floor(shifted / kLength), row) +
                           0.12 * Fbm(p, 1.0, 6, 0.65, fp, seed + 5);
      return block + joint * (0.35 - block);
    }
    case Material::kConcrete: {
      constexpr double kPanel = 3.0, kJoint = 0.02;
      const double joint = 1.0 - (1.0 - PulseTrain(h + 0.5 * kJoint, kPanel, kJoint, fp)) *
                                     (1.0 - PulseTrain(u + 0.5 * kJoint, kPanel, kJoint, fp));
      const double panel = 0.5 +
                           0.04 * DetailWeight(kPanel, fp) *
                               StepValue(seed + 6, std::floor(u / kPanel), std::floor(h / kPanel)) +
                           0.14 * Fbm(p, 2.0, 7, 0.7, fp, seed + 7);
      return panel + joint * (0.3 - panel);
    }
    case Material::kWhite:
      return 0.9;
  }
  return 0.5;
}

Eigen::Vector3f BuildingAlbedo(const StreetLayout& layout, const Building& b, const SurfaceHit& hit,
                               double fp) {
  const uint64_t seed = Hash(layout.texture_seed, 202, b.texture_id);
  const double h = layout.road_y - hit.point.y();
  // u runs along the face from its start.
  const double u = hit.normal.x() != 0 ? hit.point.z() - b.min.z() : hit.point.x() - b.min.x();
  if (hit.face != 0) {
    return Tint(0.97f, 0.98f, 1.0f) *
           static_cast<float>(WallLevel(Material::kConcrete, u, h, fp, seed));
  }
  const Eigen::Vector3f wall =
      b.tint * static_cast<float>(WallLevel(b.front_material, u, h, fp, seed));
  if (b.front_material == Material::kWhite) return wall;

  // Windows: a grid of glass panes in light frames, one row per floor, below the roof line.
  const double floor_height = 3.0 + 0.6 * ToUnit(Hash(seed, 1));
  const double period = 2.2 + 1.2 * ToUnit(Hash(seed, 2));
  const double width = 1.0 + 0.4 * ToUnit(Hash(seed, 3));
  const double height = 1.3 + 0.5 * ToUnit(Hash(seed, 4));
  const double sill = 0.8 + 0.2 * ToUnit(Hash(seed, 5));
  const double phase = period * ToUnit(Hash(seed, 6));
  const double building_height = b.max.y() - b.min.y();
  const int num_floors = std::max(0, static_cast<int>((building_height - 0.8) / floor_height));
  constexpr double kFrame = 0.08;
  const double in_floors = Interval(h, 0.0, num_floors * floor_height, fp);
  const double face_length = hit.normal.x() != 0 ? b.max.z() - b.min.z() : b.max.x() - b.min.x();
  const double in_face = Interval(u, 0.4, face_length - 0.4, fp);
  const double across =
      in_floors * in_face * PulseTrain(u - phase + kFrame, period, width + 2 * kFrame, fp);
  if (across <= 0) return wall;  // between the columns of windows (most of a facade)
  const double outer =
      across * PulseTrain(h - sill + kFrame, floor_height, height + 2 * kFrame, fp);
  if (outer <= 0) return wall;
  const double glass = in_floors * in_face * PulseTrain(u - phase, period, width, fp) *
                       PulseTrain(h - sill, floor_height, height, fp);
  const double pane = 0.16 +
                      0.05 * DetailWeight(period, fp) *
                          StepValue(seed + 8, std::floor((u - phase) / period),
                                    std::floor((h - sill) / floor_height)) +
                      0.06 * Fbm(Eigen::Vector2d(u, h), 0.8, 3, 0.5, fp, seed + 9);
  const Eigen::Vector3f frame = Grey(0.78);
  return wall * static_cast<float>(1.0 - outer) + frame * static_cast<float>(outer - glass) +
         Tint(0.85f, 0.95f, 1.1f) * static_cast<float>(pane * glass);
}

Eigen::Vector3f PoleAlbedo(const StreetLayout& layout, int index, const SurfaceHit& hit,
                           double fp) {
  const uint64_t seed = Hash(layout.texture_seed, 303, index);
  // Galvanized steel with vertical streaks and a reflective band every metre.
  const Eigen::Vector2d streak(hit.uv.x() * 4.0, hit.uv.y() * 0.5);
  double level = 0.48 + 0.10 * Fbm(streak, 0.4, 4, 0.6, fp, seed);
  const double band = PulseTrain(hit.uv.y(), 1.0, 0.12, fp);
  level = level + band * (0.2 - level);
  return Tint(0.95f, 1.0f, 1.05f) * static_cast<float>(level);
}

Eigen::Vector3f SignAlbedo(const StreetLayout& layout, const Sign& s, const SurfaceHit& hit,
                           double fp) {
  const uint64_t seed = Hash(layout.texture_seed, 404, s.texture_id);
  if (hit.face != 0) return Grey(0.42 + 0.04 * Fbm(hit.uv, 0.3, 3, 0.5, fp, seed));
  // A round traffic sign on a grey plate: red ring, white disc, two dark "digits".
  const double radius = std::min(s.half_width, s.half_height);
  const double r = hit.uv.norm();
  const double disc = Interval(r, -1.0, 0.95 * radius, fp);
  const double inner = Interval(r, -1.0, 0.72 * radius, fp);
  const double x = hit.uv.x(), y = hit.uv.y();
  const double digit_h = Interval(y, -0.4 * radius, 0.4 * radius, fp);
  const double stroke = 0.09 * radius;
  const double bars = std::max(Interval(x, -0.42 * radius, -0.42 * radius + stroke, fp),
                               Interval(x, -0.05 * radius, 0.05 * radius + stroke, fp));
  const double top = Interval(y, -0.4 * radius, -0.4 * radius + stroke, fp) *
                     Interval(x, -0.05 * radius, 0.4 * radius, fp);
  const double bottom = Interval(y, 0.4 * radius - stroke, 0.4 * radius, fp) *
                        Interval(x, -0.05 * radius, 0.4 * radius, fp);
  const double right = Interval(x, 0.4 * radius - stroke, 0.4 * radius, fp) * digit_h;
  const double ink = std::min(1.0, std::max({bars * digit_h, top, bottom, right})) * inner;
  const Eigen::Vector3f plate = Grey(0.5 + 0.03 * Fbm(hit.uv, 0.2, 3, 0.5, fp, seed));
  const Eigen::Vector3f red(0.8f, 0.1f, 0.08f), white = Grey(0.92), black = Grey(0.08);
  const Eigen::Vector3f face = Mix(Mix(red, white, inner), black, ink);
  return Mix(plate, face, disc);
}

}  // namespace

Eigen::Vector3f Scene::Albedo(const SurfaceHit& hit, double footprint) const {
  switch (hit.kind) {
    case SurfaceHit::Kind::kGround:
      return Ground(layout_, hit.uv, footprint);
    case SurfaceHit::Kind::kBuilding:
      return BuildingAlbedo(layout_, layout_.buildings[hit.index], hit, footprint);
    case SurfaceHit::Kind::kPole:
      return PoleAlbedo(layout_, hit.index, hit, footprint);
    case SurfaceHit::Kind::kSign:
      return SignAlbedo(layout_, layout_.signs[hit.index], hit, footprint);
    case SurfaceHit::Kind::kNone:
      break;
  }
  return Eigen::Vector3f::Zero();
}

Eigen::Vector3f Scene::Radiance(const SurfaceHit& hit, double footprint) const {
  const double sun = std::max(0.0, hit.normal.dot(layout_.sun_direction));
  const Eigen::Vector3f rgb = Albedo(hit, footprint) * static_cast<float>(kAmbient + kSun * sun);
  return rgb.cwiseMin(1.0f).cwiseMax(0.0f);
}

Eigen::Vector3f Scene::SkyRadiance(const Eigen::Vector3d& direction) const {
  // Brightest at the horizon, a deeper blue upwards.
  const double up = std::clamp(-direction.y() / direction.norm(), 0.0, 1.0);
  const float level = static_cast<float>(0.9 - 0.25 * up);
  return (Tint(0.82f, 0.9f, 1.0f) * level).cwiseMin(1.0f);
}

}  // namespace urbanmvs::sim
