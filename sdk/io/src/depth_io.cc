#include "urbanmvs/io/depth_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/image_io.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the float map formats are read as little-endian; add byte swapping for this host");

namespace urbanmvs::io {

namespace {

// Reads the decimal number at bytes[*pos] up to `delimiter`; false if there is none.
bool ReadHeaderNumber(const std::string& bytes, size_t* pos, char delimiter, uint64_t* value) {
  const size_t start = *pos;
  uint64_t v = 0;
  while (*pos < bytes.size() && *pos - start < 12 && bytes[*pos] >= '0' && bytes[*pos] <= '9') {
    v = v * 10 + (bytes[*pos] - '0');
    ++*pos;
  }
  if (*pos == start || *pos >= bytes.size() || bytes[*pos] != delimiter) return false;
  ++*pos;
  *value = v;
  return true;
}

float SwapFloat(float v) {
  uint32_t u;
  std::memcpy(&u, &v, 4);
  u = __builtin_bswap32(u);
  std::memcpy(&v, &u, 4);
  return v;
}

}  // namespace

ImageF ReadColmapArray(const std::string& path) {
  const std::string bytes = internal::ReadFileBytes(path);
  size_t pos = 0;
  uint64_t w = 0, h = 0, c = 0;
  if (!ReadHeaderNumber(bytes, &pos, '&', &w) || !ReadHeaderNumber(bytes, &pos, '&', &h) ||
      !ReadHeaderNumber(bytes, &pos, '&', &c)) {
    throw InputError(path, "not a COLMAP array: expected a header 'WIDTH&HEIGHT&CHANNELS&'");
  }
  if (w == 0 || h == 0 || c == 0 || w > (1u << 16) || h > (1u << 16) || c > 64) {
    throw InputError(path, StrCat("corrupt header: size ", w, "x", h, "x", c));
  }
  const uint64_t expected = w * h * c * 4;
  const uint64_t available = bytes.size() - pos;
  if (available != expected) {
    throw InputError(
        path, StrCat(available < expected ? "truncated" : "too long", ": a ", w, "x", h, "x", c,
                     " array needs ", expected, " bytes of data, the file has ", available));
  }
  ImageF image(static_cast<int>(w), static_cast<int>(h), static_cast<int>(c));
  const size_t plane = static_cast<size_t>(w) * h;
  std::vector<float> data(plane * c);
  std::memcpy(data.data(), bytes.data() + pos, expected);
  for (int k = 0; k < image.channels(); ++k) {
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const float v = data[k * plane + static_cast<size_t>(y) * w + x];
        if (!std::isfinite(v)) {
          throw InputError(
              path, StrCat("value at pixel (", x, ", ", y, "), channel ", k, " is not finite"));
        }
        image(x, y, k) = v;
      }
    }
  }
  return image;
}

void WriteColmapArray(const std::string& path, const ImageF& array) {
  if (array.empty()) throw InputError(path, "cannot write an empty array");
  std::string bytes = StrCat(array.width(), "&", array.height(), "&", array.channels(), "&");
  const size_t header = bytes.size();
  bytes.resize(header + array.size() * 4);
  std::vector<float> planar(array.size());
  const size_t plane = array.num_pixels();
  for (int k = 0; k < array.channels(); ++k) {
    for (int y = 0; y < array.height(); ++y) {
      for (int x = 0; x < array.width(); ++x) {
        const float v = array(x, y, k);
        if (!std::isfinite(v)) {
          throw InputError(path, StrCat("cannot write: value at pixel (", x, ", ", y, "), channel ",
                                        k, " is not finite"));
        }
        planar[k * plane + static_cast<size_t>(y) * array.width() + x] = v;
      }
    }
  }
  std::memcpy(bytes.data() + header, planar.data(), planar.size() * 4);
  internal::WriteFileAtomically(path, bytes);
}

ImageF ReadColmapDepthMap(const std::string& path) {
  ImageF map = ReadColmapArray(path);
  if (map.channels() != 1) {
    throw InputError(path, StrCat("a depth map has 1 channel, this array has ", map.channels()));
  }
  return map;
}

ImageF ReadColmapNormalMap(const std::string& path) {
  ImageF map = ReadColmapArray(path);
  if (map.channels() != 3) {
    throw InputError(path, StrCat("a normal map has 3 channels, this array has ", map.channels()));
  }
  return map;
}

