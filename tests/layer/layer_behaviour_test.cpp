// Behaviour of the layer through the real Vulkan loader: it loads, chains instances and
// devices (several of each, destroyed in any order), exposes the same extensions and
// entry points as the driver, and its capture-and-replay reproduces exactly what the
// driver does natively for secondaries, re-recording, simultaneous use, pool resets,
// multi-threaded recording and vkQueueSubmit2. Every program runs natively and through
// the layer in the same process, and the read-back results must be identical.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "vulkan_fixture.h"

namespace {

using pomtest::Device;
using pomtest::HostBuffer;

constexpr VkDeviceSize kBufferBytes = 4096 + 52;  // not a multiple of any block size

bool passthrough_mode() {
  const char* mode = std::getenv("POMEGRANATE_MODE");
  return mode && std::string(mode) == "passthrough";
}

// Runs `program` on a fresh device of a fresh instance and returns the buffer it filled.
using Program = std::function<void(const Device&, const HostBuffer&)>;

std::vector<uint32_t> run(bool with_layer, const Program& program, const std::vector<const char*>& device_extensions = {},
                          const void* features = nullptr) {
  VkInstance instance = pomtest::create_instance(with_layer);
  Device d = pomtest::create_device(instance, device_extensions, features);
  HostBuffer buffer = pomtest::create_host_buffer(d, kBufferBytes);
  program(d, buffer);
  POMTEST_CHECK(vkDeviceWaitIdle(d.device));
  std::vector<uint32_t> words = pomtest::read_words(buffer);
  pomtest::destroy_host_buffer(d, buffer);
  pomtest::destroy_device(d);
  vkDestroyInstance(instance, nullptr);
  return words;
}

void expect_same_natively_and_through_layer(const Program& program, const std::vector<const char*>& extensions = {},
                                            const void* features = nullptr) {
  std::vector<uint32_t> native = run(false, program, extensions, features);
  std::vector<uint32_t> layer = run(true, program, extensions, features);
  ASSERT_EQ(native.size(), layer.size());
  size_t differing = 0;
  for (size_t i = 0; i < native.size(); ++i) differing += native[i] != layer[i];
  EXPECT_EQ(differing, 0u) << "words differing between native and layer replay";
  // A program that leaves the buffer untouched would compare equal trivially.
  size_t written = 0;
  for (uint32_t w : native) written += w != 0;
  EXPECT_GT(written, 0u) << "the program wrote nothing";
}

void transfer_barrier(VkCommandBuffer cb) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier, 0, nullptr,
                       0, nullptr);
}

// Writes a recognisable pattern: fill, update from a temporary (freed before submit, so
// the layer must have copied it), barrier, copy within the buffer.
void record_pattern(VkCommandBuffer cb, const HostBuffer& b, uint32_t seed) {
  vkCmdFillBuffer(cb, b.buffer, 0, VK_WHOLE_SIZE, 0x01010101u * (seed + 1));
  {
    std::vector<uint32_t> data(37);
    for (size_t i = 0; i < data.size(); ++i) data[i] = seed * 1000 + static_cast<uint32_t>(i);
    vkCmdUpdateBuffer(cb, b.buffer, 64, data.size() * 4, data.data());
    std::fill(data.begin(), data.end(), 0xdeadbeefu);  // overwritten after recording
  }
  transfer_barrier(cb);
  VkBufferCopy region{64, 2048, 37 * 4};
  vkCmdCopyBuffer(cb, b.buffer, b.buffer, 1, &region);
}

TEST(LayerLoader, LayerIsListedAndInstancesChain) {
  uint32_t count = 0;
  ASSERT_EQ(vkEnumerateInstanceLayerProperties(&count, nullptr), VK_SUCCESS);
  std::vector<VkLayerProperties> layers(count);
  ASSERT_EQ(vkEnumerateInstanceLayerProperties(&count, layers.data()), VK_SUCCESS);
  bool found = false;
  for (const auto& l : layers) found |= std::strcmp(l.layerName, pomtest::kLayerName) == 0;
  EXPECT_TRUE(found) << "VK_ADD_LAYER_PATH must point at build/icd_json";
  VkInstance instance = pomtest::create_instance(true);
  vkDestroyInstance(instance, nullptr);
}

