// The "keypoints" provider: projection, visibility, densification and alignment on the synthetic
// street.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "sensors_test_util.h"
#include "test_data.h"
#include "urbanmvs/io/colmap_model.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/sim/street_io.h"

namespace urbanmvs::sensors {
namespace {

using testing::SensorStreet;

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Relative depth error of every sample against the exact depth of its nearest pixel.
std::vector<double> SampleErrors(const SparseDepth& samples, const ImageF& gt) {
  std::vector<double> e;
  for (const DepthSample& s : samples) {
    const int x = static_cast<int>(std::lround(s.u)), y = static_cast<int>(std::lround(s.v));
    const float g = gt(x, y);
    if (g > 0) e.push_back(std::abs(s.depth - g) / g);
  }
  return e;
}

std::string StreetModelDir() {
  static const std::string dir = [] {
    const std::string d = urbanmvs::testing::TempDir("street_colmap");
    io::WriteColmapModelText(d, sim::KeypointModel(SensorStreet()));
    return d;
  }();
  return dir;
}

TEST(KeypointProvider, ColmapKeypointsProjectOntoTheExactDepth) {
  const sim::SyntheticStreet& street = SensorStreet();
  KeypointSeedOptions o;
  o.path = StreetModelDir();
  auto provider = MakeKeypointSeedProvider(o);
  EXPECT_EQ(provider->name(), "keypoints");
  provider->Prepare(street.sequence);
  std::vector<double> errors;
  size_t total = 0;
  for (int f = 0; f < street.sequence.size(); ++f) {
    const SeedResult r = provider->Compute(street.sequence, f);
    total += r.samples.size();
    for (double e : SampleErrors(r.samples, street.depth[f])) errors.push_back(e);
    // Every sample seeds its window: at least one window, at most all of them.
    EXPECT_GE(r.map.NumSeeded(), r.samples.empty() ? 0u : 25u);
    EXPECT_LE(r.map.NumSeeded(), 25 * r.samples.size());
  }
  EXPECT_GT(total, 100u * street.sequence.size());
  // keypoint_depth_noise is 1 % (sigma), 5 % outliers: the median of |error| is ~0.7 %.
  const double median = Median(errors);
  std::printf("%zu keypoint samples, median relative depth error %.4f\n", total, median);
  EXPECT_LT(median, 0.015);
  EXPECT_GT(median, 0.003);
}

TEST(KeypointProvider, ObservedOnlyKeepsTheFramesOwnKeypoints) {
  const sim::SyntheticStreet& street = SensorStreet();
  KeypointSeedOptions o;
  o.path = StreetModelDir();
  o.projection.observed_only = true;
  auto observed = MakeKeypointSeedProvider(o);
  o.projection.observed_only = false;
  auto all = MakeKeypointSeedProvider(o);
  observed->Prepare(street.sequence);
  all->Prepare(street.sequence);
  const int f = 4;
  const size_t n_observed = observed->Samples(street.sequence, f).size();
  const size_t n_all = all->Samples(street.sequence, f).size();
  size_t expected = 0;
  for (const sim::SimKeypoint& k : street.keypoints) {
    for (const sim::SimObservation& obs : k.observations) expected += obs.frame == f;
  }
  // The observations of this frame, less the few whose noisy 3D point projects outside the image.
  EXPECT_LE(n_observed, expected);
  EXPECT_GE(n_observed, 0.98 * expected);
  EXPECT_GT(n_all, n_observed);  // points seen from other frames, some hidden here
}

TEST(KeypointProvider, ExplicitTransformMatchesTheColmapImageAlignment) {
  const sim::SyntheticStreet& street = SensorStreet();
  // The model in a frame shifted by t: X_model = X_world + t (like KITTI's X_colmap = X_kitti +
  // t_2).
  const Eigen::Vector3d t(0.06, -0.001, 0.002);
  io::ColmapModel model = sim::KeypointModel(street);
  Pose shift = Pose::Identity();
  shift.translation() = t;
  for (auto& [id, image] : model.images)
    io::SetColmapPose(shift * io::ColmapTWorldCamera(image), &image);
  for (auto& [id, point] : model.points3d) point.xyz += t;
  const std::string dir = urbanmvs::testing::TempDir("shifted_model");
  io::WriteColmapModelText(dir, model);

  KeypointSeedOptions o;
  o.path = dir;
  o.alignment = KeypointAlignmentMode::kExplicit;
  o.translation_x = -t.x();
  o.translation_y = -t.y();
  o.translation_z = -t.z();
  auto explicit_provider = MakeKeypointSeedProvider(o);
  o.alignment = KeypointAlignmentMode::kAuto;  // finds the image names: colmap_images
  auto auto_provider = MakeKeypointSeedProvider(o);
  o.alignment = KeypointAlignmentMode::kExplicit;
  o.translation_x = o.translation_y = o.translation_z = 0;  // ignoring the shift
  auto wrong_provider = MakeKeypointSeedProvider(o);
  explicit_provider->Prepare(street.sequence);
  auto_provider->Prepare(street.sequence);
  wrong_provider->Prepare(street.sequence);
  const SparseDepth a = explicit_provider->Samples(street.sequence, 3);
  const SparseDepth b = auto_provider->Samples(street.sequence, 3);
  const SparseDepth c = wrong_provider->Samples(street.sequence, 3);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  double max_du = 0, max_dc = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    max_du = std::max(
        max_du, static_cast<double>(std::abs(a[i].u - b[i].u) + std::abs(a[i].depth - b[i].depth)));
  }
  for (size_t i = 0; i < std::min(a.size(), c.size()); ++i) {
    max_dc = std::max(max_dc, static_cast<double>(std::abs(a[i].u - c[i].u)));
  }
  EXPECT_LT(max_du, 1e-3);
  EXPECT_GT(max_dc, 0.1);  // 6 cm sideways at a few metres is a visible shift
  // Against the ground truth, the aligned samples match.
  EXPECT_LT(Median(SampleErrors(a, street.depth[3])), 0.015);
}

TEST(KeypointProvider, LocalFitNormalsOnThePlanarFacades) {
  const sim::SyntheticStreet& street = SensorStreet();
  KeypointSeedOptions o;
  o.path = StreetModelDir();
  o.projection.normals = KeypointNormals::kLocalFit;
  o.projection.fit_max_residual = 0.02;
  auto provider = MakeKeypointSeedProvider(o);
  provider->Prepare(street.sequence);
  int fitted = 0, good = 0;
  for (int f = 0; f < street.sequence.size(); ++f) {
    for (const DepthSample& s : provider->Samples(street.sequence, f)) {
      if (s.normal.squaredNorm() == 0) continue;
      ++fitted;
      const int x = static_cast<int>(std::lround(s.u)), y = static_cast<int>(std::lround(s.v));
      const Eigen::Vector3f gt(street.normal[f](x, y, 0), street.normal[f](x, y, 1),
                               street.normal[f](x, y, 2));
      good += s.normal.dot(gt) > std::cos(15.0 * 3.14159265 / 180);
    }
  }
  std::printf("local fit: %d normals, %d within 15 degrees of the truth\n", fitted, good);
  EXPECT_GT(fitted, 200);
  EXPECT_GT(good, 0.7 * fitted);
}

TEST(KeypointProvider, PerImageFilesAndTheirErrors) {
  const sim::SyntheticStreet& street = SensorStreet();
  const std::string dir = urbanmvs::testing::TempDir("per_image_provider");
  for (const Frame& f : street.sequence.frames) {
    testing::WriteText(ImageKeypointPath(dir, f.name), "10 20 5\n100 50 8 0.5\n400 50 8\n");
  }
  KeypointSeedOptions o;
  o.path = dir;
  auto provider = MakeKeypointSeedProvider(o);
  provider->Prepare(street.sequence);
  const SeedResult r = provider->Compute(street.sequence, 2);
  ASSERT_EQ(r.samples.size(), 2u);  // (400, 50) is outside the 320 x 96 image
  EXPECT_EQ(r.map.NumSeeded(), 50u);
  EXPECT_EQ(r.map.depth(100, 50), 8.f);
  EXPECT_EQ(r.map.confidence(100, 50), 0.5f);
  // Files made for twice the resolution.
  o.source_width = 640;
  auto half = MakeKeypointSeedProvider(o);
  half->Prepare(street.sequence);
  const SparseDepth s = half->Samples(street.sequence, 2);
  ASSERT_EQ(s.size(), 3u);  // (400, 50) -> (199.75, 24.75)
  EXPECT_FLOAT_EQ(s[2].u, 199.75f);
  // A missing file names itself.
  std::filesystem::remove(ImageKeypointPath(dir, street.sequence.frames[5].name));
  auto broken = MakeKeypointSeedProvider(o);
  testing::ExpectInputError([&] { broken->Prepare(street.sequence); },
                            ImageKeypointPath(dir, street.sequence.frames[5].name), "cannot open");
}

TEST(KeypointProvider, BadOptionsAndFiles) {
  KeypointSeedOptions o;
  EXPECT_THROW(MakeKeypointSeedProvider(o), std::invalid_argument);  // no path
  o.path = "/nonexistent/keypoints.txt";
  testing::ExpectInputError([&] { MakeKeypointSeedProvider(o); }, o.path, "does not exist");
  o.projection.window = 4;
  try {
    MakeKeypointSeedProvider(o);
    ADD_FAILURE() << "window 4 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("window"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace urbanmvs::sensors
