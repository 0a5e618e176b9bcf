#include "urbanmvs/core/log.h"

#include <atomic>
#include <iostream>
#include <mutex>

namespace urbanmvs {
namespace {

std::atomic<LogLevel> g_level{LogLevel::kInfo};
std::mutex g_mutex;
std::function<void(LogLevel, const std::string&)> g_sink;

const char* Prefix(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "[urbanmvs] debug: ";
    case LogLevel::kWarning:
      return "[urbanmvs] warning: ";
    case LogLevel::kError:
      return "[urbanmvs] error: ";
    default:
      return "[urbanmvs] ";
  }
}

}  // namespace

void SetLogLevel(LogLevel level) { g_level = level; }
LogLevel GetLogLevel() { return g_level; }

void SetLogSink(std::function<void(LogLevel, const std::string&)> sink) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_sink = std::move(sink);
}

void Log(LogLevel level, const std::string& message) {
  if (level < g_level.load() || level == LogLevel::kSilent) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_sink) {
    g_sink(level, message);
  } else {
    std::cerr << Prefix(level) << message << '\n';
  }
}

}  // namespace urbanmvs
