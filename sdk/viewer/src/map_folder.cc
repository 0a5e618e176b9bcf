#include "map_folder.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>

#include "json.h"  // eval's: the viewer writes the same little JSON as its reports
#include "lod.h"
#include "path_guard.h"
#include "png_encode.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/eval/depth_colormap.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/map/tile_map_options.h"

namespace fs = std::filesystem;

namespace urbanmvs::viewer::internal {
namespace {

using eval::internal::JsonNumber;
using eval::internal::JsonString;

constexpr const char* kManifest = "manifest.txt";
constexpr const char* kRunFile = "run.txt";
constexpr const char* kConfigFile = "config.yaml";
constexpr const char* kSeedStudyCsv = "seed_study.csv";
// Decoded tiles kept in memory: about 27 bytes a point, so 8 M points are some 200 MiB.
constexpr size_t kCachePoints = size_t{8} << 20;
// The index lists at most this many of the folder's files (tiles/ aside).
constexpr size_t kMaxListedFiles = 1000;
constexpr int kMaxListedDepth = 4;

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

bool IsDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

std::string ReadSmallText(const fs::path& p, size_t max_bytes) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::string text(max_bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(max_bytes));
  text.resize(static_cast<size_t>(in.gcount()));
  return text;
}

// Stems of the files in `dir` ending in `suffix` ("000042" of "000042.cost.bin").
std::set<std::string> Stems(const fs::path& dir, const std::string& suffix) {
  std::set<std::string> stems;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      stems.insert(name.substr(0, name.size() - suffix.size()));
  }
  return stems;
}

// The map frame of a run that has no manifest yet: its config's map.world_up.
map::MapFrame FrameOfConfig(const fs::path& config) {
  map::TileMapOptions options;
  if (Exists(config)) {
    try {
      io::Config::Load(config.string()).Read("map", &options);
    } catch (const std::exception& e) {
      LogWarning(StrCat("view: ", e.what(), " (the frames are shown with world_up -y)"));
    }
  }
  return map::LocalMapFrame(options.world_up);
}

TileSummary Summarize(const map::MapReader& reader, const map::TileId& id) {
  TileSummary s;
  s.id = id;
  s.size = reader.options().tile_size;
  s.x_min = id.x * s.size;
  s.y_min = id.y * s.size;
  try {
    const map::TileCloud tile = reader.ReadTile(id);
    s.voxels = static_cast<int64_t>(tile.cloud.size());
    s.points = tile.TotalCount();
    s.normals = tile.cloud.HasNormals();
    s.colors = tile.cloud.HasColors();
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (const Eigen::Vector3f& p : tile.cloud.points) {
      lo = std::min(lo, p.z());
      hi = std::max(hi, p.z());
    }
    if (s.voxels > 0) {
      s.z_min = lo;
      s.z_max = hi;
    }
  } catch (const std::exception& e) {
    s.error = e.what();
  }
  return s;
}

void AppendVector(std::string* out, const Eigen::Vector3d& v) {
  *out += "[" + JsonNumber(v.x()) + "," + JsonNumber(v.y()) + "," + JsonNumber(v.z()) + "]";
}

}  // namespace

struct MapFolder::Snapshot {
  std::shared_ptr<const map::MapReader> reader;  // null: no (readable) manifest
  std::string problem;                           // why there are no tiles
  map::MapFrame frame;
  bool complete = false;
  int next_frame = 0;
  double tile_size = 0, voxel_size = 0;
  std::vector<TileSummary> tiles;
};

