// Minimal leveled logging to stderr. Library code reports progress and warnings through here (never
// exits). Applications set the threshold (e.g. the CLI's --quiet) or redirect the sink.
#pragma once

#include <functional>
#include <sstream>
#include <string>

namespace urbanmvs {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3, kSilent = 4 };

void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();
// Replaces the sink (default: stderr with a "[urbanmvs] " prefix). Pass nullptr to restore the
// default.
void SetLogSink(std::function<void(LogLevel, const std::string&)> sink);
void Log(LogLevel level, const std::string& message);

inline void LogInfo(const std::string& m) { Log(LogLevel::kInfo, m); }
inline void LogWarning(const std::string& m) { Log(LogLevel::kWarning, m); }
inline void LogDebug(const std::string& m) { Log(LogLevel::kDebug, m); }

// Concatenates its arguments with operator<<: StrCat("frame ", 3, ": ", 0.5).
template <typename... Args>
std::string StrCat(const Args&... args) {
  std::ostringstream s;
  (s << ... << args);
  return s.str();
}

}  // namespace urbanmvs
