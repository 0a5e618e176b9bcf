// The Reconstructor on a small synthetic street (CPU): what its callbacks report, a cancelled run
// that resumes to the same map as an uninterrupted one, and the errors of bad options and of a
// resume over other frames.
#include "urbanmvs/pipeline/reconstructor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace fs = std::filesystem;

namespace urbanmvs::pipeline {
namespace {

const Sequence& Street() {
  static const Sequence sequence = [] {
    sim::SyntheticStreetOptions o;
    o.width = 160;
    o.height = 64;
    o.num_frames = 7;
    o.render_right = false;
    o.keypoints_per_frame = 0;
    return sim::GenerateStreet(o).sequence;
  }();
  return sequence;
}

ReconstructOptions SmallRun() {
  ReconstructOptions o;
  o.patch_match.backend = mvs::Backend::kCpu;
  o.patch_match.num_scales = 2;
  o.patch_match.num_geom_iterations = 1;
  o.patch_match.num_sources = 2;
  o.patch_match.num_threads = 2;
  o.refine.num_iterations = 10;
  o.fusion.num_threads = 1;
  o.checkpoint_every = 2;
  o.checkpoint_seconds = 0;  // by count only: the same checkpoints on any machine
  return o;
}

std::vector<map::TileCloud> ReadMap(const std::string& dir) {
  const map::MapReader reader(dir);
  EXPECT_TRUE(reader.complete()) << dir;
  std::vector<map::TileCloud> tiles;
  for (const map::TileId& id : reader.Tiles()) tiles.push_back(reader.ReadTile(id));
  return tiles;
}

// Voxel for voxel; returns the points the map holds.
int64_t ExpectSameMap(const std::vector<map::TileCloud>& a, const std::vector<map::TileCloud>& b) {
  EXPECT_EQ(a.size(), b.size());
  int64_t points = 0;
  for (size_t t = 0; t < std::min(a.size(), b.size()); ++t) {
    EXPECT_EQ(a[t].id, b[t].id);
    EXPECT_EQ(a[t].counts, b[t].counts) << "tile " << t;
    EXPECT_EQ(a[t].cloud.points, b[t].cloud.points) << "tile " << t;
    points += a[t].TotalCount();
  }
  return points;
}

TEST(ReconstructorTest, CallbacksSeeEveryFrameInOrderAndEveryFusedPoint) {
  const std::string dir = testing::TempDir("reconstructor_callbacks");
  Reconstructor reconstructor(SmallRun());
  std::vector<int> depth_frames, progress;
  size_t points_seen = 0;
  ReconstructCallbacks callbacks;
  callbacks.on_depth = [&](int frame, const DepthNormalMaps& maps) {
    depth_frames.push_back(frame);
    EXPECT_EQ(maps.depth.width(), 160);
    EXPECT_EQ(maps.depth.height(), 64);
  };
  callbacks.on_progress = [&](int done, int total) {
    EXPECT_EQ(total, 7);
    progress.push_back(done);
  };
  callbacks.on_points = [&](const PointCloud& cloud) { points_seen += cloud.size(); };
  const ReconstructReport report = reconstructor.Run(Street(), dir, "street", false, callbacks);

  EXPECT_EQ(depth_frames, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(progress, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_TRUE(report.complete);
  EXPECT_FALSE(report.cancelled);
  EXPECT_EQ(report.frames, 7);
  EXPECT_EQ(report.fused_frames, 7);
  EXPECT_EQ(report.patch_match.frames, 7);
  EXPECT_GT(report.points, 1000u);
  EXPECT_EQ(points_seen, report.points);
  EXPECT_EQ(report.map.points_inserted, static_cast<int64_t>(report.points));
  EXPECT_GT(report.tiles, 0u);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "run.txt"));
  // The options read back from the map folder.
  const ReconstructOptions back =
      ReadReconstructOptions(io::Config::Load((fs::path(dir) / kConfigFile).string()));
  EXPECT_EQ(back.patch_match.num_scales, 2);
  EXPECT_EQ(back.patch_match.num_sources, 2);
  EXPECT_EQ(back.refine.num_iterations, 10);
  EXPECT_EQ(back.seeds->name(), "none");
  EXPECT_EQ(ReadMap(dir).size(), report.tiles);
}

// Every stage of every frame is on the timeline once, on the thread that ran it, and the span of a
// frame's stages end before that frame is fused.
TEST(ReconstructorTest, TheTimelineHoldsEveryStageOfEveryFrame) {
  const std::string dir = testing::TempDir("reconstructor_timeline");
  Timeline timeline;
  ReconstructCallbacks callbacks;
  callbacks.timeline = &timeline;
  const ReconstructReport report =
      Reconstructor(SmallRun()).Run(Street(), dir, "street", false, callbacks);
  ASSERT_TRUE(report.complete);
  std::map<std::string, std::vector<int>> frames_of;  // span name -> frames, in the order recorded
  std::map<int, double> output_end, fusion_begin;
  for (const Timeline::Entry& e : timeline.Entries()) {
    EXPECT_LE(e.begin, e.end) << e.name;
    frames_of[e.name].push_back(e.frame);
    if (std::string(e.name) == "output") output_end[e.frame] = e.end;
    if (std::string(e.name) == "fusion" && !fusion_begin.count(e.frame))
      fusion_begin[e.frame] = e.begin;
  }
  // Two levels: initialize, photometric, planar, geometric and refine once per frame and level.
  for (const char* name : {"initialize", "photometric", "planar", "geometric", "refine"})
    EXPECT_EQ(frames_of[name].size(), 14u) << name;
  for (const char* name : {"load", "output", "retire"}) {
    std::vector<int> frames = frames_of[name];
    std::sort(frames.begin(), frames.end());
    EXPECT_EQ(frames, (std::vector<int>{0, 1, 2, 3, 4, 5, 6})) << name;
  }
  EXPECT_EQ(frames_of["retire"], (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));  // in frame order
  EXPECT_GE(frames_of["fusion"].size(), 7u);
  EXPECT_FALSE(frames_of["map insert"].empty());
  EXPECT_EQ(frames_of["checkpoint"].size(), 3u);  // every 2 frames of 7
  EXPECT_EQ(frames_of["finalize"].size(), 1u);
  // The map side runs on a thread of its own, apart from PatchMatch's.
  int patch_match_thread = -1, map_thread = -1;
  for (const Timeline::Entry& e : timeline.Entries()) {
    if (std::string(e.name) == "photometric") patch_match_thread = e.thread;
    if (std::string(e.name) == "checkpoint") map_thread = e.thread;
  }
  EXPECT_NE(patch_match_thread, map_thread);
  for (const auto& [frame, end] : output_end) {
    ASSERT_TRUE(fusion_begin.count(frame)) << frame;
    EXPECT_LE(end, fusion_begin[frame]) << frame;
  }
  // The resident memory after each fused frame.
  const std::vector<Timeline::Sample> samples = timeline.Samples();
  ASSERT_EQ(samples.size(), 7u);
  for (const Timeline::Sample& c : samples) {
    EXPECT_STREQ(c.name, "resident MiB");
    EXPECT_GT(c.value, 1.0);
  }
  const std::string summary = timeline.Summary();
  EXPECT_NE(summary.find("photometric"), std::string::npos) << summary;
  EXPECT_NE(summary.find("busy per thread"), std::string::npos) << summary;
}

TEST(ReconstructorTest, ACancelledRunResumesToTheSameMap) {
  const std::string whole = testing::TempDir("reconstructor_whole");
  const std::string parts = testing::TempDir("reconstructor_cancelled");
  Reconstructor reconstructor(SmallRun());
  reconstructor.Run(Street(), whole, "street");

  // Cancelled after the fifth frame, between two of the regular checkpoints (every 2 frames): the
  // cancel writes its own.
  std::atomic<bool> cancel{false};
  ReconstructCallbacks callbacks;
  callbacks.cancel = &cancel;
  callbacks.on_progress = [&](int done, int) {
    if (done == 5) cancel = true;
  };
  const ReconstructReport first = reconstructor.Run(Street(), parts, "street", false, callbacks);
  EXPECT_TRUE(first.cancelled);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.fused_frames, 5);
  EXPECT_FALSE(map::MapReader(parts).complete());
  EXPECT_EQ(map::MapReader(parts).next_frame(), 5);

