#include "urbanmvs/core/image.h"

#include <cmath>

namespace urbanmvs {

ImageU8 ToGrey(const ImageU8& image) {
  if (image.channels() == 1) return image;
  ImageU8 grey(image.width(), image.height(), 1);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const double g = 0.299 * image(x, y, 0) + 0.587 * image(x, y, 1) + 0.114 * image(x, y, 2);
      grey(x, y) = static_cast<uint8_t>(std::lround(std::min(255.0, g)));
    }
  }
  return grey;
}

ImageF ToFloat(const ImageU8& grey) {
  ImageF out(grey.width(), grey.height(), grey.channels());
  for (size_t i = 0; i < grey.size(); ++i) out.data()[i] = grey.data()[i];
  return out;
}

namespace {

template <typename T, typename Acc>
Image<T> Downsample2xImpl(const Image<T>& in, bool round) {
  const int w = in.width() / 2, h = in.height() / 2, c = in.channels();
  Image<T> out(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < c; ++k) {
        const Acc sum = Acc(in(2 * x, 2 * y, k)) + Acc(in(2 * x + 1, 2 * y, k)) +
                        Acc(in(2 * x, 2 * y + 1, k)) + Acc(in(2 * x + 1, 2 * y + 1, k));
        out(x, y, k) = round ? static_cast<T>((sum + 2) / 4) : static_cast<T>(sum / Acc(4));
      }
    }
  }
  return out;
}

}  // namespace

ImageU8 Downsample2x(const ImageU8& image) { return Downsample2xImpl<uint8_t, int>(image, true); }
ImageF Downsample2x(const ImageF& image) { return Downsample2xImpl<float, float>(image, false); }

}  // namespace urbanmvs
