// The Vulkan instance, the chosen device and its one graphics+compute queue.
// Headless: no surface is needed. The validation layer is enabled by
// ContextOptions::validation (tests set VSL_VALIDATION=1); a debug messenger
// counts every warning and error it reports so that tests can fail on any.
#pragma once

#include <atomic>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vsl {

struct ContextOptions {
  std::string device;        // "" = best; a decimal index or a name substring
  bool validation = false;   // VK_LAYER_KHRONOS_validation + message counting
  bool sync_validation = false;
  std::vector<const char*> instance_extensions;  // e.g. from GLFW
  std::vector<const char*> device_extensions;    // e.g. VK_KHR_swapchain
  // A window's surface, made once the instance exists: the chosen device's
  // queue must then also present to it. The context destroys it.
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
  bool quiet = false;
};

// Reads VSL_VALIDATION from the environment: "1" enables validation, "sync"
// adds synchronization validation.
void apply_validation_env(ContextOptions& opts);

struct DeviceInfo {
  std::string name;
  VkPhysicalDeviceType type;
  uint32_t api_version;
};

class Context {
 public:
  explicit Context(const ContextOptions& opts);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  const std::string& device_name() const { return device_name_; }
  bool validation() const { return validation_; }
  // multiDrawIndirect and drawIndirectFirstInstance, both enabled.
  bool indirect_draws() const { return indirect_draws_; }
  VkSurfaceKHR surface() const { return surface_; }  // VK_NULL_HANDLE when headless
  // The queue's timestampValidBits: 0 = no timestamps on it; below 64 the
  // counter wraps, and differences are taken modulo 2^bits.
  uint32_t timestamp_valid_bits() const { return timestamp_bits_; }

  // Warnings and errors reported by the validation layer so far.
  int validation_messages() const { return messages_.load(); }

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  VkMemoryPropertyFlags memory_flags(uint32_t type_index) const {
    return type_index < mem_props_.memoryTypeCount ? mem_props_.memoryTypes[type_index].propertyFlags : 0;
  }

  // Records with `record`, submits, and waits on a fence (headless style).
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

  static std::vector<DeviceInfo> list_devices();

  // Objects kept for the context's lifetime and shared by key: compiled
  // compute pipelines, which lavapipe takes most of a small render to build
  // (the viewer renders many frames on one context). Safe from several
  // threads (a pipeline is built on one while the host traces rows): a key
  // being made on one is waited for on another, and made again after a
  // failure.
  std::shared_ptr<void> cached(const std::string& key, const std::function<std::shared_ptr<void>()>& make);

 private:
  void release();
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  uint32_t timestamp_bits_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceMemoryProperties mem_props_{};
  std::string device_name_;
  bool validation_ = false;
  bool indirect_draws_ = false;
  std::atomic<int> messages_{0};
  std::mutex cache_mutex_;
  std::map<std::string, std::shared_future<std::shared_ptr<void>>> cache_;
  VkResult fault_ = VK_SUCCESS;  // injected by VSL_FAULT (tests)
  long fault_after_ = 1;
  long submits_ = 0;
};

}  // namespace vsl
