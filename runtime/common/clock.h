// Clocks for the layer's measurements of itself (stats::TimeWork): monotonic wall time,
// the process's CPU time (every thread, lavapipe's workers included), and a scope that
// adds its wall time to a counter.
#pragma once

#include <time.h>

#include <chrono>
#include <cstdint>

namespace pom {

inline uint64_t wall_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

inline uint64_t process_cpu_ns() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return 0;
  return static_cast<uint64_t>(t.tv_sec) * 1000000000ull + static_cast<uint64_t>(t.tv_nsec);
}

// Adds the wall time from construction to destruction to *total.
class ScopedWallTime {
 public:
  explicit ScopedWallTime(uint64_t* total) : total_(total), start_(wall_ns()) {}
  ~ScopedWallTime() { *total_ += wall_ns() - start_; }
  ScopedWallTime(const ScopedWallTime&) = delete;
  ScopedWallTime& operator=(const ScopedWallTime&) = delete;

 private:
  uint64_t* total_;
  uint64_t start_;
};

}  // namespace pom
