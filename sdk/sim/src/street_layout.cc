// The random street: buildings, poles and signs along both sides of a straight road, drawn from
// options.seed.
#include <algorithm>
#include <cmath>

#include "random.h"
#include "texture.h"
#include "urbanmvs/sim/scene.h"
#include "urbanmvs/sim/street_options.h"

namespace urbanmvs::sim {
namespace {

// Where the street starts behind the first camera: far enough that the LiDAR's rear half sees
// buildings.
constexpr double kStreetStartBehind = 60.0;
constexpr double kEndWallThickness = 10.0;
constexpr double kPoleFromRoadEdge = 0.6;

Eigen::Vector3f FrontTint(Material material, internal::Rng& rng) {
  static const float kBrick[][3] = {
      {0.75f, 0.45f, 0.35f}, {0.7f, 0.5f, 0.4f}, {0.62f, 0.42f, 0.38f}};
  static const float kPlaster[][3] = {
      {0.95f, 0.9f, 0.8f}, {0.85f, 0.9f, 0.95f}, {0.95f, 0.85f, 0.75f}};
  const int i = rng.Index(3);
  switch (material) {
    case Material::kBrick:
      return internal::Tint(kBrick[i][0], kBrick[i][1], kBrick[i][2]);
    case Material::kPlaster:
      return internal::Tint(kPlaster[i][0], kPlaster[i][1], kPlaster[i][2]);
    case Material::kStone:
      return internal::Tint(0.9f, 0.88f, 0.82f);
    default:
      return Eigen::Vector3f::Ones();
  }
}

Material RandomFrontMaterial(internal::Rng& rng) {
  static const Material kChoices[] = {Material::kBrick, Material::kPlaster, Material::kStone};
  return kChoices[rng.Index(3)];
}

}  // namespace

StreetLayout MakeStreetLayout(const SyntheticStreetOptions& options) {
  internal::Rng rng(options.seed);
  StreetLayout layout;
  layout.texture_seed = internal::Hash(options.seed, 0x7e57);
  layout.road_y = options.camera_height;
  layout.road_x_min = options.road_offset - 0.5 * options.road_width;
  layout.road_x_max = options.road_offset + 0.5 * options.road_width;
  layout.plain_road_z_min = options.textureless_road_start;
  layout.plain_road_z_max = options.textureless_road_start + options.textureless_road_length;
  layout.solid_lines_x = {layout.road_x_min + 0.25, layout.road_x_max - 0.25};
  layout.dashed_lines_x = {options.road_offset};

  const double last_z = (options.num_frames - 1) * options.frame_spacing;
  const double z_begin = -kStreetStartBehind;
  const double z_end = last_z + options.end_wall_distance;
  layout.ground_z_min = z_begin;
  layout.ground_z_max = z_end + kEndWallThickness;

  uint32_t texture_id = 0;
  for (int side : {-1, 1}) {
    const double line_x = side > 0 ? layout.road_x_max + options.sidewalk_width
                                   : layout.road_x_min - options.sidewalk_width;
    double z = z_begin - rng.Uniform(0.0, 5.0);
    while (z < z_end) {
      const double length = rng.Uniform(options.min_building_length, options.max_building_length);
      const double setback = rng.Uniform(0.0, options.max_setback);
      const double height = rng.Uniform(options.min_building_height, options.max_building_height);
      const double depth = rng.Uniform(8.0, 15.0);
      Building b;
      const double front = line_x + side * setback;
      b.min = Eigen::Vector3d(side > 0 ? front : front - depth, layout.road_y - height, z);
      b.max = Eigen::Vector3d(side > 0 ? front + depth : front, layout.road_y,
                              std::min(z + length, z_end));
      b.front_axis = 0;
      b.front_sign = -side;  // the front faces the street
      b.front_material = RandomFrontMaterial(rng);
      b.tint = FrontTint(b.front_material, rng);
      b.texture_id = texture_id++;
      layout.buildings.push_back(b);
      z += length;
      if (rng.Bernoulli(options.gap_probability)) z += rng.Uniform(2.0, 6.0);
    }
  }
  if (options.textureless_wall) {
    // The left building covering textureless_wall_z (or the nearest one) becomes a plain white
    // wall.
    int best = -1;
    double best_distance = 0;
    for (int i = 0; i < static_cast<int>(layout.buildings.size()); ++i) {
      const Building& b = layout.buildings[i];
      if (b.front_sign != 1) continue;  // left side: front faces +x
      const double zc = options.textureless_wall_z;
      const double distance =
          zc < b.min.z() ? b.min.z() - zc : (zc > b.max.z() ? zc - b.max.z() : 0.0);
      if (best < 0 || distance < best_distance) {
        best = i;
        best_distance = distance;
      }
    }
    if (best >= 0) {
      layout.buildings[best].front_material = Material::kWhite;
      layout.buildings[best].tint = Eigen::Vector3f::Ones();
    }
  }
  {
    // The cross street's facade closing the view.
    Building end;
    const double height = rng.Uniform(6.0, 10.0);  // low enough to leave sky above it
    end.min = Eigen::Vector3d(-60.0, layout.road_y - height, z_end);
    end.max = Eigen::Vector3d(60.0, layout.road_y, z_end + kEndWallThickness);
    end.front_axis = 2;
    end.front_sign = -1;
    end.front_material = RandomFrontMaterial(rng);
    end.tint = FrontTint(end.front_material, rng);
    end.texture_id = texture_id++;
    layout.buildings.push_back(end);
  }

  uint32_t sign_id = 0;
  for (int side : {-1, 1}) {
    const double x =
        side > 0 ? layout.road_x_max + kPoleFromRoadEdge : layout.road_x_min - kPoleFromRoadEdge;
    double z = z_begin + rng.Uniform(0.0, options.pole_spacing);
    while (z < z_end - 2.0) {
      Pole pole;
      pole.x = x;
      pole.z = z;
      pole.radius = rng.Uniform(0.06, 0.12);
      const double height = rng.Uniform(3.5, 7.0);
      pole.top_y = layout.road_y - height;
      layout.poles.push_back(pole);
      if (rng.Bernoulli(options.sign_fraction)) {
        Sign sign;
        sign.half_width = sign.half_height = rng.Uniform(0.3, 0.4);
        const double centre_height =
            std::min(height - sign.half_height - 0.1, rng.Uniform(2.3, 2.8));
        sign.center = Eigen::Vector3d(x, layout.road_y - centre_height, z - pole.radius - 0.02);
        sign.texture_id = sign_id++;
        layout.signs.push_back(sign);
      }
      z += options.pole_spacing * rng.Uniform(0.6, 1.4);
    }
  }
  return layout;
}

}  // namespace urbanmvs::sim
