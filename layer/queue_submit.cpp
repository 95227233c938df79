// Submission: each application command buffer of a batch is replayed from its captured
// list into a fresh command buffer of the layer, and the batch is submitted with the
// application's semaphores, pNext chain and fence unchanged, one layer buffer in place of
// each application buffer.
//
// In pomegranate mode a batch whose command buffers hold a render pass the layer renders
// itself is expanded instead (expansion/submit_expansion.h): its waits are submitted
// alone, its command buffers run segment by segment synchronously, and its signals (and
// the fence, for the last batch) are submitted alone after them. A vkQueueSubmit batch's
// VkTimelineSemaphoreSubmitInfo is split the same way (wait values with the waits, signal
// values with the signals); batches with any other pNext chain (device groups,
// performance queries, ...) are never expanded, and their passes are counted as the
// driver's with that reason.
//
// Before anything is handed to the driver, every batch is prepared (parallel/
// parallel_submit.h): its parallel API commands are resolved, and a batch of parallel
// contexts (VkParallelContextsSubmitInfoPOM) becomes one merged command list. A batch
// that cannot be prepared fails the whole call, and nothing of it is submitted.
#include <functional>
#include <mutex>
#include <vector>

#include "capture/replay.h"
#include "common/log.h"
#include "common/settings.h"
#include "entry_points.h"
#include "expansion/pomegranate_device.h"
#include "expansion/submit_expansion.h"
#include "layer_state.h"
#include "parallel/parallel_submit.h"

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

void mark_submitted(const PreparedBatch& batch) {
  for (CommandBufferState* s : batch.submitted)
    if (s->usage & VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT) s->state = RecordingState::invalid;
}

// Replays `s` into a new layer command buffer. Caller holds the tracker's mutex.
VkResult record_replay(const QueueContext& q, const CommandBufferState& s, VkCommandBuffer* out) {
  VkResult r = q.device->submits.begin_command_buffer(q.family, out);
  if (r != VK_SUCCESS) return r;
  ReplayContext ctx(*q.device, *out);
  ctx.replay_list(s.recorder);
  r = q.device->dispatch.EndCommandBuffer(*out);
  if (r == VK_SUCCESS) r = ctx.result();
  if (r != VK_SUCCESS) {
    q.device->submits.release(q.family, {*out});
    return r;
  }
  POM_LOG_DEBUG("replayed %zu commands of command buffer %p", s.recorder.count(), static_cast<void*>(s.handle));
  return VK_SUCCESS;
}

// One vkQueueSubmit / vkQueueSubmit2 call, taken apart the same way for both.
struct SubmitOps {
  uint32_t batch_count = 0;
  std::function<std::vector<VkCommandBuffer>(uint32_t)> command_buffers;  // the app's, of batch b
  std::function<const void*(uint32_t)> pnext;                             // batch b's chain
  // Submits batches [first, last) with the layer's command buffers replayed[b] and the
  // chains of prepared[b].
  std::function<VkResult(uint32_t, uint32_t, const std::vector<std::vector<VkCommandBuffer>>&,
                         const std::vector<PreparedBatch>&, VkFence)>
      submit;
  // Whether batch b's driver chain can be split between its waits and its signals.
  std::function<bool(uint32_t, const void*)> splittable;
  std::function<VkResult(uint32_t)> submit_waits;             // batch b's waits alone (none: no-op)
  std::function<VkResult(uint32_t, VkFence)> submit_signals;  // batch b's signals alone, with `fence`
};

