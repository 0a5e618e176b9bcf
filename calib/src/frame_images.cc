#include "frame_images.h"

#include <algorithm>
#include <cmath>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/parallel.h"

namespace urbanmvs::calib::internal {

int NumViews(const Sequence& seq) { return seq.size() * (seq.HasRight() ? 2 : 1); }

const Frame& View(const Sequence& seq, int v) {
  return v < seq.size() ? seq.frames[v] : seq.right_frames[v - seq.size()];
}

Pose RelativePose(const Sequence& seq, int j, int s) {
  return View(seq, j).T_world_camera.inverse() * View(seq, s).T_world_camera;
}

ImageF GaussianBlur(const ImageF& image, double sigma) {
  if (sigma <= 0) return image;
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    kernel[i + radius] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
    sum += kernel[i + radius];
  }
  for (float& k : kernel) k = static_cast<float>(k / sum);
  const int w = image.width(), h = image.height();
  ImageF rows(w, h), out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = -radius; i <= radius; ++i) {
        acc += kernel[i + radius] * image(std::clamp(x + i, 0, w - 1), y);
      }
      rows(x, y) = acc;
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = -radius; i <= radius; ++i) {
        acc += kernel[i + radius] * rows(x, std::clamp(y + i, 0, h - 1));
      }
      out(x, y) = acc;
    }
  }
  return out;
}

PinholeCamera HalfCamera(const PinholeCamera& camera) {
  PinholeCamera c = camera;
  c.width = camera.width / 2;
  c.height = camera.height / 2;
  c.fx = camera.fx / 2;
  c.fy = camera.fy / 2;
  // New pixel i averages old pixels 2i and 2i + 1, whose centre is old 2i + 0.5.
  c.cx = (camera.cx - 0.5) / 2;
  c.cy = (camera.cy - 0.5) / 2;
  return c;
}

namespace {

ImageF TextureMap(const ImageF& image, double window) {
  const int w = image.width(), h = image.height();
  ImageF energy(w, h, 1, 0.0f);
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const float gx = 0.5f * (image(x + 1, y) - image(x - 1, y));
      const float gy = 0.5f * (image(x, y + 1) - image(x, y - 1));
      energy(x, y) = gx * gx + gy * gy;
    }
  }
  ImageF texture = GaussianBlur(energy, window);
  for (float& v : texture.vector()) v = std::sqrt(std::max(0.0f, v));
  return texture;
}

void AttachInterpolator(ImageLevel* level) {
  level->grid = std::make_unique<Grid>(level->image.data(), 0, level->image.height(), 0,
                                       level->image.width());
  level->interpolator = std::make_unique<Interpolator>(*level->grid);
}

}  // namespace

std::vector<FrameImages> BuildFrameImages(const Sequence& seq, const std::vector<bool>& needed,
                                          const LidarCameraOptions& options) {
  const int n = NumViews(seq);
  std::vector<FrameImages> frames(n);
  for (int i = 0; i < n; ++i) {
    if (!needed[i]) continue;
    const Frame& f = View(seq, i);
    const char* which = i < seq.size() ? "frame " : "right frame ";
    if (f.image.empty()) {
      throw InputError(seq.source, StrCat(which, f.index, " (", f.name,
                                          ") has no image: the LiDAR calibration compares images"));
    }
    if (!f.image.SameShape(f.camera.width, f.camera.height)) {
      throw InputError(seq.source,
                       StrCat(which, f.index, ": image is ", f.image.width(), "x", f.image.height(),
                              " but its camera is ", f.camera.width, "x", f.camera.height));
    }
  }
  ParallelFor(
      0, n,
      [&](int i) {
        if (!needed[i]) return;
        const Frame& f = View(seq, i);
        FrameImages& out = frames[i];
        ImageF sharp = ToFloat(ToGrey(f.image));
        PinholeCamera camera = f.camera;
        for (int l = 0; l < options.image_level; ++l) {
          sharp = Downsample2x(sharp);
          camera = HalfCamera(camera);
        }
        out.levels.resize(options.num_scales);
        for (int l = 0; l < options.num_scales; ++l) {
          ImageLevel& level = out.levels[l];
          level.image = GaussianBlur(sharp, options.blur_sigma * std::ldexp(1.0, l));
          level.camera = camera;
          AttachInterpolator(&level);
        }
        out.texture = TextureMap(out.levels[0].image,
                                 options.texture_window * std::ldexp(1.0, -options.image_level));
      },
      options.num_threads);
  return frames;
}

}  // namespace urbanmvs::calib::internal
