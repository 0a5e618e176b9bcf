#include "urbanmvs/io/ply_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary PLY is read as little-endian; add byte swapping for this host");

namespace urbanmvs::io {

namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ParseType(const std::string& name, PlyType* type) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [n, t] : kNames) {
    if (name == n) {
      *type = t;
      return true;
    }
  }
  return false;
}

size_t TypeSize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

bool IsFloat(PlyType t) { return t == PlyType::kFloat32 || t == PlyType::kFloat64; }

template <typename T>
double Load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double Decode(const char* p, PlyType t) {
  switch (t) {
    case PlyType::kInt8:
      return Load<int8_t>(p);
    case PlyType::kUint8:
      return Load<uint8_t>(p);
    case PlyType::kInt16:
      return Load<int16_t>(p);
    case PlyType::kUint16:
      return Load<uint16_t>(p);
    case PlyType::kInt32:
      return Load<int32_t>(p);
    case PlyType::kUint32:
      return Load<uint32_t>(p);
    case PlyType::kFloat32:
      return Load<float>(p);
    case PlyType::kFloat64:
      return Load<double>(p);
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool ascii = false;
  std::vector<PlyElement> elements;
  size_t data_offset = 0;
};

PlyHeader ParseHeader(const std::string& bytes, const std::string& path) {
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0) {
    throw InputError(path, "not a PLY file: expected 'ply' on the first line");
  }
  PlyHeader header;
  bool has_format = false;
  size_t pos = 0;
  int line_number = 0;
  for (;;) {
    const size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) throw InputError(path, "truncated header: no end_header line");
    const std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::vector<std::string> w = internal::SplitWords(line);
    const std::string where = StrCat("header line ", line_number);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info" || w[0] == "ply") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3) throw InputError(path, where + ": expected 'format TYPE VERSION'");
      if (w[1] == "ascii") {
        header.ascii = true;
      } else if (w[1] == "binary_little_endian") {
        header.ascii = false;
      } else if (w[1] == "binary_big_endian") {
        throw InputError(path,
                         "binary_big_endian PLY is not supported (convert it to little-endian)");
      } else {
        throw InputError(path, where + ": unknown format '" + w[1] + "'");
      }
      has_format = true;
    } else if (w[0] == "element") {
      uint64_t count = 0;
      if (w.size() != 3 || !internal::ParseUint64(w[2], &count)) {
        throw InputError(path, where + ": expected 'element NAME COUNT'");
      }
      header.elements.push_back({w[1], count, {}});
    } else if (w[0] == "property") {
      if (header.elements.empty()) throw InputError(path, where + ": property before any element");
      PlyProperty p;
      bool ok = false;
      if (w.size() == 5 && w[1] == "list") {
        p.is_list = true;
        ok = ParseType(w[2], &p.count_type) && ParseType(w[3], &p.type) && !IsFloat(p.count_type);
        p.name = w[4];
      } else if (w.size() == 3) {
        ok = ParseType(w[1], &p.type);
        p.name = w[2];
      }
      if (!ok) throw InputError(path, where + ": bad property '" + line + "'");
      header.elements.back().properties.push_back(p);
    } else {
      throw InputError(path, where + ": unknown keyword '" + w[0] + "'");
    }
  }
  if (!has_format) throw InputError(path, "header has no format line");
  header.data_offset = pos;
  return header;
}

// Reads PLY data values one by one from ASCII tokens or binary bytes.
class DataReader {
 public:
  DataReader(const std::string& bytes, size_t offset, bool ascii, const std::string& path)
      : bytes_(bytes), pos_(offset), ascii_(ascii), path_(path) {}

  double Next(PlyType type, const char* element, uint64_t index) {
    if (ascii_) {
      while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
      const size_t start = pos_;
      while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
        ++pos_;
      if (pos_ == start) Truncated(element, index);
      const std::string token = bytes_.substr(start, pos_ - start);
      double v = 0;
      char* end = nullptr;
      v = std::strtod(token.c_str(), &end);
      if (*end != '\0') {
        throw InputError(path_, StrCat(element, " ", index, ": '", token, "' is not a number"));
      }
      return v;
    }
    const size_t n = TypeSize(type);
    if (bytes_.size() - pos_ < n) Truncated(element, index);
    const double v = Decode(bytes_.data() + pos_, type);
    pos_ += n;
    return v;
  }
  // The length of a list: a whole number >= 0 (in an ASCII file any token is read as a number).
  uint64_t NextCount(PlyType type, const char* element, uint64_t index) {
    const double n = Next(type, element, index);
    // Below 2^53 every whole double is exact; the data ends long before such a list does.
    if (!(n >= 0 && n < 9007199254740992.0 && n == std::floor(n))) {
      throw InputError(path_,
                       StrCat(element, " ", index, ": list length ", n, " is not a count >= 0"));
    }
    return static_cast<uint64_t>(n);
  }
  // Bytes left, for checking counts before allocating.
  size_t Remaining() const { return bytes_.size() - pos_; }

 private:
  [[noreturn]] void Truncated(const char* element, uint64_t index) const {
    throw InputError(path_, StrCat("truncated: data ends inside ", element, " ", index));
  }

  const std::string& bytes_;
  size_t pos_;
  bool ascii_;
  const std::string& path_;
};