MapFolder::MapFolder(const std::string& folder, std::shared_ptr<const FrameSource> frames)
    : frames_(std::move(frames)) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw InputError(folder, "no such folder");
  if (!fs::is_directory(folder, ec)) throw InputError(folder, "not a folder");
  root_ = fs::canonical(folder, ec);
  if (ec) throw InputError(folder, "cannot resolve the path: " + ec.message());

  const bool map = Exists(root_ / kManifest) || Exists(root_ / kRunFile);
  const bool previews = IsDir(root_ / "preview") || IsDir(root_ / "cost") || IsDir(root_ / "depth");
  bool study = Exists(root_ / kSeedStudyCsv);
  for (fs::directory_iterator it(root_, ec), end; !ec && !study && it != end; it.increment(ec))
    study = it->is_directory() && Exists(it->path() / kSeedStudyCsv);
  if (!map && !previews && !study) {
    std::string hint;
    if (Exists(root_ / "pointcloud_map_metadata.yaml") && Exists(root_.parent_path() / kManifest))
      hint = StrCat(" (it holds the exported tiles of the map in ", root_.parent_path().string(),
                    ": view that folder)");
    throw InputError(folder,
                     "not a map folder: no manifest.txt or run.txt (urbanmvs reconstruct), "
                     "no preview/, depth/ or cost/ (urbanmvs depth), no seed_study.csv "
                     "(urbanmvs seed-study)" +
                         hint);
  }

  // The frames: from the run's FrameSource, else the names the previews carry.
  if (frames_ != nullptr) {
    for (int i = 0; i < frames_->size(); ++i) {
      const urbanmvs::Frame f = frames_->Info(i);
      frame_entries_.push_back({fs::path(f.name).stem().string(), f.index, true});
    }
    frames_from_ = frames_->Source();
  } else {
    std::set<std::string> names = Stems(root_ / "preview", ".png");
    for (const std::string& s : Stems(root_ / "cost", ".cost.bin")) names.insert(s);
    for (const std::string& s : Stems(root_ / "depth", ".depth.bin")) names.insert(s);
    for (const std::string& name : names) frame_entries_.push_back({name, -1, false});
    if (!names.empty()) frames_from_ = "the previews in this folder (no poses)";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  Refresh();
}

void MapFolder::Refresh() {
  const fs::path manifest = root_ / kManifest;
  std::error_code ec;
  const fs::file_time_type time = fs::last_write_time(manifest, ec);
  if (snapshot_ != nullptr && !ec && manifest_time_ && *manifest_time_ == time) return;
  if (snapshot_ != nullptr && ec && !manifest_time_) return;  // still no manifest
  auto s = std::make_shared<Snapshot>();
  if (ec) {
    manifest_time_.reset();
    s->frame = FrameOfConfig(root_ / kConfigFile);
    if (Exists(root_ / kRunFile)) s->problem = "the run has not checkpointed yet: no tiles to show";
  } else {
    manifest_time_ = time;
    try {
      s->reader = std::make_shared<const map::MapReader>(root_.string());
      s->frame = s->reader->frame();
      s->complete = s->reader->complete();
      s->next_frame = s->reader->next_frame();
      s->tile_size = s->reader->options().tile_size;
      s->voxel_size = s->reader->options().voxel_size;
      const std::vector<map::TileId> ids = s->reader->Tiles();
      s->tiles.resize(ids.size());
      if (ids.size() > 64) LogInfo(StrCat("view: reading ", ids.size(), " tiles"));
      ParallelFor(0, static_cast<int>(ids.size()),
                  [&](int i) { s->tiles[i] = Summarize(*s->reader, ids[i]); });
      for (const TileSummary& t : s->tiles)
        if (!t.error.empty()) LogWarning("view: " + t.error);
    } catch (const std::exception& e) {
      s->reader.reset();
      s->problem = e.what();
      s->frame = FrameOfConfig(root_ / kConfigFile);
      LogWarning(StrCat("view: ", e.what()));
    }
  }
  snapshot_ = std::move(s);
  cache_.clear();
  cached_points_ = 0;
}

std::optional<fs::path> MapFolder::Under(const std::string& relative) const {
  fs::path resolved;
  if (ResolveUnder(root_, relative, &resolved) != PathCheck::kOk) return std::nullopt;
  return resolved;
}