TEST(LayerLoader, SeveralInstancesAndDevicesCreatedAndDestroyedInAnyOrder) {
  for (int order = 0; order < 2; ++order) {
    VkInstance a = pomtest::create_instance(true);
    VkInstance b = pomtest::create_instance(true);
    Device a1 = pomtest::create_device(a);
    Device b1 = pomtest::create_device(b);
    Device a2 = pomtest::create_device(a);
    for (Device* d : {&a1, &b1, &a2}) {
      HostBuffer buf = pomtest::create_host_buffer(*d, kBufferBytes);
      VkCommandPool pool = pomtest::create_pool(*d);
      VkCommandBuffer cb = pomtest::allocate(*d, pool);
      pomtest::begin(cb);
      record_pattern(cb, buf, 3);
      POMTEST_CHECK(vkEndCommandBuffer(cb));
      pomtest::submit_and_wait(*d, {cb});
      EXPECT_EQ(pomtest::read_words(buf)[16], 3000u);
      vkDestroyCommandPool(d->device, pool, nullptr);
      pomtest::destroy_host_buffer(*d, buf);
    }
    pomtest::destroy_device(b1);
    if (order == 0) {
      pomtest::destroy_device(a1);
      vkDestroyInstance(b, nullptr);
      pomtest::destroy_device(a2);
      vkDestroyInstance(a, nullptr);
    } else {
      pomtest::destroy_device(a2);
      pomtest::destroy_device(a1);
      vkDestroyInstance(a, nullptr);
      vkDestroyInstance(b, nullptr);
    }
  }
}

std::vector<std::string> device_extensions(bool with_layer, const char* layer_name) {
  VkInstance instance = pomtest::create_instance(with_layer);
  uint32_t n = 0;
  POMTEST_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
  std::vector<VkPhysicalDevice> pds(n);
  POMTEST_CHECK(vkEnumeratePhysicalDevices(instance, &n, pds.data()));
  uint32_t count = 0;
  POMTEST_CHECK(vkEnumerateDeviceExtensionProperties(pds[0], layer_name, &count, nullptr));
  std::vector<VkExtensionProperties> props(count);
  POMTEST_CHECK(vkEnumerateDeviceExtensionProperties(pds[0], layer_name, &count, props.data()));
  // The two-call idiom with a short array must report VK_INCOMPLETE.
  if (count > 1) {
    uint32_t short_count = count - 1;
    EXPECT_EQ(vkEnumerateDeviceExtensionProperties(pds[0], layer_name, &short_count, props.data()), VK_INCOMPLETE);
  }
  vkDestroyInstance(instance, nullptr);
  std::vector<std::string> names;
  for (const auto& p : props) names.push_back(p.extensionName);
  return names;
}

TEST(LayerExtensions, DeviceExtensionsAreTheDriversOwnPlusTheParallelApi) {
  // Every extension lavapipe exposes has all its commands captured, so none is hidden;
  // the layer adds its own VK_POMEGRANATE_parallel_api when it captures (tests/parallel).
  std::vector<std::string> expected = device_extensions(false, nullptr);
  if (!passthrough_mode()) expected.push_back("VK_POMEGRANATE_parallel_api");
  EXPECT_EQ(device_extensions(true, nullptr), expected);
  // A query naming the layer is answered by the loader from the manifest, in every mode.
  EXPECT_EQ(device_extensions(true, pomtest::kLayerName), std::vector<std::string>{"VK_POMEGRANATE_parallel_api"});
}

TEST(LayerProcAddr, EntryPointsExistExactlyWhenTheDriverHasThem) {
  const char* names[] = {"vkCmdDraw", "vkCmdDrawMultiEXT", "vkCmdBeginRenderingKHR", "vkCmdBeginRendering",
                         "vkQueueSubmit2KHR", "vkCmdPushDescriptorSetKHR", "vkCmdSetColorWriteEnableEXT",
                         "vkCmdBuildAccelerationStructuresKHR", "vkNotAVulkanFunction"};
  VkInstance native_instance = pomtest::create_instance(false);
  VkInstance layer_instance = pomtest::create_instance(true);
  Device native = pomtest::create_device(native_instance, {"VK_KHR_push_descriptor"});
  Device layer = pomtest::create_device(layer_instance, {"VK_KHR_push_descriptor"});
  for (const char* name : names) {
    PFN_vkVoidFunction n = vkGetDeviceProcAddr(native.device, name);
    PFN_vkVoidFunction l = vkGetDeviceProcAddr(layer.device, name);
    EXPECT_EQ(n == nullptr, l == nullptr) << name;
  }
  // Passthrough forwards the driver's own functions; capture replaces vkCmd* with its own.
  PFN_vkVoidFunction native_fill = vkGetDeviceProcAddr(native.device, "vkCmdFillBuffer");
  PFN_vkVoidFunction layer_fill = vkGetDeviceProcAddr(layer.device, "vkCmdFillBuffer");
  if (passthrough_mode()) {
    EXPECT_EQ(native_fill, layer_fill);
  } else {
    EXPECT_NE(native_fill, layer_fill);
  }
  pomtest::destroy_device(native);
  pomtest::destroy_device(layer);
  vkDestroyInstance(native_instance, nullptr);
  vkDestroyInstance(layer_instance, nullptr);
}