// Replays and submits batches [first, last) as the driver's own (one driver call).
VkResult submit_replayed_batches(VkQueue queue, const QueueContext& q, const SubmitOps& ops,
                                 const std::vector<PreparedBatch>& prepared, uint32_t first, uint32_t last,
                                 VkFence fence) {
  VkResult r = VK_SUCCESS;
  std::vector<std::vector<VkCommandBuffer>> replayed(ops.batch_count);
  std::vector<VkCommandBuffer> all;
  for (uint32_t b = first; b < last && r == VK_SUCCESS; ++b) {
    for (size_t i = 0; i < prepared[b].execute.size() && r == VK_SUCCESS; ++i) {
      VkCommandBuffer cb = VK_NULL_HANDLE;
      r = record_replay(q, *prepared[b].execute[i], &cb);
      if (r == VK_SUCCESS) {
        replayed[b].push_back(cb);
        all.push_back(cb);
      }
    }
  }
  if (r == VK_SUCCESS) r = ops.submit(first, last, replayed, prepared, fence);
  if (r != VK_SUCCESS) {
    q.device->submits.release(q.family, all);
    return r;
  }
  for (uint32_t b = first; b < last; ++b) mark_submitted(prepared[b]);
  return q.device->submits.track(queue, q.family, std::move(all));
}

// Runs batch b's command buffers segment by segment (their plans made already).
VkResult run_expanded_batch(VkQueue queue, const QueueContext& q, expansion::PomegranateDevice& pd,
                            const SubmitOps& ops, uint32_t b, const PreparedBatch& batch,
                            const std::vector<expansion::SegmentedCommandBuffer>& cbs, VkFence fence) {
  VkResult r = ops.submit_waits(b);
  if (r != VK_SUCCESS) return r;
  // Nothing of the batch may start before its waits are over: wait for the queue here.
  gpu::CommandRunner& runner = pd.runner();
  pd.context().queue = queue;
  r = runner.begin();
  if (r == VK_SUCCESS) r = runner.submit_and_wait();
  for (size_t i = 0; i < cbs.size() && r == VK_SUCCESS; ++i)
    r = expansion::execute_segments(*q.device, pd, queue, cbs[i]);
  mark_submitted(batch);
  if (r != VK_SUCCESS) return r;
  return ops.submit_signals(b, fence);
}

