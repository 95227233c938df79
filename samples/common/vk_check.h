// Error handling for the samples: every VkResult goes through SAMPLE_CHECK_VK, which turns
// anything but VK_SUCCESS into a SampleError naming the call, the result and the source
// line. main() catches it, prints it and exits with status 1.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace pom::samples {

struct SampleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" and friends; the number for results it does not know.
const char* vk_result_name(VkResult result);

[[noreturn]] void throw_vk_failure(const char* call, VkResult result, const char* file, int line);
[[noreturn]] void throw_sample_failure(const std::string& message, const char* file, int line);

}  // namespace pom::samples

#define SAMPLE_CHECK_VK(call)                                                            \
  do {                                                                                   \
    const VkResult sample_result_ = (call);                                              \
    if (sample_result_ != VK_SUCCESS)                                                    \
      ::pom::samples::throw_vk_failure(#call, sample_result_, __FILE__, __LINE__);       \
  } while (0)

#define SAMPLE_CHECK(condition, message)                                                 \
  do {                                                                                   \
    if (!(condition)) ::pom::samples::throw_sample_failure((message), __FILE__, __LINE__); \
  } while (0)