TEST(Replay, TransferCommandsWithDeepCopiedData) {
  expect_same_natively_and_through_layer([](const Device& d, const HostBuffer& b) {
    VkCommandPool pool = pomtest::create_pool(d);
    VkCommandBuffer cb = pomtest::allocate(d, pool);
    pomtest::begin(cb);
    record_pattern(cb, b, 7);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
    EXPECT_EQ(pomtest::read_words(b)[512], 7000u);
    vkDestroyCommandPool(d.device, pool, nullptr);
  });
}

TEST(Replay, SecondaryCommandBuffersExecuteInOrder) {
  expect_same_natively_and_through_layer([](const Device& d, const HostBuffer& b) {
    VkCommandPool pool = pomtest::create_pool(d);
    VkCommandBuffer primary = pomtest::allocate(d, pool);
    VkCommandBuffer first = pomtest::allocate(d, pool, VK_COMMAND_BUFFER_LEVEL_SECONDARY);
    VkCommandBuffer second = pomtest::allocate(d, pool, VK_COMMAND_BUFFER_LEVEL_SECONDARY);
    VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
    pomtest::begin(first, 0, &inheritance);
    vkCmdFillBuffer(first, b.buffer, 0, 1024, 0xaaaaaaaau);
    POMTEST_CHECK(vkEndCommandBuffer(first));
    pomtest::begin(second, 0, &inheritance);
    uint32_t words[3] = {1, 2, 3};
    vkCmdUpdateBuffer(second, b.buffer, 512, sizeof(words), words);
    POMTEST_CHECK(vkEndCommandBuffer(second));
    pomtest::begin(primary);
    vkCmdFillBuffer(primary, b.buffer, 0, VK_WHOLE_SIZE, 0x55555555u);
    transfer_barrier(primary);
    VkCommandBuffer order[] = {first, second};
    vkCmdExecuteCommands(primary, 2, order);
    transfer_barrier(primary);
    vkCmdFillBuffer(primary, b.buffer, 516, 4, 0x77777777u);
    POMTEST_CHECK(vkEndCommandBuffer(primary));
    pomtest::submit_and_wait(d, {primary});
    std::vector<uint32_t> w = pomtest::read_words(b);
    EXPECT_EQ(w[0], 0xaaaaaaaau);
    EXPECT_EQ(w[128], 1u);
    EXPECT_EQ(w[129], 0x77777777u);
    EXPECT_EQ(w[300], 0x55555555u);
    vkDestroyCommandPool(d.device, pool, nullptr);
  });
}

