#include "urbanmvs/map/tile_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <stdexcept>

#include "atomic_file.h"
#include "crc32.h"
#include "disk_space.h"
#include "manifest.h"
#include "tile_store.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/map/map_metadata.h"
#include "voxel_chunk.h"
#include "voxel_table.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {

uint64_t TileCloud::TotalCount() const {
  return std::accumulate(counts.begin(), counts.end(), uint64_t{0});
}

namespace {

// What the map knows about one tile: its voxels in memory (if loaded) and its newest file.
struct TileRecord {
  std::unique_ptr<internal::VoxelTable> memory;
  size_t memory_bytes = 0;  // accounted in resident_bytes
  bool dirty = false;       // memory holds points its file does not
  uint64_t last_touch = 0;
  internal::ManifestTile file;  // the newest file ("" = none yet)
  std::string committed_file;   // the file the manifest names ("" = none)
};

bool SamePose(const Pose& a, const Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() <= 1e-9;
}

int64_t FloorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

struct TileMap::Impl {
  std::string dir;
  TileMapOptions options;
  MapFrame frame;
  int voxels_per_tile = 0;
  size_t budget_bytes = 0;
  std::map<TileId, TileRecord> tiles;
  uint64_t touch_clock = 0;
  uint64_t next_generation = 0;
  std::string committed_state_file;
  bool resumed = false;
  bool has_commit = false;  // a manifest of this map is on disk (resumed, or committed since)
  int next_frame = 0;       // of the last commit
  std::string resume_state;
  bool finalized = false;
  TileMapStats stats;
  FaultHook hook;

  std::string Path(const std::string& relative) const {
    return (fs::path(dir) / relative).string();
  }
  void Hook(const std::string& point) const {
    if (hook) hook(point);
  }
  internal::AtomicHook HookFor(const std::string& prefix) const {
    if (!hook) return nullptr;
    return [this, prefix](const std::string& point) { hook(prefix + "_" + point); };
  }

  void Open(OpenMode mode);
  void SetResident(TileRecord& r) {
    const size_t now = r.memory ? r.memory->MemoryBytes() : 0;
    stats.resident_bytes = stats.resident_bytes - r.memory_bytes + now;
    r.memory_bytes = now;
    stats.peak_resident_bytes = std::max(stats.peak_resident_bytes, stats.resident_bytes);
  }
  void CountTilesInMemory() {
    stats.tiles_in_memory = 0;
    for (const auto& [id, r] : tiles) stats.tiles_in_memory += r.memory != nullptr;
  }
  void Load(const TileId& id, TileRecord& r);
  void WriteTile(const TileId& id, TileRecord& r);
  void EnforceBudget();
  void Commit(int next, bool complete, const std::string& state);
  // Rethrows a failed write (a full disk, most likely) naming the disk and what the folder still
  // holds: the last commit, which no failed write touches.
  [[noreturn]] void FailWrite(const internal::WriteError& e) const;
};

void TileMap::Impl::Open(OpenMode mode) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / internal::kTileFolder, ec);
  if (ec) throw InputError(dir, "cannot create the map folder: " + ec.message());
  const std::string manifest_path = Path(internal::kManifestName);
  const bool has_manifest = fs::exists(manifest_path, ec);
  if (has_manifest && mode == OpenMode::kCreate) {
    throw InputError(manifest_path,
                     "the folder already holds a map; resume it or overwrite it, or choose another "
                     "folder");
  }
  if (!has_manifest || mode == OpenMode::kOverwrite) {
    internal::RemoveMapFiles(dir, {}, true);
    return;
  }
  const internal::Manifest m =
      internal::ParseManifest(internal::ReadWholeFile(manifest_path), manifest_path);
  if (m.tile_size != options.tile_size) {
    throw InputError(manifest_path, StrCat("tile_size is ", options.tile_size,
                                           " m in the options but ", m.tile_size, " m in the map"));
  }
  if (m.voxel_size != options.voxel_size) {
    throw InputError(manifest_path,
                     StrCat("voxel_size is ", options.voxel_size, " m in the options but ",
                            m.voxel_size, " m in the map"));
  }
  if (!SamePose(m.frame.T_map_world, frame.T_map_world) ||
      m.frame.georeferenced != frame.georeferenced ||
      (frame.georeferenced &&
       (std::abs(m.frame.origin.latitude - frame.origin.latitude) > 1e-12 ||
        std::abs(m.frame.origin.longitude - frame.origin.longitude) > 1e-12 ||
        std::abs(m.frame.origin.altitude - frame.origin.altitude) > 1e-9))) {
    throw InputError(manifest_path, "the map frame differs from the one the map was built in");
  }
  std::vector<std::string> keep;
  for (const internal::ManifestTile& t : m.tiles) {
    const std::string path = Path(t.file);
    const auto size = fs::file_size(path, ec);
    if (ec || size != t.bytes) {
      throw InputError(path, ec ? "missing (the manifest names it)"
                                : StrCat("is ", size, " bytes, the manifest says ", t.bytes));
    }
    TileRecord r;
    r.file = t;
    r.committed_file = t.file;
    tiles.emplace(t.id, std::move(r));
    keep.push_back(t.file);
    stats.voxels += static_cast<int64_t>(t.voxels);
  }
  if (!m.state_file.empty()) {
    const std::string path = Path(m.state_file);
    resume_state = internal::ReadWholeFile(path);
    if (resume_state.size() != m.state_bytes ||
        internal::Crc32(resume_state.data(), resume_state.size()) != m.state_crc) {
      throw InputError(path, "corrupt: size or checksum differs from the manifest's");
    }
    committed_state_file = m.state_file;
    keep.push_back(m.state_file);
  }
  internal::RemoveMapFiles(dir, keep, false);
  next_generation = m.next_generation;
  next_frame = m.next_frame;
  resumed = true;
  has_commit = true;
  stats.tiles = static_cast<int64_t>(tiles.size());
}

