// The fragment side of the Pomegranate machine for one render-pass size (DESIGN.md
// sections 1-3 and 6; paper sections 3.3-3.5, 4.1): n pipelines' rasterizers, texture
// processors (the app's translated fragment shader) and fragment processors, the rings
// between them, the fragment processors' framebuffer memory and the display pass, all as
// compute dispatches pumped in rounds.
//
// Use (everything on one DeviceContext; the caller owns the render pass logic):
//
//   FragmentMachine machine;
//   machine.create(ctx, config);                  // n, width, height, FIFO sizes
//   // The translated fragment shader's pipeline: layout = the app's set layouts plus
//   // machine.fragment_layer_set_layout() at index layer_set (what the translation's
//   // FragmentWrapperOptions::layer_set said).
//   machine.set_framebuffer(formats);            // optional: the default is one R8G8B8A8_UNORM
//                                                 // colour attachment and D32_SFLOAT depth
//   // Load: write the image regions (image_data() at color_image(c).offset, depth_image(),
//   // stencil_image(): a clear), or copy the attachments into image_buffer() at those
//   // offsets with vkCmdCopyImageToBuffer (one aspect per region), then
//   machine.record_load(cmd);                     // image regions -> fragment memory; submit it
//   machine.run(distributor, shader, state, &stats);  // one distributor pass, synchronous
//   ...                                            // more passes (other shaders / state)
//   machine.record_store(cmd);                    // fragment memory -> image regions; submit,
//   // then read the regions or copy them back into the attachments.
//
// Image regions: one per colour attachment, then depth, then stencil, each laid out as
// vkCmdCopyImageToBuffer writes a width x height image of that aspect (tightly packed,
// row-major; D24_UNORM_S8_UINT's depth aspect as 4-byte X8_D24 texels, stencil 1 byte),
// each starting 16-byte aligned in image_buffer(). The framebuffer memory's words per
// format are in records/fragment_state_records.h; FragmentState (fragment_state.h) is the
// per-run state of the fragment processors: depth / stencil tests and ops, per-attachment
// blending, write masks, logic op and blend constants, in lavapipe's arithmetic.
//
// run() takes the per-rasterizer command streams of ONE pass of the distributor
// (begin_pass() .. end_pass(): one or several draws with the same fragment shader, and
// one fragment state or several selected by state commands in the streams; the streams'
// varying slots laid out as the shader's FragmentOutputLayout reads them). It builds the
// shader's primitive table from the primitive packets, pushes the streams into the
// primitive rings as room allows, and per round dispatches rasterizer + texture gather
// (one kernel) -> the shader (indirect, nothing when no quad was gathered) -> fragment
// processor, several rounds per submit, until every ring is drained and every fragment
// processor has completed the pass's end barrier. It returns an error (with a log line)
// on malformed input, an unsupported shader output, a submit that moved nothing
// (deadlock: never a hang), damaged ring canaries, or a kernel counter that reports a
// protocol error; the framebuffer memory is then undefined.
// Texture stage (records/texture_records.h): per round, texture processor i takes up to
// batch_quads quads of rasterizer i's output in order while the fragment rings have room,
// each with an entry in the ring of the fragment processor that owns it (NextR, barrier
// and state records go into every ring), and the shader shades them at the wrapper slots
// handed out to the round and writes their shaded-quad records (coverage AND not
// discarded AND sample mask bit 0) into those entries; a quad left without a pixel
// arrives with coverage 0 and is counted as killed.
// Thread safety: none; one machine per queue user. All memory is host-visible and mapped
// (lavapipe); nothing of the machine's is in flight when run() returns.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "distribution/distributor.h"
#include "machine/fragment_state.h"
#include "machine/pass_work.h"
#include "records/fragment_records.h"
#include "records/ring_records.h"
#include "records/schedule_records.h"
#include "records/vertex_layout.h"
#include "rings/ring_network.h"
#include "shader/fragment_wrapper.h"
#include "vulkan/device_context.h"
#include "vulkan/kernel_timer.h"