TEST(Replay, ResetAndReRecordedCommandBuffersReplayTheirNewContents) {
  expect_same_natively_and_through_layer([](const Device& d, const HostBuffer& b) {
    VkCommandPool pool = pomtest::create_pool(d, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
    VkCommandBuffer cb = pomtest::allocate(d, pool);
    pomtest::begin(cb, VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT);
    record_pattern(cb, b, 1);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
    POMTEST_CHECK(vkResetCommandBuffer(cb, 0));
    pomtest::begin(cb);
    vkCmdFillBuffer(cb, b.buffer, 1024, 256, 0x12345678u);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
    pomtest::begin(cb);  // implicit reset by a second begin
    vkCmdFillBuffer(cb, b.buffer, 1280, 256, 0x9abcdef0u);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
    pomtest::submit_and_wait(d, {cb});  // resubmitted without re-recording
    std::vector<uint32_t> w = pomtest::read_words(b);
    EXPECT_EQ(w[256], 0x12345678u);
    EXPECT_EQ(w[320], 0x9abcdef0u);
    EXPECT_EQ(w[16], 1000u);
    vkDestroyCommandPool(d.device, pool, nullptr);
  });
}

TEST(Replay, SimultaneousUseInOneSubmitAndAcrossSubmit2Batches) {
  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.synchronization2 = VK_TRUE;
  expect_same_natively_and_through_layer(
      [](const Device& d, const HostBuffer& b) {
        VkCommandPool pool = pomtest::create_pool(d);
        VkCommandBuffer fill = pomtest::allocate(d, pool);
        VkCommandBuffer copy = pomtest::allocate(d, pool);
        pomtest::begin(fill, VK_COMMAND_BUFFER_USAGE_SIMULTANEOUS_USE_BIT);
        vkCmdFillBuffer(fill, b.buffer, 0, 2048, 0x0f0f0f0fu);
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(fill, &dep);
        POMTEST_CHECK(vkEndCommandBuffer(fill));
        pomtest::begin(copy, VK_COMMAND_BUFFER_USAGE_SIMULTANEOUS_USE_BIT);
        VkBufferCopy region{0, 2048, 1024};
        vkCmdCopyBuffer(copy, b.buffer, b.buffer, 1, &region);
        vkCmdPipelineBarrier2(copy, &dep);
        POMTEST_CHECK(vkEndCommandBuffer(copy));
        pomtest::submit_and_wait(d, {fill, fill, copy});

        VkCommandBufferSubmitInfo cbs[2] = {{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO},
                                            {VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO}};
        cbs[0].commandBuffer = fill;
        cbs[1].commandBuffer = copy;
        VkSubmitInfo2 batches[2] = {{VK_STRUCTURE_TYPE_SUBMIT_INFO_2}, {VK_STRUCTURE_TYPE_SUBMIT_INFO_2}};
        batches[0].commandBufferInfoCount = 2;
        batches[0].pCommandBufferInfos = cbs;
        batches[1].commandBufferInfoCount = 1;
        batches[1].pCommandBufferInfos = &cbs[1];
        POMTEST_CHECK(vkQueueSubmit2(d.queue, 2, batches, VK_NULL_HANDLE));
        POMTEST_CHECK(vkQueueWaitIdle(d.queue));
        EXPECT_EQ(pomtest::read_words(b)[600], 0x0f0f0f0fu);
        vkDestroyCommandPool(d.device, pool, nullptr);
      },
      {}, &features13);
}

TEST(Replay, CommandPoolResetTrimAndFree) {
  expect_same_natively_and_through_layer([](const Device& d, const HostBuffer& b) {
    VkCommandPool pool = pomtest::create_pool(d);
    VkCommandBuffer cb = pomtest::allocate(d, pool);
    pomtest::begin(cb);
    record_pattern(cb, b, 4);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
    POMTEST_CHECK(vkResetCommandPool(d.device, pool, VK_COMMAND_POOL_RESET_RELEASE_RESOURCES_BIT));
    vkTrimCommandPool(d.device, pool, 0);
    pomtest::begin(cb);
    vkCmdFillBuffer(cb, b.buffer, 0, 256, 0x31313131u);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
    vkFreeCommandBuffers(d.device, pool, 1, &cb);
    VkCommandBuffer again = pomtest::allocate(d, pool);
    pomtest::begin(again);
    vkCmdFillBuffer(again, b.buffer, 256, 256, 0x32323232u);
    POMTEST_CHECK(vkEndCommandBuffer(again));
    pomtest::submit_and_wait(d, {again});
    std::vector<uint32_t> w = pomtest::read_words(b);
    EXPECT_EQ(w[0], 0x31313131u);
    EXPECT_EQ(w[64], 0x32323232u);
    EXPECT_EQ(w[512], 4000u);
    vkDestroyCommandPool(d.device, pool, nullptr);
  });
}

TEST(Replay, CommandBuffersRecordedOnManyThreads) {
  constexpr uint32_t kThreads = 4;
  constexpr uint32_t kUpdatesPerThread = 61;
  expect_same_natively_and_through_layer([](const Device& d, const HostBuffer& b) {
    std::vector<VkCommandPool> pools(kThreads);
    std::vector<VkCommandBuffer> cbs(kThreads);
    for (uint32_t t = 0; t < kThreads; ++t) {
      pools[t] = pomtest::create_pool(d);
      cbs[t] = pomtest::allocate(d, pools[t]);
    }
    std::vector<std::thread> threads;
    for (uint32_t t = 0; t < kThreads; ++t) {
      threads.emplace_back([&, t] {
        pomtest::begin(cbs[t]);
        // Each thread owns a quarter of the buffer and writes it word by word.
        const uint32_t base = t * kUpdatesPerThread * 4;
        for (uint32_t i = 0; i < kUpdatesPerThread; ++i) {
          uint32_t value = (t + 1) << 24 | i;
          vkCmdUpdateBuffer(cbs[t], b.buffer, base + i * 4, 4, &value);
        }
        POMTEST_CHECK(vkEndCommandBuffer(cbs[t]));
      });
    }
    for (auto& th : threads) th.join();
    pomtest::submit_and_wait(d, cbs);
    std::vector<uint32_t> w = pomtest::read_words(b);
    EXPECT_EQ(w[kUpdatesPerThread * 3 + 5], (4u << 24) | 5u);
    for (VkCommandPool p : pools) vkDestroyCommandPool(d.device, p, nullptr);
  });
}

TEST(Replay, SubmittingACommandBufferStillRecordingFailsCleanly) {
  if (passthrough_mode()) GTEST_SKIP() << "invalid usage: only the capturing layer defines the outcome";
  VkInstance instance = pomtest::create_instance(true);
  Device d = pomtest::create_device(instance);
  VkCommandPool pool = pomtest::create_pool(d);
  VkCommandBuffer cb = pomtest::allocate(d, pool);
  pomtest::begin(cb);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  EXPECT_NE(vkQueueSubmit(d.queue, 1, &submit, VK_NULL_HANDLE), VK_SUCCESS);
  POMTEST_CHECK(vkEndCommandBuffer(cb));
  POMTEST_CHECK(vkQueueSubmit(d.queue, 1, &submit, VK_NULL_HANDLE));  // the device stays usable
  POMTEST_CHECK(vkQueueWaitIdle(d.queue));
  vkDestroyCommandPool(d.device, pool, nullptr);
  pomtest::destroy_device(d);
  vkDestroyInstance(instance, nullptr);
}

// VK_LAYER_KHRONOS_validation below the layer: ERROR messages counted.
struct ValidatedInstance {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  std::vector<std::string> errors;

  ValidatedInstance() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    const char* layers[] = {pomtest::kLayerName, "VK_LAYER_KHRONOS_validation"};  // ours on top
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = 2;
    info.ppEnabledLayerNames = layers;
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = extensions;
    POMTEST_CHECK(vkCreateInstance(&info, nullptr, &instance));
    VkDebugUtilsMessengerCreateInfoEXT m{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    m.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    m.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
    m.pfnUserCallback = &on_message;
    m.pUserData = this;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw std::runtime_error("no vkCreateDebugUtilsMessengerEXT");
    POMTEST_CHECK(create(instance, &m, nullptr, &messenger));
  }
  ~ValidatedInstance() {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy && messenger) destroy(instance, messenger, nullptr);
    vkDestroyInstance(instance, nullptr);
  }
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    static_cast<ValidatedInstance*>(self)->errors.push_back(data->pMessage ? data->pMessage : "");
    return VK_FALSE;
  }
  std::string joined() const {
    std::string all;
    for (const std::string& e : errors) all += e + "\n";
    return all;
  }
};

