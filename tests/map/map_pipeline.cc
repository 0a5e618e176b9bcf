#include "map_pipeline.h"

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {
namespace {

struct Inputs {
  sim::SyntheticStreet street;
  std::vector<DepthNormalMaps> maps;  // ground truth with a little noise, one per frame
};

const Inputs& StreetInputs() {
  static const Inputs inputs = [] {
    sim::SyntheticStreetOptions o;
    o.width = 320;
    o.height = 96;
    o.num_frames = 12;
    o.render_lidar = false;
    o.render_right = false;
    o.keypoints_per_frame = 0;
    Inputs in{sim::GenerateStreet(o), {}};
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0.f, 0.002f);
    for (int k = 0; k < o.num_frames; ++k) {
      DepthNormalMaps m = DepthNormalMaps::Allocate(o.width, o.height);
      for (int y = 0; y < o.height; ++y) {
        for (int x = 0; x < o.width; ++x) {
          const float d = in.street.depth[k](x, y);
          if (!(d > 0.f)) continue;
          m.depth(x, y) = d * (1.f + noise(rng));
          for (int c = 0; c < 3; ++c) m.normal(x, y, c) = in.street.normal[k](x, y, c);
        }
      }
      in.maps.push_back(std::move(m));
    }
    return in;
  }();
  return inputs;
}

TileMapOptions MapOptions() {
  TileMapOptions o;
  o.tile_size = 10.0;
  o.voxel_size = 0.1;
  o.memory_budget_mb = 1.0;  // small: tiles are evicted (and written) between checkpoints too
  return o;
}

}  // namespace

TileMapStats RunPipeline(const std::string& dir, const TileMap::FaultHook& hook,
                         const std::function<void(int)>& after_frame) {
  const Inputs& in = StreetInputs();
  TileMap map(dir, MapOptions(), LocalMapFrame(WorldUp::kMinusY), OpenMode::kResume);
  if (hook) map.SetFaultHookForTesting(hook);
  fusion::FusionOptions fo;
  fo.num_threads = 1;
  fusion::StreamingFusion fusion(fo);
  if (!map.resume_state().empty()) fusion.RestoreState(map.resume_state());
  const int n = in.street.sequence.size();
  for (int k = map.next_frame(); k < n; ++k) {
    DepthNormalMaps maps = in.maps[k];
    for (fusion::FusedBatch& b : fusion.Push(k, in.street.sequence.frames[k], std::move(maps))) {
      map.Insert(b.cloud);
    }
    if ((k + 1) % kCheckpointEvery == 0) map.Checkpoint(k + 1, fusion.SaveState());
    if (after_frame) after_frame(k);
  }
  for (fusion::FusedBatch& b : fusion.Finish()) map.Insert(b.cloud);
  map.Finalize(n);
  return map.stats();
}

std::vector<TileCloud> ReadMap(const std::string& dir) {
  MapReader reader(dir);
  EXPECT_TRUE(reader.complete());
  std::vector<TileCloud> tiles;
  for (const TileId& id : reader.Tiles()) tiles.push_back(reader.ReadTile(id));
  return tiles;
}

uint64_t ExpectSameMap(const std::vector<TileCloud>& map, const std::vector<TileCloud>& reference,
                       const std::string& name) {
  EXPECT_EQ(map.size(), reference.size()) << name;
  uint64_t points = 0;
  for (size_t t = 0; t < std::min(map.size(), reference.size()); ++t) {
    const TileCloud& a = map[t];
    const TileCloud& b = reference[t];
    EXPECT_EQ(a.id, b.id) << name;
    EXPECT_EQ(a.cloud.size(), b.cloud.size()) << name << " tile " << a.id.x << "," << a.id.y;
    if (a.id != b.id || a.cloud.size() != b.cloud.size()) return points;
    for (size_t i = 0; i < a.cloud.size(); ++i) {
      if (a.counts[i] != b.counts[i] || a.cloud.points[i] != b.cloud.points[i] ||
          a.cloud.normals[i] != b.cloud.normals[i] || a.cloud.colors[i] != b.cloud.colors[i]) {
        ADD_FAILURE() << name << ": tile " << a.id.x << "," << a.id.y << " voxel " << i
                      << " differs";
        return points;
      }
    }
    points += a.TotalCount();
  }
  return points;
}

void ExpectNoLeftovers(const std::string& dir, size_t num_tiles) {
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    EXPECT_NE(name[0], '.') << "temporary file left: " << e.path();
    EXPECT_EQ(name.rfind("state_", 0), std::string::npos) << e.path();
    ++files;
  }
  EXPECT_EQ(files, num_tiles + 2);
}

}  // namespace urbanmvs::map
