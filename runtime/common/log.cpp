// Implementation of the "pomegranate:" logger (see log.h).
#include "common/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <unordered_set>

namespace pom {
namespace {

std::atomic<int> g_level{static_cast<int>(LogLevel::warn)};
std::atomic<LogSink> g_sink{nullptr};
std::mutex g_once_mutex;

const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::error: return "error";
    case LogLevel::warn: return "warn";
    case LogLevel::info: return "info";
    case LogLevel::debug: return "debug";
  }
  return "?";
}

void emit(LogLevel level, const char* fmt, va_list args) {
  char body[2048];
  vsnprintf(body, sizeof(body), fmt, args);
  std::string line = std::string("pomegranate: ") + level_name(level) + ": " + body;
  if (LogSink sink = g_sink.load()) {
    sink(line);
    return;
  }
  line += '\n';
  fputs(line.c_str(), stderr);
}

}  // namespace

void set_log_level(LogLevel level) { g_level.store(static_cast<int>(level)); }
LogLevel log_level() { return static_cast<LogLevel>(g_level.load()); }
bool log_enabled(LogLevel level) { return static_cast<int>(level) <= g_level.load(); }
void set_log_sink(LogSink sink) { g_sink.store(sink); }

void log(LogLevel level, const char* fmt, ...) {
  if (!log_enabled(level)) return;
  va_list args;
  va_start(args, fmt);
  emit(level, fmt, args);
  va_end(args);
}

void log_once(LogLevel level, const std::string& key, const char* fmt, ...) {
  if (!log_enabled(level)) return;
  {
    static std::unordered_set<std::string>* seen = new std::unordered_set<std::string>();
    std::lock_guard<std::mutex> lock(g_once_mutex);
    if (!seen->insert(key).second) return;
  }
  va_list args;
  va_start(args, fmt);
  emit(level, fmt, args);
  va_end(args);
}

}  // namespace pom
