// GpuContext implementation: instance/device creation on lavapipe, the validation message
// counter, and ordered teardown of everything the harness helpers created.
#include "gpu_context.h"

#include "check.h"

#include <cstdlib>
#include <cstring>
#include <iterator>
#include <string>
#include <sstream>

namespace pom::harness {

namespace {

// Debugging aid: makes the "layer" run of a scene native too, to tell scene bugs (native vs
// native must always match) from layer bugs.
bool second_run_forced_native() {
  const char* value = std::getenv("POM_HARNESS_SECOND_RUN_NATIVE");
  return value != nullptr && value[0] != '\0' && std::strcmp(value, "0") != 0;
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  POM_CHECK_VK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  POM_CHECK_VK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
  for (const VkExtensionProperties& extension : extensions)
    if (std::strcmp(extension.extensionName, name) == 0) return true;
  return false;
}

}  // namespace

std::string ContextOptions::describe() const {
  std::string text = through_layer ? "layer" : "native";
  if (validation) text += "+validation";
  return text;
}

std::string ValidationLog::joined() const {
  std::string text;
  for (const std::string& message : messages) text += message + "\n";
  return text;
}

GpuContext::GpuContext(const ContextOptions& options) : options_(options) {
  try {
    create_instance();
    pick_physical_device();
    create_device();
  } catch (...) {
    teardown();
    throw;
  }
}

GpuContext::~GpuContext() { teardown(); }

void GpuContext::create_instance() {
  std::vector<const char*> layers;
  if (options_.through_layer && !second_run_forced_native()) layers.push_back(kPomegranateLayerName);
  // Listed after ours, so the loader puts validation between our layer and the driver: it
  // then checks what the layer sends down, not only what the scene sends.
  if (options_.validation) layers.push_back(kValidationLayerName);

  std::vector<const char*> extensions;
  if (options_.validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "pom_scene_tests";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &GpuContext::debug_callback;
  messenger_info.pUserData = this;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  // Chained so that messages from vkCreateInstance / vkDestroyInstance are counted too.
  info.pNext = options_.validation ? &messenger_info : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
  if (result == VK_ERROR_LAYER_NOT_PRESENT)
    throw_harness_failure("vkCreateInstance(" + options_.describe() +
                              ") returned VK_ERROR_LAYER_NOT_PRESENT: is VK_ADD_LAYER_PATH set to the "
                              "build's icd_json directory and the layer built?",
                          __FILE__, __LINE__);
  POM_CHECK_VK(result);

  if (options_.validation) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    POM_CHECK(create_messenger != nullptr, "VK_EXT_debug_utils is enabled but has no entry point");
    POM_CHECK_VK(create_messenger(instance_, &messenger_info, nullptr, &messenger_));
  }
}

void GpuContext::pick_physical_device() {
  uint32_t count = 0;
  POM_CHECK_VK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  POM_CHECK_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(candidate, &props);
    if (std::strstr(props.deviceName, "llvmpipe") != nullptr) {
      physical_device_ = candidate;
      properties_ = props;
      break;
    }
  }
  POM_CHECK(physical_device_ != VK_NULL_HANDLE,
            "no lavapipe (llvmpipe) device found; is VK_DRIVER_FILES set to the lavapipe ICD?");
  POM_CHECK(properties_.apiVersion >= VK_API_VERSION_1_3, "lavapipe must report Vulkan 1.3");
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, families.data());
  bool found = false;
  for (uint32_t i = 0; i < family_count && !found; ++i) {
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      queue_family_ = i;
      found = true;
    }
  }
  POM_CHECK(found, "lavapipe has no graphics queue family");
}

