// `mpirun -np 2 urbanmvs-mpi` and `-np 1` (and a killed and resumed run) against the single-process
// `urbanmvs reconstruct` on the
// synthetic street (written by `urbanmvs simulate`; CPU backend): the same tiles, voxel counts and
// points. The maps are
// expected bit for bit equal (PatchMatch's owned frames are exact with the halo, fusion continues
// from the handed-over state, and every voxel sums its points in the same order), so the test
// asserts a zero difference, not just the 1e-6 m tolerance.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include "test_data.h"
#include "urbanmvs/distributed/shard_plan.h"
#include "urbanmvs/map/tile_map.h"

namespace fs = std::filesystem;

namespace urbanmvs {
namespace {

struct Result {
  int exit_code = -1;
  std::string output;
};

Result Shell(const std::string& command) {
  Result r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Mpirun(int ranks) {
  // CI runs as root on 2 cores.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return std::string(URBANMVS_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) + " " +
         URBANMVS_MPI_BIN;
}

class MpiReconstructTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(testing::TempDir("mpi_reconstruct"));
    // The synthetic street written as a KITTI odometry dataset, small (192x64, 12 frames) so that
    // three runs fit in a minute on two shared cores; the launcher reads each shard's frames from
    // it.
    street_ = new std::string((fs::path(*dir_) / "street").string());
    simulate_ =
        new Result(Shell(std::string(URBANMVS_CLI_BIN) + " simulate " + *street_ +
                         " --frames 12 --width 192 --height 64 --supersampling 1 --keypoints 0"
                         " --no-right --no-lidar"));
    // A small schedule (sources within 3 frames: the bound on the halo is 3 * (2 * 1 + 1) = 9,
    // the street's sources i +- 1 need 3, so each rank computes a real halo: rank 0 frames 0..8,
    // rank 1 frames 3..11) and one thread per process.
    config_ = new std::string((fs::path(*dir_) / "small.yaml").string());
    std::ofstream(*config_)
        << "patch_match:\n  num_scales: 2\n  num_photo_iterations: 2\n  num_planar_iterations: 1\n"
           "  num_geom_iterations: 1\n  max_source_offset: 3\n  num_sources: 2\n  num_threads: 1\n"
           "refine:\n  num_iterations: 10\n  window_size: 5\n  max_neighbors: 8\n  num_threads: 1\n"
           "fusion:\n  num_threads: 1\n  max_relative_depth: 0.03\n  max_normal_angle_deg: 20\n";
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete street_;
    delete config_;
    delete simulate_;
  }
  static std::string Out(const std::string& name) { return (fs::path(*dir_) / name).string(); }
  static std::string Flags(const std::string& out) {
    return " --out " + out + " --config " + *config_ + " --backend cpu --quiet";
  }

