// SampleError construction for SAMPLE_CHECK_VK / SAMPLE_CHECK (vk_check.h).
#include "vk_check.h"

#include <cstring>

namespace pom::samples {

const char* vk_result_name(VkResult result) {
  switch (result) {
#define POM_SAMPLE_RESULT(name) \
  case name:                    \
    return #name;
    POM_SAMPLE_RESULT(VK_SUCCESS)
    POM_SAMPLE_RESULT(VK_NOT_READY)
    POM_SAMPLE_RESULT(VK_TIMEOUT)
    POM_SAMPLE_RESULT(VK_EVENT_SET)
    POM_SAMPLE_RESULT(VK_EVENT_RESET)
    POM_SAMPLE_RESULT(VK_INCOMPLETE)
    POM_SAMPLE_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    POM_SAMPLE_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    POM_SAMPLE_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    POM_SAMPLE_RESULT(VK_ERROR_DEVICE_LOST)
    POM_SAMPLE_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    POM_SAMPLE_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    POM_SAMPLE_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    POM_SAMPLE_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    POM_SAMPLE_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    POM_SAMPLE_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    POM_SAMPLE_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    POM_SAMPLE_RESULT(VK_ERROR_FRAGMENTED_POOL)
    POM_SAMPLE_RESULT(VK_ERROR_UNKNOWN)
    POM_SAMPLE_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    POM_SAMPLE_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    POM_SAMPLE_RESULT(VK_ERROR_FRAGMENTATION)
    POM_SAMPLE_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
#undef POM_SAMPLE_RESULT
    default:
      return "VkResult (unnamed)";
  }
}

void throw_vk_failure(const char* call, VkResult result, const char* file, int line) {
  const char* base = std::strrchr(file, '/');
  throw SampleError(std::string(call) + " failed with " + vk_result_name(result) + " (" +
                    std::to_string(static_cast<int>(result)) + ") at " + (base ? base + 1 : file) + ":" +
                    std::to_string(line));
}

void throw_sample_failure(const std::string& message, const char* file, int line) {
  const char* base = std::strrchr(file, '/');
  throw SampleError(message + " (" + (base ? base + 1 : file) + ":" + std::to_string(line) + ")");
}

}  // namespace pom::samples