void GpuContext::create_device() {
  const char* required_extensions[] = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME,
                                       VK_EXT_VERTEX_INPUT_DYNAMIC_STATE_EXTENSION_NAME, VK_EXT_MULTI_DRAW_EXTENSION_NAME};
  for (const char* extension : required_extensions)
    POM_CHECK(has_device_extension(physical_device_, extension), std::string(extension) + " is not offered by the device");

  // Enable only what is supported (validation rejects anything else), and require the
  // Vulkan 1.3 features the scenes use.
  VkPhysicalDeviceMultiDrawFeaturesEXT supported_multi_draw{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTI_DRAW_FEATURES_EXT};
  VkPhysicalDeviceVertexInputDynamicStateFeaturesEXT supported_vertex_input{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VERTEX_INPUT_DYNAMIC_STATE_FEATURES_EXT};
  supported_vertex_input.pNext = &supported_multi_draw;
  VkPhysicalDeviceVulkan11Features supported11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  supported11.pNext = &supported_vertex_input;
  VkPhysicalDeviceVulkan12Features supported12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  supported12.pNext = &supported11;
  VkPhysicalDeviceVulkan13Features supported13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  supported13.pNext = &supported12;
  VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  supported.pNext = &supported13;
  vkGetPhysicalDeviceFeatures2(physical_device_, &supported);
  POM_CHECK(supported13.dynamicRendering && supported13.synchronization2,
            "dynamicRendering and synchronization2 are required");
  POM_CHECK(supported_vertex_input.vertexInputDynamicState && supported_multi_draw.multiDraw &&
                supported12.drawIndirectCount && supported11.shaderDrawParameters,
            "vertexInputDynamicState, multiDraw, drawIndirectCount and shaderDrawParameters are required");

  VkPhysicalDeviceMultiDrawFeaturesEXT enabled_multi_draw{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTI_DRAW_FEATURES_EXT};
  enabled_multi_draw.multiDraw = VK_TRUE;
  VkPhysicalDeviceVertexInputDynamicStateFeaturesEXT enabled_vertex_input{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VERTEX_INPUT_DYNAMIC_STATE_FEATURES_EXT};
  enabled_vertex_input.vertexInputDynamicState = VK_TRUE;
  enabled_vertex_input.pNext = &enabled_multi_draw;
  VkPhysicalDeviceVulkan11Features enabled11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  enabled11.shaderDrawParameters = VK_TRUE;  // gl_DrawID
  enabled11.pNext = &enabled_vertex_input;
  VkPhysicalDeviceVulkan12Features enabled12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  enabled12.drawIndirectCount = VK_TRUE;
  // The viewport-index scenes (gl_ViewportIndex in the vertex shader).
  enabled12.shaderOutputViewportIndex = supported12.shaderOutputViewportIndex;
  enabled12.shaderOutputLayer = supported12.shaderOutputLayer;
  enabled12.pNext = &enabled11;
  VkPhysicalDeviceVulkan13Features enabled13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  enabled13.dynamicRendering = VK_TRUE;
  enabled13.synchronization2 = VK_TRUE;
  enabled13.pNext = &enabled12;
  // The fixed-function extensions OpenGL on Vulkan (zink) uses, each with every feature it
  // offers, when the device has them (the extended-dynamic-state-3 and line scenes).
  VkPhysicalDeviceExtendedDynamicState2FeaturesEXT dynamic2{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTENDED_DYNAMIC_STATE_2_FEATURES_EXT};  // its logic op
  VkPhysicalDeviceExtendedDynamicState3FeaturesEXT dynamic3{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTENDED_DYNAMIC_STATE_3_FEATURES_EXT};
  VkPhysicalDeviceLineRasterizationFeaturesEXT lines{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT};
  VkPhysicalDeviceProvokingVertexFeaturesEXT provoking{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROVOKING_VERTEX_FEATURES_EXT};
  VkPhysicalDeviceDepthClipControlFeaturesEXT clip_control{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
  VkPhysicalDeviceDepthClipEnableFeaturesEXT clip_enable{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_ENABLE_FEATURES_EXT};
  VkPhysicalDeviceColorWriteEnableFeaturesEXT write_enable{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_COLOR_WRITE_ENABLE_FEATURES_EXT};
  struct OptionalExtension {
    const char* name;
    VkBaseOutStructure* features;
  };
  const OptionalExtension optional_extensions[] = {
      {VK_EXT_EXTENDED_DYNAMIC_STATE_2_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&dynamic2)},
      {VK_EXT_EXTENDED_DYNAMIC_STATE_3_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&dynamic3)},
      {VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&lines)},
      {VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&provoking)},
      {VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&clip_control)},
      {VK_EXT_DEPTH_CLIP_ENABLE_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&clip_enable)},
      {VK_EXT_COLOR_WRITE_ENABLE_EXTENSION_NAME, reinterpret_cast<VkBaseOutStructure*>(&write_enable)},
  };
  std::vector<const char*> offered_optional;
  VkBaseOutStructure* optional_chain = reinterpret_cast<VkBaseOutStructure*>(&enabled13);
  for (const OptionalExtension& e : optional_extensions) {
    if (!has_device_extension(physical_device_, e.name)) continue;
    VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    query.pNext = e.features;
    vkGetPhysicalDeviceFeatures2(physical_device_, &query);  // enabled as offered
    e.features->pNext = optional_chain;
    optional_chain = e.features;
    offered_optional.push_back(e.name);
  }
  VkPhysicalDeviceFeatures2 enabled{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  enabled.pNext = optional_chain;
  enabled.features.independentBlend = supported.features.independentBlend;
  enabled.features.multiDrawIndirect = supported.features.multiDrawIndirect;
  enabled.features.drawIndirectFirstInstance = supported.features.drawIndirectFirstInstance;
  enabled.features.fillModeNonSolid = supported.features.fillModeNonSolid;
  enabled.features.wideLines = supported.features.wideLines;  // the line-stipple scene's wide strip
  enabled.features.depthClamp = supported.features.depthClamp;
  enabled.features.depthBiasClamp = supported.features.depthBiasClamp;  // the polygon-mode bias scenes
  enabled.features.occlusionQueryPrecise = supported.features.occlusionQueryPrecise;
  enabled.features.multiViewport = supported.features.multiViewport;
  // The logic-op and dual-source blending scenes.
  enabled.features.logicOp = supported.features.logicOp;
  enabled.features.dualSrcBlend = supported.features.dualSrcBlend;
  // The stage kernels emulate llvmpipe's fused multiply-adds exactly in double precision.
  enabled.features.shaderFloat64 = supported.features.shaderFloat64;
  enabled.features.shaderInt64 = supported.features.shaderInt64;
  // The anisotropic-filtering scene.
  enabled.features.samplerAnisotropy = supported.features.samplerAnisotropy;
  // interpolateAtCentroid (SPIR-V InterpolationFunction needs it).
  enabled.features.sampleRateShading = supported.features.sampleRateShading;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  std::vector<const char*> extensions(std::begin(required_extensions), std::end(required_extensions));
  for (const std::string& name : options_.device_extensions) extensions.push_back(name.c_str());
  extensions.insert(extensions.end(), offered_optional.begin(), offered_optional.end());
  // gl_ViewportIndex in a vertex shader compiled for Vulkan 1.1 SPIR-V declares
  // ShaderViewportIndexLayerEXT, which needs this extension (the viewport-index scenes).
  if (has_device_extension(physical_device_, VK_EXT_SHADER_VIEWPORT_INDEX_LAYER_EXTENSION_NAME))
    extensions.push_back(VK_EXT_SHADER_VIEWPORT_INDEX_LAYER_EXTENSION_NAME);
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &enabled;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  POM_CHECK_VK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  cmd_push_descriptor_set = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
  POM_CHECK(cmd_push_descriptor_set != nullptr, "vkCmdPushDescriptorSetKHR not found");
  cmd_set_vertex_input =
      reinterpret_cast<PFN_vkCmdSetVertexInputEXT>(vkGetDeviceProcAddr(device_, "vkCmdSetVertexInputEXT"));
  cmd_draw_multi = reinterpret_cast<PFN_vkCmdDrawMultiEXT>(vkGetDeviceProcAddr(device_, "vkCmdDrawMultiEXT"));
  cmd_draw_multi_indexed =
      reinterpret_cast<PFN_vkCmdDrawMultiIndexedEXT>(vkGetDeviceProcAddr(device_, "vkCmdDrawMultiIndexedEXT"));
  POM_CHECK(cmd_set_vertex_input && cmd_draw_multi && cmd_draw_multi_indexed,
            "vkCmdSetVertexInputEXT or vkCmdDrawMulti(Indexed)EXT not found");

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  POM_CHECK_VK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));
}

