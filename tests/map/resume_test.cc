// Crash and resume: the fusion -> tile map pipeline on the synthetic street is killed (a child
// process exits on the spot, no destructors) after N frames or in the middle of a write, then
// resumed from the folder; the finished map must equal the one of a run that never stopped, voxel
// for voxel.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {
namespace {

constexpr int kKilled = 42;  // exit status of a child that reached its kill point
constexpr int kCheckpointEvery = 3;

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

// Where a run dies: after pushing frame `after_frame`, or at the `count`-th write point `point`.
struct Kill {
  int after_frame = -1;
  std::string point;
  int count = 0;
};

// The reconstruct loop's fusion -> map half, resumable.
TileMapStats RunPipeline(const std::string& dir, const Kill& kill) {
  const Inputs& in = StreetInputs();
  TileMap map(dir, MapOptions(), LocalMapFrame(WorldUp::kMinusY), OpenMode::kResume);
  int hits = 0;
  if (!kill.point.empty()) {
    map.SetFaultHookForTesting([&](const std::string& point) {
      if (point == kill.point && ++hits == kill.count) std::_Exit(kKilled);
    });
  }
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
    if (k == kill.after_frame) std::_Exit(kKilled);
  }
  for (fusion::FusedBatch& b : fusion.Finish()) map.Insert(b.cloud);
  map.Finalize(n);
  return map.stats();
}

// Runs the pipeline in a child process; returns its exit status.
int RunInChild(const std::string& dir, const Kill& kill) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      RunPipeline(dir, kill);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
      std::_Exit(3);
    }
    std::_Exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<TileCloud> ReadMap(const std::string& dir) {
  MapReader reader(dir);
  EXPECT_TRUE(reader.complete());
  std::vector<TileCloud> tiles;
  for (const TileId& id : reader.Tiles()) tiles.push_back(reader.ReadTile(id));
  return tiles;
}

// The folder holds only what the manifest names (plus the manifest and the projector file).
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

class ResumeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    StreetInputs();
    reference_dir_ = new std::string(testing::TempDir("resume_reference"));
    const TileMapStats stats = RunPipeline(*reference_dir_, {});
    reference_ = new std::vector<TileCloud>(ReadMap(*reference_dir_));
    std::printf("reference run: %lld tiles, %lld flushes, %lld reloads, %d checkpoints\n",
                static_cast<long long>(stats.tiles), static_cast<long long>(stats.flushes),
                static_cast<long long>(stats.reloads), stats.checkpoints);
    // The budget binds: tiles go to disk between checkpoints and come back.
    EXPECT_GT(stats.reloads, 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_dir_);
    delete reference_dir_;
    delete reference_;
  }

  // Kills a run as told, resumes it (to the end, or through more kills), compares with the
  // reference.
  void KillAndResume(const std::string& name, const std::vector<Kill>& kills) {
    const std::string dir = testing::TempDir("resume_" + name);
    for (const Kill& kill : kills) {
      ASSERT_EQ(RunInChild(dir, kill), kKilled) << name << ": the kill point was not reached";
    }
    RunPipeline(dir, {});
    const std::vector<TileCloud> resumed = ReadMap(dir);
    ASSERT_EQ(resumed.size(), reference_->size()) << name;
    uint64_t points = 0;
    for (size_t t = 0; t < resumed.size(); ++t) {
      const TileCloud& a = resumed[t];
      const TileCloud& b = (*reference_)[t];
      ASSERT_EQ(a.id, b.id) << name;
      ASSERT_EQ(a.cloud.size(), b.cloud.size()) << name << " tile " << a.id.x << "," << a.id.y;
      for (size_t i = 0; i < a.cloud.size(); ++i) {
        ASSERT_EQ(a.counts[i], b.counts[i]) << name;
        ASSERT_EQ(a.cloud.points[i], b.cloud.points[i]) << name;
        ASSERT_EQ(a.cloud.normals[i], b.cloud.normals[i]) << name;
        ASSERT_EQ(a.cloud.colors[i], b.cloud.colors[i]) << name;
      }
      points += a.TotalCount();
    }
    EXPECT_GT(points, 50000u);
    ExpectNoLeftovers(dir, resumed.size());
    fs::remove_all(dir);
  }

  static std::string* reference_dir_;
  static std::vector<TileCloud>* reference_;
};

std::string* ResumeTest::reference_dir_ = nullptr;
std::vector<TileCloud>* ResumeTest::reference_ = nullptr;

TEST_F(ResumeTest, KilledAfterNFrames) {
  KillAndResume("after4", {{4, "", 0}});    // one checkpoint (3) behind
  KillAndResume("after8", {{8, "", 0}});    // evicted, uncommitted tile files on disk
  KillAndResume("after11", {{11, "", 0}});  // everything pushed and committed, Finish pending
  KillAndResume("after1", {{1, "", 0}});    // before the first checkpoint: starts over
}

TEST_F(ResumeTest, KilledInTheMiddleOfWrites) {
  KillAndResume("tile_temp", {{-1, "tile_temp_written", 5}});  // a tile written, not renamed
  KillAndResume("tile_renamed", {{-1, "tile_renamed", 9}});
  KillAndResume("state", {{-1, "state_written", 2}});
  KillAndResume("before_manifest", {{-1, "before_manifest", 2}});
  KillAndResume("manifest_temp", {{-1, "manifest_temp_written", 3}});  // the commit not yet renamed
  KillAndResume("manifest_written", {{-1, "manifest_written", 2}});    // old files not yet deleted
}

TEST_F(ResumeTest, KilledTwice) {
  KillAndResume("twice", {{5, "", 0}, {-1, "tile_temp_written", 3}});
}

}  // namespace
}  // namespace urbanmvs::map
