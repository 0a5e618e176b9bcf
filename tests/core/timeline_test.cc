#include "urbanmvs/core/timeline.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "urbanmvs/core/error.h"

namespace urbanmvs {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Timeline, RecordsSpansPerThreadInTheOrderTheyEnd) {
  Timeline timeline;
  {
    const Timeline::Span outer(&timeline, "outer", 3);
    { const Timeline::Span inner(&timeline, "inner", 3, 1); }
  }
  std::thread([&] { const Timeline::Span other(&timeline, "other"); }).join();
  { const Timeline::Span none(nullptr, "not recorded"); }
  const std::vector<Timeline::Entry> e = timeline.Entries();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_STREQ(e[0].name, "inner");
  EXPECT_STREQ(e[1].name, "outer");
  EXPECT_STREQ(e[2].name, "other");
  EXPECT_EQ(e[0].thread, 0);
  EXPECT_EQ(e[1].thread, 0);
  EXPECT_EQ(e[2].thread, 1);
  EXPECT_EQ(e[0].frame, 3);
  EXPECT_EQ(e[0].level, 1);
  EXPECT_EQ(e[2].frame, -1);
  EXPECT_LE(e[1].begin, e[0].begin);  // nested
  EXPECT_LE(e[0].end, e[1].end);
}

TEST(Timeline, SummaryCountsNestedSpansOnceInTheThreadsBusyTime) {
  Timeline timeline;
  timeline.Add("stage", 0, -1, 0.0, 1.0);
  timeline.Add("step", 0, -1, 0.25, 0.5);  // inside "stage"
  timeline.Add("stage", 1, -1, 3.0, 4.0);  // the wall clock is 0-4 s, the thread busy 2 s of it
  const std::string s = timeline.Summary();
  EXPECT_NE(s.find("3 spans on 1 threads over 4.000 s"), std::string::npos) << s;
  EXPECT_NE(s.find("stage                  2      2.000    1000.00    50.0%"), std::string::npos)
      << s;
  EXPECT_NE(s.find("step                   1      0.250     250.00     6.2%"), std::string::npos)
      << s;
  EXPECT_NE(s.find("busy per thread: 0 50%"), std::string::npos) << s;
}

TEST(Timeline, WritesAChromeTrace) {
  Timeline timeline;
  timeline.Add("photometric", 7, 2, 0.001, 0.0025);
  timeline.Add("a \"quoted\"\\name", -1, -1, 0.5, 0.5);
  std::thread([&] { timeline.Add("fusion", 7, -1, 0.003, 0.004); }).join();
  const std::string path = ::testing::TempDir() + "/timeline_test.json";
  timeline.WriteChromeTrace(path);
  const std::string text = ReadAll(path);
  EXPECT_EQ(text.rfind("{\"displayTimeUnit\":\"ms\",\"traceEvents\":[", 0), 0u) << text;
  EXPECT_EQ(Count(text, "\"ph\":\"M\""), 2u) << text;  // one name per thread
  EXPECT_EQ(Count(text, "\"ph\":\"X\""), 3u) << text;
  EXPECT_NE(text.find("{\"name\":\"photometric\",\"ph\":\"X\",\"pid\":1,\"tid\":0,\"ts\":1000.0,"
                      "\"dur\":1500.0,\"args\":{\"frame\":7,\"level\":2}}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"name\":\"a \\\"quoted\\\"\\\\name\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"tid\":1,\"ts\":3000.0,\"dur\":1000.0,\"args\":{\"frame\":7}}"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.substr(text.size() - 4), "\n]}\n");
}

TEST(Timeline, CountersBecomeCounterTracksAndSummaryLines) {
  Timeline timeline;
  timeline.Add("stage", 0, -1, 0.0, 1.0);
  for (double v : {300.0, 250.0, 420.0, 410.0}) timeline.Count("resident MiB", v);
  const std::vector<Timeline::Sample> samples = timeline.Samples();
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_STREQ(samples[2].name, "resident MiB");
  EXPECT_EQ(samples[2].value, 420.0);
  EXPECT_LE(samples[0].time, samples[3].time);
  const std::string s = timeline.Summary();
  EXPECT_NE(s.find("resident MiB: first 300, lowest 250, highest 420, last 410"), std::string::npos)
      << s;
  const std::string path = ::testing::TempDir() + "/timeline_counter_test.json";
  timeline.WriteChromeTrace(path);
  const std::string text = ReadAll(path);
  EXPECT_EQ(Count(text, "\"ph\":\"C\""), 4u) << text;
  EXPECT_NE(text.find("\"name\":\"resident MiB\",\"ph\":\"C\",\"pid\":1,\"ts\":"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"args\":{\"value\":420}}"), std::string::npos) << text;
}

TEST(Timeline, AnUnwritablePathNamesTheFile) {
  Timeline timeline;
  timeline.Add("x", 0, -1, 0, 1);
  try {
    timeline.WriteChromeTrace("/nonexistent-dir/trace.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent-dir/trace.json");
  }
}

}  // namespace
}  // namespace urbanmvs
