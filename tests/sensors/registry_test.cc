// The provider registry: creation by name, options from the config, errors.
#include <stdexcept>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "sensors_test_util.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::sensors {
namespace {

TEST(SeedProviderRegistry, ListsTheBuiltInProviders) {
  std::vector<std::string> names;
  for (const SeedProviderEntry& e : SeedProviders()) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"none", "keypoints", "tracked_keypoints", "lidar",
                                             "stereo"}));
  EXPECT_EQ(SeedProviderNames(), "none, keypoints, tracked_keypoints, lidar, stereo");
  for (const char* name : {"none", "lidar", "stereo", "tracked_keypoints"}) {
    EXPECT_EQ(CreateSeedProvider(name)->name(), name);
  }
}

// What each provider needs of a dataset, said by the provider (commands load it; none compares
// names).
TEST(SeedProviderRegistry, ProvidersSayWhatTheyNeed) {
  for (const char* name : {"none", "lidar", "stereo", "tracked_keypoints"}) {
    const auto provider = CreateSeedProvider(name);
    EXPECT_EQ(provider->NeedsScans(), std::string(name) == "lidar") << name;
    EXPECT_EQ(provider->NeedsRightCamera(), std::string(name) == "stereo") << name;
    EXPECT_EQ(provider->GivesSeeds(), std::string(name) != "none") << name;
  }
}

TEST(SeedProviderRegistry, UnknownNamesAreErrors) {
  testing::ExpectInputError([] { CreateSeedProvider("radar"); }, "seed provider",
                            "unknown seed provider 'radar' (known: none, keypoints");
  const io::Config config = io::Config::FromString("seeds:\n  provider: sonar\n", "run.yaml");
  testing::ExpectInputError([&] { CreateSeedProvider(config); }, "run.yaml",
                            "unknown seed provider 'sonar'");
}

TEST(SeedProviderRegistry, OptionsComeFromTheConfig) {
  const io::Config config = io::Config::FromString(
      "seeds:\n"
      "  provider: lidar\n"
      "  lidar:\n"
      "    mode: densify\n"
      "    window: 3\n"
      "    quality:\n"
      "      max_samples: 40\n",
      "run.yaml");
  auto provider = CreateSeedProvider(config);
  EXPECT_EQ(provider->name(), "lidar");
  EXPECT_EQ(provider->quality().max_samples, 40);
  EXPECT_TRUE(config.UnusedKeys().empty());
  const sim::SyntheticStreet& street = testing::SensorStreet();
  provider->Prepare(street.sequence);
  const SeedResult r = provider->Compute(street.sequence, 1);
  EXPECT_EQ(r.samples.size(), 40u);
  EXPECT_LE(r.map.NumSeeded(), 9u * 40u);
  EXPECT_GE(r.map.NumSeeded(), 40u);
}

TEST(SeedProviderRegistry, BadValuesNameTheKeyOrTheField) {
  const io::Config typo =
      io::Config::FromString("seeds:\n  lidar:\n    window: many\n", "bad.yaml");
  testing::ExpectInputError([&] { CreateSeedProvider("lidar", typo); }, "bad.yaml",
                            "seeds.lidar.window");
  const io::Config range =
      io::Config::FromString("seeds:\n  stereo:\n    block_size: 4\n", "range.yaml");
  try {
    CreateSeedProvider("stereo", range);
    ADD_FAILURE() << "block_size 4 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("block_size"), std::string::npos) << e.what();
  }
  const io::Config mode = io::Config::FromString("seeds:\n  lidar:\n    mode: mesh\n", "mode.yaml");
  testing::ExpectInputError([&] { CreateSeedProvider("lidar", mode); }, "mode.yaml", "mesh");
}

TEST(SeedProviderRegistry, NoneGivesNoSeedsAndTheSeedFunctionChecksSizes) {
  const sim::SyntheticStreet& street = testing::SensorStreet();
  auto none = CreateSeedProvider("none");
  auto fn = MakeSeedFunction(*none, street.sequence);
  EXPECT_TRUE(fn(0, street.sequence.frames[0]).empty());
  auto lidar = CreateSeedProvider("lidar");
  int calls = 0;
  auto seeded = MakeSeedFunction(*lidar, street.sequence, [&](int, const SeedResult& r) {
    ++calls;
    EXPECT_GT(r.samples.size(), 0u);
  });
  const SeedMap map = seeded(2, street.sequence.frames[2]);
  EXPECT_EQ(map.depth.width(), 320);
  EXPECT_EQ(calls, 1);
  Frame small = street.sequence.frames[2];
  small.camera = small.camera.Downsampled();
  EXPECT_THROW(seeded(2, small), std::invalid_argument);
  EXPECT_THROW(seeded(99, small), std::invalid_argument);
}

}  // namespace
}  // namespace urbanmvs::sensors