void SkipElement(const PlyElement& e, DataReader* reader) {
  // Without properties an element has no data, whatever its count says.
  if (e.properties.empty()) return;
  for (uint64_t i = 0; i < e.count; ++i) {
    for (const PlyProperty& p : e.properties) {
      if (p.is_list) {
        const uint64_t n = reader->NextCount(p.count_type, e.name.c_str(), i);
        for (uint64_t k = 0; k < n; ++k) reader->Next(p.type, e.name.c_str(), i);
      } else {
        reader->Next(p.type, e.name.c_str(), i);
      }
    }
  }
}

}  // namespace

void WritePly(const std::string& path, const PointCloud& cloud) {
  if (!cloud.IsConsistent()) {
    throw InputError(
        path, StrCat("cannot write: ", cloud.points.size(), " points but ", cloud.normals.size(),
                     " normals and ", cloud.colors.size(), " colours"));
  }
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by UrbanMVS\n";
  header += StrCat("element vertex ", cloud.size(), "\n");
  header += "property float x\nproperty float y\nproperty float z\n";
  if (cloud.HasNormals()) header += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.HasColors())
    header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "end_header\n";
  const size_t stride = 12 + (cloud.HasNormals() ? 12 : 0) + (cloud.HasColors() ? 3 : 0);
  std::string data(stride * cloud.size(), '\0');
  char* out = data.data();
  for (size_t i = 0; i < cloud.size(); ++i) {
    std::memcpy(out, cloud.points[i].data(), 12);
    out += 12;
    if (cloud.HasNormals()) {
      std::memcpy(out, cloud.normals[i].data(), 12);
      out += 12;
    }
    if (cloud.HasColors()) {
      std::memcpy(out, cloud.colors[i].data(), 3);
      out += 3;
    }
  }
  internal::AtomicFile file(path);
  file.Write(header);
  file.Write(data);
  file.Commit();
}

PointCloud ReadPly(const std::string& path) {
  const std::string bytes = internal::ReadFileBytes(path);
  const PlyHeader header = ParseHeader(bytes, path);
  DataReader reader(bytes, header.data_offset, header.ascii, path);
  for (const PlyElement& e : header.elements) {
    if (e.name != "vertex") {
      SkipElement(e, &reader);
      continue;
    }
    // Property positions of the fields we keep (-1 = absent).
    auto find = [&](const char* name) {
      for (size_t k = 0; k < e.properties.size(); ++k) {
        if (e.properties[k].name == name && !e.properties[k].is_list) return static_cast<int>(k);
      }
      return -1;
    };
    const int xyz[3] = {find("x"), find("y"), find("z")};
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
      throw InputError(path, "the vertex element has no x, y and z properties");
    }
    const int normal[3] = {find("nx"), find("ny"), find("nz")};
    const int color[3] = {find("red"), find("green"), find("blue")};
    const bool has_normals = normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0;
    const bool has_colors = color[0] >= 0 && color[1] >= 0 && color[2] >= 0;
    // The count is checked against the bytes left before anything is allocated. A binary vertex
    // takes at least the sizes of its properties (a list at least its count); an ASCII one at least
    // one character and one blank per property, except for the file's very last value.
    size_t min_bytes = 0;
    for (const PlyProperty& p : e.properties) {
      min_bytes += header.ascii ? 2 : p.is_list ? TypeSize(p.count_type) : TypeSize(p.type);
    }
    const size_t slack = header.ascii ? 1 : 0;
    if (e.count > (reader.Remaining() + slack) / min_bytes) {
      throw InputError(path,
                       StrCat("truncated: ", e.count, " vertices of at least ", min_bytes,
                              " bytes each, the file has ", reader.Remaining(), " bytes of data"));
    }
    PointCloud cloud;
    cloud.points.resize(e.count);
    if (has_normals) cloud.normals.resize(e.count);
    if (has_colors) cloud.colors.resize(e.count);
    std::vector<double> values(e.properties.size());
    for (uint64_t i = 0; i < e.count; ++i) {
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        if (p.is_list) {
          const uint64_t n = reader.NextCount(p.count_type, "vertex", i);
          for (uint64_t j = 0; j < n; ++j) reader.Next(p.type, "vertex", i);
        } else {
          values[k] = reader.Next(p.type, "vertex", i);
        }
      }
      // Coordinates and normals are stored as float: a double beyond its range is not finite.
      for (int a = 0; a < 3; ++a) {
        cloud.points[i][a] = static_cast<float>(values[xyz[a]]);
        if (!std::isfinite(cloud.points[i][a])) {
          throw InputError(path, StrCat("vertex ", i, " is not finite (", values[xyz[0]], ", ",
                                        values[xyz[1]], ", ", values[xyz[2]], ")"));
        }
        if (has_normals) {
          cloud.normals[i][a] = static_cast<float>(values[normal[a]]);
          if (!std::isfinite(cloud.normals[i][a])) {
            throw InputError(path, StrCat("vertex ", i, ": normal is not finite"));
          }
        }
        if (has_colors) {
          const double c =
              IsFloat(e.properties[color[a]].type) ? values[color[a]] * 255.0 : values[color[a]];
          if (std::isnan(c))
            throw InputError(path, StrCat("vertex ", i, ": colour is not a number"));
          cloud.colors[i][a] = static_cast<uint8_t>(std::clamp(std::round(c), 0.0, 255.0));
        }
      }
    }
    return cloud;
  }
  throw InputError(path, "no vertex element");
}

}  // namespace urbanmvs::io