std::string MapFolder::IndexJson() {
  std::shared_ptr<const Snapshot> s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Refresh();
    s = snapshot_;
  }
  std::string j = "{\"folder\":" + JsonString(root_.string());
  j += ",\"name\":" + JsonString(root_.filename().string());

  // --- The map --------------------------------------------------------------------------------
  j += ",\"map\":";
  if (s->reader == nullptr && s->problem.empty()) {
    j += "null";
  } else {
    j += "{\"readable\":" + std::string(s->reader ? "true" : "false");
    j += ",\"problem\":" + JsonString(s->problem);
    j += ",\"complete\":" + std::string(s->complete ? "true" : "false");
    j += ",\"next_frame\":" + std::to_string(s->next_frame);
    j += ",\"tile_size\":" + JsonNumber(s->tile_size);
    j += ",\"voxel_size\":" + JsonNumber(s->voxel_size);
    j += ",\"georeferenced\":" + std::string(s->frame.georeferenced ? "true" : "false");
    j += ",\"tiles\":[";
    for (size_t i = 0; i < s->tiles.size(); ++i) {
      const TileSummary& t = s->tiles[i];
      if (i) j += ",";
      j += "{\"x\":" + std::to_string(t.id.x) + ",\"y\":" + std::to_string(t.id.y);
      j += ",\"x_min\":" + JsonNumber(t.x_min) + ",\"y_min\":" + JsonNumber(t.y_min);
      j += ",\"size\":" + JsonNumber(t.size) + ",\"z_min\":" + JsonNumber(t.z_min);
      j += ",\"z_max\":" + JsonNumber(t.z_max) + ",\"voxels\":" + std::to_string(t.voxels);
      j += ",\"points\":" + std::to_string(t.points);
      j += ",\"normals\":" + std::string(t.normals ? "true" : "false");
      j += ",\"colors\":" + std::string(t.colors ? "true" : "false");
      j += ",\"error\":" + JsonString(t.error) + "}";
    }
    j += "]}";
  }

  // --- The frames -----------------------------------------------------------------------------
  j += ",\"frames_from\":" + JsonString(frames_from_);
  j += ",\"frames\":[";
  for (size_t i = 0; i < frame_entries_.size(); ++i) {
    const FrameEntry& e = frame_entries_[i];
    if (i) j += ",";
    j += "{\"name\":" + JsonString(e.name) + ",\"index\":" + std::to_string(e.index);
    const bool in_map =
        s->reader != nullptr && (s->complete || static_cast<int>(i) < s->next_frame);
    j += ",\"in_map\":" + std::string(in_map ? "true" : "false");
    if (e.has_pose) {
      const urbanmvs::Frame f = frames_->Info(static_cast<int>(i));
      const Pose T_map_camera = s->frame.T_map_world * f.T_world_camera;
      j += ",\"center\":";
      AppendVector(&j, T_map_camera.translation());
      j += ",\"rotation\":[";  // R_map_camera, row-major
      const Eigen::Matrix3d R = T_map_camera.rotation();
      for (int k = 0; k < 9; ++k) j += (k ? "," : "") + JsonNumber(R(k / 3, k % 3));
      j += "],\"camera\":{\"width\":" + std::to_string(f.camera.width) +
           ",\"height\":" + std::to_string(f.camera.height) + ",\"fx\":" + JsonNumber(f.camera.fx) +
           ",\"fy\":" + JsonNumber(f.camera.fy) + ",\"cx\":" + JsonNumber(f.camera.cx) +
           ",\"cy\":" + JsonNumber(f.camera.cy) + "}";
    }
    const std::string base = "/api/frame/" + std::to_string(i);
    const bool depth = Exists(root_ / "preview" / (e.name + ".png")) ||
                       Exists(root_ / "depth" / (e.name + ".png")) ||
                       Exists(root_ / "depth" / (e.name + ".depth.bin"));
    const bool cost = Exists(root_ / "cost" / (e.name + ".cost.bin"));
    j += ",\"image\":" + (frames_ != nullptr ? JsonString(base + "/image.png") : "null");
    j += ",\"depth\":" + (depth ? JsonString(base + "/depth.png") : "null");
    j += ",\"cost\":" + (cost ? JsonString(base + "/cost.png") : "null") + "}";
  }
  j += "]";

  // --- Seed studies (this folder or one below) ------------------------------------------------
  j += ",\"seed_studies\":[";
  std::vector<std::string> studies;
  if (Exists(root_ / kSeedStudyCsv)) studies.push_back("");
  std::error_code ec;
  std::vector<std::string> below;
  for (fs::directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory() && Exists(it->path() / kSeedStudyCsv))
      below.push_back(it->path().filename().string() + "/");
  }
  std::sort(below.begin(), below.end());
  studies.insert(studies.end(), below.begin(), below.end());
  for (size_t i = 0; i < studies.size(); ++i) {
    const std::string& d = studies[i];
    if (i) j += ",";
    j += "{\"folder\":" + JsonString(d) + ",\"table\":" + JsonString("/files/" + d + kSeedStudyCsv);
    j += ",\"plot\":" + (Under(d + "seed_study.png") ? JsonString("/files/" + d + "seed_study.png")
                                                     : std::string("null"));
    j += ",\"options\":" +
         (Under(d + "seed_study.yaml") ? JsonString("/files/" + d + "seed_study.yaml")
                                       : std::string("null")) +
         "}";
  }
  j += "]";

  // --- What made the map, and the folder's files ----------------------------------------------
  j += ",\"run\":" + JsonString(ReadSmallText(root_ / kRunFile, 4096));
  j += ",\"files\":[";
  size_t listed = 0;
  bool truncated = false;
  fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, ec);
  for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(root_);
    if (it.depth() == 0 && it->is_directory() && rel == "tiles") {
      it.disable_recursion_pending();  // the tile map's own files: the tiles above show them
      continue;
    }
    if (it.depth() >= kMaxListedDepth) it.disable_recursion_pending();
    if (!it->is_regular_file() || !Under(rel.generic_string())) continue;
    if (listed == kMaxListedFiles) {
      truncated = true;
      break;
    }
    std::error_code size_ec;
    const uintmax_t bytes = it->file_size(size_ec);
    j += (listed++ ? ",{\"path\":" : "{\"path\":") + JsonString(rel.generic_string()) +
         ",\"bytes\":" + std::to_string(size_ec ? 0 : bytes) + "}";
  }
  j += "],\"files_truncated\":" + std::string(truncated ? "true" : "false") + "}";
  return j;
}

