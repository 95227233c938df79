// Declarations of the layer's implementations of the entry points listed in
// dispatch/entry_points.h (layer_<Name>), defined across the layer's .cpp files.
#pragma once

#include <vulkan/vulkan.h>
#include <vulkan/vk_pomegranate_parallel_api.h>

#include "dispatch/entry_points.h"

namespace pom {

#define POM_DECLARE(name, ...) extern PFN_vk##name const layer_##name;
POM_INSTANCE_ENTRY_POINTS(POM_DECLARE)
POM_DEVICE_ENTRY_POINTS(POM_DECLARE)
POM_DEVICE_LAYER_ENTRY_POINTS(POM_DECLARE)
#undef POM_DECLARE

// True when the layer captures command buffers (capture or pomegranate mode).
bool capturing();
// True when render passes go through the Pomegranate pipeline (POMEGRANATE_MODE=pomegranate).
bool pomegranate_mode();

}  // namespace pom