void TileMap::Impl::Load(const TileId& id, TileRecord& r) {
  r.memory = std::make_unique<internal::VoxelTable>();
  if (!r.file.file.empty()) {
    const std::string path = Path(r.file.file);
    internal::DecodeChunks(internal::ReadWholeFile(path), path, id, options.tile_size,
                           options.voxel_size, r.memory.get());
    stats.reloads++;
  }
}

void TileMap::Impl::WriteTile(const TileId& id, TileRecord& r) {
  const Timer timer;
  const std::string relative = internal::TileFileName(id, next_generation++);
  const std::string bytes =
      internal::EncodeChunk(id, options.tile_size, options.voxel_size, *r.memory);
  internal::WriteFileAtomically(Path(relative), bytes, HookFor("tile"));
  Hook("tile_renamed");
  // An uncommitted older generation is garbage now; the committed one stays until the next
  // manifest no longer names it.
  if (!r.file.file.empty() && r.file.file != r.committed_file) {
    std::error_code ec;
    fs::remove(Path(r.file.file), ec);
  }
  r.file.id = id;
  r.file.file = relative;
  r.file.voxels = r.memory->size();
  r.file.bytes = bytes.size();
  r.file.crc = internal::Crc32(bytes.data(), bytes.size());
  r.dirty = false;
  stats.flushes++;
  stats.bytes_written += static_cast<int64_t>(bytes.size());
  stats.write_seconds += timer.Seconds();
}

void TileMap::Impl::EnforceBudget() {
  while (stats.resident_bytes > budget_bytes) {
    // The least recently touched tile in memory goes to disk.
    TileRecord* victim = nullptr;
    TileId victim_id;
    for (auto& [id, r] : tiles) {
      if (r.memory && (victim == nullptr || r.last_touch < victim->last_touch)) {
        victim = &r;
        victim_id = id;
      }
    }
    if (victim == nullptr) return;
    if (victim->dirty) WriteTile(victim_id, *victim);
    victim->memory.reset();
    SetResident(*victim);
  }
}

