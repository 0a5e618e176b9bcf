// Scene geometry: the z-binned object index and exact ray intersection with the primitives.
#include "urbanmvs/sim/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace urbanmvs::sim {
namespace {

constexpr double kMinT =
    1e-9;  // metres: hits closer than this to the origin are the origin's own surface
constexpr double kFar = 1e7;      // metres: "infinitely" far, but finite for the slab bounds
constexpr double kMargin = 1e-6;  // metres added to the ray's extent in a slab (rounding)

}  // namespace

const char* ToString(Label label) {
  switch (label) {
    case Label::kSky:
      return "sky";
    case Label::kRoad:
      return "road";
    case Label::kRoadTextureless:
      return "road_textureless";
    case Label::kFacade:
      return "facade";
    case Label::kWallTextureless:
      return "wall_textureless";
    case Label::kPole:
      return "pole";
    case Label::kSign:
      return "sign";
    case Label::kCar:
      return "car";
  }
  return "unknown";
}

Scene::Scene(StreetLayout layout) : layout_(std::move(layout)) {
  // z extent of every object.
  struct Extent {
    ObjectRef ref;
    double z0, z1;
  };
  std::vector<Extent> extents;
  for (int i = 0; i < static_cast<int>(layout_.buildings.size()); ++i) {
    const Building& b = layout_.buildings[i];
    extents.push_back({{ObjectType::kBuilding, i, b.min.x(), b.max.x(), b.min.y(), b.max.y()},
                       b.min.z(),
                       b.max.z()});
  }
  for (int i = 0; i < static_cast<int>(layout_.poles.size()); ++i) {
    const Pole& p = layout_.poles[i];
    extents.push_back(
        {{ObjectType::kPole, i, p.x - p.radius, p.x + p.radius, p.top_y, layout_.road_y},
         p.z - p.radius,
         p.z + p.radius});
  }
  for (int i = 0; i < static_cast<int>(layout_.signs.size()); ++i) {
    const Sign& s = layout_.signs[i];
    extents.push_back(
        {{ObjectType::kSign, i, s.center.x() - s.half_width, s.center.x() + s.half_width,
          s.center.y() - s.half_height, s.center.y() + s.half_height},
         s.center.z(),
         s.center.z()});
  }
  if (extents.empty()) return;
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (const Extent& e : extents) {
    z_min = std::min(z_min, e.z0);
    z_max = std::max(z_max, e.z1);
  }
  bin_z0_ = z_min - 1e-6;
  const int num_bins =
      std::max(1, static_cast<int>(std::ceil((z_max - bin_z0_ + 1e-6) / bin_size_)));
  bins_.assign(num_bins, {});
  for (const Extent& e : extents) {
    const int b0 =
        std::clamp(static_cast<int>(std::floor((e.z0 - bin_z0_) / bin_size_)), 0, num_bins - 1);
    const int b1 =
        std::clamp(static_cast<int>(std::floor((e.z1 - bin_z0_) / bin_size_)), 0, num_bins - 1);
    for (int b = b0; b <= b1; ++b) bins_[b].push_back(e.ref);
  }
}

