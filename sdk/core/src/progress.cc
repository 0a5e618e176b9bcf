#include "urbanmvs/core/progress.h"

#include <unistd.h>

#include <cstdio>

#include "urbanmvs/core/log.h"

namespace urbanmvs {

Progress::Progress(std::string label, int total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Advance(int n) {
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (done_ >= total_ || since >= (tty_ ? 0.2 : 5.0)) {
    last_print_ = now;
    Print(false);
  }
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  Print(true);
}

void Progress::Print(bool final) {
  if (GetLogLevel() > LogLevel::kInfo) return;
  const double t = ElapsedSeconds();
  const double rate = t > 0 ? done_ / t : 0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0;
  char bar[21];
  const int filled = total_ > 0 ? 20 * done_ / total_ : 20;
  for (int i = 0; i < 20; ++i) bar[i] = i < filled ? '#' : '.';
  bar[20] = '\0';
  char line[256];
  if (final) {
    std::snprintf(line, sizeof(line), "%s: %d %s in %.1f s (%.2f %s/s)", label_.c_str(), done_,
                  unit_.c_str(), t, rate, unit_.c_str());
  } else {
    std::snprintf(line, sizeof(line), "%s [%s] %d/%d %s, %.2f %s/s, ETA %.0f s", label_.c_str(),
                  bar, done_, total_, unit_.c_str(), rate, unit_.c_str(), eta);
  }
  if (tty_ && !final) {
    std::fprintf(stderr, "\r%s\033[K", line);
  } else {
    std::fprintf(stderr, "%s%s\n", tty_ ? "\r\033[K" : "", line);
  }
  std::fflush(stderr);
}

}  // namespace urbanmvs