void TileMap::Impl::Commit(int next, bool complete, const std::string& state) {
  std::string state_file;
  uint32_t state_crc = 0;
  if (!state.empty()) {
    state_file = internal::StateFileName(next_generation++);
    internal::WriteFileAtomically(Path(state_file), state, HookFor("state"));
    state_crc = internal::Crc32(state.data(), state.size());
    Hook("state_written");
  }
  // A state file no manifest will name is garbage (the tile files written stay: they hold the
  // tiles' voxels, and a later commit names them).
  auto remove_state = [&] {
    std::error_code ec;
    if (!state_file.empty()) fs::remove(Path(state_file), ec);
  };
  try {
    for (auto& [id, r] : tiles) {
      if (r.memory && r.dirty) WriteTile(id, r);
    }
  } catch (const internal::WriteError&) {
    remove_state();
    throw;
  }
  internal::Manifest m;
  m.tile_size = options.tile_size;
  m.voxel_size = options.voxel_size;
  m.world_up = options.world_up;
  m.frame = frame;
  m.next_frame = next;
  m.complete = complete;
  m.next_generation = next_generation;
  m.state_file = state_file;
  m.state_bytes = state.size();
  m.state_crc = state_crc;
  for (const auto& [id, r] : tiles) {
    if (!r.file.file.empty()) m.tiles.push_back(r.file);
  }
  Hook("before_manifest");
  try {
    internal::WriteFileAtomically(Path(internal::kManifestName), internal::FormatManifest(m),
                                  HookFor("manifest"));
  } catch (const internal::WriteError&) {
    remove_state();
    throw;
  }
  Hook("manifest_written");
  // Committed: the files the previous manifest named and this one does not are garbage.
  std::error_code ec;
  for (auto& [id, r] : tiles) {
    if (!r.committed_file.empty() && r.committed_file != r.file.file) {
      fs::remove(Path(r.committed_file), ec);
    }
    r.committed_file = r.file.file;
  }
  if (!committed_state_file.empty() && committed_state_file != state_file) {
    fs::remove(Path(committed_state_file), ec);
  }
  committed_state_file = state_file;
  next_frame = next;
  has_commit = true;
  stats.checkpoints++;
}

void TileMap::Impl::FailWrite(const internal::WriteError& e) const {
  const std::string kept =
      !has_commit      ? StrCat("nothing was checkpointed yet: ", dir, " holds no map")
      : next_frame > 0 ? StrCat("the map in ", dir, " is intact at its last complete checkpoint, ",
                                "frames 0 to ", next_frame - 1, ": resume it once there is space")
                       : StrCat("the map in ", dir,
                                " is intact at its last complete checkpoint, which holds no frame");
  throw InputError(e.source(), StrCat(e.problem(), " (", internal::DescribeDisk(dir), "); ", kept));
}

TileMap::TileMap(const std::string& directory, const TileMapOptions& options, const MapFrame& frame,
                 OpenMode mode)
    : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("TileMapOptions: " + error);
  if (!IsValidPose(frame.T_map_world, 1e-6)) {
    throw std::invalid_argument("MapFrame: T_map_world is not a rigid transform");
  }
  Impl& s = *impl_;
  s.dir = directory;
  s.options = options;
  s.frame = frame;
  s.voxels_per_tile = static_cast<int>(std::lround(options.tile_size / options.voxel_size));
  s.budget_bytes = static_cast<size_t>(options.memory_budget_mb * 1024.0 * 1024.0);
  s.Open(mode);
}

TileMap::~TileMap() = default;

bool TileMap::resumed() const { return impl_->resumed; }
int TileMap::next_frame() const { return impl_->next_frame; }
const std::string& TileMap::resume_state() const { return impl_->resume_state; }
bool TileMap::finalized() const { return impl_->finalized; }
const TileMapStats& TileMap::stats() const { return impl_->stats; }
const TileMapOptions& TileMap::options() const { return impl_->options; }
const MapFrame& TileMap::frame() const { return impl_->frame; }
const std::string& TileMap::directory() const { return impl_->dir; }
void TileMap::SetFaultHookForTesting(FaultHook hook) { impl_->hook = std::move(hook); }

TileId TileMap::TileOf(const Eigen::Vector3d& p) const {
  const double v = impl_->options.voxel_size;
  const int64_t n = impl_->voxels_per_tile;
  return {static_cast<int>(FloorDiv(static_cast<int64_t>(std::floor(p.x() / v)), n)),
          static_cast<int>(FloorDiv(static_cast<int64_t>(std::floor(p.y() / v)), n))};
}

