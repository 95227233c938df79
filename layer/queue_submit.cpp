// Submission: each application command buffer of a batch is replayed from its captured
// list into a fresh command buffer of the layer, and the batch is submitted with the
// application's semaphores, pNext chain and fence unchanged, one layer buffer in place of
// each application buffer.
#include <mutex>
#include <vector>

#include "capture/replay.h"
#include "common/log.h"
#include "entry_points.h"
#include "layer_state.h"

namespace pom {
namespace {

struct QueueContext {
  DeviceState* device = nullptr;
  uint32_t family = 0;
};

VkResult queue_context(VkQueue queue, QueueContext* out) {
  out->device = find_device(dispatch_key(queue));
  if (!out->device) return VK_ERROR_DEVICE_LOST;
  std::lock_guard<std::mutex> lock(out->device->queue_mutex);
  auto it = out->device->queue_families.find(queue);
  if (it == out->device->queue_families.end()) {
    POM_LOG_ERROR("vkQueueSubmit on a queue the layer did not see retrieved with vkGetDeviceQueue");
    return VK_ERROR_UNKNOWN;
  }
  out->family = it->second;
  return VK_SUCCESS;
}

// Replays `app_cb` into a new layer command buffer. Caller holds the tracker's mutex.
VkResult record_replay(const QueueContext& q, VkCommandBuffer app_cb, VkCommandBuffer* out) {
  CommandBufferState* s = find_command_buffer(app_cb);
  if (!s || s->state != RecordingState::executable || s->level != VK_COMMAND_BUFFER_LEVEL_PRIMARY) {
    POM_LOG_ERROR("vkQueueSubmit: command buffer %p is not an executable primary command buffer",
                  static_cast<void*>(app_cb));
    return VK_ERROR_UNKNOWN;
  }
  VkResult r = q.device->submits.begin_command_buffer(q.family, out);
  if (r != VK_SUCCESS) return r;
  ReplayContext ctx(*q.device, *out);
  ctx.replay_list(s->recorder);
  r = q.device->dispatch.EndCommandBuffer(*out);
  if (r == VK_SUCCESS) r = ctx.result();
  if (r != VK_SUCCESS) {
    q.device->submits.release(q.family, {*out});
    return r;
  }
  if (s->usage & VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT) s->state = RecordingState::invalid;
  POM_LOG_DEBUG("replayed %zu commands of command buffer %p", s->recorder.count(), static_cast<void*>(app_cb));
  return VK_SUCCESS;
}

// Replays every command buffer of every batch; `get` and `set` read and replace the
// application's handle at (batch, index) of the submit's own structures.
template <typename CountFn, typename GetFn, typename SubmitFn>
VkResult submit_replayed(VkQueue queue, uint32_t batch_count, CountFn count, GetFn get, SubmitFn submit) {
  QueueContext q;
  VkResult r = queue_context(queue, &q);
  if (r != VK_SUCCESS) return r;
  std::lock_guard<std::mutex> lock(q.device->submits.mutex());
  q.device->submits.recycle();
  std::vector<std::vector<VkCommandBuffer>> replayed(batch_count);
  std::vector<VkCommandBuffer> all;
  for (uint32_t b = 0; b < batch_count && r == VK_SUCCESS; ++b) {
    for (uint32_t i = 0; i < count(b) && r == VK_SUCCESS; ++i) {
      VkCommandBuffer cb = VK_NULL_HANDLE;
      r = record_replay(q, get(b, i), &cb);
      if (r == VK_SUCCESS) {
        replayed[b].push_back(cb);
        all.push_back(cb);
      }
    }
  }
  if (r == VK_SUCCESS) r = submit(replayed);
  if (r != VK_SUCCESS) {
    q.device->submits.release(q.family, all);
    return r;
  }
  return q.device->submits.track(queue, q.family, std::move(all));
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, uint32_t count, const VkSubmitInfo* submits, VkFence fence) {
  return submit_replayed(
      queue, count, [&](uint32_t b) { return submits[b].commandBufferCount; },
      [&](uint32_t b, uint32_t i) { return submits[b].pCommandBuffers[i]; },
      [&](const std::vector<std::vector<VkCommandBuffer>>& replayed) {
        std::vector<VkSubmitInfo> infos(submits, submits + count);
        for (uint32_t b = 0; b < count; ++b) infos[b].pCommandBuffers = replayed[b].data();
        DeviceState* device = find_device(dispatch_key(queue));
        return device->dispatch.QueueSubmit(queue, count, infos.data(), fence);
      });
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit2(VkQueue queue, uint32_t count, const VkSubmitInfo2* submits,
                                            VkFence fence) {
  return submit_replayed(
      queue, count, [&](uint32_t b) { return submits[b].commandBufferInfoCount; },
      [&](uint32_t b, uint32_t i) { return submits[b].pCommandBufferInfos[i].commandBuffer; },
      [&](const std::vector<std::vector<VkCommandBuffer>>& replayed) {
        std::vector<VkSubmitInfo2> infos(submits, submits + count);
        std::vector<std::vector<VkCommandBufferSubmitInfo>> cb_infos(count);
        for (uint32_t b = 0; b < count; ++b) {
          cb_infos[b].assign(submits[b].pCommandBufferInfos,
                             submits[b].pCommandBufferInfos + submits[b].commandBufferInfoCount);
          for (uint32_t i = 0; i < cb_infos[b].size(); ++i) cb_infos[b][i].commandBuffer = replayed[b][i];
          infos[b].pCommandBufferInfos = cb_infos[b].data();
        }
        DeviceState* device = find_device(dispatch_key(queue));
        return device->dispatch.QueueSubmit2(queue, count, infos.data(), fence);
      });
}

}  // namespace

PFN_vkQueueSubmit const layer_QueueSubmit = &QueueSubmit;
PFN_vkQueueSubmit2 const layer_QueueSubmit2 = &QueueSubmit2;

}  // namespace pom