namespace pom::machine {

// The most quads a texture processor takes a round (its wrapper slots; the gather's windows
// of 8 quads stay well within the loop budget of a lavapipe invocation group,
// compute_shaders/loop_budget.glsl).
constexpr uint32_t kMaxBatchQuads = 1024;

// The layer's batch for n pipelines: rounds are bounded by the batch where the rings are
// not (steady state at n = 4, texture FIFO 1024: stencil_s8 11.7 -> 7.5 ms from 256 to
// 1024 quads). The wrapper's slot buffers grow with n * B; many pipelines take smaller
// batches (n = 64: 256), chosen when the shader's output buffer was 80 MB at 1024 and not
// measured again since it went.
constexpr uint32_t default_batch_quads(uint32_t pipelines) {
  const uint32_t b = 16384 / (pipelines ? pipelines : 1);
  return b < 256 ? 256 : b > kMaxBatchQuads ? kMaxBatchQuads : b;
}

struct FragmentMachineConfig {
  uint32_t pipelines = 4;  // n, 1..64
  uint32_t width = 0, height = 0;
  // FIFO entries per destination, divided among the sources (rings/ring_network.h); the
  // layer passes POMEGRANATE_FIFO_PRIMITIVE / _TEXTURE / _FRAGMENT here.
  uint32_t primitive_fifo = 64;
  uint32_t raster_fifo = 256;  // rasterizer -> texture processor (Table 2 "texture")
  uint32_t fragment_fifo = 64;
  // Largest primitive record a pass may carry (words of a primitive-ring entry).
  uint32_t max_primitive_words =
      records::pom_prim_packet_words(records::kPrimKindPoint, records::kMaxVaryingSlots);
  // B: records a texture processor gathers per batch (<= kMaxBatchQuads; the layer takes
  // default_batch_quads(n)).
  uint32_t batch_quads = kMaxBatchQuads;
  uint32_t rounds_per_submit = 16;   // rounds recorded into one submit
  uint64_t max_buffer_bytes = 128ull << 20;  // maxStorageBufferRange (lavapipe: 128 MiB)
  // POMEGRANATE_VIS: 0 off, 1 tint by rasterizer (= texture processor), 2 by fragment
  // processor (fragment_processor.comp). Not the app's image: for pictures only.
  uint32_t visualisation = 0;
  // POMEGRANATE_PROFILE=kernels: timestamps between the kernels (FragmentRunStats::kernel_ns).
  bool time_kernels = false;
};

// The app's translated fragment shader, created by the caller.
struct TextureShader {
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;  // app set layouts + fragment_layer_set_layout() at layer_set
  uint32_t layer_set = 0;
  shader::FragmentOutputLayout output;  // TranslationResult::fragment_layout
  // Binds the app's descriptor sets and push constants at the COMPUTE bind point before
  // every shader dispatch (recorded once per round, after the pipeline is bound and before
  // the machine binds its own set at layer_set with `layout`, so use `layout` or a layout
  // compatible with it for sets below layer_set); may be empty.
  std::function<void(VkCommandBuffer)> bind_app_resources;
};

// A byte range of image_buffer().
struct ImageSpan {
  VkDeviceSize offset = 0, size = 0;
};

// Per pipeline, from the kernels' cursors after a run.
struct UnitStats {
  uint32_t primitives = 0, raster_quads = 0, raster_fragments = 0, raster_forwarded = 0, raster_stalls = 0;
  uint32_t batches = 0, shaded_quads = 0, shaded_fragments = 0;  // gathered and shaded
  uint32_t routed_quads = 0, routed_fragments = 0, killed_quads = 0, texture_broadcasts = 0, texture_stalls = 0;
  uint32_t merged_quads = 0, merged_fragments = 0, passed_fragments = 0;
  uint32_t next_r = 0, barriers = 0, states = 0, fragment_stalls = 0;
  uint32_t texel_requests = 0;  // texel-block requests to this pipeline's texture memory
};

// How full one network's rings got in a run: the high-water marks the producers keep
// (records/ring_layout.h), over all (source, destination) rings.
struct RingFill {
  uint32_t rings = 0, capacity = 0;  // per ring, entries
  uint32_t high_water = 0;           // the fullest ring
  double mean_high_water = 0;        // the rings' marks on average
};

// The machine's kernels, in the order a round runs them (FragmentRunStats::kernel_ns).
enum Kernel : uint32_t {
  kKernelRasterizer,  // with the texture gather (rasterizer.comp, texture_gather.glsl)
  kKernelShader,      // the app's translated fragment shader, which sends the shaded quads
  kKernelFragmentProcessor,
  kKernelCount
};
const char* kernel_name(uint32_t kernel);  // "rasterizer", "shader", ...

struct FragmentRunStats {
  uint32_t rounds = 0, submits = 0;
  // Device wall time per Kernel (lavapipe's queue thread, timestamps between dispatches),
  // and the host's wall time in the run's submits (recording, submit, wait).
  std::vector<uint64_t> kernel_ns;
  uint64_t submit_ns = 0;
  RingFill primitive_rings, texture_rings, fragment_rings;  // geometry->raster, raster->texture, texture->fragment
  PassWork pass;  // what the streams held (packets, NextR, barriers, state copies)
  std::vector<UnitStats> units;
};

// The set layout of the fragment wrapper's own set (params, quads, primitives, output;
// COMPUTE), as every machine's fragment_layer_set_layout() is defined: pipelines made with
// it can bind any machine's set (identically defined set layouts are compatible).
VkResult create_fragment_layer_set_layout(const gpu::DeviceContext& ctx, VkDescriptorSetLayout* out);

class FragmentMachine {
 public:
  FragmentMachine() = default;
  ~FragmentMachine() { destroy(); }
  FragmentMachine(const FragmentMachine&) = delete;
  FragmentMachine& operator=(const FragmentMachine&) = delete;

