// Keypoint readers (COLMAP, PLY, text, per-image files), their errors, and the model-to-world
// alignment.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "sensors_test_util.h"
#include "test_data.h"
#include "urbanmvs/io/colmap_model.h"
#include "urbanmvs/io/ply_io.h"
#include "urbanmvs/sensors/world_keypoints.h"
#include "urbanmvs/sim/street_io.h"

namespace urbanmvs::sensors {
namespace {

using testing::ExpectInputError;
using testing::WriteText;
namespace fs = std::filesystem;

TEST(KeypointReaders, TextXyz) {
  const std::string dir = urbanmvs::testing::TempDir("xyz");
  const std::string path = dir + "/points.txt";
  WriteText(path, "# x y z\n1 2 3\n\n  -4.5 0 12 255 255 255\n7e-1 8 9  # comment\n");
  const WorldKeypoints k = ReadXyzKeypoints(path);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k.points[1], Eigen::Vector3d(-4.5, 0, 12));
  EXPECT_DOUBLE_EQ(k.points[2].x(), 0.7);
  EXPECT_FALSE(k.has_tracks);
  EXPECT_EQ(DetectKeypointFormat(path), KeypointFormat::kXyz);
  EXPECT_EQ(ReadWorldKeypoints(path, KeypointFormat::kAuto).size(), 3u);
}

TEST(KeypointReaders, TextXyzBadInput) {
  const std::string dir = urbanmvs::testing::TempDir("xyz_bad");
  ExpectInputError([&] { ReadXyzKeypoints(dir + "/missing.txt"); }, dir + "/missing.txt",
                   "cannot open");
  WriteText(dir + "/nan.txt", "1 2 3\n4 nan 6\n");
  ExpectInputError([&] { ReadXyzKeypoints(dir + "/nan.txt"); }, dir + "/nan.txt",
                   "line 2: value is not finite");
  WriteText(dir + "/short.txt", "1 2 3\n4 5\n");
  ExpectInputError([&] { ReadXyzKeypoints(dir + "/short.txt"); }, dir + "/short.txt",
                   "line 2: expected 'x y z'");
  WriteText(dir + "/text.txt", "1 2 three\n");
  ExpectInputError([&] { ReadXyzKeypoints(dir + "/text.txt"); }, dir + "/text.txt",
                   "not a number: 'three'");
  WriteText(dir + "/empty.txt", "# nothing\n");
  ExpectInputError([&] { ReadXyzKeypoints(dir + "/empty.txt"); }, dir + "/empty.txt",
                   "no keypoints");
  ExpectInputError([&] { DetectKeypointFormat(dir + "/nowhere"); }, dir + "/nowhere",
                   "does not exist");
}

TEST(KeypointReaders, PlyAndItsErrors) {
  const std::string dir = urbanmvs::testing::TempDir("ply");
  PointCloud cloud;
  cloud.points = {{1, 2, 3}, {4, 5, 6}};
  io::WritePly(dir + "/k.ply", cloud);
  const WorldKeypoints k = ReadWorldKeypoints(dir + "/k.ply", KeypointFormat::kAuto);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k.points[1], Eigen::Vector3d(4, 5, 6));
  // Truncated binary data.
  const std::string bytes = [&] {
    std::ifstream in(dir + "/k.ply", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  WriteText(dir + "/cut.ply", bytes.substr(0, bytes.size() - 5));
  ExpectInputError([&] { ReadPlyKeypoints(dir + "/cut.ply"); }, dir + "/cut.ply", "truncated");
  WriteText(dir + "/none.ply",
            "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n");
  ExpectInputError([&] { ReadPlyKeypoints(dir + "/none.ply"); }, dir + "/none.ply", "no vertices");
}

TEST(KeypointReaders, ColmapModelWithTracks) {
  const sim::SyntheticStreet& street = testing::SensorStreet();
  const std::string dir = urbanmvs::testing::TempDir("colmap");
  const io::ColmapModel model = sim::KeypointModel(street);
  io::WriteColmapModelText(dir, model);
  EXPECT_EQ(DetectKeypointFormat(dir), KeypointFormat::kColmap);
  const WorldKeypoints k = ReadColmapKeypoints(dir);
  EXPECT_EQ(k.size(), model.points3d.size());
  EXPECT_TRUE(k.has_tracks);
  EXPECT_EQ(k.image_poses.size(), static_cast<size_t>(street.sequence.size()));
  size_t observations = 0, expected = 0;
  for (const auto& [name, points] : k.points_by_image) observations += points.size();
  for (const auto& [id, p] : model.points3d) expected += p.track.size();
  EXPECT_EQ(observations, expected);
  ASSERT_TRUE(k.points_by_image.count("000003.png"));
  // min_observations drops the short tracks.
  size_t long_tracks = 0;
  for (const auto& [id, p] : model.points3d) long_tracks += p.track.size() >= 5;
  EXPECT_EQ(ReadColmapKeypoints(dir, 5).size(), long_tracks);
  EXPECT_LT(long_tracks, k.size());
}

TEST(KeypointReaders, ColmapBadInput) {
  const std::string dir = urbanmvs::testing::TempDir("colmap_bad");
  ExpectInputError([&] { ReadColmapKeypoints(dir); }, dir, "cameras");
  const io::ColmapModel model = sim::KeypointModel(testing::SensorStreet());
  io::WriteColmapModelText(dir, model);
  // A NaN coordinate in points3D.txt.
  std::ifstream in(dir + "/points3D.txt");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t line = text.find('\n', text.rfind("# ") + 1) + 1;  // first data line
  const size_t space = text.find(' ', line);
  text.replace(space + 1, text.find(' ', space + 1) - space - 1, "nan");
  WriteText(dir + "/points3D.txt", text);
  try {
    ReadColmapKeypoints(dir);
    ADD_FAILURE() << "no error for a NaN point";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points3D.txt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadColmapKeypoints(urbanmvs::testing::TempDir("colmap_empty") + "/x"), InputError);
}

TEST(KeypointReaders, PerImageFiles) {
  const std::string dir = urbanmvs::testing::TempDir("per_image");
  WriteText(dir + "/000010.txt", "10 20 5.5\n# a comment\n100.25 50 12 0.5\n");
  EXPECT_EQ(ImageKeypointPath(dir, "000010.png"), dir + "/000010.txt");
  EXPECT_EQ(DetectKeypointFormat(dir), KeypointFormat::kPerImage);
  const SparseDepth s = ReadImageKeypoints(dir + "/000010.txt");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].u, 10.f);
  EXPECT_EQ(s[0].depth, 5.5f);
  EXPECT_EQ(s[0].confidence, 1.f);
  EXPECT_EQ(s[1].confidence, 0.5f);
  // Half resolution: pixel-centre aware.
  const SparseDepth half = ReadImageKeypoints(dir + "/000010.txt", 0.5);
  EXPECT_FLOAT_EQ(half[0].u, 4.75f);  // (10 + 0.5) / 2 - 0.5
  EXPECT_FLOAT_EQ(half[0].v, 9.75f);
  EXPECT_EQ(half[0].depth, 5.5f);
}

