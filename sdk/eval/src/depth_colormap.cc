#include "urbanmvs/eval/depth_colormap.h"

#include <algorithm>
#include <cmath>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::eval {

namespace {

// Turbo's published degree-5 polynomial fit (Ruofei Du, Google), per channel, coefficients of t^0
// .. t^5. It stays within a few 1/255 of the 256-entry table over [0, 1].
constexpr double kTurboRed[6] = {0.13572138,   4.61539260,    -42.66032258,
                                 132.13108234, -152.94239396, 59.28637943};
constexpr double kTurboGreen[6] = {0.09140261,   2.19418839, 4.84296658,
                                   -14.18503333, 4.27729857, 2.82956604};
constexpr double kTurboBlue[6] = {0.10667330,   12.64194608,  -60.58204836,
                                  110.36276771, -89.90310912, 27.34824973};

uint8_t Channel(const double (&c)[6], double t) {
  double v = c[5];
  for (int i = 4; i >= 0; --i) v = v * t + c[i];  // Horner
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

bool IsDepth(float d) { return std::isfinite(d) && d > 0; }

void SetPixel(ImageU8& image, int x, int y, const std::array<uint8_t, 3>& rgb) {
  for (int c = 0; c < 3; ++c) image(x, y, c) = rgb[c];
}

}  // namespace

std::array<uint8_t, 3> TurboColor(double t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  return {Channel(kTurboRed, t), Channel(kTurboGreen, t), Channel(kTurboBlue, t)};
}

ImageU8 ColorizeDepth(const ImageF& depth, double min_depth, double max_depth) {
  if (!(std::isfinite(min_depth) && std::isfinite(max_depth) && min_depth >= 0 &&
        min_depth < max_depth)) {
    throw InputError("ColorizeDepth", StrCat("need 0 <= min_depth < max_depth (are ", min_depth,
                                             ", ", max_depth, ")"));
  }
  if (depth.channels() != 1) throw InputError("ColorizeDepth", "the depth map must have 1 channel");
  ImageU8 rgb(depth.width(), depth.height(), 3, 0);
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      const float d = depth(x, y);
      if (!IsDepth(d)) continue;
      SetPixel(rgb, x, y, TurboColor((max_depth - d) / (max_depth - min_depth)));
    }
  }
  return rgb;
}

ImageU8 ColorizeRelativeError(const ImageF& pred, const ImageF& gt, double max_error) {
  if (!(max_error > 0 && std::isfinite(max_error))) {
    throw InputError("ColorizeRelativeError",
                     StrCat("max_error: must be > 0 (is ", max_error, ")"));
  }
  if (!pred.SameShape(gt) || pred.channels() != 1 || gt.channels() != 1) {
    throw InputError(
        "ColorizeRelativeError",
        StrCat("prediction is ", pred.width(), "x", pred.height(), "x", pred.channels(),
               " but ground truth is ", gt.width(), "x", gt.height(), "x", gt.channels()));
  }
  ImageU8 rgb(gt.width(), gt.height(), 3, 0);
  for (int y = 0; y < gt.height(); ++y) {
    for (int x = 0; x < gt.width(); ++x) {
      const float d = pred(x, y), t = gt(x, y);
      if (!IsDepth(d) || !IsDepth(t)) continue;
      SetPixel(rgb, x, y, TurboColor(std::abs(d - t) / t / max_error));
    }
  }
  return rgb;
}

}  // namespace urbanmvs::eval
