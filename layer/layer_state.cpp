// The registries of layer_state.h.
#include "layer_state.h"

#include "common/settings.h"
#include "entry_points.h"

namespace pom {
namespace {

template <typename Key, typename State>
class Registry {
 public:
  void add(Key key, std::unique_ptr<State> state) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    map_[key] = std::move(state);
  }
  State* find(Key key) {
    std::shared_lock<std::shared_mutex> lock(mutex_);
    auto it = map_.find(key);
    return it == map_.end() ? nullptr : it->second.get();
  }
  std::unique_ptr<State> remove(Key key) {
    std::unique_lock<std::shared_mutex> lock(mutex_);
    auto it = map_.find(key);
    if (it == map_.end()) return nullptr;
    std::unique_ptr<State> state = std::move(it->second);
    map_.erase(it);
    return state;
  }

 private:
  std::shared_mutex mutex_;
  std::unordered_map<Key, std::unique_ptr<State>> map_;
};

// Leaked on purpose: layers can be called during static destruction of the application.
Registry<DispatchKey, InstanceState>& instances() {
  static auto* r = new Registry<DispatchKey, InstanceState>();
  return *r;
}
Registry<DispatchKey, DeviceState>& devices() {
  static auto* r = new Registry<DispatchKey, DeviceState>();
  return *r;
}
Registry<VkCommandBuffer, CommandBufferState>& command_buffers() {
  static auto* r = new Registry<VkCommandBuffer, CommandBufferState>();
  return *r;
}

}  // namespace

bool capturing() { return settings().mode != Mode::passthrough; }
bool pomegranate_mode() { return settings().mode == Mode::pomegranate; }

void register_instance(std::unique_ptr<InstanceState> state) {
  DispatchKey key = dispatch_key(state->handle);
  instances().add(key, std::move(state));
}
InstanceState* find_instance(DispatchKey key) { return instances().find(key); }
std::unique_ptr<InstanceState> unregister_instance(DispatchKey key) { return instances().remove(key); }

void register_device(std::unique_ptr<DeviceState> state) {
  DispatchKey key = dispatch_key(state->handle);
  devices().add(key, std::move(state));
}
DeviceState* find_device(DispatchKey key) { return devices().find(key); }
std::unique_ptr<DeviceState> unregister_device(DispatchKey key) { return devices().remove(key); }

void register_command_buffer(std::unique_ptr<CommandBufferState> state) {
  VkCommandBuffer cb = state->handle;
  command_buffers().add(cb, std::move(state));
}
CommandBufferState* find_command_buffer(VkCommandBuffer cb) { return command_buffers().find(cb); }
void unregister_command_buffer(VkCommandBuffer cb) { command_buffers().remove(cb); }

}  // namespace pom
