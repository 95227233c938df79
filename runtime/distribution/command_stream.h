// The command stream of one (context, rasterizer) pair: a growable array of 32-bit words
// holding ring records (records/ring_records.h) in the order the rasterizer must consume
// them. Growing is amortised and never initialises memory; clear() keeps the capacity, so
// a stream reused pass after pass stops allocating.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>

namespace pom::distribution {

class CommandStream {
 public:
  CommandStream() = default;
  CommandStream(CommandStream&&) noexcept = default;
  CommandStream& operator=(CommandStream&&) noexcept = default;

  // Reserves `words` words at the end and returns them; valid until the next append.
  uint32_t* append(uint32_t words) {
    if (size_ + words > capacity_) grow(size_ + words);
    uint32_t* p = data_.get() + size_;
    size_ += words;
    // Streams are written once, far beyond the caches: fetch the lines ahead for writing
    // so that packet stores do not stall on misses.
    if (size_ + kPrefetchWords <= capacity_)
      __builtin_prefetch(data_.get() + size_ + kPrefetchWords - 16, 1, 0);
    return p;
  }
  void clear() { size_ = 0; }
  void reserve(size_t words) {
    if (words > capacity_) grow(words);
  }

  const uint32_t* data() const { return data_.get(); }
  // For rewriting a record already appended (the distributor's tile split).
  uint32_t* data_mutable() { return data_.get(); }
  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }

 private:
  static constexpr size_t kPrefetchWords = 256;  // 1 KiB ahead

  void grow(size_t needed) {
    size_t capacity = capacity_ ? capacity_ : 1024;
    while (capacity < needed) capacity *= 2;
    std::unique_ptr<uint32_t[]> data(new uint32_t[capacity]);
    if (size_) std::memcpy(data.get(), data_.get(), size_ * sizeof(uint32_t));
    data_ = std::move(data);
    capacity_ = capacity;
  }

  std::unique_ptr<uint32_t[]> data_;
  size_t size_ = 0;
  size_t capacity_ = 0;
};

}  // namespace pom::distribution
