#include "manifest.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::map::internal {
namespace {

constexpr const char* kFormat = "urbanmvs-tile-map";
constexpr int kVersion = 1;

// Doubles with all their digits, so that a manifest read back compares equal.
std::string Exact(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

class LineParser {
 public:
  LineParser(const std::string& text, const std::string& path) : in_(text), path_(path) {}

  // The next non-empty line split into words; its first word must be `key`.
  std::istringstream Expect(const char* key) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::istringstream words(line);
      std::string word;
      words >> word;
      if (word != key) Fail(StrCat("expected '", key, "', found '", word, "'"));
      return words;
    }
    Fail(StrCat("truncated: '", key, "' is missing"));
  }
  template <typename T>
  T Read(std::istringstream& words, const char* what) {
    T value{};
    if (!(words >> value)) Fail(StrCat("'", what, "' is not a valid value"));
    return value;
  }
  void End(std::istringstream& words) {
    std::string extra;
    if (words >> extra) Fail(StrCat("unexpected '", extra, "'"));
  }
  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(path_, StrCat("line ", line_number_, ": ", problem));
  }

 private:
  std::istringstream in_;
  std::string path_;
  int line_number_ = 0;
};

// A relative path that stays in the map folder.
bool IsInsideFolder(const std::string& file) {
  return !file.empty() && file[0] != '/' && file.find("..") == std::string::npos;
}

}  // namespace

std::string FormatManifest(const Manifest& m) {
  std::ostringstream s;
  s << kFormat << " " << kVersion << "\n";
  s << "tile_size " << Exact(m.tile_size) << "\n";
  s << "voxel_size " << Exact(m.voxel_size) << "\n";
  s << "world_up " << ToString(m.world_up) << "\n";
  s << "T_map_world";
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) s << " " << Exact(m.frame.T_map_world.matrix()(r, c));
  }
  s << "\n";
  s << "georeferenced " << (m.frame.georeferenced ? 1 : 0);
  if (m.frame.georeferenced) {
    s << " " << Exact(m.frame.origin.latitude) << " " << Exact(m.frame.origin.longitude) << " "
      << Exact(m.frame.origin.altitude);
  }
  s << "\n";
  s << "next_frame " << m.next_frame << "\n";
  s << "complete " << (m.complete ? 1 : 0) << "\n";
  s << "next_generation " << m.next_generation << "\n";
  if (m.state_file.empty()) {
    s << "state -\n";
  } else {
    s << "state " << m.state_file << " " << m.state_bytes << " " << m.state_crc << "\n";
  }
  s << "tiles " << m.tiles.size() << "\n";
  for (const ManifestTile& t : m.tiles) {
    s << "tile " << t.id.x << " " << t.id.y << " " << t.file << " " << t.voxels << " " << t.bytes
      << " " << t.crc << "\n";
  }
  s << "end\n";
  return s.str();
}

Manifest ParseManifest(const std::string& text, const std::string& path) {
  LineParser p(text, path);
  Manifest m;
  {
    auto w = p.Expect(kFormat);
    if (const int version = p.Read<int>(w, "version"); version != kVersion) {
      p.Fail(StrCat("format version ", version, " is not supported (expected ", kVersion, ")"));
    }
    p.End(w);
  }
  {
    auto w = p.Expect("tile_size");
    m.tile_size = p.Read<double>(w, "tile_size");
    p.End(w);
  }
  {
    auto w = p.Expect("voxel_size");
    m.voxel_size = p.Read<double>(w, "voxel_size");
    p.End(w);
  }
  if (!(m.tile_size > 0 && m.voxel_size > 0 && std::isfinite(m.tile_size))) {
    p.Fail("tile_size and voxel_size must be positive");
  }
  {
    auto w = p.Expect("world_up");
    const std::string up = p.Read<std::string>(w, "world_up");
    if (!FromString(up, &m.world_up)) p.Fail(StrCat("unknown world_up '", up, "'"));
    p.End(w);
  }
  {
    auto w = p.Expect("T_map_world");
    m.frame.T_map_world = Pose::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        m.frame.T_map_world.matrix()(r, c) = p.Read<double>(w, "T_map_world");
    }
    p.End(w);
    if (!IsValidPose(m.frame.T_map_world, 1e-6)) p.Fail("T_map_world is not a rigid transform");
  }
  {
    auto w = p.Expect("georeferenced");
    m.frame.georeferenced = p.Read<int>(w, "georeferenced") != 0;
    if (m.frame.georeferenced) {
      m.frame.origin.latitude = p.Read<double>(w, "latitude");
      m.frame.origin.longitude = p.Read<double>(w, "longitude");
      m.frame.origin.altitude = p.Read<double>(w, "altitude");
    }
    p.End(w);
  }
  {
    auto w = p.Expect("next_frame");
    m.next_frame = p.Read<int>(w, "next_frame");
    if (m.next_frame < 0) p.Fail("next_frame is negative");
    p.End(w);
  }
  {
    auto w = p.Expect("complete");
    m.complete = p.Read<int>(w, "complete") != 0;
    p.End(w);
  }
  {
    auto w = p.Expect("next_generation");
    m.next_generation = p.Read<uint64_t>(w, "next_generation");
    p.End(w);
  }
  {
    auto w = p.Expect("state");
    const std::string file = p.Read<std::string>(w, "state file");
    if (file != "-") {
      if (!IsInsideFolder(file)) p.Fail(StrCat("state file '", file, "' leaves the map folder"));
      m.state_file = file;
      m.state_bytes = p.Read<uint64_t>(w, "state bytes");
      m.state_crc = p.Read<uint32_t>(w, "state crc");
    }
    p.End(w);
  }
  size_t count = 0;
  {
    auto w = p.Expect("tiles");
    count = p.Read<size_t>(w, "tiles");
    p.End(w);
  }
  for (size_t i = 0; i < count; ++i) {
    auto w = p.Expect("tile");
    ManifestTile t;
    t.id.x = p.Read<int>(w, "tile x");
    t.id.y = p.Read<int>(w, "tile y");
    t.file = p.Read<std::string>(w, "tile file");
    t.voxels = p.Read<uint64_t>(w, "tile voxels");
    t.bytes = p.Read<uint64_t>(w, "tile bytes");
    t.crc = p.Read<uint32_t>(w, "tile crc");
    p.End(w);
    if (!IsInsideFolder(t.file)) p.Fail(StrCat("tile file '", t.file, "' leaves the map folder"));
    if (!m.tiles.empty() && !(m.tiles.back().id < t.id)) p.Fail("tiles are not sorted");
    m.tiles.push_back(t);
  }
  auto w = p.Expect("end");
  p.End(w);
  return m;
}

}  // namespace urbanmvs::map::internal
