// Error checking for the image-test harness: every Vulkan call a scene or the harness makes
// goes through POM_CHECK_VK, so a failure names the call, its VkResult and file:line instead
// of producing a confusing image difference later. Failures throw HarnessError (a
// std::runtime_error), which GoogleTest reports as a test failure with the message.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace pom::harness {

class HarnessError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Readable name of a VkResult ("VK_ERROR_LAYER_NOT_PRESENT"), or its number when unknown.
std::string vk_result_name(VkResult result);

[[noreturn]] void throw_vk_failure(VkResult result, const char* call, const char* file, int line);
[[noreturn]] void throw_harness_failure(const std::string& message, const char* file, int line);

}  // namespace pom::harness

// Checks a VkResult-returning call; anything but VK_SUCCESS throws with the call's text.
#define POM_CHECK_VK(call)                                                          \
  do {                                                                              \
    const VkResult pom_check_result_ = (call);                                      \
    if (pom_check_result_ != VK_SUCCESS)                                            \
      ::pom::harness::throw_vk_failure(pom_check_result_, #call, __FILE__, __LINE__); \
  } while (0)

// Checks a harness-level condition (a missing memory type, an unsupported format, ...).
#define POM_CHECK(condition, message)                                          \
  do {                                                                         \
    if (!(condition))                                                          \
      ::pom::harness::throw_harness_failure(std::string(#condition ": ") + (message), \
                                            __FILE__, __LINE__);               \
  } while (0)
