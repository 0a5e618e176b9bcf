// The ablation library on a small synthetic street: the paper's rows, seeds that help the KP row,
// the table and the JSON.
#include "urbanmvs/studies/ablation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "urbanmvs/sensors/sample_provider.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::studies {
namespace {

TEST(Ablation, ThePapersRowsInTheOrderOfItsTable) {
  const std::vector<AblationRow>& rows = PaperAblationRows();
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows.front().name, "Baseline (ACMP)");
  EXPECT_FALSE(rows.front().ms || rows.front().kp || rows.front().gc || rows.front().ref);
  EXPECT_TRUE(rows.back().ms && rows.back().kp && rows.back().gc && rows.back().ref);
}

TEST(Ablation, KeypointSeedsImproveTheirRowAndEveryRowIsReported) {
  sim::SyntheticStreetOptions street;
  street.width = 160;
  street.height = 64;
  street.num_frames = 6;
  street.render_right = false;
  const sim::SyntheticStreet s = sim::GenerateStreet(street);
  // "Keypoints": 600 exact depths per frame, dense enough that their interpolation may stand in
  // for PatchMatch where it is unreliable.
  std::vector<SparseDepth> samples(s.sequence.size());
  std::mt19937 rng(3);
  for (int f = 0; f < s.sequence.size(); ++f) {
    std::uniform_int_distribution<int> u(0, street.width - 1), v(0, street.height - 1);
    while (samples[f].size() < 600) {
      const int x = u(rng), y = v(rng);
      if (s.depth[f](x, y) > 0) samples[f].push_back({float(x), float(y), s.depth[f](x, y)});
    }
  }
  sensors::SampleSeedOptions seed_options;
  seed_options.fall_back_to_seeds = true;
  const auto keypoints = sensors::MakeSampleSeedProvider(samples, seed_options);
  mvs::PatchMatchOptions base;
  base.backend = mvs::Backend::kCpu;
  base.num_scales = 2;
  base.num_geom_iterations = 1;
  base.num_threads = 2;
  refine::RefinerOptions refine;
  refine.num_iterations = 10;
  const std::vector<AblationRow> rows = {PaperAblationRows()[2], PaperAblationRows()[3]};
  int reported = 0;
  const std::vector<AblationResult> results = RunAblation(
      s.sequence, base, refine, *keypoints, rows, [&](const AblationResult&) { ++reported; });
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(reported, 2);
  const double plain = results[0].quality.dense.Mean().abs_rel;
  const double seeded = results[1].quality.dense.Mean().abs_rel;
  EXPECT_GT(results[0].quality.dense.Mean().completeness, 0.9);
  EXPECT_LT(seeded, 0.5 * plain) << "+ MS " << plain << ", + MS + KP " << seeded;
  EXPECT_GT(results[1].quality.filtered.Mean().completeness, 0.0);

  const std::string line = AblationTableLine(results[1]);
  EXPECT_EQ(line.rfind("| + MS + KP | yes | yes | - | - |", 0), 0u) << line;
  const std::string header = AblationTableHeader();
  EXPECT_EQ(std::count(header.begin(), header.end(), '\n'), 2);
  const std::string json = AblationJson(results, "street", "CPU");
  EXPECT_NE(json.find("\"name\": \"+ MS + KP\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"device\": \"CPU\""), std::string::npos);
}

}  // namespace
}  // namespace urbanmvs::studies