bool Scene::Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                      SurfaceHit* hit) const {
  double best = t_max;
  bool found = false;

  // The ground plane.
  if (d.y() > 0) {
    const double t = (layout_.road_y - o.y()) / d.y();
    if (t > kMinT && t < best) {
      const Eigen::Vector3d p = o + t * d;
      if (p.z() >= layout_.ground_z_min && p.z() <= layout_.ground_z_max) {
        best = t;
        found = true;
        hit->t = t;
        hit->point = p;
        hit->point.y() = layout_.road_y;  // exactly on the plane
        hit->normal = Eigen::Vector3d(0, -1, 0);
        hit->uv = Eigen::Vector2d(p.x(), p.z());
        hit->kind = SurfaceHit::Kind::kGround;
        hit->index = 0;
        hit->face = 0;
        const bool asphalt = p.x() >= layout_.road_x_min && p.x() <= layout_.road_x_max;
        const bool plain = p.z() >= layout_.plain_road_z_min && p.z() < layout_.plain_road_z_max;
        hit->label = asphalt && plain ? Label::kRoadTextureless : Label::kRoad;
      }
    }
  }
  if (bins_.empty()) return found;

  const Eigen::Vector3d inv(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());
  const int num_bins = static_cast<int>(bins_.size());
  const double z_end = bin_z0_ + num_bins * bin_size_;
  int bin, step;
  double t_bin_enter = 0;  // where the ray enters the current slab
  if (std::abs(d.z()) < 1e-12) {
    // Parallel to the slabs: only the slab of the origin.
    if (o.z() < bin_z0_ || o.z() >= z_end) return found;
    bin = static_cast<int>((o.z() - bin_z0_) / bin_size_);
    step = 0;
  } else {
    const double ta = (bin_z0_ - o.z()) * inv.z(), tb = (z_end - o.z()) * inv.z();
    const double t_enter = std::max(0.0, std::min(ta, tb)), t_leave = std::max(ta, tb);
    if (t_enter >= std::min(t_leave, best)) return found;
    const double z = o.z() + t_enter * d.z();
    bin = std::clamp(static_cast<int>(std::floor((z - bin_z0_) / bin_size_)), 0, num_bins - 1);
    step = d.z() > 0 ? 1 : -1;
    t_bin_enter = t_enter;
  }
  SurfaceHit candidate;
  for (;;) {
    double t_exit = kFar;
    if (step != 0) {
      const double boundary = bin_z0_ + (bin + (step > 0 ? 1 : 0)) * bin_size_;
      t_exit = (boundary - o.z()) * inv.z();
    }
    // The ray's x and y extent inside this slab (up to the best hit so far): objects outside it are
    // skipped without an intersection test (most rays pass far from most objects).
    const double t0 = t_bin_enter, t1 = std::min({t_exit, best, kFar});
    const double xa = o.x() + t0 * d.x(), xb = o.x() + t1 * d.x();
    const double ya = o.y() + t0 * d.y(), yb = o.y() + t1 * d.y();
    const double x_lo = std::min(xa, xb) - kMargin, x_hi = std::max(xa, xb) + kMargin;
    const double y_lo = std::min(ya, yb) - kMargin, y_hi = std::max(ya, yb) + kMargin;
    for (const ObjectRef& ref : bins_[bin]) {
      if (ref.x1 < x_lo || ref.x0 > x_hi || ref.y1 < y_lo || ref.y0 > y_hi) continue;
      if (IntersectObject(ref, o, d, inv, best, &candidate)) {
        best = candidate.t;
        *hit = candidate;
        found = true;
      }
    }
    if (step == 0 || best <= t_exit) break;
    t_bin_enter = t_exit;
    bin += step;
    if (bin < 0 || bin >= num_bins) break;
  }
  return found;
}