TEST(KeypointReaders, PerImageBadInput) {
  const std::string dir = urbanmvs::testing::TempDir("per_image_bad");
  ExpectInputError([&] { ReadImageKeypoints(dir + "/000001.txt"); }, dir + "/000001.txt",
                   "cannot open");
  WriteText(dir + "/nan.txt", "1 2 3\n4 5 nan\n");
  ExpectInputError([&] { ReadImageKeypoints(dir + "/nan.txt"); }, dir + "/nan.txt",
                   "line 2: value is not finite");
  WriteText(dir + "/neg.txt", "1 2 -3\n");
  ExpectInputError([&] { ReadImageKeypoints(dir + "/neg.txt"); }, dir + "/neg.txt",
                   "line 1: depth must be > 0");
  WriteText(dir + "/cols.txt", "1 2\n");
  ExpectInputError([&] { ReadImageKeypoints(dir + "/cols.txt"); }, dir + "/cols.txt",
                   "line 1: expected 'u v depth [confidence]'");
  WriteText(dir + "/conf.txt", "1 2 3 1.5\n");
  ExpectInputError([&] { ReadImageKeypoints(dir + "/conf.txt"); }, dir + "/conf.txt",
                   "line 1: confidence must be in [0, 1]");
}

TEST(KeypointAlignment, RecoversAKnownModelFrame) {
  const sim::SyntheticStreet& street = testing::SensorStreet();
  const std::string dir = urbanmvs::testing::TempDir("colmap_shifted");
  io::ColmapModel model = sim::KeypointModel(street);
  // Move the model into another frame: X_model = T_model_world X_world.
  Pose T_model_world = Pose::Identity();
  T_model_world.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  T_model_world.translation() = Eigen::Vector3d(5, -2, 40);
  for (auto& [id, image] : model.images)
    io::SetColmapPose(T_model_world * io::ColmapTWorldCamera(image), &image);
  for (auto& [id, point] : model.points3d) point.xyz = T_model_world * point.xyz;
  io::WriteColmapModelText(dir, model);
  const WorldKeypoints k = ReadColmapKeypoints(dir);
  const KeypointAlignment a = AlignToSequence(k, street.sequence);
  EXPECT_EQ(a.num_matched, street.sequence.size());
  EXPECT_LT(a.max_translation_error, 1e-4);  // the text model keeps 17 digits; poses are exact
  EXPECT_LT(a.max_rotation_error_deg, 1e-4);
  const Pose expected = T_model_world.inverse();
  EXPECT_LT((a.T_world_model.matrix() - expected.matrix()).norm(), 1e-6);
  // Names that match no frame.
  Sequence other = street.sequence;
  for (Frame& f : other.frames) f.name = "x" + f.name;
  ExpectInputError([&] { AlignToSequence(k, other); }, dir, "no image name matches");
  WorldKeypoints no_poses = k;
  no_poses.image_poses.clear();
  ExpectInputError([&] { AlignToSequence(no_poses, street.sequence); }, dir, "no image poses");
}

}  // namespace
}  // namespace urbanmvs::sensors
