// The per-device Pomegranate machine of the layer (pomegranate_device.h).
#include "expansion/pomegranate_device.h"

#include <algorithm>

#include "common/log.h"
#include "common/settings.h"
#include "expansion/render_pass_plan.h"
#include "shader/spirv_tools.h"
#include "layer_state.h"

namespace pom::expansion {
namespace {

// Render-pass sizes whose fragment machines are kept (a frame rarely has more).
constexpr size_t kMaxCachedMachines = 4;

uint32_t interpolation_mode(shader::Interpolation mode) {
  switch (mode) {
    case shader::Interpolation::flat: return records::kInterpFlat;
    case shader::Interpolation::noperspective: return records::kInterpNoPerspective;
    default: return records::kInterpSmooth;
  }
}

struct Specialization {
  VkSpecializationInfo info{};
  const VkSpecializationInfo* get(const ShaderStageState& stage) {
    if (stage.specialization_entries.empty()) return nullptr;
    info.mapEntryCount = static_cast<uint32_t>(stage.specialization_entries.size());
    info.pMapEntries = stage.specialization_entries.data();
    info.dataSize = stage.specialization_data.size();
    info.pData = stage.specialization_data.data();
    return &info;
  }
};

shader::ShaderSource source_of(const ShaderStageState& stage, Specialization* spec) {
  shader::ShaderSource s;
  s.code = stage.spirv->data();
  s.size_bytes = stage.spirv->size() * 4;
  s.entry_point = stage.entry_point;
  s.specialization = spec->get(stage);
  return s;
}

// What of a vertex-input state the vertex wrapper is generated from (strides excluded).
std::vector<uint32_t> vertex_input_signature(const shader::VertexInputState& input) {
  std::vector<uint32_t> key;
  for (const VkVertexInputBindingDescription& b : input.bindings) {
    key.push_back(b.binding);
    key.push_back(uint32_t(b.inputRate));
  }
  key.push_back(~0u);  // bindings end
  for (const VkVertexInputAttributeDescription& a : input.attributes) {
    key.push_back(a.location);
    key.push_back(a.binding);
    key.push_back(uint32_t(a.format));
    key.push_back(a.offset);
  }
  return key;
}

}  // namespace

PomegranateDevice::~PomegranateDevice() {
  const std::string& path = settings().stats_path;
  if (!path.empty()) {
    std::string error;
    if (statistics_.write(path, &error))
      POM_LOG_INFO("statistics of %zu render passes written to %s", statistics_.passes().size(), path.c_str());
    else
      POM_LOG_ERROR("POMEGRANATE_STATS: %s", error.c_str());
  }
  machines_.clear();
  if (device_) query_writer_.destroy(*device_);
  for (auto& entry : pipelines_) entry.second->vertex.reset();
  pipelines_.clear();
  for (auto& entry : fragment_stages_) destroy_compute_stage(ctx_, &entry.second->stage);
  for (auto& stage : unshared_fragment_stages_) destroy_compute_stage(ctx_, &stage->stage);
  fragment_stages_.clear();
  unshared_fragment_stages_.clear();
  shaded_vertices_.clear();
  gpu::destroy_host_buffer(ctx_, &readback_);
  if (fragment_layer_set_layout_) ctx_.vk.DestroyDescriptorSetLayout(ctx_.device, fragment_layer_set_layout_, nullptr);
  runner_.destroy();
}

VkResult PomegranateDevice::init(DeviceState& device) {
  device_ = &device;
  statistics_ = stats::RenderStatistics(settings().pipelines);
  ctx_.device = device.handle;
  const char* missing = nullptr;
  if (!ctx_.vk.load(device.dispatch.GetDeviceProcAddr, device.handle, &missing)) {
    POM_LOG_ERROR("the next layer has no %s; render passes go to the driver", missing);
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  // What the machine's kernels and translated shaders need of the device
  // (instance.cpp raises the instance version and enables shaderFloat64 where it can).
  if (device.api_version < VK_API_VERSION_1_1) {
    POM_LOG_ERROR("the device runs Vulkan 1.0 (the layer's translated shaders are SPIR-V 1.3, which needs 1.1); "
                  "render passes go to the driver");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  if (!device.float64_enabled) {
    POM_LOG_ERROR("the device has no shaderFloat64 (the fragment stages' exact fused multiply-adds need it); "
                  "render passes go to the driver");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  device.instance->dispatch.GetPhysicalDeviceProperties2(device.physical_device, &properties);
  // The texture router and fragment processor kernels are one 8-lane subgroup each
  // (llvmpipe's vector) and exchange values between their lanes with subgroup operations.
  constexpr VkSubgroupFeatureFlags kKernelSubgroupOps = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT |
                                                        VK_SUBGROUP_FEATURE_SHUFFLE_BIT |
                                                        VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
  if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) || subgroup.subgroupSize != 8 ||
      (subgroup.supportedOperations & kKernelSubgroupOps) != kKernelSubgroupOps) {
    POM_LOG_ERROR("the device's compute subgroups are not 8 lanes with basic, ballot, shuffle and arithmetic "
                  "operations (subgroupSize %u, operations 0x%x; the stage kernels are written for lavapipe's); "
                  "render passes go to the driver",
                  subgroup.subgroupSize, subgroup.supportedOperations);
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  // Without quad operations in compute shaders, the wrappers exchange quad values in
  // shared memory instead.
  const bool subgroup_quads = (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) &&
                              (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_QUAD_BIT) && subgroup.subgroupSize >= 4;
  quad_operations_ = subgroup_quads ? shader::QuadOperations::subgroup : shader::QuadOperations::shared_memory;
  device.instance->dispatch.GetPhysicalDeviceMemoryProperties(device.physical_device, &ctx_.memory);
  ctx_.timestamp_period_ns = properties.properties.limits.timestampPeriod;
  PFN_vkSetDeviceLoaderData set_loader_data = device.set_loader_data;
  VkDevice handle = device.handle;
  ctx_.init_command_buffer = [set_loader_data, handle](VkCommandBuffer cb) {
    return set_loader_data ? set_loader_data(handle, cb) : VK_SUCCESS;
  };
  VkResult r = machine::create_fragment_layer_set_layout(ctx_, &fragment_layer_set_layout_);
  if (r != VK_SUCCESS) return r;
  return runner_.create(ctx_);
}

ShadedVertices* PomegranateDevice::shaded_vertices(size_t i) {
  while (shaded_vertices_.size() <= i) shaded_vertices_.push_back(std::make_unique<ShadedVertices>());
  return shaded_vertices_[i].get();
}

VkResult PomegranateDevice::read_buffer(VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size,
                                        std::vector<uint8_t>* out) {
  out->clear();
  if (size == 0) return VK_SUCCESS;
  VkResult r = gpu::ensure_host_buffer(ctx_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, &readback_);
  if (r == VK_SUCCESS) r = runner_.begin();
  if (r != VK_SUCCESS) return r;
  VkBufferCopy region{offset, 0, size};
  ctx_.vk.CmdCopyBuffer(runner_.cmd(), buffer, readback_.buffer, 1, &region);
  gpu::record_host_barrier(ctx_, runner_.cmd());
  r = runner_.submit_and_wait();
  if (r != VK_SUCCESS) return r;
  const auto* bytes = static_cast<const uint8_t*>(readback_.mapped);
  out->assign(bytes, bytes + size);
  return VK_SUCCESS;
}

VkResult PomegranateDevice::machine_for(uint32_t width, uint32_t height, uint32_t max_primitive_words,
                                        machine::FragmentMachine** out) {
  const auto key = std::make_tuple(width, height, max_primitive_words);
  auto it = machines_.find(key);
  if (it != machines_.end()) {
    *out = it->second.get();
    return VK_SUCCESS;
  }
  if (machines_.size() >= kMaxCachedMachines) machines_.erase(machines_.begin());
  const Settings& s = settings();
  machine::FragmentMachineConfig config;
  config.pipelines = s.pipelines;
  config.width = width;
  config.height = height;
  config.primitive_fifo = s.fifo_primitive;
  config.raster_fifo = s.fifo_texture;
  config.fragment_fifo = s.fifo_fragment;
  config.max_primitive_words = max_primitive_words;
  config.batch_quads = machine::default_batch_quads(s.pipelines);
  // The texture processor i shades rasterizer i's quads, so both pictures are the same.
  config.visualisation = s.vis == Visualisation::fragment ? 2u : s.vis == Visualisation::off ? 0u : 1u;
  config.time_kernels = s.profile == Profile::kernels;
  auto m = std::make_unique<machine::FragmentMachine>();
  VkResult r = m->create(ctx_, config);
  if (r != VK_SUCCESS) return r;
  *out = m.get();
  machines_[key] = std::move(m);
  return VK_SUCCESS;
}

const TranslatedPipeline& PomegranateDevice::translate(const std::shared_ptr<const GraphicsPipelineState>& pipeline,
                                                       const shader::VertexInputState& input,
                                                       shader::AnisotropicSamplers anisotropic_samplers) {
  auto key = std::make_tuple(pipeline.get(), vertex_input_signature(input), anisotropic_samplers);
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return *it->second;
  auto t = std::make_unique<TranslatedPipeline>();
  t->pipeline = pipeline;
  t->unsupported_reason = build(*pipeline, input, anisotropic_samplers, fragment_layer_set_layout_, t.get());
  if (!t->unsupported_reason.empty()) {
    t->vertex.reset();
    t->fragment = nullptr;  // a shared stage stays with the device
  }
  return *(pipelines_[std::move(key)] = std::move(t));
}

std::string PomegranateDevice::build(const GraphicsPipelineState& pipeline, const shader::VertexInputState& input,
                                     shader::AnisotropicSamplers anisotropic_samplers,
                                     VkDescriptorSetLayout layer_set_layout,
                                     TranslatedPipeline* out) {
  const ShaderStageState* vs = pipeline.stage(VK_SHADER_STAGE_VERTEX_BIT);
  const ShaderStageState* fs = pipeline.stage(VK_SHADER_STAGE_FRAGMENT_BIT);
  if (!vs || !vs->spirv) return "the pipeline lacks a vertex shader";
  if (fs && !fs->spirv) return "the fragment shader has no SPIR-V";
  if (!pipeline.layout_state) return "the pipeline layout is unknown to the layer";
  if (!pipeline.vertex_input.divisors.empty()) return "vertex attribute divisors";
  const std::vector<VkDescriptorSetLayout>& set_layouts = pipeline.layout_state->set_layouts;
  for (VkDescriptorSetLayout l : set_layouts)
    if (!l) return "a pipeline layout with an empty set";
  uint32_t push_bytes = 0;
  for (const VkPushConstantRange& r : pipeline.layout_state->push_constant_ranges)
    push_bytes = std::max(push_bytes, r.offset + r.size);
  const uint32_t layer_set = static_cast<uint32_t>(set_layouts.size());

  Specialization vs_spec, fs_spec;
  shader::FragmentRequest freq;
  if (fs) {
    freq.source = source_of(*fs, &fs_spec);
  } else {
    // No fragment shader (a shadow map, a depth prepass): an empty one, as lavapipe runs.
    if (empty_fragment_spirv_.empty()) {
      std::string log;
      shader::SpirvWords words;
      if (!shader::compile_glsl("#version 450\nvoid main() {}\n", shader::GlslStage::fragment, 0x00010000, &words, &log))
        return "compiling the empty fragment shader failed: " + log;
      empty_fragment_spirv_.assign(words.begin(), words.end());
    }
    freq.source.code = empty_fragment_spirv_.data();
    freq.source.size_bytes = empty_fragment_spirv_.size() * 4;
  }
  freq.options.layer_set = layer_set;
  freq.options.quad_operations = quad_operations_;
  freq.options.count_texel_requests = !settings().stats_path.empty();  // only for POMEGRANATE_STATS
  freq.options.anisotropic_samplers = anisotropic_samplers;
  shader::TranslationResult fragment = translator_.translate_fragment(freq);
  if (!fragment.ok) return "fragment shader: " + fragment.message;
  const shader::FragmentOutputLayout& fl = fragment.fragment_layout;
  // Every colour attachment the shader has an output for takes that kind of value
  // (integers for R32_UINT, floats for the others); one without an output is checked per
  // draw against its write mask (prepare_render_pass). A gl_SampleMask written without
  // bit 0 drops the fragment (one sample), in the wrapper (fragment_wrapper.cpp).
  for (size_t c = 0; c < pipeline.target.color_formats.size(); ++c) {
    if ((fl.color_declared & (1u << c)) == 0) continue;
    const bool integer = pipeline.target.color_formats[c] == VK_FORMAT_R32_UINT;
    const shader::ScalarKind kind = fl.color_kind[c];
    if (integer != (kind == shader::ScalarKind::u32 || kind == shader::ScalarKind::i32))
      return "the fragment shader's output at location " + std::to_string(c) +
             " does not match its attachment's format (integer or float)";
  }

  shader::VertexRequest vreq;
  vreq.source = source_of(*vs, &vs_spec);
  vreq.input = input;
  vreq.layer_set = layer_set;
  shader::TranslationResult vertex = translator_.translate_vertex(vreq);
  if (!vertex.ok) return "vertex shader: " + vertex.message;

  out->vertex_layout = vertex.vertex_layout;
  for (uint32_t s = 0; s < out->vertex_layout.varying_count && s < fl.input_slots && s < records::kMaxVaryingSlots; ++s)
    out->vertex_layout.interpolation[s] = interpolation_mode(fl.interpolation[s]);
  out->fragment_layout = fl;
  // Point packets are the largest (point-coordinate planes after the varyings).
  out->max_primitive_words = records::pom_prim_packet_words(records::kPrimKindPoint, out->vertex_layout.varying_count);

  out->vertex = std::make_unique<VertexStage>();
  VkResult r = out->vertex->create(ctx_, vertex.spirv, set_layouts, push_bytes, vreq.input, out->vertex_layout);
  if (r != VK_SUCCESS) return "creating the vertex compute stage failed (" + std::to_string(r) + ")";
  r = fragment_stage(pipeline, push_bytes, layer_set_layout, fragment.spirv, &out->fragment);
  if (r != VK_SUCCESS) return "creating the fragment compute stage failed (" + std::to_string(r) + ")";
  return {};
}

VkResult PomegranateDevice::fragment_stage(const GraphicsPipelineState& pipeline, uint32_t push_bytes,
                                           VkDescriptorSetLayout layer_set_layout, const std::vector<uint32_t>& spirv,
                                           const ComputeStage** out) {
  const PipelineLayoutState& layout = *pipeline.layout_state;
  FragmentStageKey key{spirv, {}, push_bytes};
  bool shareable = layout.set_layout_states.size() == layout.set_layouts.size();
  for (const auto& state : layout.set_layout_states) {
    shareable = shareable && state != nullptr;
    key.set_layouts.push_back(state.get());
  }
  if (shareable) {
    const auto it = fragment_stages_.find(key);
    if (it != fragment_stages_.end()) {
      *out = &it->second->stage;
      return VK_SUCCESS;
    }
  }
  auto shared = std::make_unique<SharedFragmentStage>();
  const VkResult r = create_compute_stage(ctx_, layout.set_layouts, push_bytes, layer_set_layout, spirv, &shared->stage);
  if (r != VK_SUCCESS) {
    destroy_compute_stage(ctx_, &shared->stage);
    return r;
  }
  shared->set_layouts = layout.set_layout_states;
  *out = &shared->stage;
  if (shareable)
    fragment_stages_[std::move(key)] = std::move(shared);
  else
    unshared_fragment_stages_.push_back(std::move(shared));  // an untracked set layout: its own
  return VK_SUCCESS;
}

}  // namespace pom::expansion
