// Fusion on analytic scenes where every count is known: a fronto-parallel wall seen by cameras that
// slide sideways by exactly 10 pixels of disparity per frame.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/fusion/streaming_fusion.h"

namespace urbanmvs::fusion {
namespace {

constexpr int kWidth = 64, kHeight = 32;
constexpr double kFocal = 50.0, kWallDepth = 10.0;
// Baseline giving a disparity of exactly 10 pixels on the wall.
constexpr double kBaseline = 10.0 * kWallDepth / kFocal;

PinholeCamera WallCamera() {
  PinholeCamera c;
  c.width = kWidth;
  c.height = kHeight;
  c.fx = c.fy = kFocal;
  c.cx = 32;
  c.cy = 16;
  return c;
}

// Frame k: camera k * kBaseline to the right of camera 0, looking at the wall z = kWallDepth.
Frame WallFrame(int k) {
  Frame f;
  f.index = k;
  f.name = StrCat("wall_", k, ".png");
  f.camera = WallCamera();
  f.T_world_camera = Pose::Identity();
  f.T_world_camera.translation() = Eigen::Vector3d(k * kBaseline, 0, 0);
  f.image = ImageU8(kWidth, kHeight, 3, static_cast<uint8_t>(10 * k));
  return f;
}

DepthNormalMaps WallMaps(double depth_scale = 1.0) {
  DepthNormalMaps m = DepthNormalMaps::Allocate(kWidth, kHeight);
  m.depth.Fill(static_cast<float>(kWallDepth * depth_scale));
  return m;  // Allocate's normals are (0, 0, -1): facing the camera
}

FusionOptions WallOptions(int min_views, int radius) {
  FusionOptions o;
  o.min_views = min_views;
  o.window_radius = radius;
  o.num_threads = 2;
  return o;
}

struct Result {
  std::vector<FusedBatch> batches;
  int64_t points = 0;
};

Result Collect(std::vector<FusedBatch>&& batches, Result r = {}) {
  for (FusedBatch& b : batches) {
    r.points += static_cast<int64_t>(b.cloud.size());
    r.batches.push_back(std::move(b));
  }
  return r;
}

Result FuseWall(const FusionOptions& options, int num_frames,
                const std::function<void(int, Frame&, DepthNormalMaps&)>& edit = nullptr) {
  StreamingFusion fusion(options);
  Result r;
  for (int k = 0; k < num_frames; ++k) {
    Frame f = WallFrame(k);
    DepthNormalMaps m = WallMaps();
    if (edit) edit(k, f, m);
    r = Collect(fusion.Push(k, f, std::move(m)), std::move(r));
  }
  return Collect(fusion.Finish(), std::move(r));
}

TEST(FusionWall, EverySurfacePointEmittedOnce) {
  // Seen by all three frames (N_min = 2): wall columns u0 in [20, 64) of frame 0, 44 x 32 pixels.
  const Result three = FuseWall(WallOptions(2, 2), 3);
  EXPECT_EQ(three.points, 44 * kHeight);
  ASSERT_EQ(three.batches.size(), 3u);
  EXPECT_EQ(three.batches[0].cloud.size(), 44u * kHeight);  // frames 1, 2 hold only used pixels
  EXPECT_EQ(three.batches[1].cloud.size(), 0u);
  EXPECT_EQ(three.batches[2].cloud.size(), 0u);
  for (size_t i = 0; i < three.batches[0].cloud.size(); ++i) {
    EXPECT_NEAR(three.batches[0].cloud.points[i].z(), kWallDepth, 1e-4);
    EXPECT_NEAR(three.batches[0].cloud.normals[i].z(), -1.f, 1e-6);
    EXPECT_EQ(three.batches[0].num_views[i], 3);
    // Colour: the mean of the three frames' grey levels 0, 10, 20.
    EXPECT_EQ(three.batches[0].cloud.colors[i][0], 10);
  }
  // Seen by at least two frames (N_min = 1): 64 wall columns (frame-0 u0 in [10, 74)), each once.
  const Result two = FuseWall(WallOptions(1, 2), 3);
  EXPECT_EQ(two.points, 64 * kHeight);
  EXPECT_EQ(two.batches[0].cloud.size(), 54u * kHeight);
  EXPECT_EQ(two.batches[1].cloud.size(), 10u * kHeight);
}

TEST(FusionWall, PointsAreTheAverageOfTheViews) {
  // Frame 1 sees the wall 0.5 % too far: the fused depth is the mean of 10, 10.05 and 10.
  const Result r = FuseWall(WallOptions(2, 2), 3, [](int k, Frame&, DepthNormalMaps& m) {
    if (k == 1) m.depth.Fill(static_cast<float>(kWallDepth * 1.005));
  });
  ASSERT_GT(r.batches[0].cloud.size(), 0u);
  // Frame 1's point is off along its own ray; its depth is what moves the mean.
  EXPECT_NEAR(r.batches[0].cloud.points[0].z(), kWallDepth * (1 + 0.005 / 3), 1e-4);
}

TEST(FusionWall, RelativeDepthThreshold) {
  // Frame 2 1.5 % too far: inconsistent (epsilon = 1 %), so nothing has two consistent sources.
  const Result far = FuseWall(WallOptions(2, 2), 3, [](int k, Frame&, DepthNormalMaps& m) {
    if (k == 2) m.depth.Fill(static_cast<float>(kWallDepth * 1.015));
  });
  EXPECT_EQ(far.points, 0);
  const Result near = FuseWall(WallOptions(2, 2), 3, [](int k, Frame&, DepthNormalMaps& m) {
    if (k == 2) m.depth.Fill(static_cast<float>(kWallDepth * 1.005));
  });
  EXPECT_EQ(near.points, 44 * kHeight);
}

TEST(FusionWall, NormalAngleThreshold) {
  auto tilted = [](double degrees) {
    return [degrees](int k, Frame&, DepthNormalMaps& m) {
      if (k != 2) return;
      const double a = degrees * M_PI / 180;
      for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
          m.normal(x, y, 0) = static_cast<float>(std::sin(a));
          m.normal(x, y, 2) = static_cast<float>(-std::cos(a));
        }
      }
    };
  };
  EXPECT_EQ(FuseWall(WallOptions(2, 2), 3, tilted(8)).points, 44 * kHeight);  // theta = 10 deg
  EXPECT_EQ(FuseWall(WallOptions(2, 2), 3, tilted(12)).points, 0);
}