std::shared_ptr<const map::TileCloud> MapFolder::Tile(const map::TileId& id, std::string* error) {
  std::shared_ptr<const Snapshot> s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if (it->first != id) continue;
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front().second;
    }
    s = snapshot_;
  }
  if (s->reader == nullptr) {
    *error = s->problem.empty() ? "the folder holds no map" : s->problem;
    return nullptr;
  }
  const bool known = std::any_of(s->tiles.begin(), s->tiles.end(),
                                 [&](const TileSummary& t) { return t.id == id; });
  if (!known) {
    *error = StrCat("the map has no tile (", id.x, ", ", id.y, ")");
    return nullptr;
  }
  std::shared_ptr<const map::TileCloud> tile;
  try {
    tile = std::make_shared<const map::TileCloud>(s->reader->ReadTile(id));
  } catch (const std::exception& e) {
    *error = e.what();  // e.g. a tile file a later checkpoint of a running map replaced
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (snapshot_ != s) return tile;  // the map changed meanwhile: serve it, do not cache it
  cache_.emplace_front(id, tile);
  cached_points_ += tile->cloud.size();
  while (cached_points_ > kCachePoints && cache_.size() > 1) {
    cached_points_ -= cache_.back().second->cloud.size();
    cache_.pop_back();
  }
  return tile;
}