  // Fails with VK_ERROR_INITIALIZATION_FAILED (and a log line) for a bad configuration,
  // VK_ERROR_OUT_OF_DEVICE_MEMORY for buffers beyond max_buffer_bytes, or the failing
  // call's result. destroy() releases whatever was made.
  VkResult create(const gpu::DeviceContext& ctx, const FragmentMachineConfig& config);
  void destroy();
  const FragmentMachineConfig& config() const { return config_; }

  // Replaces the framebuffer's attachments (the memory's contents are then undefined until
  // the next load). VK_ERROR_FORMAT_NOT_SUPPORTED (and a log line) for formats or counts
  // the machine does not support, VK_ERROR_OUT_OF_DEVICE_MEMORY beyond max_buffer_bytes.
  VkResult set_framebuffer(const FramebufferFormats& formats);
  const FramebufferLayout& framebuffer() const { return layout_; }

  VkBuffer image_buffer() const { return images_.buffer; }
  uint8_t* image_data() const { return static_cast<uint8_t*>(images_.mapped); }
  ImageSpan color_image(uint32_t attachment) const;  // size 0 past the last attachment
  ImageSpan depth_image() const;                     // size 0 without a depth aspect
  ImageSpan stencil_image() const;                   // size 0 without a stencil aspect
  // Colour attachment 0's and the depth's regions as words (4-byte formats).
  uint32_t* color_words() const { return reinterpret_cast<uint32_t*>(image_data() + color_image(0).offset); }
  uint32_t* depth_words() const { return reinterpret_cast<uint32_t*>(image_data() + depth_image().offset); }

  // display.comp: image regions -> fragment memory (load) and back (store). Each records
  // a barrier before (host, transfer and compute writes -> its reads) and after (its
  // writes -> compute, transfer and host access).
  // `fill_regions` bit i: region i (colour attachments, then depth, then stencil, as
  // mirrored) holds one texel at its start, which the load puts into every pixel (an image
  // the driver cleared whole); the others hold the whole image. `moved_regions` bit i:
  // region i is loaded / stored at all (the others' memory or image is left as it is: an
  // aspect the pass neither reads nor keeps, a DONT_CARE store).
  // Each region is one dispatch of a pipeline specialized for its path, made on first use
  // (the Vulkan error of making it is returned).
  VkResult record_load(VkCommandBuffer cmd, uint32_t fill_regions = 0, uint32_t moved_regions = ~0u);
  VkResult record_store(VkCommandBuffer cmd, uint32_t moved_regions = ~0u);

  // The fragment wrapper's own set (params, quads, primitives, output; COMPUTE stage).
  VkDescriptorSetLayout fragment_layer_set_layout() const { return layer_set_layout_; }

  // VK_ERROR_UNKNOWN for bad input, an unsupported shader output or state (a colour
  // location the framebuffer's format cannot take, dual-source blending), no progress, damaged
  // canaries or protocol errors (each with a log line); VK_ERROR_OUT_OF_DEVICE_MEMORY for
  // shader buffers beyond max_buffer_bytes; otherwise the failing Vulkan call's result.
  // `stats` may be null.
  VkResult run(const distribution::Distributor& work, const TextureShader& shader, const FragmentState& state,
               FragmentRunStats* stats) {
    return run(work, shader, std::vector<FragmentState>{state}, stats);
  }
  // A run of several states (1..records::kFsMaxRunStates, of this framebuffer): state 0
  // is in force from the start, and a state command records::kStateFragmentState with
  // payload {s} in the streams (Distributor::broadcast_state) puts state s in force for the
  // quads after it.
  VkResult run(const distribution::Distributor& work, const TextureShader& shader,
               const std::vector<FragmentState>& states, FragmentRunStats* stats);