TEST(FusionWall, ReprojectionThreshold) {
  // Frame 2 0.8 % too far (within epsilon): its forward-backward error is 20 px * 0.008 / 1.008 =
  // 0.159 px from frame 0 and 0.079 px from frame 1.
  auto far = [](int k, Frame&, DepthNormalMaps& m) {
    if (k == 2) m.depth.Fill(static_cast<float>(kWallDepth * 1.008));
  };
  FusionOptions o = WallOptions(2, 2);
  o.max_reprojection = 0.2f;
  const Result loose = FuseWall(o, 3, far);
  EXPECT_EQ(loose.batches[0].cloud.size(), 44u * kHeight);
  o.max_reprojection = 0.12f;
  const Result tight = FuseWall(o, 3, far);
  EXPECT_EQ(tight.batches[0].cloud.size(), 0u);             // frame 2 fails gamma from frame 0
  EXPECT_EQ(tight.batches[1].cloud.size(), 44u * kHeight);  // but passes it from frame 1
}

TEST(FusionWall, MasksAreHonoured) {
  // Reference mask: the left half of frame 0 is ignored.
  const Result half = FuseWall(WallOptions(2, 2), 3, [](int k, Frame& f, DepthNormalMaps&) {
    if (k != 0) return;
    f.mask = ImageU8(kWidth, kHeight, 1, 255);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth / 2; ++x) f.mask(x, y) = 0;
    }
  });
  EXPECT_EQ(half.points, 32 * kHeight);
  // A fully masked source leaves every reference with at most one consistent source.
  const Result none = FuseWall(WallOptions(2, 2), 3, [](int k, Frame& f, DepthNormalMaps&) {
    if (k == 2) f.mask = ImageU8(kWidth, kHeight, 1, 0);
  });
  EXPECT_EQ(none.points, 0);
}

TEST(FusionWall, DepthAndCostLimits) {
  FusionOptions o = WallOptions(2, 2);
  o.max_depth = 9.f;
  EXPECT_EQ(FuseWall(o, 3).points, 0);
  o = WallOptions(2, 2);
  o.max_cost = 0.5f;
  // Frame 1 has a high cost everywhere: its pixels are not used.
  EXPECT_EQ(
      FuseWall(o, 3, [](int k, Frame&, DepthNormalMaps& m) { m.cost.Fill(k == 1 ? 1.f : 0.1f); })
          .points,
      0);
}

