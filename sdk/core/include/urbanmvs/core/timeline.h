// What each thread of a run did and when: named spans (a stage of a frame, fusion, a map insert)
// and sampled values (resident memory) on one clock, for finding where a run waits. Written as a
// Chrome trace (JSON that Perfetto and chrome://tracing open, one track per thread) and summarized
// per span name.
//
//   Timeline timeline;
//   { const Timeline::Span span(&timeline, "fusion", frame); ... }
//   timeline.WriteChromeTrace("trace.json");
//   std::cout << timeline.Summary();
//
// Thread-safe; a null Timeline* makes a Span a no-op, so instrumented code costs nothing untraced.
#pragma once

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace urbanmvs {

class Timeline {
 public:
  struct Entry {
    const char* name = "";      // a string literal (not copied)
    int frame = -1;             // -1: none
    int level = -1;             // pyramid level, -1: none
    int thread = 0;             // 0, 1, ... in the order the threads first recorded
    double begin = 0, end = 0;  // seconds since the Timeline was made
  };

  // Records [begin, end) of the calling thread on destruction.
  class Span {
   public:
    Span(Timeline* timeline, const char* name, int frame = -1, int level = -1);
    ~Span();
    Span(const Span&) = delete;
    Span& operator=(const Span&) = delete;

   private:
    Timeline* timeline_;
    const char* name_;
    int frame_, level_;
    double begin_;
  };

  // A value sampled at a time (resident memory, ...): a counter track of the trace.
  struct Sample {
    const char* name = "";  // a string literal (not copied)
    double time = 0;        // seconds since the Timeline was made
    double value = 0;
  };

  Timeline();

  double Now() const;  // seconds since construction
  void Add(const char* name, int frame, int level, double begin, double end);
  void Count(const char* name, double value);  // at Now()
  std::vector<Entry> Entries() const;          // in the order they ended
  std::vector<Sample> Samples() const;         // in the order they were taken

  // The Chrome trace event format ("X" events in microseconds, args frame and level). Throws
  // InputError naming `path` when it cannot be written.
  void WriteChromeTrace(const std::string& path) const;

  // Per span name: count, total and mean time, and the total over the wall clock (first begin to
  // last end; above 100 % where threads overlap); then per thread the share of the wall clock it
  // spent in spans; then per counter its first, lowest, highest and last value.
  std::string Summary() const;

 private:
  int ThreadIndex();  // with mutex_ held

  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::vector<std::thread::id> threads_;
  std::vector<Entry> entries_;
  std::vector<Sample> samples_;
};

}  // namespace urbanmvs