  static std::string* dir_;
  static std::string* street_;
  static std::string* config_;
  static Result* simulate_;
};
std::string* MpiReconstructTest::dir_ = nullptr;
std::string* MpiReconstructTest::street_ = nullptr;
std::string* MpiReconstructTest::config_ = nullptr;
Result* MpiReconstructTest::simulate_ = nullptr;

// Largest coordinate difference between two maps' tiles; fails on different tiles or counts.
double MaxDifference(const std::string& a_dir, const std::string& b_dir) {
  const map::MapReader a(a_dir), b(b_dir);
  EXPECT_TRUE(b.complete());
  EXPECT_EQ(a.next_frame(), b.next_frame());
  EXPECT_EQ(a.Tiles(), b.Tiles());
  if (a.Tiles() != b.Tiles()) return 1e30;
  double max_diff = 0;
  for (const map::TileId& id : a.Tiles()) {
    const map::TileCloud ta = a.ReadTile(id), tb = b.ReadTile(id);
    EXPECT_EQ(ta.counts, tb.counts) << "tile " << id.x << " " << id.y;
    EXPECT_EQ(ta.cloud.colors, tb.cloud.colors) << "tile " << id.x << " " << id.y;
    if (ta.cloud.size() != tb.cloud.size()) return 1e30;
    for (size_t i = 0; i < ta.cloud.size(); ++i) {
      max_diff = std::max<double>(max_diff,
                                  (ta.cloud.points[i] - tb.cloud.points[i]).cwiseAbs().maxCoeff());
      max_diff = std::max<double>(
          max_diff, (ta.cloud.normals[i] - tb.cloud.normals[i]).cwiseAbs().maxCoeff());
    }
  }
  return max_diff;
}

TEST_F(MpiReconstructTest, TwoRanksAndOneRankGiveTheSingleProcessMap) {
  ASSERT_EQ(simulate_->exit_code, 0) << simulate_->output;
  const std::string street = " " + *street_;
  const Result single =
      Shell(std::string(URBANMVS_CLI_BIN) + " reconstruct" + street + Flags(Out("single")));
  ASSERT_EQ(single.exit_code, 0) << single.output;
  const Result two = Shell(Mpirun(2) + street + Flags(Out("two")));
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NE(two.output.find("on 2 ranks: 12 frames"), std::string::npos) << two.output;
  EXPECT_NE(two.output.find("0..5          0..8"), std::string::npos) << two.output;
  EXPECT_NE(two.output.find("6..11         3..11"), std::string::npos) << two.output;
  EXPECT_NE(two.output.find("throughput: "), std::string::npos) << two.output;
  const Result one = Shell(Mpirun(1) + street + Flags(Out("one")));
  ASSERT_EQ(one.exit_code, 0) << one.output;

  const map::MapReader single_map(Out("single"));
  // 14,592 fused points in 11,554 voxels of 10 tiles when this test was written; both ranks own
  // some of them, so points crossed between the ranks.
  ASSERT_GE(single_map.Tiles().size(), 5u);
  int owned_by_rank_1 = 0;
  uint64_t voxels = 0, points = 0;
  for (const map::TileId& id : single_map.Tiles()) {
    owned_by_rank_1 += distributed::TileOwner(id.x, id.y, 2);
    const map::TileCloud t = single_map.ReadTile(id);
    voxels += t.counts.size();
    points += t.TotalCount();
  }
  EXPECT_GT(owned_by_rank_1, 0);
  EXPECT_LT(owned_by_rank_1, static_cast<int>(single_map.Tiles().size()));
  EXPECT_GT(voxels, 5000u);
  EXPECT_GT(points, 10000u);

  const double two_diff = MaxDifference(Out("single"), Out("two"));
  EXPECT_LE(two_diff, 1e-6);
  EXPECT_EQ(two_diff, 0.0);
  const double one_diff = MaxDifference(Out("single"), Out("one"));
  EXPECT_LE(one_diff, 1e-6);
  EXPECT_EQ(one_diff, 0.0);
  EXPECT_FALSE(fs::exists(fs::path(Out("two")) / "shards"));  // merged and cleaned up
}

// `reconstruct` killed right after its checkpoint at frame 10 (the test hook) and resumed gives the
// map of an uninterrupted run: the resumed run re-estimates the frames the remaining ones read
// (mvs::ComputeRange) and fuses from the checkpointed fusion state.
TEST_F(MpiReconstructTest, AKilledAndResumedReconstructionGivesTheSameMap) {
  ASSERT_EQ(simulate_->exit_code, 0) << simulate_->output;
  const std::string cli = std::string(URBANMVS_CLI_BIN) + " reconstruct " + *street_;
  const Result single = Shell(cli + Flags(Out("uninterrupted")));
  ASSERT_EQ(single.exit_code, 0) << single.output;
  const Result killed =
      Shell("URBANMVS_TEST_EXIT_AFTER_CHECKPOINT=1 " + cli + Flags(Out("resumed")) +
            " --checkpoint-every 10 --checkpoint-seconds 0");
  ASSERT_EQ(killed.exit_code, 75) << killed.output;
  {
    const map::MapReader partial(Out("resumed"));
    EXPECT_FALSE(partial.complete());
    EXPECT_EQ(partial.next_frame(), 10);
  }
  // Resuming with other frames is refused before the map is touched (it used to mark the map
  // complete with frames never fused).
  const Result other = Shell(cli + Flags(Out("resumed")) + " --frames 0:5 --resume");
  EXPECT_NE(other.exit_code, 0) << other.output;
  EXPECT_NE(other.output.find("run.txt"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("--resume continues the same dataset and --frames"),
            std::string::npos)
      << other.output;
  EXPECT_EQ(map::MapReader(Out("resumed")).next_frame(), 10);
  const Result resumed = Shell(cli + Flags(Out("resumed")) + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const double diff = MaxDifference(Out("uninterrupted"), Out("resumed"));
  EXPECT_EQ(diff, 0.0);
}

TEST_F(MpiReconstructTest, AFailingRankStopsTheRunNamingTheRankAndTheProblem) {
  // Rank 0 refuses an existing map.
  fs::create_directories(Out("taken"));
  std::ofstream(fs::path(Out("taken")) / "manifest.txt") << "urbanmvs-tile-map 1\n";
  const Result taken = Shell(Mpirun(2) + " " + *street_ + Flags(Out("taken")));
  EXPECT_NE(taken.exit_code, 0);
  EXPECT_NE(taken.output.find("urbanmvs-mpi: rank 0 of 2: error:"), std::string::npos)
      << taken.output;
  EXPECT_NE(taken.output.find("already holds a map"), std::string::npos) << taken.output;

  // Every rank fails to read a missing dataset; the first to fail stops the run.
  const Result missing = Shell(Mpirun(2) + " " + Out("no_such_dataset") + Flags(Out("missing")));
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find(" of 2: error:"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("no_such_dataset"), std::string::npos) << missing.output;

  // Only rank 1 reads frame 11 (rank 0 computes frames 0..8): a truncated image stops the run
  // while rank 0 waits in the exchange.
  ASSERT_EQ(simulate_->exit_code, 0) << simulate_->output;
  const fs::path broken = fs::path(*dir_) / "broken_street";
  fs::copy(*street_, broken, fs::copy_options::recursive);
  fs::resize_file(broken / "image_2" / "000011.png", 100);
  const Result corrupt = Shell(Mpirun(2) + " " + broken.string() + Flags(Out("corrupt")));
  EXPECT_NE(corrupt.exit_code, 0);
  EXPECT_NE(corrupt.output.find("urbanmvs-mpi: rank 1 of 2: error:"), std::string::npos)
      << corrupt.output;
  EXPECT_NE(corrupt.output.find("000011.png"), std::string::npos) << corrupt.output;
  EXPECT_EQ(corrupt.output.find("rank 0 of 2: error"), std::string::npos) << corrupt.output;
  EXPECT_FALSE(fs::exists(fs::path(Out("corrupt")) / "manifest.txt"));

  const Result usage = Shell(Mpirun(1) + " --out");
  EXPECT_NE(usage.exit_code, 0);
  EXPECT_NE(usage.output.find("urbanmvs-mpi: rank 0 of 1:"), std::string::npos) << usage.output;
}

}  // namespace
}  // namespace urbanmvs