  std::vector<int> depth_frames;
  ReconstructCallbacks resumed;
  resumed.on_depth = [&](int frame, const DepthNormalMaps&) { depth_frames.push_back(frame); };
  const ReconstructReport second = reconstructor.Run(Street(), parts, "street", true, resumed);
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.first_fused, 5);
  EXPECT_EQ(second.fused_frames, 2);
  EXPECT_EQ(depth_frames, (std::vector<int>{5, 6}));  // re-estimated frames are not reported
  EXPECT_GT(ExpectSameMap(ReadMap(parts), ReadMap(whole)), 1000);
}

// The street as a KITTI odometry folder, for the runs that read their frames from disk.
const std::string& StreetFolder() {
  static const std::string dir = [] {
    const std::string d = testing::TempDir("reconstructor_street_kitti");
    io::WriteKittiOdometry(d, Street());
    return d;
  }();
  return dir;
}

// Read on demand, the frames give the map they give from memory, also when the run is cancelled and
// resumed.
TEST(ReconstructorTest, AFolderReadOnDemandGivesTheMapOfTheFramesInMemory) {
  Reconstructor reconstructor(SmallRun());
  const Recording recording = reconstructor.Open(StreetFolder());
  ASSERT_NE(recording.frames, nullptr);
  EXPECT_EQ(recording.size(), 7);
  EXPECT_TRUE(recording.sensors.frames[3].image.empty());
  const std::string in_memory = testing::TempDir("reconstructor_folder_in_memory");
  const std::string on_demand = testing::TempDir("reconstructor_folder_on_demand");
  reconstructor.Run(reconstructor.Load(StreetFolder()), in_memory, StreetFolder());

  std::atomic<bool> cancel{false};
  ReconstructCallbacks callbacks;
  callbacks.cancel = &cancel;
  callbacks.on_progress = [&](int done, int) {
    if (done == 4) cancel = true;
  };
  EXPECT_TRUE(reconstructor.Run(recording, on_demand, StreetFolder(), false, callbacks).cancelled);
  EXPECT_TRUE(reconstructor.Run(recording, on_demand, StreetFolder(), true).complete);
  EXPECT_GT(ExpectSameMap(ReadMap(on_demand), ReadMap(in_memory)), 1000);

  // A provider that reads every image up front gets them in memory.
  ReconstructOptions tracked = SmallRun();
  tracked.seeds = sensors::CreateSeedProvider("tracked_keypoints", io::Config());
  EXPECT_EQ(Reconstructor(tracked).Open(StreetFolder()).frames, nullptr);
}