uint32_t GpuContext::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) &&
        (memory_properties_.memoryTypes[i].propertyFlags & required) == required)
      return i;
  }
  throw_harness_failure("no memory type with property flags " + std::to_string(required), __FILE__,
                        __LINE__);
}

ValidationLog GpuContext::validation_log() const {
  std::lock_guard<std::mutex> lock(log_mutex_);
  return log_;
}

VKAPI_ATTR VkBool32 VKAPI_CALL GpuContext::debug_callback(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data) {
  static_cast<GpuContext*>(user_data)->record_message(severity, data->pMessage);
  return VK_FALSE;  // never abort the call: the test wants to see every message
}

void GpuContext::record_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* text) {
  // Only errors fail a test; warnings are ignored (they include best-practice noise).
  if (!(severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) return;
  std::lock_guard<std::mutex> lock(log_mutex_);
  ++log_.error_count;
  log_.messages.emplace_back(text != nullptr ? text : "(no message text)");
}

void GpuContext::shutdown() {
  if (device_ != VK_NULL_HANDLE) POM_CHECK_VK(vkDeviceWaitIdle(device_));
  teardown();
}

void GpuContext::teardown() noexcept {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);  // best effort here: shutdown() is the checked path
    for (auto it = pending_destroys_.rbegin(); it != pending_destroys_.rend(); ++it) (*it)();
    pending_destroys_.clear();
    if (command_pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, command_pool_, nullptr);
    command_pool_ = VK_NULL_HANDLE;
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy_messenger != nullptr) destroy_messenger(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_ != VK_NULL_HANDLE) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

std::string vk_result_name(VkResult result) {
  switch (result) {
#define POM_RESULT_CASE(name) \
  case name:                  \
    return #name;
    POM_RESULT_CASE(VK_SUCCESS)
    POM_RESULT_CASE(VK_NOT_READY)
    POM_RESULT_CASE(VK_TIMEOUT)
    POM_RESULT_CASE(VK_INCOMPLETE)
    POM_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    POM_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    POM_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    POM_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    POM_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    POM_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    POM_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    POM_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    POM_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    POM_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    POM_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    POM_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    POM_RESULT_CASE(VK_ERROR_UNKNOWN)
    POM_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef POM_RESULT_CASE
    default:
      return "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
  }
}

void throw_vk_failure(VkResult result, const char* call, const char* file, int line) {
  std::ostringstream text;
  text << file << ":" << line << ": " << call << " returned " << vk_result_name(result);
  throw HarnessError(text.str());
}

void throw_harness_failure(const std::string& message, const char* file, int line) {
  std::ostringstream text;
  text << file << ":" << line << ": " << message;
  throw HarnessError(text.str());
}

}  // namespace pom::harness
