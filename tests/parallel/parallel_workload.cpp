// Recording and submitting the parallel workloads (parallel_workload.h).
#include "parallel_workload.h"

#include <string>

namespace pom::paralleltest {
namespace {

constexpr uint32_t kSize = 64;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// A context's rectangles: draw k is vertices [6k, 6k + 6). Opaque draws get distinct
// depths over every context, so that their order cannot change the picture (the
// constraints leave it free); transparent ones are half transparent.
std::vector<ColorVertex> context_vertices(const ParallelWorkload& workload, uint32_t context) {
  SceneRandom random(1000 + context);
  uint32_t draws_before = 0, total = 0;
  for (uint32_t c = 0; c < workload.contexts.size(); ++c) {
    if (c < context) draws_before += static_cast<uint32_t>(workload.contexts[c].draws.size());
    total += static_cast<uint32_t>(workload.contexts[c].draws.size());
  }
  std::vector<ColorVertex> vertices;
  const std::vector<DrawSpec>& draws = workload.contexts[context].draws;
  for (uint32_t k = 0; k < draws.size(); ++k) {
    const float x0 = random.next() * 1.4f - 1.0f, y0 = random.next() * 1.4f - 1.0f;
    const float x1 = x0 + 0.3f + random.next() * 0.6f, y1 = y0 + 0.3f + random.next() * 0.6f;
    const float rgba[4] = {random.next(), random.next(), random.next(), draws[k].transparent ? 0.5f : 1.0f};
    const float z = draws[k].transparent ? random.next() : 0.05f + 0.9f * float(draws_before + k + 1) / float(total + 1);
    add_rectangle(vertices, x0, y0, x1, y1, z, rgba);
  }
  if (vertices.empty()) {  // a context without draws still gets a (never drawn) buffer
    const float none[4] = {0, 0, 0, 0};
    add_rectangle(vertices, 0, 0, 0, 0, 0.5f, none);
  }
  return vertices;
}

void record_draw(VkCommandBuffer cmd, const WorkloadObjects& objects, const ParallelWorkload& workload, DrawRef ref) {
  const DrawSpec& draw = workload.contexts[ref.context].draws[ref.draw];
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.transparent ? objects.transparent : objects.opaque);
  vkCmdDraw(cmd, 6, 1, 6 * ref.draw, 0);
}

void bind_vertices(VkCommandBuffer cmd, const WorkloadObjects& objects, uint32_t context) {
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &objects.vertex_buffers[context].buffer, &offset);
}

// A later render pass instance on the same framebuffer: it keeps what the previous one
// stored.
void begin_load_pass(VkCommandBuffer cmd, const WorkloadObjects& objects) {
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = objects.load_pass;
  info.framebuffer = objects.target.framebuffer;
  info.renderArea = {{0, 0}, {kSize, kSize}};
  vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
}

// Context c's command buffer: its vertex buffer bound before the pass (state the layer
// must carry to its draws), then its steps inside the pass.
VkCommandBuffer record_context(GpuContext& ctx, const WorkloadObjects& objects, const ParallelWorkload& workload,
                               uint32_t context) {
  VkCommandBuffer cmd = allocate_command_buffer(ctx);
  begin_command_buffer(cmd);
  const ContextScript& script = workload.contexts[context];
  if (script.render_pass) {
    bind_vertices(cmd, objects, context);
    begin_render_pass(cmd, objects.target);
  }
  for (const Step& step : script.steps) {
    switch (step.kind) {
      case Step::draw: record_draw(cmd, objects, workload, {context, step.index}); break;
      case Step::barrier: objects.functions.cmd_barrier(cmd, objects.barriers[step.index]); break;
      case Step::semaphore_p: objects.functions.cmd_p(cmd, objects.semaphores[step.index]); break;
      case Step::semaphore_v: objects.functions.cmd_v(cmd, objects.semaphores[step.index]); break;
      case Step::next_pass:
        vkCmdEndRenderPass(cmd);
        begin_load_pass(cmd, objects);
        break;
    }
  }
  if (script.render_pass) vkCmdEndRenderPass(cmd);
  end_command_buffer(cmd);
  return cmd;
}

}  // namespace

