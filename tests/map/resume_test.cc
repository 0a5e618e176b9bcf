// Crash and resume: the fusion -> tile map pipeline on the synthetic street is killed (a child
// process exits on the spot, no destructors) after N frames or in the middle of a write, then
// resumed from the folder; the finished map must equal the one of a run that never stopped, voxel
// for voxel.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "map_pipeline.h"
#include "test_data.h"
#include "urbanmvs/map/tile_map.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {
namespace {

constexpr int kKilled = 42;  // exit status of a child that reached its kill point

// Where a run dies: after pushing frame `after_frame`, or at the `count`-th write point `point`.
struct Kill {
  int after_frame = -1;
  std::string point;
  int count = 0;
};

// Runs the pipeline in a child process that dies as told; returns its exit status.
int RunInChild(const std::string& dir, const Kill& kill) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    int hits = 0;
    TileMap::FaultHook hook;
    if (!kill.point.empty()) {
      hook = [&](const std::string& point) {
        if (point == kill.point && ++hits == kill.count) std::_Exit(kKilled);
      };
    }
    try {
      RunPipeline(dir, hook, [&](int k) {
        if (k == kill.after_frame) std::_Exit(kKilled);
      });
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

class ResumeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = new std::string(testing::TempDir("resume_reference"));
    const TileMapStats stats = RunPipeline(*reference_dir_);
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
    RunPipeline(dir);
    const std::vector<TileCloud> resumed = ReadMap(dir);
    EXPECT_GT(ExpectSameMap(resumed, *reference_, name), 50000u);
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