void TileMap::Insert(const PointCloud& cloud) {
  Impl& s = *impl_;
  if (s.finalized) throw std::logic_error("TileMap::Insert after Finalize");
  if (!cloud.IsConsistent()) {
    throw std::invalid_argument("TileMap::Insert: normals/colors do not match the points");
  }
  const size_t n = cloud.size();
  if (n == 0) return;
  const double v = s.options.voxel_size;
  const int64_t per_tile = s.voxels_per_tile;
  // A voxel index must fit the tile and z fields (int32 tiles and z voxels) with a wide margin.
  const double max_index = 1e9;
  struct Placed {
    TileId tile;
    uint64_t key;
    Eigen::Vector3d map;
  };
  // Each point's tile and voxel, in parallel; a bad point is reported after, the first one by
  // index, as a serial loop would.
  std::vector<Placed> placed(n);
  constexpr size_t kChunk = 8192;
  const int chunks = static_cast<int>((n + kChunk - 1) / kChunk);
  std::vector<size_t> first_bad(chunks, n);
  ParallelFor(0, chunks, [&](int c) {
    for (size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      const Eigen::Vector3d p = s.frame.T_map_world * cloud.points[i].cast<double>();
      const double fx = std::floor(p.x() / v), fy = std::floor(p.y() / v),
                   fz = std::floor(p.z() / v);
      if (!p.allFinite() || std::abs(fx) > max_index || std::abs(fy) > max_index ||
          std::abs(fz) > max_index) {
        first_bad[c] = i;
        return;
      }
      const int64_t vx = static_cast<int64_t>(fx), vy = static_cast<int64_t>(fy);
      const int64_t tx = FloorDiv(vx, per_tile), ty = FloorDiv(vy, per_tile);
      Placed& q = placed[i];
      q.tile = {static_cast<int>(tx), static_cast<int>(ty)};
      q.key = internal::VoxelKey(static_cast<int>(vx - tx * per_tile),
                                 static_cast<int>(vy - ty * per_tile), static_cast<int32_t>(fz));
      q.map = p;
    }
  });
  const size_t bad = *std::min_element(first_bad.begin(), first_bad.end());
  if (bad < n) {
    const Eigen::Vector3d p = s.frame.T_map_world * cloud.points[bad].cast<double>();
    if (!p.allFinite())
      throw InputError("TileMap::Insert", StrCat("point ", bad, " is not finite"));
    throw InputError("TileMap::Insert", StrCat("point ", bad, " (", p.transpose(),
                                               ") is too far from the map origin"));
  }
  // The points of each tile (a frame touches a few), tiles in ascending order, points in input
  // order.
  std::vector<TileId> ids;
  std::map<TileId, uint32_t> index_of;
  std::vector<uint32_t> tile_of(n);
  for (size_t i = 0, last = 0; i < n; ++i) {
    if (ids.empty() || !(ids[last] == placed[i].tile)) {  // neighbouring points share tiles
      const auto [it, added] =
          index_of.try_emplace(placed[i].tile, static_cast<uint32_t>(ids.size()));
      if (added) ids.push_back(placed[i].tile);
      last = it->second;
    }
    tile_of[i] = static_cast<uint32_t>(last);
  }
  std::vector<uint32_t> rank(ids.size());
  std::iota(rank.begin(), rank.end(), 0u);
  std::sort(rank.begin(), rank.end(), [&](uint32_t a, uint32_t b) { return ids[a] < ids[b]; });
  std::vector<uint32_t> position(ids.size());
  for (size_t r = 0; r < rank.size(); ++r) position[rank[r]] = static_cast<uint32_t>(r);
  // Per tile (in ascending order) and per shard, the points in input order.
  constexpr int kShards = internal::VoxelTable::kShards;
  std::vector<size_t> offset(ids.size() * kShards + 1, 0);
  std::vector<uint32_t> bucket(n);  // tile position * kShards + shard
  for (size_t i = 0; i < n; ++i) {
    bucket[i] = position[tile_of[i]] * kShards + internal::VoxelTable::ShardOf(placed[i].key);
    ++offset[bucket[i] + 1];
  }
  for (size_t b = 1; b < offset.size(); ++b) offset[b] += offset[b - 1];
  std::vector<uint32_t> order(n);
  {
    std::vector<size_t> next(offset.begin(), offset.end() - 1);
    for (size_t i = 0; i < n; ++i) order[next[bucket[i]]++] = static_cast<uint32_t>(i);
  }
  const bool has_normals = cloud.HasNormals(), has_colors = cloud.HasColors();
  const Eigen::Matrix3d R = s.frame.T_map_world.linear();
  for (size_t t = 0; t < ids.size(); ++t) {
    const TileId id = ids[rank[t]];
    auto [it, created] = s.tiles.try_emplace(id);
    TileRecord& r = it->second;
    if (created) s.stats.tiles++;
    if (!r.memory) s.Load(id, r);
    const size_t voxels_before = r.memory->size();
    const double x0 = id.x * s.options.tile_size, y0 = id.y * s.options.tile_size;
    // Shards apart: every voxel sums its points in input order, whatever the threads.
    ParallelFor(0, kShards, [&](int sh) {
      const size_t begin = offset[t * kShards + sh], end = offset[t * kShards + sh + 1];
      // No reserve for the points: most fall into voxels the tile has, and a table sized for
      // them as new voxels would hold several times the memory it needs.
      internal::VoxelTable::Shard& shard = r.memory->shard(sh);
      constexpr size_t kAhead = 8;  // the hash table misses the cache: fetch ahead
      for (size_t k = begin; k < end; ++k) {
        if (k + kAhead < end) shard.Prefetch(placed[order[k + kAhead]].key);
        const uint32_t i = order[k];
        const Placed& q = placed[i];
        internal::VoxelSum& sum = shard[q.key];
        sum.position[0] += q.map.x() - x0;
        sum.position[1] += q.map.y() - y0;
        sum.position[2] += q.map.z();
        sum.count++;
        if (has_normals) {
          const Eigen::Vector3f nm = (R * cloud.normals[i].cast<double>()).cast<float>();
          for (int c = 0; c < 3; ++c) sum.normal[c] += nm[c];
        }
        if (has_colors) {
          for (int c = 0; c < 3; ++c) sum.color[c] += cloud.colors[i][c];
          sum.color_count++;
        }
      }
    });
    s.stats.voxels += static_cast<int64_t>(r.memory->size() - voxels_before);
    r.dirty = true;
    r.last_touch = ++s.touch_clock;
    s.SetResident(r);
    try {
      s.EnforceBudget();
    } catch (const internal::WriteError& e) {
      s.FailWrite(e);
    }
  }
  s.stats.points_inserted += static_cast<int64_t>(n);
  s.CountTilesInMemory();
}