ParallelWorkload figure4_workload(uint32_t contexts) {
  ParallelWorkload w;
  w.barrier_counts = {contexts};
  w.semaphore_initial.assign(contexts > 1 ? contexts - 1 : 0, 0);
  w.contexts.resize(contexts);
  constexpr uint32_t kOpaque = 3, kTransparent = 2;
  for (uint32_t c = 0; c < contexts; ++c) {
    ContextScript& s = w.contexts[c];
    s.steps.push_back({Step::barrier, 0});  // the paper's: context A's clear is done
    for (uint32_t k = 0; k < kOpaque; ++k) {
      s.draws.push_back({false});
      s.steps.push_back({Step::draw, k});
    }
    s.steps.push_back({Step::barrier, 0});  // every opaque primitive before any transparent one
    if (c > 0) s.steps.push_back({Step::semaphore_p, c - 1});
    for (uint32_t k = kOpaque; k < kOpaque + kTransparent; ++k) {
      s.draws.push_back({true});
      s.steps.push_back({Step::draw, k});
    }
    if (c + 1 < contexts) s.steps.push_back({Step::semaphore_v, c});
    s.steps.push_back({Step::barrier, 0});  // all drawing done before the frame ends
  }
  for (uint32_t c = 0; c < contexts; ++c)
    for (uint32_t k = 0; k < kOpaque; ++k) w.serial_order.push_back({c, k});
  for (uint32_t c = 0; c < contexts; ++c)
    for (uint32_t k = kOpaque; k < kOpaque + kTransparent; ++k) w.serial_order.push_back({c, k});
  return w;
}

ParallelWorkload figure4_two_passes_workload(uint32_t contexts) {
  ParallelWorkload w = figure4_workload(contexts);
  for (ContextScript& s : w.contexts) {
    // After the barrier that ends the opaque draws (the second one).
    size_t barriers = 0;
    for (size_t i = 0; i < s.steps.size(); ++i)
      if (s.steps[i].kind == Step::barrier && ++barriers == 2) {
        s.steps.insert(s.steps.begin() + long(i) + 1, Step{Step::next_pass, 0});
        break;
      }
  }
  size_t opaque = 0;
  for (const DrawRef& ref : w.serial_order) opaque += !w.contexts[ref.context].draws[ref.draw].transparent;
  w.serial_pass_breaks = {opaque};
  return w;
}

ParallelApiFunctions ParallelApiFunctions::load(VkDevice device) {
  ParallelApiFunctions f;
  f.create_barrier = reinterpret_cast<PFN_vkCreateGraphicsBarrierPOM>(
      vkGetDeviceProcAddr(device, "vkCreateGraphicsBarrierPOM"));
  f.destroy_barrier = reinterpret_cast<PFN_vkDestroyGraphicsBarrierPOM>(
      vkGetDeviceProcAddr(device, "vkDestroyGraphicsBarrierPOM"));
  f.create_semaphore = reinterpret_cast<PFN_vkCreateGraphicsSemaphorePOM>(
      vkGetDeviceProcAddr(device, "vkCreateGraphicsSemaphorePOM"));
  f.destroy_semaphore = reinterpret_cast<PFN_vkDestroyGraphicsSemaphorePOM>(
      vkGetDeviceProcAddr(device, "vkDestroyGraphicsSemaphorePOM"));
  f.cmd_barrier = reinterpret_cast<PFN_vkCmdGraphicsBarrierPOM>(vkGetDeviceProcAddr(device, "vkCmdGraphicsBarrierPOM"));
  f.cmd_p = reinterpret_cast<PFN_vkCmdGraphicsSemaphorePPOM>(vkGetDeviceProcAddr(device, "vkCmdGraphicsSemaphorePPOM"));
  f.cmd_v = reinterpret_cast<PFN_vkCmdGraphicsSemaphoreVPOM>(vkGetDeviceProcAddr(device, "vkCmdGraphicsSemaphoreVPOM"));
  return f;
}

bool ParallelApiFunctions::complete() const {
  return create_barrier && destroy_barrier && create_semaphore && destroy_semaphore && cmd_barrier && cmd_p && cmd_v;
}

