#include "street_fixture.h"

#include <cmath>

namespace urbanmvs::sim::testing {

SyntheticStreetOptions SmallStreetOptions() {
  SyntheticStreetOptions options;
  options.width = 320;
  options.height = 96;
  options.num_frames = 10;
  return options;
}

const SyntheticStreet& SmallStreet() {
  static const SyntheticStreet street = GenerateStreet(SmallStreetOptions());
  return street;
}

const SyntheticStreet& WeavingStreet() {
  static const SyntheticStreet street = [] {
    SyntheticStreetOptions options = SmallStreetOptions();
    options.num_frames = 6;
    options.lateral_amplitude = 0.4;
    options.yaw_amplitude = 3.0;
    options.motion_period = 8;
    options.render_lidar = false;
    options.keypoints_per_frame = 0;
    return GenerateStreet(options);
  }();
  return street;
}

ImageF GreyFloat(const ImageU8& image) { return ToFloat(ToGrey(image)); }

bool SampleBilinear(const ImageF& image, double u, double v, float* value) {
  if (u < 0 || v < 0 || u > image.width() - 1 || v > image.height() - 1) return false;
  const int x0 = std::min(static_cast<int>(u), image.width() - 2);
  const int y0 = std::min(static_cast<int>(v), image.height() - 2);
  const double fx = u - x0, fy = v - y0;
  *value =
      static_cast<float>((1 - fx) * (1 - fy) * image(x0, y0) + fx * (1 - fy) * image(x0 + 1, y0) +
                         (1 - fx) * fy * image(x0, y0 + 1) + fx * fy * image(x0 + 1, y0 + 1));
  return true;
}

double Ncc(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  if (saa <= 1e-12 || sbb <= 1e-12) return 0.0;
  return sab / std::sqrt(saa * sbb);
}

}  // namespace urbanmvs::sim::testing
