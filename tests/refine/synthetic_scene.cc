#include "synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace urbanmvs::refine::testing {
namespace {

// Plane {X : n.X = offset} with unit normal n facing the camera.
struct PlaneModel {
  Eigen::Vector3d n;
  double offset;
};

PlaneModel PlaneThrough(Eigen::Vector3d n, double depth_on_axis) {
  n.normalize();
  return {n, n.z() * depth_on_axis};
}

double DepthOn(const PlaneModel& p, const Eigen::Vector3d& ray) { return p.offset / p.n.dot(ray); }

}  // namespace

Scene MakeScene(const SceneOptions& o) {
  Scene s;
  const int w = o.width, h = o.height;
  s.camera.width = w;
  s.camera.height = h;
  s.camera.fx = s.camera.fy = 0.8 * w;
  s.camera.cx = 0.5 * (w - 1);
  s.camera.cy = 0.5 * (h - 1);
  s.box_x0 = w / 3;
  s.box_x1 = 2 * w / 3;
  s.box_y0 = h / 4;
  s.box_y1 = 3 * h / 4;
  // A background tilted sideways and towards the ground, and a box face slightly turned, 9 m in
  // front.
  const PlaneModel background = PlaneThrough({0.3, -0.4, -1.0}, 15.0);
  const PlaneModel box = PlaneThrough({-0.2, 0.05, -1.0}, 6.0);

  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  s.image = ImageU8(w, h);
  s.gt_depth = ImageF(w, h);
  s.gt_normal = ImageF(w, h, 3);
  s.on_box = ImageU8(w, h);
  s.outlier = ImageU8(w, h);
  s.depth = ImageF(w, h);
  s.normal = ImageF(w, h, 3);
  s.cost = ImageF(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d ray((x - s.camera.cx) / s.camera.fx, (y - s.camera.cy) / s.camera.fy,
                                1.0);
      const bool in_box = x >= s.box_x0 && x < s.box_x1 && y >= s.box_y0 && y < s.box_y1;
      const PlaneModel& plane = in_box ? box : background;
      const double z = DepthOn(plane, ray);
      s.on_box(x, y) = in_box;
      s.gt_depth(x, y) = static_cast<float>(z);
      for (int c = 0; c < 3; ++c) s.gt_normal(x, y, c) = static_cast<float>(plane.n[c]);
      // Texture on both surfaces, a clear intensity step at the box outline.
      const double base = in_box ? 0.65 : 0.35;
      const double texture = 0.08 * std::sin(0.7 * x + 0.3 * y) * std::cos(0.4 * y - 0.2 * x);
      const double intensity = base + texture + 0.01 * gauss(rng);
      s.image(x, y) = static_cast<uint8_t>(std::clamp(std::lround(255.0 * intensity), 0L, 255L));

      const bool out = uniform(rng) < o.outlier_fraction;
      s.outlier(x, y) = out;
      Eigen::Vector3d n = plane.n;
      double d = z;
      if (out) {
        d = 2.0 + 38.0 * uniform(rng);
        do {
          n = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
        } while (n.normalized().dot(ray.normalized()) > -0.2);
        s.cost(x, y) = static_cast<float>(0.85 + 0.1 * uniform(rng));
      } else {
        d = z * (1.0 + o.depth_noise * gauss(rng));
        n += o.normal_noise * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
        s.cost(x, y) = static_cast<float>(0.1 + 0.3 * uniform(rng));
      }
      n.normalize();
      s.depth(x, y) = static_cast<float>(d);
      for (int c = 0; c < 3; ++c) s.normal(x, y, c) = static_cast<float>(n[c]);
    }
  }
  return s;
}

mvs::LevelMaps LevelMapsOf(Scene& scene) {
  mvs::LevelMaps m;
  m.camera = scene.camera;
  m.image = &scene.image;
  m.depth = &scene.depth;
  m.normal = &scene.normal;
  m.cost = &scene.cost;
  m.min_depth = 1.f;
  m.max_depth = 80.f;
  return m;
}

double MeanRelativeError(const ImageF& depth, const ImageF& gt) {
  double sum = 0;
  for (size_t i = 0; i < gt.num_pixels(); ++i)
    sum += std::abs(depth.data()[i] - gt.data()[i]) / gt.data()[i];
  return sum / static_cast<double>(gt.num_pixels());
}

ImageF Median5x5(const ImageF& depth) {
  ImageF out(depth.width(), depth.height());
  std::vector<float> v;
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      v.clear();
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          if (depth.InBounds(x + dx, y + dy)) v.push_back(depth(x + dx, y + dy));
        }
      }
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      out(x, y) = v[v.size() / 2];
    }
  }
  return out;
}

double AngleDeg(const float* a, const float* b) {
  const Eigen::Vector3d u(a[0], a[1], a[2]), v(b[0], b[1], b[2]);
  const double c = u.normalized().dot(v.normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace urbanmvs::refine::testing
