// The analytic street scene: a road plane, box buildings, cylinder poles and rectangular signs, in
// the world frame of SyntheticStreetOptions (x right, y down, z forward). Rays are cast exactly
// against the primitives, so depth and normals are exact; appearance comes from procedural textures
// that are filtered by the footprint of the ray (metres per sample), which keeps them free of
// aliasing and consistent between views at different distances (the property patch matching needs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace urbanmvs::sim {

struct SyntheticStreetOptions;

// What a pixel (or a LiDAR return) sees, for region-specific tests. The values are stable: they are
// written into label images.
enum class Label : uint8_t {
  kSky = 0,              // no geometry; depth 0 (invalid) in the ground truth
  kRoad = 1,             // textured asphalt with markings, and the sidewalks
  kRoadTextureless = 2,  // the stretch of plain road
  kFacade = 3,           // textured building surfaces
  kWallTextureless = 4,  // the plain white facade
  kPole = 5,
  kSign = 6,
  kCar = 7,  // the moving car (SyntheticStreetOptions::car_distance)
};
inline constexpr int kNumLabels = 8;
const char* ToString(Label label);

// Surface appearance models (procedural textures).
enum class Material : uint8_t {
  kBrick = 0,     // bricks with mortar joints and windows
  kPlaster = 1,   // rough plaster with windows
  kStone = 2,     // large stone blocks with windows
  kConcrete = 3,  // cast concrete panels (the sides and backs of buildings)
  kWhite = 4,     // plain white paint: no texture at all
};

// An axis-aligned building. Its front face (the one towards the street) carries `front_material`;
// the other faces are concrete. Hits on the front face of a kWhite building are labelled
// kWallTextureless.
struct Building {
  Eigen::Vector3d min;  // metres; min.y is the roof (y points down), max.y the road
  Eigen::Vector3d max;
  // 0: the front faces along x (the sides of the street); 2: along z (the end of the street).
  int front_axis = 0;
  int front_sign = -1;  // direction of the front's outward normal along front_axis, +1 or -1
  Material front_material = Material::kBrick;
  Eigen::Vector3f tint = Eigen::Vector3f::Ones();  // RGB factor with BT.601 luma 1
  uint32_t texture_id = 0;                         // decorrelates the textures of buildings
  bool car = false;  // the moving car: every face labelled kCar, textured like a front
};

// A vertical cylinder standing on the road plane.
struct Pole {
  double x = 0, z = 0;  // axis position, metres
  double radius = 0.1;  // metres
  double top_y = 0;     // world y of the top (the bottom is the road)
};

// A rectangle facing -z (towards the approaching cameras): textured front, plain back.
struct Sign {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double half_width = 0.3;   // metres, along x
  double half_height = 0.3;  // metres, along y
  uint32_t texture_id = 0;
};

// Everything that defines a street, in plain data (tests compute analytic surfaces from it).
struct StreetLayout {
  double road_y = 1.65;  // the ground plane y = road_y (everything at ground level is this plane)
  double ground_z_min = -60, ground_z_max = 100;  // extent of the ground along z (beyond: nothing)
  double road_x_min = -5.25, road_x_max = 1.75;   // asphalt; outside are sidewalks
  // The textureless stretch of asphalt, z in [plain_road_z_min, plain_road_z_max) (empty if equal).
  double plain_road_z_min = 0, plain_road_z_max = 0;
  std::vector<double> solid_lines_x;   // centres of the solid lane markings
  std::vector<double> dashed_lines_x;  // centres of the dashed ones (3 m line, 6 m gap)
  std::vector<Building> buildings;
  std::vector<Pole> poles;
  std::vector<Sign> signs;
  uint64_t texture_seed = 1;
  // Unit vector towards the sun (up-left-behind: it lights the road and the right-hand facades).
  Eigen::Vector3d sun_direction = Eigen::Vector3d(-0.45, -0.8, -0.4).normalized();
};

// The StreetLayout of the options (deterministic in options.seed).
StreetLayout MakeStreetLayout(const SyntheticStreetOptions& options);

// A ray-surface intersection.
struct SurfaceHit {
  double t = 0;                                     // distance along the unit ray direction, metres
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // world, unit, facing the ray's origin
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();      // surface coordinates of the texture, metres
  Label label = Label::kSky;
  // Which primitive was hit: its kind and index into the layout's vector.
  enum class Kind : uint8_t { kNone, kGround, kBuilding, kPole, kSign } kind = Kind::kNone;
  int index = -1;
  int face = 0;  // buildings: front (0) or other; signs: front (0) or back (1)
};

class Scene {
 public:
  explicit Scene(StreetLayout layout);

  const StreetLayout& layout() const { return layout_; }

  // Nearest intersection of the ray origin + t * direction (unit direction) with 0 < t < t_max.
  bool Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                 SurfaceHit* hit) const;

  // Reflectance (RGB in [0, 1]) at a hit, low-pass filtered for a footprint of `footprint` metres.
  Eigen::Vector3f Albedo(const SurfaceHit& hit, double footprint) const;
  // Albedo times the light (ambient + Lambertian sun), RGB in [0, 1]. Independent of the viewpoint,
  // so the same surface point looks the same from every camera.
  Eigen::Vector3f Radiance(const SurfaceHit& hit, double footprint) const;
  // Colour of the sky in `direction` (a function of the direction only: the sky is at infinity).
  Eigen::Vector3f SkyRadiance(const Eigen::Vector3d& direction) const;

 private:
  enum class ObjectType : uint8_t { kBuilding, kPole, kSign };
  struct ObjectRef {
    ObjectType type;
    int index;
    double x0, x1, y0, y1;  // the object's extent in x and y, to skip it cheaply
  };
  bool IntersectObject(const ObjectRef& ref, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& direction, const Eigen::Vector3d& inv_direction,
                       double t_max, SurfaceHit* hit) const;

  StreetLayout layout_;
  // Objects binned along z (slabs of bin_size_ metres starting at bin_z0_), walked in the order a
  // ray crosses them so most rays test only the few objects near their path.
  double bin_z0_ = 0;
  double bin_size_ = 4;
  std::vector<std::vector<ObjectRef>> bins_;
};

}  // namespace urbanmvs::sim
