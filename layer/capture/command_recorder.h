// The typed command list of one application command buffer: every vkCmd* call is
// appended as a generated Cmd* struct (commands.gen.h) whose pointers point into the
// recorder's arena. Recording errors (out of memory) are sticky and returned by
// vkEndCommandBuffer, as the Vulkan spec allows.
#pragma once

#include <vulkan/vulkan.h>

#include "capture/command_arena.h"
#include "commands.gen.h"

namespace pom {

class CommandRecorder {
 public:
  // A zero-initialised command of type T with its header set, or nullptr once an error
  // has been recorded. The command joins the list only with commit().
  template <typename T>
  T* allocate() {
    if (error_ != VK_SUCCESS) return nullptr;
    T* c = arena_.allocate_object<T>();
    if (!c) {
      error_ = VK_ERROR_OUT_OF_HOST_MEMORY;
      return nullptr;
    }
    c->type = T::kType;
    c->next = nullptr;
    return c;
  }

  // Appends `cmd` unless one of its deep copies failed.
  void commit(CommandHeader* cmd) {
    if (arena_.failed()) {
      error_ = VK_ERROR_OUT_OF_HOST_MEMORY;
      return;
    }
    if (last_) last_->next = cmd; else first_ = cmd;
    last_ = cmd;
    ++count_;
  }

  void fail(VkResult error) {
    if (error_ == VK_SUCCESS) error_ = error;
  }

  void reset() {
    arena_.reset();
    first_ = last_ = nullptr;
    count_ = 0;
    error_ = VK_SUCCESS;
  }

  // Returns the arena's memory to the system (after a reset with RELEASE_RESOURCES).
  void release_memory() { arena_.release(); }

  CommandArena& arena() { return arena_; }
  const CommandHeader* first() const { return first_; }
  size_t count() const { return count_; }
  VkResult error() const { return error_; }

 private:
  CommandArena arena_;
  CommandHeader* first_ = nullptr;
  CommandHeader* last_ = nullptr;
  size_t count_ = 0;
  VkResult error_ = VK_SUCCESS;
};

// The recorder of `cb` if it is in the recording state; otherwise logs (once per command
// name) and returns nullptr, so that the call is ignored rather than corrupting a list.
CommandRecorder* recorder_for(VkCommandBuffer cb, const char* command);

}  // namespace pom
