#include "urbanmvs/core/timeline.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "urbanmvs/core/error.h"

namespace urbanmvs {

Timeline::Span::Span(Timeline* timeline, const char* name, int frame, int level)
    : timeline_(timeline),
      name_(name),
      frame_(frame),
      level_(level),
      begin_(timeline != nullptr ? timeline->Now() : 0.0) {}

Timeline::Span::~Span() {
  if (timeline_ != nullptr) timeline_->Add(name_, frame_, level_, begin_, timeline_->Now());
}

Timeline::Timeline() : start_(std::chrono::steady_clock::now()) {}

double Timeline::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

int Timeline::ThreadIndex() {
  const std::thread::id id = std::this_thread::get_id();
  for (size_t k = 0; k < threads_.size(); ++k) {
    if (threads_[k] == id) return static_cast<int>(k);
  }
  threads_.push_back(id);
  return static_cast<int>(threads_.size()) - 1;
}

void Timeline::Add(const char* name, int frame, int level, double begin, double end) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry e;
  e.name = name;
  e.frame = frame;
  e.level = level;
  e.thread = ThreadIndex();
  e.begin = begin;
  e.end = end;
  entries_.push_back(e);
}

void Timeline::Count(const char* name, double value) {
  const double now = Now();
  std::lock_guard<std::mutex> lock(mutex_);
  samples_.push_back({name, now, value});
}

std::vector<Timeline::Sample> Timeline::Samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}

std::vector<Timeline::Entry> Timeline::Entries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_;
}

namespace {

// Span names are the program's own literals; escape anyway so that the file is always JSON.
std::string JsonString(const char* s) {
  std::string out = "\"";
  for (; *s != '\0'; ++s) {
    const unsigned char c = static_cast<unsigned char>(*s);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

void Timeline::WriteChromeTrace(const std::string& path) const {
  const std::vector<Entry> entries = Entries();
  std::ostringstream os;
  os << "{\"displayTimeUnit\":\"ms\",\"traceEvents\":[\n";
  int threads = 0;
  for (const Entry& e : entries) threads = std::max(threads, e.thread + 1);
  bool first = true;
  for (int t = 0; t < threads; ++t) {
    os << (first ? "" : ",\n") << "{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":" << t
       << ",\"args\":{\"name\":\"thread " << t << "\"}}";
    first = false;
  }
  char buf[96];
  for (const Entry& e : entries) {
    std::snprintf(buf, sizeof(buf), "\"ts\":%.1f,\"dur\":%.1f", 1e6 * e.begin,
                  1e6 * (e.end - e.begin));
    os << (first ? "" : ",\n") << "{\"name\":" << JsonString(e.name)
       << ",\"ph\":\"X\",\"pid\":1,\"tid\":" << e.thread << "," << buf << ",\"args\":{";
    if (e.frame >= 0) os << "\"frame\":" << e.frame;
    if (e.level >= 0) os << (e.frame >= 0 ? "," : "") << "\"level\":" << e.level;
    os << "}}";
    first = false;
  }
  for (const Sample& c : Samples()) {
    std::snprintf(buf, sizeof(buf), "\"ts\":%.1f,\"args\":{\"value\":%.6g}}", 1e6 * c.time,
                  c.value);
    os << (first ? "" : ",\n") << "{\"name\":" << JsonString(c.name) << ",\"ph\":\"C\",\"pid\":1,"
       << buf;
    first = false;
  }
  os << "\n]}\n";
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(path, "cannot open the timeline file for writing");
  const std::string text = os.str();
  f.write(text.data(), static_cast<std::streamsize>(text.size()));
  f.close();
  if (!f) throw InputError(path, "cannot write the timeline file (disk full?)");
}

std::string Timeline::Summary() const {
  const std::vector<Entry> entries = Entries();
  if (entries.empty()) return "timeline: no spans\n";
  double begin = entries.front().begin, end = entries.front().end;
  struct Sum {
    int count = 0;
    double seconds = 0;
  };
  std::map<std::string, Sum> by_name;
  std::vector<std::string> order;  // names in the order they first ended
  std::map<int, double> busy;      // per thread: the union of its spans (nested spans count once)
  std::map<int, std::vector<std::pair<double, double>>> intervals;
  for (const Entry& e : entries) {
    begin = std::min(begin, e.begin);
    end = std::max(end, e.end);
    Sum& s = by_name[e.name];
    if (s.count == 0) order.emplace_back(e.name);
    s.count++;
    s.seconds += e.end - e.begin;
    intervals[e.thread].emplace_back(e.begin, e.end);
  }
  for (auto& [thread, list] : intervals) {
    std::sort(list.begin(), list.end());
    double covered = 0, lo = list.front().first, hi = list.front().second;
    for (const auto& [b, e] : list) {
      if (b > hi) {
        covered += hi - lo;
        lo = b;
        hi = e;
      } else {
        hi = std::max(hi, e);
      }
    }
    busy[thread] = covered + (hi - lo);
  }
  const double wall = std::max(end - begin, 1e-9);
  std::ostringstream os;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "timeline: %zu spans on %zu threads over %.3f s\n",
                entries.size(), busy.size(), wall);
  os << buf;
  std::snprintf(buf, sizeof(buf), "  %-16s %7s %10s %10s %8s\n", "span", "count", "total s",
                "mean ms", "of wall");
  os << buf;
  for (const std::string& name : order) {
    const Sum& s = by_name[name];
    std::snprintf(buf, sizeof(buf), "  %-16s %7d %10.3f %10.2f %7.1f%%\n", name.c_str(), s.count,
                  s.seconds, 1e3 * s.seconds / s.count, 100 * s.seconds / wall);
    os << buf;
  }
  os << "  busy per thread:";
  for (const auto& [thread, seconds] : busy) {
    std::snprintf(buf, sizeof(buf), " %d %.0f%%", thread, 100 * seconds / wall);
    os << buf;
  }
  os << "\n";
  struct Range {
    double first = 0, low = 0, high = 0, last = 0;
  };
  std::map<std::string, Range> ranges;
  std::vector<std::string> counters;
  for (const Sample& c : Samples()) {
    auto [it, added] = ranges.try_emplace(c.name, Range{c.value, c.value, c.value, c.value});
    if (added) counters.emplace_back(c.name);
    Range& r = it->second;
    r.low = std::min(r.low, c.value);
    r.high = std::max(r.high, c.value);
    r.last = c.value;
  }
  for (const std::string& name : counters) {
    const Range& r = ranges[name];
    std::snprintf(buf, sizeof(buf), "  %s: first %.6g, lowest %.6g, highest %.6g, last %.6g\n",
                  name.c_str(), r.first, r.low, r.high, r.last);
    os << buf;
  }
  return os.str();
}

}  // namespace urbanmvs
