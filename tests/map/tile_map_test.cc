// The tile map: partition, voxel statistics, the memory budget, commits and reading back, open
// modes, and damaged files.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "crc32.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/map/tile_map.h"
#include "voxel_chunk.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {
namespace {

// A z-up world, so that the map frame is the world frame.
MapFrame Identity() { return LocalMapFrame(WorldUp::kZ); }

TileMapOptions SmallTiles() {
  TileMapOptions o;
  o.tile_size = 20.0;
  o.voxel_size = 0.5;
  return o;
}

// Points spread over 5 x 5 tiles, a fifth of them exactly on tile or voxel borders.
PointCloud RandomCloud(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-40.f, 60.f), z(-2.f, 8.f), unit(-1.f, 1.f);
  std::uniform_int_distribution<int> border(-2, 3), pick(0, 4), c(0, 255);
  PointCloud cloud;
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p(xy(rng), xy(rng), z(rng));
    if (pick(rng) == 0) p.x() = 20.f * border(rng);  // on a tile border
    if (pick(rng) == 0) p.y() = 20.f * border(rng) + 0.5f * pick(rng);
    cloud.points.push_back(p);
    cloud.normals.push_back(Eigen::Vector3f(unit(rng), unit(rng), 1.f).normalized());
    cloud.colors.push_back(Color(c(rng), c(rng), c(rng)));
  }
  return cloud;
}

using VoxelIndex = std::tuple<int64_t, int64_t, int64_t>;
VoxelIndex IndexOf(const Eigen::Vector3d& p, double v) {
  return {static_cast<int64_t>(std::floor(p.x() / v)), static_cast<int64_t>(std::floor(p.y() / v)),
          static_cast<int64_t>(std::floor(p.z() / v))};
}

std::vector<TileCloud> AllTiles(const TileMap& map) {
  std::vector<TileCloud> tiles;
  for (const TileId& id : map.Tiles()) tiles.push_back(map.ReadTile(id));
  return tiles;
}

void ExpectSameTiles(const std::vector<TileCloud>& a, const std::vector<TileCloud>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t t = 0; t < a.size(); ++t) {
    ASSERT_EQ(a[t].id, b[t].id);
    ASSERT_EQ(a[t].cloud.size(), b[t].cloud.size()) << "tile " << a[t].id.x << "," << a[t].id.y;
    for (size_t i = 0; i < a[t].cloud.size(); ++i) {
      ASSERT_EQ(a[t].cloud.points[i], b[t].cloud.points[i]);
      ASSERT_EQ(a[t].cloud.normals[i], b[t].cloud.normals[i]);
      ASSERT_EQ(a[t].cloud.colors[i], b[t].cloud.colors[i]);
      ASSERT_EQ(a[t].counts[i], b[t].counts[i]);
    }
  }
}

TEST(TileMap, TilesPartitionThePoints) {
  const std::string dir = testing::TempDir("tiles_partition");
  const TileMapOptions o = SmallTiles();
  TileMap map(dir, o, Identity(), OpenMode::kCreate);
  const PointCloud cloud = RandomCloud(20000, 1);
  for (size_t begin = 0; begin < cloud.size(); begin += 5000) {
    PointCloud part;
    for (size_t i = begin; i < begin + 5000; ++i) {
      part.points.push_back(cloud.points[i]);
      part.normals.push_back(cloud.normals[i]);
      part.colors.push_back(cloud.colors[i]);
    }
    map.Insert(part);
  }
  // Brute force on the global voxel grid.
  std::map<VoxelIndex, uint32_t> expected;
  for (const Eigen::Vector3f& p : cloud.points) expected[IndexOf(p.cast<double>(), o.voxel_size)]++;

  std::map<VoxelIndex, uint32_t> found;
  uint64_t total = 0;
  for (const TileCloud& t : AllTiles(map)) {
    EXPECT_EQ(t.size, 20.0);
    for (size_t i = 0; i < t.cloud.size(); ++i) {
      const Eigen::Vector3d p = t.cloud.points[i].cast<double>();
      // Inside its own tile (the mean of points of one voxel stays in the voxel).
      EXPECT_GE(p.x(), t.x_min - 1e-4);
      EXPECT_LT(p.x(), t.x_min + t.size + 1e-4);
      EXPECT_GE(p.y(), t.y_min - 1e-4);
      EXPECT_LT(p.y(), t.y_min + t.size + 1e-4);
      const bool fresh = found.emplace(IndexOf(p, o.voxel_size), t.counts[i]).second;
      EXPECT_TRUE(fresh) << "voxel in two tiles or twice in one at " << p.transpose();
      total += t.counts[i];
    }
  }
  EXPECT_EQ(total, cloud.size());  // nothing lost
  EXPECT_EQ(found, expected);      // nothing duplicated, every voxel where it belongs
  EXPECT_EQ(map.stats().points_inserted, 20000);
  EXPECT_EQ(map.stats().voxels, static_cast<int64_t>(expected.size()));
  EXPECT_EQ(map.stats().tiles, 36);  // x and y tiles -2..3 (the 60 m border belongs to tile 3)
  EXPECT_EQ(map.TileOf({20.0, -0.001, 0}), (TileId{1, -1}));
  fs::remove_all(dir);
}

