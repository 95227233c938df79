// CommandArena implementation (see command_arena.h).
#include "capture/command_arena.h"

#include <algorithm>
#include <new>

namespace pom {

void* CommandArena::allocate(size_t size, size_t align) {
  if (failed_) return nullptr;
  if (!blocks_.empty()) {
    Block& b = blocks_.back();
    // Align the address, not the offset: blocks themselves are only 16-byte aligned.
    uintptr_t base = reinterpret_cast<uintptr_t>(b.data.get());
    size_t start = ((base + b.used + align - 1) & ~uintptr_t(align - 1)) - base;
    if (start + size <= b.size) {
      b.used = start + size;
      return b.data.get() + start;
    }
  }
  // Blocks double so that a huge command buffer needs few of them.
  size_t want = blocks_.empty() ? kFirstBlockSize : blocks_.back().size * 2;
  want = std::max(want, size + align);
  if (limit_ != 0) {
    size_t held = 0;
    for (const Block& b : blocks_) held += b.size;
    if (held + want > limit_) {
      failed_ = true;
      return nullptr;
    }
  }
  Block block;
  block.data.reset(new (std::nothrow) uint8_t[want]);
  if (!block.data) {
    failed_ = true;
    return nullptr;
  }
  block.size = want;
  blocks_.push_back(std::move(block));
  return allocate(size, align);
}

const void* CommandArena::copy_bytes(const void* src, size_t size) {
  if (!src || size == 0) return nullptr;
  void* dst = allocate(size, 16);
  if (dst) std::memcpy(dst, src, size);
  return dst;
}

const char* CommandArena::copy_string(const char* src) {
  if (!src) return nullptr;
  return static_cast<const char*>(copy_bytes(src, std::strlen(src) + 1));
}

void CommandArena::reset() {
  if (blocks_.size() > 1) {
    // Keep the largest block: the next recording is likely the same size.
    auto largest = std::max_element(blocks_.begin(), blocks_.end(),
                                    [](const Block& a, const Block& b) { return a.size < b.size; });
    Block keep = std::move(*largest);
    blocks_.clear();
    blocks_.push_back(std::move(keep));
  }
  if (!blocks_.empty()) blocks_.back().used = 0;
  failed_ = false;
}

size_t CommandArena::bytes_used() const {
  size_t n = 0;
  for (const Block& b : blocks_) n += b.used;
  return n;
}

}  // namespace pom