bool Scene::IntersectObject(const ObjectRef& ref, const Eigen::Vector3d& o,
                            const Eigen::Vector3d& d, const Eigen::Vector3d& inv, double t_max,
                            SurfaceHit* hit) const {
  switch (ref.type) {
    case ObjectType::kBuilding: {
      const Building& b = layout_.buildings[ref.index];
      double t_near = kMinT, t_far = t_max;
      int axis = -1;
      for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) {
          if (o[a] < b.min[a] || o[a] > b.max[a]) return false;
          continue;
        }
        double t0 = (b.min[a] - o[a]) * inv[a], t1 = (b.max[a] - o[a]) * inv[a];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > t_near) {
          t_near = t0;
          axis = a;
        }
        t_far = std::min(t_far, t1);
        if (t_near > t_far) return false;
      }
      if (axis < 0 || t_near >= t_max) return false;  // origin inside, or too far
      hit->t = t_near;
      hit->point = o + t_near * d;
      const int sign = d[axis] > 0 ? -1 : 1;
      hit->point[axis] = sign < 0 ? b.min[axis] : b.max[axis];  // exactly on the face
      hit->normal = Eigen::Vector3d::Zero();
      hit->normal[axis] = sign;
      const Eigen::Vector3d& p = hit->point;
      hit->uv = axis == 0
                    ? Eigen::Vector2d(p.z(), p.y())
                    : (axis == 2 ? Eigen::Vector2d(p.x(), p.y()) : Eigen::Vector2d(p.x(), p.z()));
      const bool front = axis == b.front_axis && sign == b.front_sign;
      hit->face = front ? 0 : 1;
      hit->label = b.car                                           ? Label::kCar
                   : front && b.front_material == Material::kWhite ? Label::kWallTextureless
                                                                   : Label::kFacade;
      if (b.car) hit->face = 0;
      hit->kind = SurfaceHit::Kind::kBuilding;
      hit->index = ref.index;
      return true;
    }
    case ObjectType::kPole: {
      const Pole& pole = layout_.poles[ref.index];
      double best = t_max;
      bool found = false;
      const double dx = o.x() - pole.x, dz = o.z() - pole.z;
      const double a = d.x() * d.x() + d.z() * d.z();
      if (a > 1e-14) {
        const double b = dx * d.x() + dz * d.z();
        const double c = dx * dx + dz * dz - pole.radius * pole.radius;
        const double disc = b * b - a * c;
        if (disc >= 0) {
          const double t = (-b - std::sqrt(disc)) / a;
          const double y = o.y() + t * d.y();
          if (t > kMinT && t < best && y >= pole.top_y && y <= layout_.road_y) {
            best = t;
            found = true;
            hit->point = o + t * d;
            hit->normal =
                Eigen::Vector3d(hit->point.x() - pole.x, 0, hit->point.z() - pole.z) / pole.radius;
            hit->normal.normalize();
            hit->uv =
                Eigen::Vector2d(std::atan2(hit->normal.z(), hit->normal.x()) * pole.radius, y);
            hit->face = 0;
          }
        }
      }
      if (d.y() > 0 && o.y() < pole.top_y) {  // the top cap, seen from above
        const double t = (pole.top_y - o.y()) * inv.y();
        const Eigen::Vector3d p = o + t * d;
        const double r2 = (p.x() - pole.x) * (p.x() - pole.x) + (p.z() - pole.z) * (p.z() - pole.z);
        if (t > kMinT && t < best && r2 <= pole.radius * pole.radius) {
          best = t;
          found = true;
          hit->point = p;
          hit->point.y() = pole.top_y;
          hit->normal = Eigen::Vector3d(0, -1, 0);
          hit->uv = Eigen::Vector2d(p.x(), p.z());
          hit->face = 1;
        }
      }
      if (!found) return false;
      hit->t = best;
      hit->label = Label::kPole;
      hit->kind = SurfaceHit::Kind::kPole;
      hit->index = ref.index;
      return true;
    }
    case ObjectType::kSign: {
      const Sign& s = layout_.signs[ref.index];
      if (std::abs(d.z()) < 1e-14) return false;
      const double t = (s.center.z() - o.z()) * inv.z();
      if (t <= kMinT || t >= t_max) return false;
      Eigen::Vector3d p = o + t * d;
      if (std::abs(p.x() - s.center.x()) > s.half_width ||
          std::abs(p.y() - s.center.y()) > s.half_height) {
        return false;
      }
      p.z() = s.center.z();
      hit->t = t;
      hit->point = p;
      hit->face = d.z() > 0 ? 0 : 1;  // the front faces -z
      hit->normal = Eigen::Vector3d(0, 0, d.z() > 0 ? -1 : 1);
      hit->uv = Eigen::Vector2d(p.x() - s.center.x(), p.y() - s.center.y());
      hit->label = Label::kSign;
      hit->kind = SurfaceHit::Kind::kSign;
      hit->index = ref.index;
      return true;
    }
  }
  return false;
}

}  // namespace urbanmvs::sim