TEST(TileMap, VoxelStatistics) {
  const std::string dir = testing::TempDir("tiles_voxel");
  TileMapOptions o;
  o.voxel_size = 1.0;
  TileMap map(dir, o, Identity(), OpenMode::kCreate);
  PointCloud c;
  c.points = {{0.25f, 0.5f, 0.5f}, {0.75f, 0.5f, 0.5f}, {0.5f, 0.25f, 0.5f}, {0.5f, 0.75f, 0.5f}};
  c.normals = {{1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}};
  c.colors = {Color(0, 0, 0), Color(100, 0, 0), Color(200, 0, 40), Color(100, 0, 0)};
  map.Insert(c);
  PointCloud bare;  // no normals, no colours: they do not dilute the means
  bare.points = {{0.5f, 0.5f, 0.5f}};
  map.Insert(bare);
  const TileCloud t = map.ReadTile({0, 0});
  ASSERT_EQ(t.cloud.size(), 1u);
  EXPECT_EQ(t.counts[0], 5u);
  EXPECT_TRUE(t.cloud.points[0].isApprox(Eigen::Vector3f(0.5f, 0.5f, 0.5f)));
  EXPECT_TRUE(t.cloud.normals[0].isApprox(Eigen::Vector3f(1, 1, 0).normalized()));
  EXPECT_EQ(t.cloud.colors[0], Color(100, 0, 10));
  EXPECT_EQ(t.TotalCount(), 5u);
  fs::remove_all(dir);
}

TEST(TileMap, WorldIsTurnedZUp) {
  const std::string dir = testing::TempDir("tiles_frame");
  TileMap map(dir, TileMapOptions(), LocalMapFrame(WorldUp::kMinusY), OpenMode::kCreate);
  PointCloud c;
  // Camera convention: 30 m ahead (z), 2 m right (x), on the road 1.65 m below the camera (+y).
  c.points = {{2.f, 1.65f, 30.f}};
  c.normals = {{0.f, -1.f, 0.f}};  // the road's normal points up: -y
  map.Insert(c);
  ASSERT_EQ(map.Tiles().size(), 1u);
  EXPECT_EQ(map.Tiles()[0], (TileId{0, 1}));  // map y = 30 m: the second 20 m tile
  const TileCloud t = map.ReadTile(map.Tiles()[0]);
  EXPECT_TRUE(t.cloud.points[0].isApprox(Eigen::Vector3f(2.f, 30.f, -1.65f), 1e-5f));
  EXPECT_TRUE(t.cloud.normals[0].isApprox(Eigen::Vector3f(0, 0, 1)));
  fs::remove_all(dir);
}

