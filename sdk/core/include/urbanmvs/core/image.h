// Dense images and per-pixel maps. Row-major, channels interleaved (pixel (x, y), channel c lives
// at data[(y * width + x) * channels + c]). Pixel centres are at integer coordinates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace urbanmvs {

template <typename T>
class Image {
 public:
  using value_type = T;

  Image() = default;
  Image(int width, int height, int channels = 1, T fill = T())
      : width_(width),
        height_(height),
        channels_(channels),
        data_(static_cast<size_t>(width) * height * channels, fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  bool empty() const { return data_.empty(); }
  // Number of elements (pixels times channels).
  size_t size() const { return data_.size(); }
  size_t num_pixels() const { return static_cast<size_t>(width_) * height_; }

  bool InBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool SameShape(int width, int height) const { return width == width_ && height == height_; }
  template <typename U>
  bool SameShape(const Image<U>& other) const {
    return width_ == other.width() && height_ == other.height();
  }

  T& operator()(int x, int y, int c = 0) { return data_[Index(x, y, c)]; }
  const T& operator()(int x, int y, int c = 0) const { return data_[Index(x, y, c)]; }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  T* row(int y) { return data_.data() + static_cast<size_t>(y) * width_ * channels_; }
  const T* row(int y) const { return data_.data() + static_cast<size_t>(y) * width_ * channels_; }
  std::vector<T>& vector() { return data_; }
  const std::vector<T>& vector() const { return data_; }

  void Fill(T value) { std::fill(data_.begin(), data_.end(), value); }

 private:
  size_t Index(int x, int y, int c) const {
    return (static_cast<size_t>(y) * width_ + x) * channels_ + c;
  }

  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  std::vector<T> data_;
};

using ImageU8 = Image<uint8_t>;
using ImageU16 = Image<uint16_t>;
using ImageU32 = Image<uint32_t>;
using ImageF = Image<float>;

// Grey from colour with the ITU-R BT.601 luma weights; a 1-channel image is returned unchanged.
ImageU8 ToGrey(const ImageU8& image);
ImageF ToFloat(const ImageU8& grey);

// Halves an image by averaging 2x2 blocks (odd trailing rows/columns are dropped), the pyramid used
// by the multi-scale schedule. A camera matching the result is PinholeCamera::Downsampled().
ImageU8 Downsample2x(const ImageU8& image);
ImageF Downsample2x(const ImageF& image);

}  // namespace urbanmvs
