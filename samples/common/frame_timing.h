// Frame times of a sample run: wall-clock milliseconds from vkQueueSubmit of a frame's
// command buffer to its fence signalling (through the layer this includes the whole
// expansion: geometry, distribution, the raster/texture/fragment rounds and display).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace pom::samples {

class FrameTimes {
 public:
  using Clock = std::chrono::steady_clock;

  void add(Clock::time_point start, Clock::time_point end) {
    ms_.push_back(std::chrono::duration<double, std::milli>(end - start).count());
  }
  bool empty() const { return ms_.empty(); }
  size_t count() const { return ms_.size(); }
  double first() const { return ms_.empty() ? 0.0 : ms_.front(); }
  double min() const { return ms_.empty() ? 0.0 : *std::min_element(ms_.begin(), ms_.end()); }
  double median() const {
    if (ms_.empty()) return 0.0;
    std::vector<double> sorted = ms_;
    std::sort(sorted.begin(), sorted.end());
    const size_t mid = sorted.size() / 2;
    return sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  }

 private:
  std::vector<double> ms_;
};

}  // namespace pom::samples