TEST(FusionStreaming, WindowStaysBoundedAndBatchesComeInOrder) {
  const FusionOptions o = WallOptions(2, 3);
  StreamingFusion fusion(o);
  int expected_next = 0;
  int max_held = 0;
  for (int k = 0; k < 60; ++k) {
    for (FusedBatch& b : fusion.Push(k, WallFrame(k), WallMaps())) {
      EXPECT_EQ(b.frame, expected_next++);
      EXPECT_EQ(b.frame, k - o.window_radius);  // a reference is fused when its last source arrives
    }
    max_held = std::max(max_held, fusion.stats().frames_held);
  }
  for (FusedBatch& b : fusion.Finish()) EXPECT_EQ(b.frame, expected_next++);
  EXPECT_EQ(expected_next, 60);
  EXPECT_LE(max_held, 2 * o.window_radius);
  EXPECT_EQ(fusion.stats().frames_held, 0);
  EXPECT_EQ(fusion.stats().frames_fused, 60);
  EXPECT_EQ(fusion.stats().input_pixels, 60 * kWidth * kHeight);
  // The wall scrolls by 10 columns a frame: all but the last frames' fresh columns are covered.
  EXPECT_GT(fusion.stats().Completeness(), 0.9);
  EXPECT_LE(fusion.stats().covered_pixels, fusion.stats().input_pixels);
}

TEST(FusionStreaming, GapsInTheSequence) {
  // Frames 1 and 3 have no maps (PatchMatch skipped them): frame 0 still has frames 2 and 4 within
  // a radius of 4.
  StreamingFusion fusion(WallOptions(2, 4));
  int64_t points = 0;
  for (int k : {0, 2, 4}) {
    for (FusedBatch& b : fusion.Push(k, WallFrame(k), WallMaps())) points += b.cloud.size();
  }
  for (FusedBatch& b : fusion.Finish()) points += b.cloud.size();
  EXPECT_EQ(points, 24 * kHeight);  // seen by frames 0, 2 and 4: columns [40, 64) of frame 0
}

TEST(FusionErrors, CorruptFrameIsNamed) {
  StreamingFusion fusion(WallOptions(2, 2));
  fusion.Push(0, WallFrame(0), WallMaps());
  DepthNormalMaps bad = WallMaps();
  bad.depth(5, 7) = std::numeric_limits<float>::quiet_NaN();
  try {
    fusion.Push(1, WallFrame(1), std::move(bad));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "frame 1 (wall_1.png)");
    EXPECT_EQ(e.problem(), "depth is NaN at pixel (5, 7)");
  }
}

TEST(FusionErrors, KindsOfCorruption) {
  auto problem = [](const std::function<void(Frame&, DepthNormalMaps&)>& edit) -> std::string {
    StreamingFusion fusion(WallOptions(2, 2));
    Frame f = WallFrame(0);
    DepthNormalMaps m = WallMaps();
    edit(f, m);
    try {
      fusion.Push(0, f, std::move(m));
    } catch (const InputError& e) {
      return e.problem();
    }
    return "";
  };
  EXPECT_EQ(problem([](Frame&, DepthNormalMaps& m) { m.depth(1, 2) = -3.f; }),
            "depth is negative (-3) at pixel (1, 2)");
  EXPECT_EQ(problem([](Frame&, DepthNormalMaps& m) {
              m.depth(0, 0) = std::numeric_limits<float>::infinity();
            }),
            "depth is infinite at pixel (0, 0)");
  EXPECT_EQ(problem([](Frame&, DepthNormalMaps& m) { m.normal(3, 4, 2) = -0.5f; }),
            "normal at pixel (3, 4) is not a unit vector (length 0.5)");
  EXPECT_EQ(problem([](Frame&, DepthNormalMaps& m) { m.depth = ImageF(10, 10, 1, 1.f); }),
            "depth map is 10x10, but the camera is 64x32");
  EXPECT_EQ(problem([](Frame& f, DepthNormalMaps&) {
              f.T_world_camera.translation().x() = std::numeric_limits<double>::quiet_NaN();
            }),
            "pose is not a rigid transform (NaN, or a rotation that is not orthonormal)");
  EXPECT_EQ(problem([](Frame& f, DepthNormalMaps&) { f.mask = ImageU8(3, 3, 1, 1); }),
            "mask is 3x3x1, expected 64x32x1");
  EXPECT_EQ(problem([](Frame& f, DepthNormalMaps&) { f.camera.fx = 0; }).rfind("camera: ", 0), 0u);
  EXPECT_EQ(problem([](Frame&, DepthNormalMaps&) {}), "");
}