TEST(TileMap, MemoryBudgetHolds) {
  const std::string unlimited_dir = testing::TempDir("tiles_unlimited");
  const std::string tiny_dir = testing::TempDir("tiles_tiny");
  TileMapOptions big = SmallTiles();
  big.voxel_size = 0.1;
  TileMapOptions tiny = big;
  tiny.memory_budget_mb = 0.5;
  TileMap reference(unlimited_dir, big, Identity(), OpenMode::kCreate);
  TileMap bounded(tiny_dir, tiny, Identity(), OpenMode::kCreate);
  const size_t budget = static_cast<size_t>(0.5 * 1024 * 1024);
  // A drive along x and back: 30 batches of points around a moving centre, revisiting tiles.
  std::mt19937 rng(7);
  std::normal_distribution<float> spread(0.f, 6.f);
  size_t largest_tile = 0;
  for (int b = 0; b < 30; ++b) {
    const float centre = 8.f * (b < 15 ? b : 30 - b);
    PointCloud c;
    for (int i = 0; i < 4000; ++i) {
      c.points.emplace_back(centre + spread(rng), spread(rng), 0.3f * spread(rng));
      c.normals.emplace_back(0.f, 0.f, 1.f);
      c.colors.emplace_back(Color(b, 0, 0));
    }
    reference.Insert(c);
    bounded.Insert(c);
    EXPECT_LE(bounded.stats().resident_bytes, budget) << "after batch " << b;
    for (const TileId& id : reference.Tiles()) {
      // The most memory one tile can take on its own: its table reserved for its voxels plus a
      // whole batch.
      const size_t voxels = reference.ReadTile(id).cloud.size() + 4000;
      size_t capacity = 16;
      while (capacity * 3 < voxels * 4 + 4) capacity *= 2;
      largest_tile = std::max(largest_tile, capacity * 64);
    }
  }
  EXPECT_LE(bounded.stats().peak_resident_bytes, budget + largest_tile);
  EXPECT_GT(reference.stats().resident_bytes, 4 * budget);  // the budget did bind
  EXPECT_GT(bounded.stats().flushes, 10);
  EXPECT_GT(bounded.stats().reloads, 5);  // the way back revisits evicted tiles
  EXPECT_EQ(bounded.stats().voxels, reference.stats().voxels);
  ExpectSameTiles(AllTiles(bounded), AllTiles(reference));
  // And once committed, the files hold the same.
  bounded.Finalize(30);
  EXPECT_EQ(bounded.stats().resident_bytes, 0u);
  MapReader reader(tiny_dir);
  std::vector<TileCloud> from_disk;
  for (const TileId& id : reader.Tiles()) from_disk.push_back(reader.ReadTile(id));
  ExpectSameTiles(from_disk, AllTiles(reference));
  fs::remove_all(unlimited_dir);
  fs::remove_all(tiny_dir);
}

TEST(TileMap, CheckpointFinalizeAndRead) {
  const std::string dir = testing::TempDir("tiles_commit");
  TileMap map(dir, SmallTiles(), Identity(), OpenMode::kCreate);
  EXPECT_FALSE(map.resumed());
  EXPECT_EQ(map.next_frame(), 0);
  EXPECT_THROW(MapReader{dir}, InputError);  // nothing committed yet
  map.Insert(RandomCloud(3000, 2));
  map.Checkpoint(5, "pipeline state");
  {
    MapReader reader(dir);
    EXPECT_FALSE(reader.complete());
    EXPECT_EQ(reader.next_frame(), 5);
    EXPECT_EQ(reader.Tiles(), map.Tiles());
  }
  map.Insert(RandomCloud(3000, 3));
  map.Finalize(9);
  EXPECT_THROW(map.Insert(RandomCloud(1, 4)), std::logic_error);
  MapReader reader(dir);
  EXPECT_TRUE(reader.complete());
  EXPECT_EQ(reader.next_frame(), 9);
  EXPECT_EQ(reader.options().tile_size, 20.0);
  EXPECT_EQ(reader.options().voxel_size, 0.5);
  uint64_t total = 0;
  for (const TileId& id : reader.Tiles()) total += reader.ReadTile(id).TotalCount();
  EXPECT_EQ(total, 6000u);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "map_projector_info.yaml"));
  // Only committed files remain: the manifest, the projector file, one file per tile.
  size_t tile_files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "tiles")) {
    EXPECT_EQ(e.path().extension(), ".umvc");
    ++tile_files;
  }
  EXPECT_EQ(tile_files, reader.Tiles().size());
  EXPECT_FALSE(fs::exists(fs::path(dir) / "state_g0.bin"));  // the state went with the checkpoint
  fs::remove_all(dir);
}