ImageF ReadDepthPng(const std::string& path) {
  const ImageU16 png = ReadPng16(path);
  if (png.channels() != 1) {
    throw InputError(path, StrCat("a depth PNG has 1 channel, this one has ", png.channels()));
  }
  ImageF depth(png.width(), png.height(), 1);
  for (size_t i = 0; i < png.size(); ++i) depth.data()[i] = png.data()[i] / 256.0f;
  return depth;
}

void WriteDepthPng(const std::string& path, const ImageF& depth) {
  if (depth.channels() != 1) {
    throw InputError(path,
                     StrCat("cannot write a ", depth.channels(), "-channel map as a depth PNG"));
  }
  ImageU16 png(depth.width(), depth.height(), 1);
  for (size_t i = 0; i < depth.size(); ++i) {
    const float d = depth.data()[i];
    uint16_t v = 0;
    if (std::isfinite(d) && d > 0) {
      const double scaled = std::round(double(d) * 256.0);
      v = scaled > 65535.0 ? 0 : static_cast<uint16_t>(std::max(1.0, scaled));
    }
    png.data()[i] = v;
  }
  WritePng16(path, png);
}

ImageF ReadPfm(const std::string& path) {
  const std::string bytes = internal::ReadFileBytes(path);
  // Header: "PF" or "Pf", width, height, scale, each separated by whitespace; one whitespace byte
  // after the scale, then the data.
  std::vector<std::string> tokens;
  size_t pos = 0;
  while (tokens.size() < 4 && pos < bytes.size() && pos < 256) {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    if (pos > start) tokens.push_back(bytes.substr(start, pos - start));
  }
  if (tokens.empty() || (tokens[0] != "PF" && tokens[0] != "Pf")) {
    throw InputError(path, "not a PFM file: expected 'PF' or 'Pf' at the start");
  }
  int64_t w = 0, h = 0;
  double scale = 0;
  if (tokens.size() < 4 || pos >= bytes.size() || !internal::ParseInt64(tokens[1], &w) ||
      !internal::ParseInt64(tokens[2], &h) || !internal::ParseDouble(tokens[3], &scale) || w <= 0 ||
      h <= 0 || w > (1 << 16) || h > (1 << 16) || scale == 0) {
    throw InputError(path, "corrupt PFM header: expected 'P[Ff] WIDTH HEIGHT SCALE'");
  }
  ++pos;  // the single whitespace byte before the data
  const int channels = tokens[0] == "PF" ? 3 : 1;
  const uint64_t expected = static_cast<uint64_t>(w) * h * channels * 4;
  const uint64_t available = bytes.size() - pos;
  if (available != expected) {
    throw InputError(path, StrCat(available < expected ? "truncated" : "too long", ": a ", w, "x",
                                  h, " PFM with ", channels, " channels needs ", expected,
                                  " bytes of data, the file has ", available));
  }
  ImageF image(static_cast<int>(w), static_cast<int>(h), channels);
  const size_t row_values = static_cast<size_t>(w) * channels;
  for (int y = 0; y < image.height(); ++y) {
    // PFM rows run bottom to top.
    std::memcpy(image.row(image.height() - 1 - y), bytes.data() + pos + y * row_values * 4,
                row_values * 4);
  }
  if (scale > 0) {
    for (float& v : image.vector()) v = SwapFloat(v);
  }
  return image;
}

void WritePfm(const std::string& path, const ImageF& image) {
  if (image.channels() != 1 && image.channels() != 3) {
    throw InputError(path, StrCat("cannot write a ", image.channels(),
                                  "-channel image as PFM (1 or 3 channels)"));
  }
  if (image.empty()) throw InputError(path, "cannot write an empty image");
  std::string bytes = StrCat(image.channels() == 3 ? "PF" : "Pf", "\n", image.width(), " ",
                             image.height(), "\n-1\n");
  const size_t row_bytes = static_cast<size_t>(image.width()) * image.channels() * 4;
  for (int y = image.height() - 1; y >= 0; --y) {
    bytes.append(reinterpret_cast<const char*>(image.row(y)), row_bytes);
  }
  internal::WriteFileAtomically(path, bytes);
}

}  // namespace urbanmvs::io