TEST(FusionErrors, CorruptFrameSkippedWithWarning) {
  FusionOptions o = WallOptions(1, 2);
  o.skip_corrupt_frames = true;
  std::vector<std::string> warnings;
  SetLogSink([&](LogLevel level, const std::string& message) {
    if (level == LogLevel::kWarning) warnings.push_back(message);
  });
  const Result skipped = FuseWall(o, 4, [](int k, Frame&, DepthNormalMaps& m) {
    if (k == 2) m.depth(0, 0) = std::numeric_limits<float>::quiet_NaN();
  });
  SetLogSink(nullptr);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("frame 2 (wall_2.png): depth is NaN at pixel (0, 0)"),
            std::string::npos)
      << warnings[0];
  // The same as a sequence in which frame 2 has no maps at all.
  const Result without = FuseWall(o, 4, [](int k, Frame&, DepthNormalMaps& m) {
    if (k == 2) m = DepthNormalMaps();
  });
  EXPECT_EQ(skipped.points, without.points);
  EXPECT_GT(skipped.points, 0);
}

TEST(FusionErrors, OrderAndOptions) {
  StreamingFusion fusion(WallOptions(2, 2));
  fusion.Push(3, WallFrame(0), WallMaps());
  EXPECT_THROW(fusion.Push(3, WallFrame(1), WallMaps()), std::invalid_argument);
  EXPECT_THROW(fusion.Push(2, WallFrame(1), WallMaps()), std::invalid_argument);
  fusion.Finish();
  EXPECT_THROW(fusion.Push(9, WallFrame(1), WallMaps()), std::logic_error);

  std::string error;
  FusionOptions o;
  EXPECT_TRUE(o.Check(&error));
  o.min_views = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "min_views: must be >= 1 (is 0)");
  o = FusionOptions();
  o.window_radius = 9;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "window_radius: must be <= 8 (is 9)");
  o = FusionOptions();
  o.max_normal_angle_deg = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "max_normal_angle_deg: must be in (0, 180] (is 0)");
  EXPECT_THROW(StreamingFusion{o}, std::invalid_argument);
}

TEST(FusionState, RestoredFusionContinuesExactly) {
  const FusionOptions o = WallOptions(2, 3);
  auto edit = [](int k, Frame& f, DepthNormalMaps& m) {
    // Something that differs per frame and per pixel.
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) m.depth(x, y) *= 1.f + 0.001f * ((x * 7 + y * 3 + k) % 5);
    }
    f.image(1, 1, 0) = static_cast<uint8_t>(k);
  };
  const Result whole = FuseWall(o, 12, edit);

  StreamingFusion first(o);
  Result split;
  std::string state;
  for (int k = 0; k < 7; ++k) {
    Frame f = WallFrame(k);
    DepthNormalMaps m = WallMaps();
    edit(k, f, m);
    split = Collect(first.Push(k, f, std::move(m)), std::move(split));
  }
  state = first.SaveState();
  StreamingFusion second(o);
  second.RestoreState(state);
  EXPECT_EQ(second.last_frame(), 6);
  for (int k = 7; k < 12; ++k) {
    Frame f = WallFrame(k);
    DepthNormalMaps m = WallMaps();
    edit(k, f, m);
    split = Collect(second.Push(k, f, std::move(m)), std::move(split));
  }
  split = Collect(second.Finish(), std::move(split));
  ASSERT_EQ(split.batches.size(), whole.batches.size());
  EXPECT_GT(whole.points, 0);
  for (size_t b = 0; b < whole.batches.size(); ++b) {
    ASSERT_EQ(split.batches[b].cloud.size(), whole.batches[b].cloud.size()) << "batch " << b;
    for (size_t i = 0; i < whole.batches[b].cloud.size(); ++i) {
      EXPECT_EQ(split.batches[b].cloud.points[i], whole.batches[b].cloud.points[i]);
    }
  }
  EXPECT_EQ(second.stats().points, whole.points);

  // Damaged, truncated or foreign states are refused with the reason.
  StreamingFusion third(o);
  std::string damaged = state;
  damaged[damaged.size() / 2] ^= 0x40;
  try {
    third.RestoreState(damaged);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "fusion state: corrupt (checksum mismatch)");
  }
  EXPECT_THROW(third.RestoreState(state.substr(0, 20)), InputError);
  EXPECT_THROW(third.RestoreState("not a state"), InputError);
  FusionOptions other = o;
  other.min_views = 3;
  StreamingFusion fourth(other);
  try {
    fourth.RestoreState(state);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problem(), "was saved with other fusion options than these");
  }
}

}  // namespace
}  // namespace urbanmvs::fusion