TEST(TileMap, OpenModes) {
  const std::string dir = testing::TempDir("tiles_modes");
  {
    TileMap map(dir, SmallTiles(), Identity(), OpenMode::kCreate);
    map.Insert(RandomCloud(100, 5));
    map.Checkpoint(3, "abc");
  }
  try {
    TileMap again(dir, SmallTiles(), Identity(), OpenMode::kCreate);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), (fs::path(dir) / "manifest.txt").string());
    EXPECT_NE(e.problem().find("already holds a map"), std::string::npos);
  }
  TileMapOptions other = SmallTiles();
  other.tile_size = 10.0;
  try {
    TileMap wrong(dir, other, Identity(), OpenMode::kResume);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problem(), "tile_size is 10 m in the options but 20 m in the map");
  }
  EXPECT_THROW(TileMap(dir, SmallTiles(), LocalMapFrame(WorldUp::kMinusY), OpenMode::kResume),
               InputError);
  {
    TileMapOptions more_memory = SmallTiles();
    more_memory.memory_budget_mb = 4096;  // the budget may change between runs
    TileMap resumed(dir, more_memory, Identity(), OpenMode::kResume);
    EXPECT_TRUE(resumed.resumed());
    EXPECT_EQ(resumed.next_frame(), 3);
    EXPECT_EQ(resumed.resume_state(), "abc");
    uint64_t total = 0;
    for (const TileCloud& t : AllTiles(resumed)) total += t.TotalCount();
    EXPECT_EQ(total, 100u);
  }
  {
    TileMap fresh(dir, SmallTiles(), Identity(), OpenMode::kOverwrite);
    EXPECT_FALSE(fresh.resumed());
    EXPECT_TRUE(fresh.Tiles().empty());
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "manifest.txt"));
  EXPECT_TRUE(fs::is_empty(fs::path(dir) / "tiles"));

  std::string error;
  TileMapOptions bad;
  bad.voxel_size = 0.3;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "voxel_size: must divide tile_size a whole number of times (is 0.3)");
  bad = TileMapOptions();
  bad.memory_budget_mb = 0;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "memory_budget_mb: must be > 0 (is 0)");
  bad = TileMapOptions();
  bad.voxel_size = 0.0001;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "voxel_size: gives more than 65535 voxels per tile edge (is 0.0001)");
  EXPECT_THROW(TileMap(dir, bad, Identity(), OpenMode::kOverwrite), std::invalid_argument);
  WorldUp up;
  EXPECT_TRUE(FromString("-y", &up));
  EXPECT_EQ(up, WorldUp::kMinusY);
  EXPECT_FALSE(FromString("y", &up));
  fs::remove_all(dir);
}

TEST(TileMap, NonFinitePointIsRefused) {
  const std::string dir = testing::TempDir("tiles_nan");
  TileMap map(dir, SmallTiles(), Identity(), OpenMode::kCreate);
  PointCloud c;
  c.points = {{1, 2, 3}, {NAN, 0, 0}};
  try {
    map.Insert(c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "TileMap::Insert: point 1 is not finite");
  }
  c.points = {{1e12f, 0, 0}};
  EXPECT_THROW(map.Insert(c), InputError);
  // Points are placed in parallel chunks: the message names the first bad point all the same.
  c = RandomCloud(50000, 9);
  c.points[41000].x() = NAN;
  c.points[30000].y() = 1e12f;
  try {
    map.Insert(c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 30000 ("), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A tile's voxels are summed by several threads (one per shard of its table): the tiles are the
// same bit for bit with one thread and with many.
TEST(TileMap, TheSameTilesOnAnyNumberOfThreads) {
  std::vector<std::vector<TileCloud>> maps;
  for (const char* threads : {"1", "3", "8"}) {
    setenv("URBANMVS_NUM_THREADS", threads, 1);
    const std::string dir = testing::TempDir(std::string("tiles_threads_") + threads);
    TileMap map(dir, SmallTiles(), Identity(), OpenMode::kCreate);
    for (uint32_t batch = 0; batch < 4; ++batch) map.Insert(RandomCloud(40000, 100 + batch));
    maps.push_back(AllTiles(map));
    fs::remove_all(dir);
  }
  unsetenv("URBANMVS_NUM_THREADS");
  EXPECT_GT(maps[0].size(), 20u);
  ExpectSameTiles(maps[0], maps[1]);
  ExpectSameTiles(maps[0], maps[2]);
}

// Writes `bytes` over the file (truncating it).
void Overwrite(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}
std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(TileMap, DamagedFilesAreNamed) {
  const std::string dir = testing::TempDir("tiles_damage");
  {
    TileMap map(dir, SmallTiles(), Identity(), OpenMode::kCreate);
    PointCloud c;
    c.points = {{1, 1, 1}, {2, 2, 2}, {30, 1, 1}};
    map.Insert(c);
    map.Finalize(1);
  }
  const fs::path tile = fs::path(dir) / "tiles";
  fs::path file;
  for (const auto& e : fs::directory_iterator(tile)) {
    if (e.path().filename().string().rfind("tile_0_0_", 0) == 0) file = e.path();
  }
  ASSERT_FALSE(file.empty());
  const std::string good = Slurp(file);
  auto problem = [&]() -> std::string {
    try {
      MapReader(dir).ReadTile({0, 0});
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), file.string());
      return e.problem();
    }
    return "";
  };
  EXPECT_EQ(problem(), "");
  Overwrite(file, good.substr(0, good.size() - 10));
  EXPECT_EQ(problem(),
            StrCat("truncated: ", good.size() - 10, " bytes, the manifest says ", good.size()));
  std::string flipped = good;
  flipped[70] ^= 1;
  Overwrite(file, flipped);
  EXPECT_EQ(problem(), "corrupt: checksum differs from the manifest's");
  fs::remove(file);
  EXPECT_NE(problem().find("cannot read"), std::string::npos);
  // A resume refuses to continue over a missing tile.
  try {
    TileMap resumed(dir, SmallTiles(), Identity(), OpenMode::kResume);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), file.string());
    EXPECT_EQ(e.problem(), "missing (the manifest names it)");
  }
  // A damaged manifest names its line.
  const fs::path manifest = fs::path(dir) / "manifest.txt";
  std::string text = Slurp(manifest);
  text.replace(text.find("tile_size 20"), 12, "tile_size xx");
  Overwrite(manifest, text);
  try {
    MapReader reader(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              manifest.string() + ": line 2: 'tile_size' is not a valid value");
  }
  Overwrite(manifest, text.substr(0, 40));
  EXPECT_THROW(MapReader{dir}, InputError);
  fs::remove_all(dir);
}

