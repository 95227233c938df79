// Bump allocator owning the deep copies of everything a recorded command buffer points
// to. Memory is released all at once when the command buffer is reset or re-begun; the
// first block is kept so that re-recording a command buffer every frame allocates nothing.
// An allocation failure is sticky: failed() tells the recorder to return
// VK_ERROR_OUT_OF_HOST_MEMORY from vkEndCommandBuffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace pom {

class CommandArena {
 public:
  CommandArena() = default;
  CommandArena(const CommandArena&) = delete;
  CommandArena& operator=(const CommandArena&) = delete;

  void* allocate(size_t size, size_t align);

  template <typename T>
  T* allocate_object() {
    void* p = allocate(sizeof(T), alignof(T));
    return p ? new (p) T() : nullptr;
  }

  // Shallow copy of `count` elements; nullptr for a null source or a zero count.
  template <typename T>
  T* copy_array(const T* src, size_t count) {
    if (!src || count == 0) return nullptr;
    T* dst = static_cast<T*>(allocate(sizeof(T) * count, alignof(T)));
    if (dst) std::memcpy(static_cast<void*>(dst), src, sizeof(T) * count);
    return dst;
  }

  // Copies `count` elements that lie `stride` bytes apart into a packed array.
  template <typename T>
  T* copy_strided(const T* src, size_t count, size_t stride) {
    if (!src || count == 0) return nullptr;
    T* dst = static_cast<T*>(allocate(sizeof(T) * count, alignof(T)));
    if (!dst) return nullptr;
    const auto* bytes = reinterpret_cast<const uint8_t*>(src);
    for (size_t i = 0; i < count; ++i) std::memcpy(static_cast<void*>(dst + i), bytes + i * stride, sizeof(T));
    return dst;
  }

  const void* copy_bytes(const void* src, size_t size);
  const char* copy_string(const char* src);

  void reset();
  // Caps the bytes the arena may hold (0: no cap). Lets tests exercise allocation failure.
  void set_limit(size_t max_bytes) { limit_ = max_bytes; }
  void release() {
    blocks_.clear();
    failed_ = false;
  }
  bool failed() const { return failed_; }
  size_t bytes_used() const;

 private:
  struct Block {
    std::unique_ptr<uint8_t[]> data;
    size_t size = 0;
    size_t used = 0;
  };
  static constexpr size_t kFirstBlockSize = 16 * 1024;
  std::vector<Block> blocks_;
  size_t limit_ = 0;
  bool failed_ = false;
};

}  // namespace pom
