// PatchMatchOptions::Check: every number has a finite range, so a typo in a config is an error
// naming the key instead of a run that never ends (num_view_samples: 2000000000) or a search to
// infinity (max_depth: .inf).
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "urbanmvs/mvs/patch_match_options.h"

namespace urbanmvs::mvs {
namespace {

std::string ErrorOf(void (*change)(PatchMatchOptions&)) {
  PatchMatchOptions o;
  change(o);
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  return error;
}

TEST(PatchMatchOptions, DefaultsPassAndUnboundedOrNonFiniteValuesAreRefused) {
  std::string error;
  EXPECT_TRUE(PatchMatchOptions().Check(&error)) << error;
  constexpr float inf = std::numeric_limits<float>::infinity();
  EXPECT_NE(ErrorOf([](PatchMatchOptions& o) {
              o.num_view_samples = 2000000000;
            }).find("num_view_samples"),
            std::string::npos);
  EXPECT_NE(ErrorOf([](PatchMatchOptions& o) { o.max_depth = INFINITY; }).find("max_depth"),
            std::string::npos);
  EXPECT_NE(ErrorOf([](PatchMatchOptions& o) { o.min_depth = NAN; }).find("min_depth"),
            std::string::npos);
  EXPECT_NE(ErrorOf([](PatchMatchOptions& o) {
              o.num_geom_iterations = 1000000;
            }).find("num_geom_iterations"),
            std::string::npos);
  EXPECT_NE(ErrorOf([](PatchMatchOptions& o) { o.tau = inf; }).find("tau"), std::string::npos);
  EXPECT_NE(
      ErrorOf([](PatchMatchOptions& o) { o.seed_prior_weight = inf; }).find("seed_prior_weight"),
      std::string::npos);
  EXPECT_NE(ErrorOf([](PatchMatchOptions& o) { o.gpu_streams = 100000; }).find("gpu_streams"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf([](PatchMatchOptions& o) { o.seed_fallback_cost = 3.f; }).find("seed_fallback_cost"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf([](PatchMatchOptions& o) { o.seed_fallback_views = 5; }).find("seed_fallback_views"),
      std::string::npos);
}

}  // namespace
}  // namespace urbanmvs::mvs
