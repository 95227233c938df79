// prepare_batch (parallel_submit.h): check, resolve, schedule, merge.
#include "parallel/parallel_submit.h"

#include <vulkan/vk_pomegranate_parallel_api.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "common/log.h"
#include "common/settings.h"
#include "layer_state.h"
#include "parallel/merged_pass.h"
#include "parallel/parallel_program.h"
#include "sequencer/sequencer.h"

namespace pom {
namespace {

CommandBufferState* executable_primary(VkCommandBuffer cb) {
  CommandBufferState* s = find_command_buffer(cb);
  if (!s || s->state != RecordingState::executable || s->level != VK_COMMAND_BUFFER_LEVEL_PRIMARY) {
    POM_LOG_ERROR("vkQueueSubmit: command buffer %p is not an executable primary command buffer",
                  static_cast<void*>(cb));
    return nullptr;
  }
  return s;
}

std::string command_buffer_name(VkCommandBuffer cb) {
  char text[48];
  std::snprintf(text, sizeof text, "%p", static_cast<void*>(cb));
  return text;
}

// `chain` without the structure `skip`: the structures before it are copied (they link to
// it), the rest is shared. False when one of those cannot be copied (size unknown).
bool chain_without(const void* chain, const void* skip, PreparedBatch* out) {
  const void* rest = static_cast<const VkBaseInStructure*>(skip)->pNext;
  std::vector<const VkBaseInStructure*> before;
  for (auto* s = static_cast<const VkBaseInStructure*>(chain); s != skip; s = s->pNext) before.push_back(s);
  const void* next = rest;
  for (auto it = before.rbegin(); it != before.rend(); ++it) {
    const size_t size = structure_size((*it)->sType);
    if (size == 0) return false;
    out->pnext_copies.emplace_back(new unsigned char[size]);
    unsigned char* copy = out->pnext_copies.back().get();
    std::memcpy(copy, *it, size);
    reinterpret_cast<VkBaseOutStructure*>(copy)->pNext = static_cast<VkBaseOutStructure*>(const_cast<void*>(next));
    next = copy;
  }
  out->driver_pnext = next;
  return true;
}

const void* find_parallel_contexts_info(const void* chain) {
  for (auto* s = static_cast<const VkBaseInStructure*>(chain); s; s = s->pNext)
    if (s->sType == VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM) return s;
  return nullptr;
}

// Resolves and schedules `built`; logs and returns VK_ERROR_UNKNOWN when it cannot progress.
VkResult resolve_and_schedule(const ParallelProgramFromCommands& built, uint32_t batch,
                              const std::vector<std::string>& context_names, seq::Resolution* resolution,
                              seq::Schedule* schedule) {
  if (!built.error.empty()) {
    POM_LOG_ERROR("vkQueueSubmit: batch %u: %s; nothing of this submit is executed", batch, built.error.c_str());
    return VK_ERROR_UNKNOWN;
  }
  *resolution = seq::resolve_parallel_api(built.program);
  if (!resolution->ok) {
    POM_LOG_ERROR("vkQueueSubmit: batch %u: %s nothing of this submit is executed", batch,
                  describe_resolution_failure(built, *resolution, context_names).c_str());
    return VK_ERROR_UNKNOWN;
  }
  // One Yield per NextR to every rasterizer, as the machine's distribution would.
  *schedule = seq::run_sequencer(*resolution, {settings().pipelines});
  // Unreachable: a resolved program always drains (parallel_api.h).
  if (!schedule->ok) {
    POM_LOG_ERROR("vkQueueSubmit: batch %u: the sequencer failed on a resolved program: %s", batch,
                  schedule->error.c_str());
    return VK_ERROR_UNKNOWN;
  }
  return VK_SUCCESS;
}

VkResult prepare_serial(DeviceState& device, uint32_t batch, PreparedBatch* out) {
  std::vector<std::vector<const CommandRecorder*>> serial(1);
  std::string names = "the batch's serial order (command buffers";
  for (CommandBufferState* s : out->submitted) {
    serial[0].push_back(&s->recorder);
    names += " " + command_buffer_name(s->handle);
  }
  names += ")";
  ParallelProgramFromCommands built = build_parallel_program(device.parallel_objects, serial);
  if (built.error.empty() && has_no_synchronisation(built)) return VK_SUCCESS;  // the common case
  seq::Resolution resolution;
  seq::Schedule schedule;
  return resolve_and_schedule(built, batch, {names}, &resolution, &schedule);
}

VkResult prepare_parallel(DeviceState& device, uint32_t batch, PreparedBatch* out) {
  if (out->submitted.empty()) return VK_SUCCESS;  // no context: nothing to interleave
  std::vector<std::vector<const CommandRecorder*>> contexts;
  std::vector<const CommandRecorder*> lists;
  std::vector<std::string> names;
  for (size_t c = 0; c < out->submitted.size(); ++c) {
    lists.push_back(&out->submitted[c]->recorder);
    contexts.push_back({lists.back()});
    names.push_back("context " + std::to_string(c) + " (command buffer " +
                    command_buffer_name(out->submitted[c]->handle) + ")");
  }
  ParallelProgramFromCommands built = build_parallel_program(device.parallel_objects, contexts);
  if (built.error.empty()) {
    const std::string uneven = add_instance_boundaries(&built);
    if (!uneven.empty()) {
      POM_LOG_ERROR("vkQueueSubmit: batch %u: parallel contexts in a shape the layer does not support yet (%s; "
                    "docs/parallel-api.md); nothing of this submit is executed",
                    batch, uneven.c_str());
      return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    if (built.instance_barriers > 0 && !seq::resolve_parallel_api(built.program).ok) {
      // Either the application's program cannot progress at all (its own error, below,
      // from the program without the layer's barriers), or only merging instance by
      // instance stops it: a constraint that needs a later instance's work first.
      ParallelProgramFromCommands plain = build_parallel_program(device.parallel_objects, contexts);
      if (seq::resolve_parallel_api(plain.program).ok) {
        POM_LOG_ERROR("vkQueueSubmit: batch %u: parallel contexts in a shape the layer does not support yet (a "
                      "barrier or semaphore orders work of a later render pass instance before work of an earlier "
                      "one; docs/parallel-api.md); nothing of this submit is executed",
                      batch);
        return VK_ERROR_FEATURE_NOT_PRESENT;
      }
      seq::Resolution resolution;
      seq::Schedule schedule;
      return resolve_and_schedule(plain, batch, names, &resolution, &schedule);
    }
  }
  seq::Resolution resolution;
  seq::Schedule schedule;
  VkResult r = resolve_and_schedule(built, batch, names, &resolution, &schedule);
  if (r != VK_SUCCESS) return r;

  out->merged = std::make_unique<CommandBufferState>();
  out->merged->state = RecordingState::executable;
  std::string broken_rule;
  auto info = std::make_shared<MergedPassInfo>();
  info->contexts = uint32_t(contexts.size());
  info->sequencer = schedule.stats;
  r = merge_parallel_contexts(lists, built, resolution, schedule, &out->merged->recorder, &broken_rule, info.get());
  out->merged->merged_pass = std::move(info);
  if (r == VK_ERROR_FEATURE_NOT_PRESENT) {
    POM_LOG_ERROR("vkQueueSubmit: batch %u: parallel contexts in a shape the layer does not support yet (%s; "
                  "docs/parallel-api.md); nothing of this submit is executed",
                  batch, broken_rule.c_str());
  }
  if (r != VK_SUCCESS) return r;
  POM_LOG_DEBUG("batch %u: %zu parallel contexts merged into %zu commands (%u Execute, %u AdvanceContext, "
                "%u AwaitContext)",
                batch, contexts.size(), out->merged->recorder.count(), schedule.stats.executes,
                schedule.stats.advances, schedule.stats.awaits);
  out->execute = {out->merged.get()};
  return VK_SUCCESS;
}

}  // namespace

VkResult prepare_batch(DeviceState& device, uint32_t batch, const std::vector<VkCommandBuffer>& command_buffers,
                       const void* pnext, PreparedBatch* out) {
  for (VkCommandBuffer cb : command_buffers) {
    CommandBufferState* s = executable_primary(cb);
    if (!s) return VK_ERROR_UNKNOWN;
    out->submitted.push_back(s);
    out->execute.push_back(s);
  }
  out->driver_pnext = pnext;
  const void* parallel = find_parallel_contexts_info(pnext);
  if (!parallel) return prepare_serial(device, batch, out);
  if (!device.parallel_api_enabled) {
    // The structure of an extension the device did not enable: invalid usage.
    POM_LOG_ERROR("vkQueueSubmit: batch %u carries VkParallelContextsSubmitInfoPOM, but the device was created "
                  "without %s",
                  batch, VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME);
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  if (!chain_without(pnext, parallel, out)) {
    POM_LOG_ERROR("vkQueueSubmit: batch %u: a structure the layer does not know precedes "
                  "VkParallelContextsSubmitInfoPOM in the pNext chain; put the layer's structure first",
                  batch);
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  return prepare_parallel(device, batch, out);
}

}  // namespace pom
