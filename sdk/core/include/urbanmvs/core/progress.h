// Progress of a long run: "<label> [#####.....] 12/51 frames, 3.1 frames/s, ETA 12 s", rewritten in
// place on a terminal and printed every few seconds otherwise (logs of batch jobs stay readable).
#pragma once

#include <chrono>
#include <string>

namespace urbanmvs {

class Progress {
 public:
  Progress(std::string label, int total, std::string unit = "frames");
  // Marks `n` more items done and prints if due.
  void Advance(int n = 1);
  // Prints the final line (total time, rate).
  void Finish();
  double ElapsedSeconds() const;

 private:
  void Print(bool final);

  std::string label_;
  std::string unit_;
  int total_ = 0;
  int done_ = 0;
  bool tty_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace urbanmvs