// The checksums written into map files: CRC-32 (IEEE), its standard check value, and continued.
TEST(Crc32, CheckValueAndContinuation) {
  const std::string text = "123456789";
  EXPECT_EQ(internal::Crc32(text.data(), text.size()), 0xCBF43926u);
  EXPECT_EQ(internal::Crc32(text.data(), 0), 0u);
  const uint32_t head = internal::Crc32(text.data(), 4);
  EXPECT_EQ(internal::Crc32(text.data() + 4, text.size() - 4, head), 0xCBF43926u);
}

TEST(VoxelChunk, ConcatenatedChunksMerge) {
  // The format is append-friendly: two chunks of the same tile in one file read as their union.
  internal::VoxelTable a, b, both;
  auto add = [](internal::VoxelTable& t, uint64_t key, double x, uint32_t n) {
    internal::VoxelSum& s = t[key];
    s.position[0] += x;
    s.count += n;
  };
  add(a, internal::VoxelKey(1, 2, 3), 1.0, 2);
  add(a, internal::VoxelKey(5, 5, -1), 4.0, 1);
  add(b, internal::VoxelKey(1, 2, 3), 0.5, 1);
  add(b, internal::VoxelKey(7, 0, 0), 2.0, 3);
  const std::string bytes =
      internal::EncodeChunk({3, -4}, 20.0, 0.5, a) + internal::EncodeChunk({3, -4}, 20.0, 0.5, b);
  internal::DecodeChunks(bytes, "two.umvc", {3, -4}, 20.0, 0.5, &both);
  EXPECT_EQ(both.size(), 3u);
  EXPECT_EQ(both[internal::VoxelKey(1, 2, 3)].count, 3u);
  EXPECT_EQ(both[internal::VoxelKey(1, 2, 3)].position[0], 1.5);
  EXPECT_EQ(both[internal::VoxelKey(7, 0, 0)].count, 3u);
  EXPECT_EQ(internal::KeyZ(internal::VoxelKey(5, 5, -1)), -1);
  // The wrong tile, a truncated second chunk, a damaged header.
  internal::VoxelTable t;
  try {
    internal::DecodeChunks(bytes, "two.umvc", {3, 4}, 20.0, 0.5, &t);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("belongs to tile (3, -4)"), std::string::npos) << e.problem();
  }
  try {
    internal::DecodeChunks(bytes.substr(0, bytes.size() - 1), "two.umvc", {3, -4}, 20.0, 0.5, &t);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problem(), "truncated: chunk 1 at byte 192 declares 2 voxels, the file holds 1");
  }
  std::string header = bytes;
  header[20] ^= 1;
  EXPECT_THROW(internal::DecodeChunks(header, "x", {3, -4}, 20.0, 0.5, &t), InputError);
  EXPECT_THROW(internal::DecodeChunks("UMVSVOX1", "x", {3, -4}, 20.0, 0.5, &t), InputError);
}

}  // namespace
}  // namespace urbanmvs::map