void TileMap::Checkpoint(int next_frame, const std::string& state) {
  if (impl_->finalized) throw std::logic_error("TileMap::Checkpoint after Finalize");
  try {
    impl_->Commit(next_frame, false, state);
  } catch (const internal::WriteError& e) {
    impl_->FailWrite(e);
  }
}

void TileMap::Finalize(int num_frames) {
  Impl& s = *impl_;
  if (s.finalized) return;
  try {
    // The projector file first: once the manifest says complete, the map has everything.
    WriteMapProjectorInfo(s.Path(kMapProjectorInfoName), s.frame);
    s.Commit(num_frames, true, "");
  } catch (const internal::WriteError& e) {
    s.FailWrite(e);
  }
  for (auto& [id, r] : s.tiles) {
    r.memory.reset();
    s.SetResident(r);
  }
  s.CountTilesInMemory();
  s.finalized = true;
}

std::vector<TileId> TileMap::Tiles() const {
  std::vector<TileId> ids;
  for (const auto& [id, r] : impl_->tiles) ids.push_back(id);
  return ids;
}

TileCloud TileMap::ReadTile(const TileId& id) const {
  const Impl& s = *impl_;
  const auto it = s.tiles.find(id);
  if (it == s.tiles.end()) {
    TileCloud empty;
    empty.id = id;
    empty.size = s.options.tile_size;
    empty.x_min = id.x * s.options.tile_size;
    empty.y_min = id.y * s.options.tile_size;
    return empty;
  }
  if (it->second.memory) return internal::ToTileCloud(id, s.options.tile_size, *it->second.memory);
  internal::VoxelTable table;
  const std::string path = s.Path(it->second.file.file);
  internal::DecodeChunks(internal::ReadWholeFile(path), path, id, s.options.tile_size,
                         s.options.voxel_size, &table);
  return internal::ToTileCloud(id, s.options.tile_size, table);
}

}  // namespace urbanmvs::map