  // One line per damaged ring (canaries, fixed fields); empty when all are intact.
  std::vector<std::string> check_rings() const;

 private:
  // One image region: where it is, how display.comp moves it.
  struct ImageRegion {
    uint32_t word_offset = 0, bytes_per_pixel = 0, component = 0, value_mask = 0;
    VkDeviceSize bytes = 0;
  };
  VkResult create_buffers();
  // Wrapper slots: the batches of a round take theirs one after another, an even number
  // each (texture_gather), so n batches need n * B rounded up to even.
  uint64_t shader_slots() const { return uint64_t(config_.pipelines) * ((config_.batch_quads + 1u) & ~1u); }
  void bind_kernels();
  VkResult create_kernels();
  VkResult ensure_primitive_table(uint32_t primitive_words);
  VkResult select_fragment_pipeline(const FragmentSpecialization& spec);
  void destroy_fragment_pipelines();
  void bind_layer_set();
  void reset_pass(uint32_t first_rasterizer);
  void record_round(VkCommandBuffer cmd, const TextureShader& shader) const;
  // Float bits of 1 / n rounded to nearest, for the kernels' divisions by n
  // (records/small_division.h).
  uint32_t units_reciprocal_bits() const;
  void reset_schedule();
  VkResult record_display(VkCommandBuffer cmd, uint32_t load, uint32_t moved_regions, uint32_t fill_regions);
  // display.comp specialized for a load or a store, 1/2/4-word texels (0: smaller) and a fill.
  VkResult display_pipeline(uint32_t load, uint32_t texel_words, uint32_t fill, VkPipeline* out);
  bool push_streams(const distribution::Distributor& work, const PassWork& pass, std::vector<size_t>* next,
                    uint64_t* pushed) const;
  bool drained() const;
  std::vector<uint32_t> progress_signature(uint64_t pushed) const;
  std::string protocol_errors() const;
  void collect_stats(FragmentRunStats* stats) const;

  const gpu::DeviceContext* ctx_ = nullptr;
  FragmentMachineConfig config_;
  rings::RingNetwork prim_net_, raster_net_, frag_net_;

  gpu::HostBuffer prim_rings_, raster_rings_, frag_rings_;
  gpu::HostBuffer raster_cursors_, texture_cursors_, fragment_cursors_;
  gpu::HostBuffer batches_, wrapper_params_, wrapper_quads_, dispatch_;
  gpu::HostBuffer schedule_;  // records/schedule_records.h
  gpu::HostBuffer fragment_sources_;     // records/fragment_records.h kFragmentSourceWords per (f, r)
  gpu::HostBuffer wrapper_primitives_;  // the primitive table, sized per run
  gpu::HostBuffer memory_, images_, state_;
  gpu::HostBuffer display_regions_;  // display.comp's region table (records/fragment_records.h)
  FramebufferLayout layout_;
  std::vector<ImageRegion> regions_;  // colour attachments, then depth, then stencil
  int32_t depth_region_ = -1, stencil_region_ = -1;

  gpu::StorageKernel raster_, fragment_, display_;  // raster_ gathers too
  static constexpr uint32_t kRasterPushWords = 11, kFragmentPushWords = 6;
  // fragment_processor.comp per state structure (fragment_ holds only its layout and set).
  std::map<FragmentSpecialization, VkPipeline> fragment_pipelines_;
  std::map<uint32_t, VkPipeline> display_pipelines_;  // display_pipeline's key: load | words << 1 | fill << 4
  VkPipeline fragment_pipeline_ = VK_NULL_HANDLE;  // this run's
  VkDescriptorSetLayout layer_set_layout_ = VK_NULL_HANDLE;
  VkDescriptorPool layer_pool_ = VK_NULL_HANDLE;
  VkDescriptorSet layer_set_ = VK_NULL_HANDLE;
  gpu::CommandRunner runner_;
  mutable gpu::KernelTimer timer_;  // marked while rounds are recorded

  // Per run: push constants of the kernels whose values depend on the pass or shader.
  uint32_t packet_count_ = 0;
  uint32_t state_count_ = 1;
};

}  // namespace pom::machine
