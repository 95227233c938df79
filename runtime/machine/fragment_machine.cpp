// The fragment machine (fragment_machine.h): its resources, the framebuffer's memory and
// image regions, and the display pass (the pump is fragment_pump.cpp).
#include "machine/fragment_machine.h"

#include <algorithm>
#include <cstring>
#include <sstream>

#include "common/log.h"
#include "display.comp.h"
#include "fragment_processor.comp.h"
#include "machine/host_rsqrt.h"
#include "rasterizer.comp.h"
#include "records/quad_records.h"
#include "records/texture_records.h"

namespace pom::machine {

namespace rec = pom::records;

static_assert(rec::kTextureShaderLocalSize == shader::kFragmentWrapperLocalSize,
              "texture_gather sizes the shader dispatch by the wrapper's workgroup size");

namespace {

constexpr uint32_t kMaxPipelines = 64;
constexpr uint32_t kMaxExtent = 16384;      // lavapipe's maxFramebufferWidth / Height
constexpr uint32_t kDisplayPushWords = 8;
static_assert(rec::kDisplayMaxRegions >= rec::kMaxColorAttachments + 2, "a region per attachment image");

void record_barrier(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, VkPipelineStageFlags src_stages,
                    VkAccessFlags src_access, VkPipelineStageFlags dst_stages, VkAccessFlags dst_access) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = dst_access;
  ctx.vk.CmdPipelineBarrier(cmd, src_stages, dst_stages, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace

VkResult FragmentMachine::create(const gpu::DeviceContext& ctx, const FragmentMachineConfig& config) {
  destroy();
  const FragmentMachineConfig& c = config;
  std::ostringstream bad;
  if (c.pipelines < 1 || c.pipelines > kMaxPipelines) bad << "pipelines " << c.pipelines << " outside 1.." << kMaxPipelines;
  else if (c.width < 1 || c.height < 1 || c.width > kMaxExtent || c.height > kMaxExtent)
    bad << "render area " << c.width << "x" << c.height << " outside 1.." << kMaxExtent;
  else if (c.batch_quads < 1 || c.batch_quads > kMaxBatchQuads)
    bad << "batch of " << c.batch_quads << " quads outside 1.." << kMaxBatchQuads;
  else if (c.rounds_per_submit < 1) bad << "no rounds per submit";
  else if (c.max_primitive_words < rec::kPrimFixedWords)
    bad << "primitive entries of " << c.max_primitive_words << " words cannot hold a packet";
  if (!bad.str().empty()) {
    POM_LOG_ERROR("fragment machine: %s", bad.str().c_str());
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  ctx_ = &ctx;
  config_ = config;
  const uint32_t n = c.pipelines;
  std::string error;
  if (!rings::RingNetwork::create({1, n, c.primitive_fifo, c.max_primitive_words}, &prim_net_, &error) ||
      // A rasterizer's output ring holds at least one SIMD quad pair (texture_gather.glsl).
      !rings::RingNetwork::create({1, n, std::max(c.raster_fifo, 2u), rec::kRasterOutputMinEntryWords}, &raster_net_,
                                  &error) ||
      !rings::RingNetwork::create({n, n, c.fragment_fifo, rec::kFragmentInputEntryWords}, &frag_net_, &error)) {
    POM_LOG_ERROR("fragment machine: %s", error.c_str());
    destroy();
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  VkResult r = create_buffers();
  if (r == VK_SUCCESS) r = create_kernels();
  if (r == VK_SUCCESS) r = runner_.create(ctx);
  if (r == VK_SUCCESS && config_.time_kernels)
    r = timer_.create(ctx, kKernelCount * config_.rounds_per_submit, ctx.timestamp_period_ns);
  if (r == VK_SUCCESS) r = set_framebuffer(FramebufferFormats{});
  if (r != VK_SUCCESS) {
    POM_LOG_ERROR("fragment machine: creation failed (VkResult %d)", int(r));
    destroy();
  }
  return r;
}

VkResult FragmentMachine::create_buffers() {
  const uint32_t n = config_.pipelines;
  const uint64_t entries = uint64_t(n) * config_.batch_quads;
  const uint64_t slots = shader_slots();
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  struct Want {
    gpu::HostBuffer* buffer;
    uint64_t words;
    VkBufferUsageFlags usage;
    const char* what;
  };
  const Want wants[] = {
      {&prim_rings_, prim_net_.total_words(), storage, "primitive rings"},
      {&raster_rings_, raster_net_.total_words(), storage, "raster-output rings"},
      {&frag_rings_, frag_net_.total_words(), storage, "fragment rings"},
      {&raster_cursors_, uint64_t(n) * rec::kRasterCursorWords, storage, "rasterizer cursors"},
      {&texture_cursors_, uint64_t(n) * rec::kTextureCursorWords, storage, "texture cursors"},
      {&fragment_cursors_, uint64_t(n) * rec::kFragmentCursorWords, storage, "fragment cursors"},
      {&batches_, entries * rec::kWrapperQuadWords, storage, "staged wrapper quads"},
      {&wrapper_params_, rec::kParamsTexelRequests + n, storage, "shader parameters"},
      {&fragment_sources_, uint64_t(n) * n * rec::kFragmentSourceWords, storage, "fragment counts per source"},
      {&wrapper_quads_, slots * rec::kWrapperQuadWords, storage, "shader quad list"},
      {&dispatch_, rec::kDispatchWords, storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, "shader dispatch"},
      {&schedule_, rec::kScheduleWords, storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, "schedule"},
      {&state_, 4 * rec::kFsStateBufferVec4s, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "fragment state"},
      {&display_regions_, 4 * rec::kDisplayRegionVec4s * rec::kDisplayMaxRegions, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
       "display regions"},
  };
  for (const Want& w : wants) {
    if (4 * w.words > config_.max_buffer_bytes) {
      POM_LOG_ERROR("fragment machine: %s need %llu bytes, more than the %llu a storage buffer may hold", w.what,
                    static_cast<unsigned long long>(4 * w.words),
                    static_cast<unsigned long long>(config_.max_buffer_bytes));
      return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    const VkResult r = gpu::create_host_buffer(*ctx_, 4 * w.words, w.usage, w.buffer);
    if (r != VK_SUCCESS) return r;
  }
  // The host's rsqrtps for the sRGB8 encode (host_rsqrt.h), after the run's state words.
  const HostRsqrtTable& rsqrt = host_rsqrt_table();
  if (!rsqrt.valid)
    log_once(LogLevel::warn, "host-rsqrt",
             "%s: sRGB attachments are encoded from the exact curve, up to 1 LSB from lavapipe's encode",
             kHostRsqrtUntabulated);
  state_.words()[rec::kFsWordRsqrtValid] = rsqrt.valid ? 1u : 0u;
  std::memcpy(state_.words() + rec::kFsWordRsqrtTable, rsqrt.entries.data(), 4 * rsqrt.entries.size());
  wrapper_params_.words()[rec::kParamsQuadCount] = static_cast<uint32_t>(slots);
  wrapper_params_.words()[rec::kParamsPipelines] = n;
  return VK_SUCCESS;
}

VkResult create_fragment_layer_set_layout(const gpu::DeviceContext& ctx, VkDescriptorSetLayout* out) {
  // The wrapper's own set (fragment_wrapper.h): params, quads, primitives, output.
  return gpu::create_storage_set_layout(ctx, 4, out);
}

VkResult FragmentMachine::create_kernels() {
  const gpu::DeviceContext& ctx = *ctx_;
  // The rasterizer also runs its texture processor's gather (texture_gather.glsl).
  VkResult r = gpu::create_storage_kernel(ctx, rasterizer_comp_spv, 9, kRasterPushWords, &raster_);
  // Its pipelines are made per state structure (select_fragment_pipeline); the state is a
  // uniform buffer (read at uniform offsets: one load a vector).
  if (r == VK_SUCCESS)
    r = gpu::create_storage_kernel(ctx, nullptr, 0, 7, kFragmentPushWords, &fragment_, 1u << rec::kFsStateBinding);
  // The display's pipelines are specialized per path (display_pipeline); its regions are a
  // uniform-buffer table.
  if (r == VK_SUCCESS)
    r = gpu::create_storage_kernel(ctx, nullptr, 0, 4, kDisplayPushWords, &display_, 1u << rec::kDisplayRegionBinding);
  if (r != VK_SUCCESS) return r;
  // Every kernel is bound by set_framebuffer (bind_kernels): the fragment rings are sized
  // for the framebuffer's attachments.

  r = create_fragment_layer_set_layout(ctx, &layer_set_layout_);
  if (r != VK_SUCCESS) return r;
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &size;
  r = ctx.vk.CreateDescriptorPool(ctx.device, &pool_info, nullptr, &layer_pool_);
  if (r != VK_SUCCESS) return r;
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = layer_pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layer_set_layout_;
  return ctx.vk.AllocateDescriptorSets(ctx.device, &alloc, &layer_set_);
}

// A pass's structure rarely changes within an application; the bound only keeps a
// program that cycles through many from holding pipelines without end.
constexpr size_t kMaxFragmentPipelines = 64;

VkResult FragmentMachine::select_fragment_pipeline(const FragmentSpecialization& spec) {
  auto it = fragment_pipelines_.find(spec);
  if (it == fragment_pipelines_.end()) {
    if (fragment_pipelines_.size() >= kMaxFragmentPipelines) destroy_fragment_pipelines();  // none in flight
    VkSpecializationMapEntry entries[rec::kFsSpecWords];
    for (uint32_t i = 0; i < rec::kFsSpecWords; ++i) entries[i] = {i, 4 * i, 4};
    VkSpecializationInfo info{rec::kFsSpecWords, entries, sizeof(spec), spec.data()};
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r = gpu::create_compute_pipeline(*ctx_, fragment_.layout, fragment_processor_comp_spv,
                                                    sizeof(fragment_processor_comp_spv), &pipeline, &info);
    if (r != VK_SUCCESS) return r;
    it = fragment_pipelines_.emplace(spec, pipeline).first;
  }
  fragment_pipeline_ = it->second;
  return VK_SUCCESS;
}

VkResult FragmentMachine::display_pipeline(uint32_t load, uint32_t texel_words, uint32_t fill, VkPipeline* out) {
  const uint32_t key = load | texel_words << 1 | fill << 4;
  auto it = display_pipelines_.find(key);
  if (it == display_pipelines_.end()) {
    const uint32_t values[3] = {load, texel_words, fill};
    const VkSpecializationMapEntry entries[3] = {{rec::kDisplaySpecLoad, 0, 4},
                                                 {rec::kDisplaySpecTexelWords, 4, 4},
                                                 {rec::kDisplaySpecFill, 8, 4}};
    const VkSpecializationInfo info{3, entries, sizeof(values), values};
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r =
        gpu::create_compute_pipeline(*ctx_, display_.layout, display_comp_spv, sizeof(display_comp_spv), &pipeline, &info);
    if (r != VK_SUCCESS) return r;
    it = display_pipelines_.emplace(key, pipeline).first;
  }
  *out = it->second;
  return VK_SUCCESS;
}

void FragmentMachine::destroy_fragment_pipelines() {
  for (auto& [spec, pipeline] : fragment_pipelines_) ctx_->vk.DestroyPipeline(ctx_->device, pipeline, nullptr);
  fragment_pipelines_.clear();
  fragment_pipeline_ = VK_NULL_HANDLE;
}

void FragmentMachine::destroy() {
  if (!ctx_) return;
  const gpu::DeviceContext& ctx = *ctx_;
  runner_.destroy();
  timer_.destroy();
  destroy_fragment_pipelines();
  for (auto& [key, pipeline] : display_pipelines_) ctx.vk.DestroyPipeline(ctx.device, pipeline, nullptr);
  display_pipelines_.clear();
  for (gpu::StorageKernel* k : {&raster_, &fragment_, &display_}) gpu::destroy_storage_kernel(ctx, k);
  if (layer_pool_) ctx.vk.DestroyDescriptorPool(ctx.device, layer_pool_, nullptr);
  if (layer_set_layout_) ctx.vk.DestroyDescriptorSetLayout(ctx.device, layer_set_layout_, nullptr);
  layer_pool_ = VK_NULL_HANDLE;
  layer_set_layout_ = VK_NULL_HANDLE;
  layer_set_ = VK_NULL_HANDLE;
  for (gpu::HostBuffer* b : {&prim_rings_, &raster_rings_, &frag_rings_, &raster_cursors_, &texture_cursors_,
                             &fragment_cursors_, &batches_, &wrapper_params_, &wrapper_quads_, &dispatch_, &schedule_,
                             &fragment_sources_, &wrapper_primitives_, &memory_, &images_, &state_, &display_regions_})
    gpu::destroy_host_buffer(ctx, b);
  regions_.clear();
  depth_region_ = stencil_region_ = -1;
  layout_ = FramebufferLayout{};
  ctx_ = nullptr;
}

VkResult FragmentMachine::ensure_primitive_table(uint32_t primitive_words) {
  const uint64_t bytes = 4ull * std::max<uint64_t>(primitive_words, 1);
  if (bytes > config_.max_buffer_bytes) {
    POM_LOG_ERROR("fragment machine: a primitive table of %llu bytes exceeds the %llu a storage buffer may hold",
                  static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(config_.max_buffer_bytes));
    return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  }
  // Nothing of ours is in flight between runs (run() waits for every submit).
  if (wrapper_primitives_.size >= bytes) return VK_SUCCESS;
  gpu::destroy_host_buffer(*ctx_, &wrapper_primitives_);
  const VkResult r =
      gpu::create_host_buffer(*ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, &wrapper_primitives_);
  if (r != VK_SUCCESS) return r;
  bind_layer_set();
  return VK_SUCCESS;
}

void FragmentMachine::bind_kernels() {
  gpu::bind_storage_buffers(*ctx_, raster_,
                            {prim_rings_.buffer, raster_rings_.buffer, raster_cursors_.buffer, schedule_.buffer,
                             batches_.buffer, texture_cursors_.buffer, wrapper_quads_.buffer, dispatch_.buffer,
                             frag_rings_.buffer});
  gpu::bind_storage_buffers(*ctx_, fragment_, {frag_rings_.buffer, memory_.buffer, fragment_cursors_.buffer,
                                               state_.buffer, schedule_.buffer, dispatch_.buffer,
                                               fragment_sources_.buffer});
  gpu::bind_storage_buffers(*ctx_, display_,
                            {memory_.buffer, images_.buffer, display_regions_.buffer, images_.buffer});
  if (wrapper_primitives_.buffer) bind_layer_set();
}

VkResult FragmentMachine::set_framebuffer(const FramebufferFormats& formats) {
  if (!ctx_) {
    POM_LOG_ERROR("fragment machine: set_framebuffer() before create()");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  FramebufferLayout layout;
  std::string why;
  if (!framebuffer_layout(formats, &layout, &why)) {
    POM_LOG_ERROR("fragment machine: %s", why.c_str());
    return VK_ERROR_FORMAT_NOT_SUPPORTED;
  }
  const uint32_t n = config_.pipelines;
  const uint64_t memory_words = uint64_t(n) * rec::pom_fragment_slots(config_.width, config_.height, n) * layout.slot_words;
  // Regions: colour attachments, depth, stencil, each 16-byte aligned.
  std::vector<ImageRegion> regions;
  uint64_t image_bytes = 0;
  const uint64_t pixels = uint64_t(config_.width) * config_.height;
  const auto add = [&](uint32_t bytes_per_pixel, uint32_t component, uint32_t value_mask) {
    ImageRegion region;
    region.word_offset = static_cast<uint32_t>(image_bytes / 4);
    region.bytes_per_pixel = bytes_per_pixel;
    region.component = component;
    region.value_mask = value_mask;
    region.bytes = pixels * bytes_per_pixel;
    image_bytes += (region.bytes + 15) & ~uint64_t(15);
    regions.push_back(region);
  };
  for (uint32_t c = 0; c < layout.color_count; ++c)
    add(rec::pom_color_format_bytes(layout.color_format[c]), layout.color_offset[c], 0xffffffffu);
  int32_t depth_region = -1, stencil_region = -1;
  if (layout.depth_format != rec::kDepthFormatNone) {
    depth_region = static_cast<int32_t>(regions.size());
    const uint32_t bytes = rec::pom_depth_format_bytes(layout.depth_format);
    add(bytes, layout.depth_offset, layout.depth_format == rec::kDepthFormatD24 ? 0x00ffffffu : 0xffffffffu);
  }
  if (layout.stencil) {
    stencil_region = static_cast<int32_t>(regions.size());
    add(1, layout.stencil_offset, 0xffu);
  }
  image_bytes = std::max<uint64_t>(image_bytes, 16);
  const uint32_t entry_words = std::max(rec::kFragmentInputEntryWords, rec::pom_shaded_quad_words(layout.shaded_colors()));
  for (uint64_t bytes : {4 * memory_words, image_bytes}) {
    if (bytes > config_.max_buffer_bytes) {
      POM_LOG_ERROR("fragment machine: the framebuffer needs %llu bytes, more than the %llu a storage buffer may hold",
                    static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(config_.max_buffer_bytes));
      return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
  }
  // Nothing of ours is in flight between calls (run() and the caller's submits wait).
  VkResult r = VK_SUCCESS;
  if (frag_net_.spec().entry_words != entry_words) {
    rings::RingNetwork net;
    // Wider entries (more attachments) may not fit the configured FIFO depth in one storage
    // buffer: halve the depth until they do. The rings stay correct at any depth (one entry
    // per ring is tested); only the buffering between the stages shrinks.
    uint32_t fifo = config_.fragment_fifo;
    for (;;) {
      if (!rings::RingNetwork::create({n, n, fifo, entry_words}, &net, &why)) {
        POM_LOG_ERROR("fragment machine: %s", why.c_str());
        return VK_ERROR_INITIALIZATION_FAILED;
      }
      if (4 * net.total_words() <= config_.max_buffer_bytes || fifo <= 1) break;
      fifo /= 2;
    }
    if (fifo != config_.fragment_fifo)
      POM_LOG_DEBUG("fragment machine: fragment FIFO %u instead of %u for %u-word entries", fifo,
                    config_.fragment_fifo, entry_words);
    if (4 * net.total_words() > config_.max_buffer_bytes) {
      POM_LOG_ERROR("fragment machine: fragment rings of %llu bytes exceed a storage buffer",
                    static_cast<unsigned long long>(4 * net.total_words()));
      return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    gpu::destroy_host_buffer(*ctx_, &frag_rings_);
    r = gpu::create_host_buffer(*ctx_, 4 * net.total_words(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, &frag_rings_);
    if (r != VK_SUCCESS) return r;
    frag_net_ = net;
  }
  const VkBufferUsageFlags image_usage =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  if (memory_.size != 4 * memory_words) {
    gpu::destroy_host_buffer(*ctx_, &memory_);
    r = gpu::create_host_buffer(*ctx_, 4 * memory_words, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, &memory_);
    if (r != VK_SUCCESS) return r;
  }
  if (images_.size != image_bytes) {
    gpu::destroy_host_buffer(*ctx_, &images_);
    r = gpu::create_host_buffer(*ctx_, image_bytes, image_usage, &images_);
    if (r != VK_SUCCESS) return r;
  }
  layout_ = layout;
  regions_ = std::move(regions);
  // display.comp's table (records/fragment_records.h).
  uint32_t* table = display_regions_.words();
  for (size_t i = 0; i < regions_.size(); ++i) {
    const ImageRegion& region = regions_[i];
    uint32_t* entry = table + 4 * rec::kDisplayRegionVec4s * i;
    entry[0] = region.component;
    entry[1] = region.word_offset;
    entry[2] = region.bytes_per_pixel;
    entry[3] = region.value_mask;
    entry[4] = static_cast<uint32_t>((region.bytes + 3) / 4);
    entry[5] = entry[6] = entry[7] = 0;
  }
  depth_region_ = depth_region;
  stencil_region_ = stencil_region;
  bind_kernels();
  return VK_SUCCESS;
}

ImageSpan FragmentMachine::color_image(uint32_t attachment) const {
  if (attachment >= layout_.color_count) return {};
  return {VkDeviceSize(4) * regions_[attachment].word_offset, regions_[attachment].bytes};
}
ImageSpan FragmentMachine::depth_image() const {
  if (depth_region_ < 0) return {};
  return {VkDeviceSize(4) * regions_[depth_region_].word_offset, regions_[depth_region_].bytes};
}
ImageSpan FragmentMachine::stencil_image() const {
  if (stencil_region_ < 0) return {};
  return {VkDeviceSize(4) * regions_[stencil_region_].word_offset, regions_[stencil_region_].bytes};
}

void FragmentMachine::bind_layer_set() {
  // The shader writes its quads' shaded records into the fragment rings.
  const VkBuffer buffers[4] = {wrapper_params_.buffer, wrapper_quads_.buffer, wrapper_primitives_.buffer,
                               frag_rings_.buffer};
  VkDescriptorBufferInfo infos[4];
  VkWriteDescriptorSet writes[4];
  for (uint32_t b = 0; b < 4; ++b) {
    infos[b] = {buffers[b], 0, VK_WHOLE_SIZE};
    writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[b].dstSet = layer_set_;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[b].pBufferInfo = &infos[b];
  }
  ctx_->vk.UpdateDescriptorSets(ctx_->device, 4, writes, 0, nullptr);
}

VkResult FragmentMachine::record_display(VkCommandBuffer cmd, uint32_t load, uint32_t moved_regions,
                                         uint32_t fill_regions) {
  const VkAccessFlags all = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                            VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_HOST_READ_BIT | VK_ACCESS_HOST_WRITE_BIT;
  const VkPipelineStageFlags stages =
      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_HOST_BIT;
  record_barrier(*ctx_, cmd, stages, VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_HOST_WRITE_BIT,
                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  // A workgroup row per kDisplayGroupRows quad rows, 64 quad columns a workgroup
  // (display.comp; regions of smaller texels stride over the same invocations). The
  // regions' words are disjoint, so their dispatches need no barrier between them.
  const uint32_t groups_x = (rec::pom_quads_per_row(config_.width) + rec::kDisplayGroupQuads - 1) / rec::kDisplayGroupQuads;
  const uint32_t groups_y = ((config_.height + 1) / 2 + rec::kDisplayGroupRows - 1) / rec::kDisplayGroupRows;
  const uint32_t n = config_.pipelines;
  constexpr uint32_t kRegionWord = 4;  // display.comp's push word `region`
  uint32_t push[kDisplayPushWords] = {n,
                                      config_.width,
                                      config_.height,
                                      layout_.slot_words,
                                      0,
                                      units_reciprocal_bits(),
                                      rec::pom_fragment_slots(config_.width, config_.height, n),
                                      rec::pom_fragment_slots_per_row(config_.width, n)};
  for (uint32_t i = 0; i < regions_.size(); ++i) {
    if (((moved_regions >> i) & 1u) == 0) continue;
    const uint32_t bpp = regions_[i].bytes_per_pixel;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r = display_pipeline(load, bpp >= 4 ? bpp / 4 : 0, load & (fill_regions >> i) & 1u, &pipeline);
    if (r != VK_SUCCESS) return r;
    push[kRegionWord] = i;
    gpu::record_dispatch(*ctx_, cmd, display_, pipeline, push, groups_x, groups_y);
  }
  record_barrier(*ctx_, cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, stages, all);
  return VK_SUCCESS;
}

uint32_t FragmentMachine::units_reciprocal_bits() const {
  const float reciprocal = 1.0f / static_cast<float>(config_.pipelines);  // IEEE division: rounded to nearest
  uint32_t bits = 0;
  std::memcpy(&bits, &reciprocal, sizeof bits);
  return bits;
}

VkResult FragmentMachine::record_load(VkCommandBuffer cmd, uint32_t fill_regions, uint32_t moved_regions) {
  return record_display(cmd, 1u, moved_regions, fill_regions);
}
VkResult FragmentMachine::record_store(VkCommandBuffer cmd, uint32_t moved_regions) {
  return record_display(cmd, 0u, moved_regions, 0u);
}

std::vector<std::string> FragmentMachine::check_rings() const {
  std::vector<std::string> problems;
  const std::pair<const rings::RingNetwork*, const gpu::HostBuffer*> nets[] = {
      {&prim_net_, &prim_rings_}, {&raster_net_, &raster_rings_}, {&frag_net_, &frag_rings_}};
  const char* names[] = {"primitive", "raster-output", "fragment"};
  for (int i = 0; i < 3; ++i)
    for (const std::string& line : nets[i].first->check(nets[i].second->words()))
      problems.push_back(std::string(names[i]) + " " + line);
  return problems;
}

}  // namespace pom::machine
