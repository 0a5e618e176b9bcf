// RefinerOptions: the reference defaults, Check() naming each broken field, and the YAML field
// list.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/refine/refiner_options.h"

namespace urbanmvs::refine {
namespace {

TEST(RefinerOptions, DefaultsAreTheReferenceValues) {
  const RefinerOptions o;
  EXPECT_EQ(o.backend, mvs::Backend::kCpu);
  EXPECT_FLOAT_EQ(o.lambda, 7.5f);
  EXPECT_FLOAT_EQ(o.gamma, 5.5f);
  EXPECT_EQ(o.window_size, 9);
  EXPECT_EQ(o.patch_size, 3);
  EXPECT_EQ(o.max_neighbors, 20);
  EXPECT_FLOAT_EQ(o.sigma_intensity, 0.07f);
  EXPECT_FLOAT_EQ(o.sigma_spatial, 3.f);
  std::string error;
  EXPECT_TRUE(o.Check(&error)) << error;
}

TEST(RefinerOptions, CheckNamesTheField) {
  const std::map<std::string, void (*)(RefinerOptions&)> broken = {
      {"lambda", [](RefinerOptions& o) { o.lambda = 0.f; }},
      {"gamma", [](RefinerOptions& o) { o.gamma = -1.f; }},
      {"window_size", [](RefinerOptions& o) { o.window_size = 8; }},
      {"patch_size", [](RefinerOptions& o) { o.patch_size = 9; }},
      {"max_neighbors", [](RefinerOptions& o) { o.max_neighbors = 33; }},
      {"sigma_intensity", [](RefinerOptions& o) { o.sigma_intensity = 0.f; }},
      {"sigma_spatial", [](RefinerOptions& o) { o.sigma_spatial = -3.f; }},
      {"min_relative_weight", [](RefinerOptions& o) { o.min_relative_weight = 1.f; }},
      {"num_iterations", [](RefinerOptions& o) { o.num_iterations = 0; }},
      {"step_first", [](RefinerOptions& o) { o.step_first = 0.f; }},
      {"step_last", [](RefinerOptions& o) { o.step_last = 2.f; }},
      {"gradient_step_scale", [](RefinerOptions& o) { o.gradient_step_scale = 0.f; }},
      {"num_threads", [](RefinerOptions& o) { o.num_threads = -1; }},
  };
  for (const auto& [field, breaker] : broken) {
    RefinerOptions o;
    breaker(o);
    std::string error;
    EXPECT_FALSE(o.Check(&error)) << field;
    EXPECT_EQ(error.rfind(field + ":", 0), 0u) << field << ": " << error;
    EXPECT_THROW(GraphRefiner{o}, std::invalid_argument) << field;
  }
}

struct KeyCollector {
  std::map<std::string, int> keys;
  template <class T>
  void operator()(const char* key, T&) {
    ++keys[key];
  }
};

TEST(RefinerOptions, VisitFieldsListsEveryFieldOnce) {
  RefinerOptions o;
  KeyCollector c;
  VisitFields(o, c);
  const char* expected[] = {"backend",
                            "lambda",
                            "gamma",
                            "window_size",
                            "patch_size",
                            "max_neighbors",
                            "sigma_intensity",
                            "sigma_spatial",
                            "min_relative_weight",
                            "num_iterations",
                            "step_first",
                            "step_last",
                            "gradient_step_scale",
                            "num_threads",
                            "report_energy"};
  EXPECT_EQ(c.keys.size(), sizeof(expected) / sizeof(expected[0]));
  for (const char* key : expected) EXPECT_EQ(c.keys[key], 1) << key;
  // One entry per data member: the struct's size is what the listed fields take.
  EXPECT_EQ(sizeof(RefinerOptions), sizeof(mvs::Backend) + 8 * sizeof(float) + 5 * sizeof(int) +
                                        sizeof(bool) + 3 /* padding after the bool */);
}

}  // namespace
}  // namespace urbanmvs::refine