std::optional<std::string> MapFolder::TileLod(int x, int y, double voxel, std::string* error) {
  const std::shared_ptr<const map::TileCloud> tile = Tile({x, y}, error);
  if (tile == nullptr) return std::nullopt;
  double map_voxel;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    map_voxel = snapshot_->voxel_size;
  }
  const double level = std::max(voxel, map_voxel);
  return EncodePoints(VoxelSubsample(*tile, level, map_voxel), static_cast<float>(level));
}

const MapFolder::FrameEntry* MapFolder::Frame(int i, std::string* error) const {
  if (i < 0 || i >= static_cast<int>(frame_entries_.size())) {
    *error = StrCat("no frame ", i, " (", frame_entries_.size(), " frames)");
    return nullptr;
  }
  return &frame_entries_[i];
}

std::optional<std::string> MapFolder::FrameImage(int i, std::string* error) {
  const FrameEntry* e = Frame(i, error);
  if (e == nullptr) return std::nullopt;
  if (frames_ == nullptr) {
    *error = "the frames' images are not known: the folder does not say what it was made from";
    return std::nullopt;
  }
  try {
    ImageU8 image;
    {
      std::lock_guard<std::mutex> lock(frames_mutex_);
      image = frames_->Load(i).image;
    }
    return EncodePng(image);
  } catch (const std::exception& ex) {
    *error = ex.what();
    return std::nullopt;
  }
}

std::optional<std::string> MapFolder::FrameDepth(int i, std::string* error) {
  const FrameEntry* e = Frame(i, error);
  if (e == nullptr) return std::nullopt;
  try {
    // `urbanmvs depth`'s own preview (Turbo, 1-80 m) as it is; else its depth map in those colours.
    if (const auto preview = Under("preview/" + e->name + ".png"))
      return EncodePng(io::ReadImage(preview->string()));
    ImageF depth;
    if (const auto png = Under("depth/" + e->name + ".png")) {
      depth = io::ReadDepthPng(png->string());
    } else if (const auto bin = Under("depth/" + e->name + ".depth.bin")) {
      depth = io::ReadColmapDepthMap(bin->string());
    } else {
      *error = "no depth map of frame " + e->name +
               " in the folder (reconstruct --previews or urbanmvs depth writes them)";
      return std::nullopt;
    }
    return EncodePng(eval::ColorizeDepth(depth, 1.0, 80.0));
  } catch (const std::exception& ex) {
    *error = ex.what();
    return std::nullopt;
  }
}

std::optional<std::string> MapFolder::FrameCost(int i, std::string* error) {
  const FrameEntry* e = Frame(i, error);
  if (e == nullptr) return std::nullopt;
  const auto bin = Under("cost/" + e->name + ".cost.bin");
  if (!bin) {
    *error = "no cost map of frame " + e->name +
             " in the folder (reconstruct --previews or urbanmvs depth writes them)";
    return std::nullopt;
  }
  try {
    // 1 - NCC: 0 (a perfect match) dark blue to 1 and above (no correlation) dark red; black where
    // the map has no value.
    const ImageF cost = io::ReadColmapArray(bin->string());
    ImageU8 rgb(cost.width(), cost.height(), 3, 0);
    for (int y = 0; y < cost.height(); ++y) {
      for (int x = 0; x < cost.width(); ++x) {
        const float c = cost(x, y, 0);
        if (!std::isfinite(c) || c < 0) continue;
        const auto t = eval::TurboColor(std::min(1.0f, c));
        for (int k = 0; k < 3; ++k) rgb(x, y, k) = t[k];
      }
    }
    return EncodePng(rgb);
  } catch (const std::exception& ex) {
    *error = ex.what();
    return std::nullopt;
  }
}

}  // namespace urbanmvs::viewer::internal