WorkloadObjects create_workload_objects(GpuContext& ctx, const ParallelWorkload& workload) {
  WorkloadObjects o;
  o.target = create_render_target(ctx, kSize, kSize, kDepthFormat);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  o.opaque = color_vertex_pipeline(ctx, layout, kSize, kSize)
                 .render_pass(o.target.render_pass)
                 .depth(true, true, VK_COMPARE_OP_LESS)
                 .build(ctx);
  o.transparent = color_vertex_pipeline(ctx, layout, kSize, kSize)
                      .render_pass(o.target.render_pass)
                      .depth(true, false, VK_COMPARE_OP_LESS)
                      .blend(alpha_over_blend())
                      .build(ctx);
  {
    RenderPassBuilder pass;
    AttachmentDesc color;
    color.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.initial_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    pass.color(color);
    AttachmentDesc depth;
    depth.format = kDepthFormat;
    depth.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.initial_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    pass.depth(depth);
    o.load_pass = pass.build(ctx);
  }
  for (uint32_t c = 0; c < workload.contexts.size(); ++c)
    o.vertex_buffers.push_back(create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, context_vertices(workload, c)));

  if (!ctx.options().through_layer) return o;
  o.functions = ParallelApiFunctions::load(ctx.device());
  POM_CHECK(o.functions.complete(), "VK_POMEGRANATE_parallel_api is enabled but its functions are missing");
  for (uint32_t count : workload.barrier_counts) {
    VkGraphicsBarrierCreateInfoPOM info{VK_STRUCTURE_TYPE_GRAPHICS_BARRIER_CREATE_INFO_POM};
    info.count = count;
    VkGraphicsBarrierPOM barrier = VK_NULL_HANDLE;
    POM_CHECK_VK(o.functions.create_barrier(ctx.device(), &info, nullptr, &barrier));
    o.barriers.push_back(barrier);
    const ParallelApiFunctions f = o.functions;
    VkDevice device = ctx.device();
    ctx.defer_destroy([f, device, barrier] { f.destroy_barrier(device, barrier, nullptr); });
  }
  for (size_t s = 0; s < workload.semaphore_initial.size(); ++s) {
    const std::string name = "sem" + std::to_string(s);
    VkGraphicsSemaphoreCreateInfoPOM info{VK_STRUCTURE_TYPE_GRAPHICS_SEMAPHORE_CREATE_INFO_POM};
    info.initialCount = workload.semaphore_initial[s];
    info.pName = name.c_str();
    VkGraphicsSemaphorePOM semaphore = VK_NULL_HANDLE;
    POM_CHECK_VK(o.functions.create_semaphore(ctx.device(), &info, nullptr, &semaphore));
    o.semaphores.push_back(semaphore);
    const ParallelApiFunctions f = o.functions;
    VkDevice device = ctx.device();
    ctx.defer_destroy([f, device, semaphore] { f.destroy_semaphore(device, semaphore, nullptr); });
  }
  return o;
}

VkResult submit_parallel(GpuContext& ctx, const WorkloadObjects& objects, const ParallelWorkload& workload,
                         SubmitCall call, VkResult* fence_status_after_failure) {
  std::vector<VkCommandBuffer> cbs;
  for (uint32_t c = 0; c < workload.contexts.size(); ++c) cbs.push_back(record_context(ctx, objects, workload, c));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateFence(ctx.device(), &fence_info, nullptr, &fence));
  VkParallelContextsSubmitInfoPOM parallel{VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM};
  VkResult result;
  if (call == SubmitCall::queue_submit) {
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.pNext = &parallel;
    submit.commandBufferCount = static_cast<uint32_t>(cbs.size());
    submit.pCommandBuffers = cbs.data();
    result = vkQueueSubmit(ctx.queue(), 1, &submit, fence);
  } else {
    std::vector<VkCommandBufferSubmitInfo> infos;
    for (VkCommandBuffer cb : cbs) {
      VkCommandBufferSubmitInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
      info.commandBuffer = cb;
      infos.push_back(info);
    }
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.pNext = &parallel;
    submit.commandBufferInfoCount = static_cast<uint32_t>(infos.size());
    submit.pCommandBufferInfos = infos.data();
    result = vkQueueSubmit2(ctx.queue(), 1, &submit, fence);
  }
  if (result == VK_SUCCESS) POM_CHECK_VK(vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  else if (fence_status_after_failure) *fence_status_after_failure = vkGetFenceStatus(ctx.device(), fence);
  vkDestroyFence(ctx.device(), fence, nullptr);
  return result;
}

void submit_serial_reference(GpuContext& ctx, const WorkloadObjects& objects, const ParallelWorkload& workload) {
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, objects.target);
    for (size_t i = 0; i < workload.serial_order.size(); ++i) {
      const DrawRef& ref = workload.serial_order[i];
      for (size_t at : workload.serial_pass_breaks)
        if (at == i) {
          vkCmdEndRenderPass(cmd);
          begin_load_pass(cmd, objects);
        }
      bind_vertices(cmd, objects, ref.context);
      record_draw(cmd, objects, workload, ref);
    }
    vkCmdEndRenderPass(cmd);
  });
}

SceneOutput render_serial_reference(const ParallelWorkload& workload, const ContextOptions& options) {
  GpuContext ctx(options);
  WorkloadObjects objects = create_workload_objects(ctx, workload);
  submit_serial_reference(ctx, objects, workload);
  SceneOutput out = read_target(ctx, objects.target);
  ctx.shutdown();
  return out;
}

ContextOptions layer_with_parallel_api(bool validation) {
  ContextOptions options;
  options.through_layer = true;
  options.validation = validation;
  options.device_extensions = {VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME};
  return options;
}

}  // namespace pom::paralleltest