VkResult submit(VkQueue queue, const SubmitOps& ops, VkFence fence) {
  QueueContext q;
  VkResult r = queue_context(queue, &q);
  if (r != VK_SUCCESS) return r;
  std::lock_guard<std::mutex> lock(q.device->submits.mutex());
  q.device->submits.recycle();

  // Everything is checked and resolved before the driver sees any batch of the call.
  std::vector<PreparedBatch> prepared(ops.batch_count);
  for (uint32_t b = 0; b < ops.batch_count; ++b) {
    r = prepare_batch(*q.device, b, ops.command_buffers(b), ops.pnext(b), &prepared[b]);
    if (r != VK_SUCCESS) return r;
  }

  expansion::PomegranateDevice* pd =
      settings().mode == Mode::pomegranate ? expansion::pomegranate_device(*q.device) : nullptr;
  if (!pd) return submit_replayed_batches(queue, q, ops, prepared, 0, ops.batch_count, fence);

  std::lock_guard<std::mutex> machine_lock(pd->mutex());
  std::vector<std::vector<expansion::SegmentedCommandBuffer>> segmented(ops.batch_count);
  std::vector<bool> expand(ops.batch_count, false);
  bool any = false;
  for (uint32_t b = 0; b < ops.batch_count; ++b) {
    for (const CommandBufferState* s : prepared[b].execute) {
      segmented[b].emplace_back();
      expansion::segment_command_buffer(*q.device, *pd, *s, &segmented[b].back());
      expand[b] = expand[b] || segmented[b].back().has_layer_passes;
    }
    if (expand[b] && !ops.splittable(b, prepared[b].driver_pnext)) {
      const char* reason = "a submit batch with a pNext chain the layer cannot split (device group, ...)";
      log_once(LogLevel::warn, "submit-pnext", "render passes go to the driver: %s", reason);
      for (const expansion::SegmentedCommandBuffer& cb : segmented[b])
        for (const expansion::Segment& seg : cb.segments)
          if (seg.plan) pd->statistics().record_fallback(seg.plan->framebuffer_width, seg.plan->framebuffer_height, reason);
      expand[b] = false;
    }
    any = any || expand[b];
  }
  if (!any) return submit_replayed_batches(queue, q, ops, prepared, 0, ops.batch_count, fence);

  // Runs of non-expanded batches keep one driver call each; expanded batches run alone.
  for (uint32_t b = 0; b < ops.batch_count && r == VK_SUCCESS;) {
    const bool last = b + 1 == ops.batch_count;
    if (expand[b]) {
      r = run_expanded_batch(queue, q, *pd, ops, b, prepared[b], segmented[b], last ? fence : VK_NULL_HANDLE);
      ++b;
      continue;
    }
    uint32_t end = b;
    while (end < ops.batch_count && !expand[end]) ++end;
    r = submit_replayed_batches(queue, q, ops, prepared, b, end, end == ops.batch_count ? fence : VK_NULL_HANDLE);
    b = end;
  }
  return r;
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, uint32_t count, const VkSubmitInfo* submits, VkFence fence) {
  DeviceState* device = find_device(dispatch_key(queue));
  if (!device) return VK_ERROR_DEVICE_LOST;
  SubmitOps ops;
  ops.batch_count = count;
  ops.command_buffers = [&](uint32_t b) {
    return std::vector<VkCommandBuffer>(submits[b].pCommandBuffers,
                                        submits[b].pCommandBuffers + submits[b].commandBufferCount);
  };
  ops.pnext = [&](uint32_t b) { return submits[b].pNext; };
  // Timeline values: the whole chain is one VkTimelineSemaphoreSubmitInfo, whose wait and
  // signal arrays go with the waits and signals submitted alone.
  auto timeline = [&](uint32_t b) {
    auto* t = static_cast<const VkTimelineSemaphoreSubmitInfo*>(submits[b].pNext);
    return t && t->sType == VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO ? t : nullptr;
  };
  ops.splittable = [&](uint32_t b, const void* chain) {
    return !chain || (chain == submits[b].pNext && timeline(b) && !timeline(b)->pNext);
  };
  ops.submit = [&](uint32_t first, uint32_t last, const std::vector<std::vector<VkCommandBuffer>>& replayed,
                   const std::vector<PreparedBatch>& prepared, VkFence f) {
    std::vector<VkSubmitInfo> infos(submits + first, submits + last);
    for (uint32_t b = first; b < last; ++b) {
      infos[b - first].pNext = prepared[b].driver_pnext;
      infos[b - first].pCommandBuffers = replayed[b].data();
      infos[b - first].commandBufferCount = static_cast<uint32_t>(replayed[b].size());
    }
    return device->dispatch.QueueSubmit(queue, static_cast<uint32_t>(infos.size()), infos.data(), f);
  };
  ops.submit_waits = [&](uint32_t b) {
    if (submits[b].waitSemaphoreCount == 0) return VK_SUCCESS;
    VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    info.waitSemaphoreCount = submits[b].waitSemaphoreCount;
    info.pWaitSemaphores = submits[b].pWaitSemaphores;
    info.pWaitDstStageMask = submits[b].pWaitDstStageMask;
    VkTimelineSemaphoreSubmitInfo values{VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO};
    if (const VkTimelineSemaphoreSubmitInfo* t = timeline(b)) {
      values.waitSemaphoreValueCount = t->waitSemaphoreValueCount;
      values.pWaitSemaphoreValues = t->pWaitSemaphoreValues;
      info.pNext = &values;
    }
    return device->dispatch.QueueSubmit(queue, 1, &info, VK_NULL_HANDLE);
  };
  ops.submit_signals = [&](uint32_t b, VkFence f) {
    if (submits[b].signalSemaphoreCount == 0)
      return f ? device->dispatch.QueueSubmit(queue, 0, nullptr, f) : VK_SUCCESS;
    VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    info.signalSemaphoreCount = submits[b].signalSemaphoreCount;
    info.pSignalSemaphores = submits[b].pSignalSemaphores;
    VkTimelineSemaphoreSubmitInfo values{VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO};
    if (const VkTimelineSemaphoreSubmitInfo* t = timeline(b)) {
      values.signalSemaphoreValueCount = t->signalSemaphoreValueCount;
      values.pSignalSemaphoreValues = t->pSignalSemaphoreValues;
      info.pNext = &values;
    }
    return device->dispatch.QueueSubmit(queue, 1, &info, f);
  };
  return submit(queue, ops, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit2(VkQueue queue, uint32_t count, const VkSubmitInfo2* submits,
                                            VkFence fence) {
  DeviceState* device = find_device(dispatch_key(queue));
  if (!device) return VK_ERROR_DEVICE_LOST;
  SubmitOps ops;
  ops.batch_count = count;
  ops.command_buffers = [&](uint32_t b) {
    std::vector<VkCommandBuffer> cbs;
    for (uint32_t i = 0; i < submits[b].commandBufferInfoCount; ++i)
      cbs.push_back(submits[b].pCommandBufferInfos[i].commandBuffer);
    return cbs;
  };
  ops.pnext = [&](uint32_t b) { return submits[b].pNext; };
  ops.splittable = [](uint32_t, const void* chain) { return chain == nullptr; };  // values are in the semaphore infos
  ops.submit = [&](uint32_t first, uint32_t last, const std::vector<std::vector<VkCommandBuffer>>& replayed,
                   const std::vector<PreparedBatch>& prepared, VkFence f) {
    std::vector<VkSubmitInfo2> infos(submits + first, submits + last);
    std::vector<std::vector<VkCommandBufferSubmitInfo>> cb_infos(last - first);
    for (uint32_t b = first; b < last; ++b) {
      std::vector<VkCommandBufferSubmitInfo>& c = cb_infos[b - first];
      c.assign(submits[b].pCommandBufferInfos, submits[b].pCommandBufferInfos + submits[b].commandBufferInfoCount);
      // A merged batch has one command buffer for all its contexts: the first one's entry.
      c.resize(replayed[b].size(), VkCommandBufferSubmitInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO});
      for (uint32_t i = 0; i < c.size(); ++i) c[i].commandBuffer = replayed[b][i];
      infos[b - first].pNext = prepared[b].driver_pnext;
      infos[b - first].commandBufferInfoCount = static_cast<uint32_t>(c.size());
      infos[b - first].pCommandBufferInfos = c.data();
    }
    return device->dispatch.QueueSubmit2(queue, static_cast<uint32_t>(infos.size()), infos.data(), f);
  };
  ops.submit_waits = [&](uint32_t b) {
    if (submits[b].waitSemaphoreInfoCount == 0) return VK_SUCCESS;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.waitSemaphoreInfoCount = submits[b].waitSemaphoreInfoCount;
    info.pWaitSemaphoreInfos = submits[b].pWaitSemaphoreInfos;
    return device->dispatch.QueueSubmit2(queue, 1, &info, VK_NULL_HANDLE);
  };
  ops.submit_signals = [&](uint32_t b, VkFence f) {
    if (submits[b].signalSemaphoreInfoCount == 0)
      return f ? device->dispatch.QueueSubmit2(queue, 0, nullptr, f) : VK_SUCCESS;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.signalSemaphoreInfoCount = submits[b].signalSemaphoreInfoCount;
    info.pSignalSemaphoreInfos = submits[b].pSignalSemaphoreInfos;
    return device->dispatch.QueueSubmit2(queue, 1, &info, f);
  };
  return submit(queue, ops, fence);
}

}  // namespace

PFN_vkQueueSubmit const layer_QueueSubmit = &QueueSubmit;
PFN_vkQueueSubmit2 const layer_QueueSubmit2 = &QueueSubmit2;

}  // namespace pom
