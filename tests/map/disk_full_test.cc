// A run that loses nothing when writes start failing: the fusion -> tile map pipeline
// (map_pipeline.h) writes its map onto a tmpfs with room for two checkpoints until the disk is
// full (mounted in a child process's own mount namespace, which needs root: skipped otherwise), and
// onto the test's disk with a file size limit of 0 set after the second checkpoint (RLIMIT_FSIZE:
// the kernel refuses every later write, no privileges needed). Each time the error names the file,
// the disk and the last complete checkpoint; the folder still reads as that checkpoint, every
// tile's checksums holding; and resumed where there is room, the run ends with the map of a run
// that never stopped, voxel for voxel.
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "map_pipeline.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/map/tile_map.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {
namespace {

// Exit statuses of the child.
constexpr int kWriteFailed = 0;     // the pipeline threw InputError (the message is in the report)
constexpr int kFinished = 1;        // the pipeline wrote everything: nothing failed
constexpr int kOtherError = 2;      // another exception (in the report)
constexpr int kCannotPrepare = 77;  // the child could not set up its disk (the reason is reported)

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// What the files of a folder take on a tmpfs: whole pages.
uintmax_t Footprint(const std::string& dir) {
  uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) bytes += (e.file_size() + 4095) / 4096 * 4096;
  }
  return bytes;
}

struct Outcome {
  int status = -1;
  std::string report;  // the error message, or why the child could not prepare
};

// Runs the pipeline into `map_dir` in a child process: `prepare` (false: it cannot, with the
// reason) sets up the child's disk first, `hook` is the map's fault hook. After the run fails the
// child copies what it left in `map_dir` to `copy_dir`, where the parent can read it (a tmpfs of
// the child's namespace is gone once it exits).
Outcome RunInChild(const std::string& map_dir, const std::string& copy_dir,
                   const std::function<bool(std::string*)>& prepare,
                   const TileMap::FaultHook& hook) {
  const std::string report = copy_dir + ".report";
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::string why;
    if (!prepare(&why)) {
      WriteText(report, why);
      std::_Exit(kCannotPrepare);
    }
    int status = kFinished;
    std::string message;
    try {
      RunPipeline(map_dir, hook);
    } catch (const InputError& e) {
      message = e.what();
      status = kWriteFailed;
    } catch (const std::exception& e) {
      message = e.what();
      status = kOtherError;
    }
    rlimit limit;  // a file size limit the hook set must not stop the report and the copy
    ::getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = limit.rlim_max;
    ::setrlimit(RLIMIT_FSIZE, &limit);
    WriteText(report, message);
    std::error_code ec;
    fs::copy(map_dir, copy_dir, fs::copy_options::recursive, ec);
    std::_Exit(ec ? kOtherError : status);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const Outcome outcome{WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(report)};
  // URBANMVS_PRINT_ERRORS=1 prints the message, to review its wording (as the io tests do).
  if (std::getenv("URBANMVS_PRINT_ERRORS")) std::printf("  error: %s\n", outcome.report.c_str());
  return outcome;
}

// What the folder left by a failed run must be: the last checkpoint the error names, intact.
void ExpectCheckpointNamedAndIntact(const Outcome& outcome, const std::string& map_dir,
                                    const std::string& copy_dir) {
  const MapReader reader(copy_dir);
  EXPECT_FALSE(reader.complete());
  ASSERT_GE(reader.next_frame(), kCheckpointEvery) << "no checkpoint before the failure";
  EXPECT_NE(outcome.report.find(StrCat("the map in ", map_dir,
                                       " is intact at its last complete checkpoint, frames 0 to ",
                                       reader.next_frame() - 1)),
            std::string::npos)
      << outcome.report;
  EXPECT_NE(outcome.report.find(" bytes free"), std::string::npos) << outcome.report;
  ASSERT_FALSE(reader.Tiles().empty());
  for (const TileId& id : reader.Tiles()) EXPECT_FALSE(reader.ReadTile(id).cloud.empty());
}

class DiskFullTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_dir_ = new std::string(testing::TempDir("disk_full_reference"));
    // The most the folder holds on the way to each commit, measured at every write point (the
    // peaks are there: a file written and not yet renamed over, or the files of the last commit
    // not yet deleted).
    commit_peaks_ = new std::vector<uintmax_t>();
    uintmax_t peak = 0;
    RunPipeline(*reference_dir_, [&peak](const std::string& point) {
      peak = std::max(peak, Footprint(*reference_dir_));
      if (point == "manifest_written") {
        commit_peaks_->push_back(peak);
        peak = 0;
      }
    });
    reference_ = new std::vector<TileCloud>(ReadMap(*reference_dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_dir_);
    delete reference_dir_;
    delete reference_;
    delete commit_peaks_;
  }

  // Resumes the folder a failed run left, on a disk with room, to the end.
  void ExpectResumedToTheReference(const std::string& dir, const std::string& name) {
    RunPipeline(dir);
    const std::vector<TileCloud> resumed = ReadMap(dir);
    EXPECT_GT(ExpectSameMap(resumed, *reference_, name), 50000u);
    ExpectNoLeftovers(dir, resumed.size());
  }

  static std::string* reference_dir_;
  static std::vector<TileCloud>* reference_;
  static std::vector<uintmax_t>* commit_peaks_;
};

std::string* DiskFullTest::reference_dir_ = nullptr;
std::vector<TileCloud>* DiskFullTest::reference_ = nullptr;
std::vector<uintmax_t>* DiskFullTest::commit_peaks_ = nullptr;

TEST_F(DiskFullTest, SmallTmpfsFillsUp) {
  // Room for the way to the second commit (frames 0 to 5) and a few pages more (a file system's
  // own accounting), not for the way to the third.
  ASSERT_GE(commit_peaks_->size(), 3u);
  const uintmax_t bytes = std::max((*commit_peaks_)[0], (*commit_peaks_)[1]) + 4 * 4096;
  ASSERT_GT((*commit_peaks_)[2], bytes);
  const std::string disk = testing::TempDir("disk_full_tmpfs");
  const std::string map_dir = disk + "/map";
  const std::string copy_dir = testing::TempDir("disk_full_tmpfs_copy") + "/map";
  const Outcome outcome = RunInChild(
      map_dir, copy_dir,
      [&](std::string* why) {
        const std::string size = "size=" + std::to_string(bytes);
        if (::unshare(CLONE_NEWNS) != 0 ||
            ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
            ::mount("tmpfs", disk.c_str(), "tmpfs", 0, size.c_str()) != 0) {
          *why = std::string("cannot mount a tmpfs (needs root): ") + std::strerror(errno);
          return false;
        }
        return true;
      },
      nullptr);
  if (outcome.status == kCannotPrepare) GTEST_SKIP() << outcome.report;
  ASSERT_EQ(outcome.status, kWriteFailed) << outcome.report;
  EXPECT_NE(outcome.report.find(": cannot write: No space left on device (disk tmpfs (tmpfs) "
                                "mounted on " +
                                disk + ": "),
            std::string::npos)
      << outcome.report;
  ExpectCheckpointNamedAndIntact(outcome, map_dir, copy_dir);
  EXPECT_EQ(MapReader(copy_dir).next_frame(), 2 * kCheckpointEvery);
  ExpectResumedToTheReference(copy_dir, "tmpfs");
}

TEST_F(DiskFullTest, KernelRefusesWritesAfterTheSecondCheckpoint) {
  const std::string map_dir = testing::TempDir("disk_full_fsize") + "/map";
  const std::string copy_dir = testing::TempDir("disk_full_fsize_copy") + "/map";
  const Outcome outcome = RunInChild(
      map_dir, copy_dir,
      [](std::string*) {
        std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead
        return true;
      },
      [commits = 0](const std::string& point) mutable {
        // The first commit holds no tile yet (fusion emits points a window behind).
        if (point != "manifest_written" || ++commits != 2) return;
        rlimit limit;
        ::getrlimit(RLIMIT_FSIZE, &limit);
        limit.rlim_cur = 0;  // every later write; the hard limit lets the child lift it again
        ::setrlimit(RLIMIT_FSIZE, &limit);
      });
  ASSERT_EQ(outcome.status, kWriteFailed) << outcome.report;
  EXPECT_NE(outcome.report.find(": cannot write: File too large (disk "), std::string::npos)
      << outcome.report;
  ExpectCheckpointNamedAndIntact(outcome, map_dir, copy_dir);
  EXPECT_EQ(MapReader(copy_dir).next_frame(), 2 * kCheckpointEvery);
  ExpectResumedToTheReference(copy_dir, "file size limit");
}

}  // namespace
}  // namespace urbanmvs::map