// Frames that count how often their images are read.
class CountingFrames : public SequenceFrameSource {
 public:
  using SequenceFrameSource::SequenceFrameSource;
  Frame Load(int i) const override {
    ++loads;
    return SequenceFrameSource::Load(i);
  }
  mutable std::atomic<int> loads{0};
};

// PatchMatch and fusion both load each frame; the run reads its image once.
TEST(ReconstructorTest, ARecordingReadsEachImageOnce) {
  auto frames = std::make_shared<CountingFrames>(Street());
  Recording recording;
  recording.frames = frames;
  recording.sensors = Street();
  const std::string dir = testing::TempDir("reconstructor_reads_once");
  EXPECT_TRUE(Reconstructor(SmallRun()).Run(recording, dir, "street").complete);
  EXPECT_EQ(frames->loads, Street().size());
}

// An image that turns bad during a run stops it with an error naming the file.
TEST(ReconstructorTest, AnImageThatTurnsBadStopsTheRunAndNamesIt) {
  const std::string folder = testing::TempDir("reconstructor_bad_image_kitti");
  io::WriteKittiOdometry(folder, Street());
  Reconstructor reconstructor(SmallRun());
  const Recording recording = reconstructor.Open(folder);
  const std::string image = folder + "/image_2/000005.png";
  fs::resize_file(image, 40);
  const std::string dir = testing::TempDir("reconstructor_bad_image_map");
  try {
    reconstructor.Run(recording, dir, folder);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(image), std::string::npos) << e.what();
  }
  // PatchMatch reads frame 5 before a checkpoint is due: no map, and nothing that looks complete.
  EXPECT_FALSE(fs::exists(fs::path(dir) / "manifest.txt") && map::MapReader(dir).complete());
}

// An error of the map side (a callback here; a full disk in practice) stops the run with that error
// and leaves the map of the last checkpoint.
TEST(ReconstructorTest, AnErrorOfTheMapSideStopsTheRun) {
  const std::string dir = testing::TempDir("reconstructor_map_error");
  ReconstructCallbacks callbacks;
  int fused = 0;
  callbacks.on_progress = [&](int done, int) {
    fused = done;
    if (done == 3) throw std::runtime_error("the map side failed");
  };
  try {
    Reconstructor(SmallRun()).Run(Street(), dir, "street", false, callbacks);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the map side failed");
  }
  EXPECT_EQ(fused, 3);
  const map::MapReader reader(dir);
  EXPECT_FALSE(reader.complete());
  EXPECT_EQ(reader.next_frame(), 2);  // the checkpoint after frame 1 (every 2 frames)
}

TEST(ReconstructorTest, BadOptionsNameTheSectionAndTheKey) {
  ReconstructOptions o = SmallRun();
  o.fusion.min_views = 0;
  try {
    Reconstructor reconstructor(o);
    FAIL() << "accepted fusion.min_views 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fusion.min_views"), std::string::npos) << e.what();
  }
  o = SmallRun();
  o.checkpoint_every = -1;
  EXPECT_THROW(Reconstructor{o}, std::invalid_argument);
  o = SmallRun();
  o.checkpoint_seconds = std::nan("");
  EXPECT_THROW(Reconstructor{o}, std::invalid_argument);
}

TEST(ReconstructorTest, RefusesToResumeOverOtherFramesAndToOverwriteAMap) {
  const std::string dir = testing::TempDir("reconstructor_refuses");
  Reconstructor reconstructor(SmallRun());
  std::atomic<bool> cancel{true};
  ReconstructCallbacks callbacks;
  callbacks.cancel = &cancel;
  EXPECT_TRUE(reconstructor.Run(Street(), dir, "street", false, callbacks).cancelled);

  Sequence fewer = SubSequence(Street(), 0, 5);
  try {
    reconstructor.Run(fewer, dir, "street", true);
    FAIL() << "resumed a map of 7 frames with 5";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.txt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(reconstructor.Run(Street(), dir, "street", false), InputError);
  // What was checkpointed is still there and resumes.
  EXPECT_TRUE(reconstructor.Run(Street(), dir, "street", true).complete);
}

}  // namespace
}  // namespace urbanmvs::pipeline