// As Amber does: the application waits on the fence of its last submit and destroys the
// device at once, without vkDeviceWaitIdle. The layer's own tracking fences were submitted
// after the application's batch and must not be reset or destroyed while still pending
// (VUID-vkResetFences-pFences-01123, VUID-vkDestroyFence-fence-01120).
TEST(Replay, DestroyingTheDeviceRightAfterAFenceWaitIsValidationClean) {
  ValidatedInstance validated;
  Device d = pomtest::create_device(validated.instance);
  HostBuffer buffer = pomtest::create_host_buffer(d, kBufferBytes);
  VkCommandPool pool = pomtest::create_pool(d);
  for (int submit = 0; submit < 3; ++submit) {  // several batches tracked at once
    VkCommandBuffer cb = pomtest::allocate(d, pool);
    pomtest::begin(cb);
    vkCmdFillBuffer(cb, buffer.buffer, 0, VK_WHOLE_SIZE, 0x50u + submit);
    POMTEST_CHECK(vkEndCommandBuffer(cb));
    pomtest::submit_and_wait(d, {cb});
  }
  EXPECT_EQ(pomtest::read_words(buffer)[0], 0x52u);
  vkDestroyCommandPool(d.device, pool, nullptr);
  pomtest::destroy_host_buffer(d, buffer);
  pomtest::destroy_device(d);
  EXPECT_TRUE(validated.errors.empty()) << validated.errors.size() << " validation errors:\n" << validated.joined();
}

}  // namespace
