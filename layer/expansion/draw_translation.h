// A planned draw's Vulkan state in the machine's terms: the geometry stage's rasterization
// state, the fragment processors' state, the vertex-shading request, and the draw calls a
// planned draw stands for (itself, a multi-draw's entries, or an indirect buffer's records).
// Shared by the serial draw loop and the per-context one (render_pass_executor.cpp).
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "expansion/pomegranate_device.h"
#include "expansion/render_pass_plan.h"
#include "expansion/vertex_shading.h"
#include "geometry/geometry_types.h"

namespace pom::expansion {

geometry::Topology topology_of(VkPrimitiveTopology t);
geometry::IndexType index_type_of(VkIndexType type);
geometry::RasterState raster_state_of(const RenderPassPlan& plan, const PlannedDraw& draw,
                                      const TranslatedPipeline& translated);
machine::FragmentState fragment_state_of(const RenderPassPlan& plan, const PlannedDraw& draw);
machine::FramebufferFormats framebuffer_formats_of(const RenderPassPlan& plan);
AppResources app_resources_of(const PlannedDraw& draw);
VertexDraw vertex_draw_of(const PlannedDraw& draw, const DrawParameters& params, const AppResources& app);

// The draw calls of one planned draw: itself, the entries of a multi-draw, or the records
// of its indirect buffer as they are now (after every earlier command of the submission
// has executed), as many as its count buffer then says (at most maxDrawCount).
VkResult resolve_draw_calls(PomegranateDevice& pd, const DrawParameters& params, std::vector<DrawParameters>* out);

}  // namespace pom::expansion
