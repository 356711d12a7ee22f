#include "gpu/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "gpu/check.h"

namespace vsl {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool has_layer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool has_instance_extension(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data());
  for (const auto& e : exts)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

// Discrete GPUs first, the CPU (lavapipe) last.
int type_rank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_OTHER: return 3;
    default: return 4;
  }
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

VkInstance make_instance(bool validation, bool sync, std::vector<const char*> exts,
                         bool debug_utils) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vsl";
  app.apiVersion = VK_API_VERSION_1_2;
  if (debug_utils) exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  ci.enabledExtensionCount = uint32_t(exts.size());
  ci.ppEnabledExtensionNames = exts.data();
  if (validation) {
    ci.enabledLayerCount = 1;
    ci.ppEnabledLayerNames = &kValidationLayer;
  }
  VkValidationFeatureEnableEXT sync_feature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  if (validation && sync) {
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &sync_feature;
    ci.pNext = &features;
  }
  VkInstance instance = VK_NULL_HANDLE;
  VkResult r = vkCreateInstance(&ci, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    fail("no Vulkan 1.2 driver found (install mesa-vulkan-drivers for lavapipe)");
  VK_CHECK(r);
  return instance;
}

}  // namespace

void apply_validation_env(ContextOptions& opts) {
  const char* v = std::getenv("VSL_VALIDATION");
  if (!v || !*v || std::strcmp(v, "0") == 0) return;
  opts.validation = true;
  if (std::strcmp(v, "sync") == 0) opts.sync_validation = true;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
  auto* self = static_cast<Context*>(user);
  self->messages_.fetch_add(1);
  std::fprintf(stderr, "vsl: validation: %s\n", data && data->pMessage ? data->pMessage : "?");
  return VK_FALSE;
}

std::vector<DeviceInfo> Context::list_devices() {
  std::vector<DeviceInfo> out;
  VkInstance inst = make_instance(false, false, {}, false);
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(inst, &n, nullptr);
  std::vector<VkPhysicalDevice> devs(n);
  vkEnumeratePhysicalDevices(inst, &n, devs.data());
  for (VkPhysicalDevice d : devs) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    out.push_back({p.deviceName, p.deviceType, p.apiVersion});
  }
  vkDestroyInstance(inst, nullptr);
  return out;
}

Context::Context(const ContextOptions& opts) {
  validation_ = opts.validation;
  // Fault injection for the tests of the failure paths (README, robustness):
  // VSL_FAULT=device-lost|timeout fails the VSL_FAULT_AFTER-th submit (default 1).
  if (const char* f = std::getenv("VSL_FAULT"); f && *f) {
    if (std::strcmp(f, "device-lost") == 0) fault_ = VK_ERROR_DEVICE_LOST;
    else if (std::strcmp(f, "timeout") == 0) fault_ = VK_TIMEOUT;
    else fail("VSL_FAULT: unknown fault '", f, "' (device-lost, timeout)");
    if (const char* n = std::getenv("VSL_FAULT_AFTER"); n && *n) fault_after_ = std::max(1L, std::strtol(n, nullptr, 10));
  }
  if (validation_ && !has_layer(kValidationLayer))
    fail("validation requested but ", kValidationLayer,
         " is not installed (apt-get install vulkan-validationlayers)");
  const bool debug_utils = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  instance_ = make_instance(validation_, opts.sync_validation, opts.instance_extensions,
                            debug_utils);
  try {
    if (debug_utils && validation_) {
      auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
      VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
      mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
      mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
      mi.pfnUserCallback = &Context::on_message;
      mi.pUserData = this;
      VK_CHECK(create(instance_, &mi, nullptr, &messenger_));
    }

    if (opts.make_surface) surface_ = opts.make_surface(instance_);

    // Choose the device: explicit index or name, else the best ranked.
    uint32_t n = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &n, nullptr));
    std::vector<VkPhysicalDevice> devs(n);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &n, devs.data()));
    if (devs.empty()) fail("no Vulkan device found (install mesa-vulkan-drivers for lavapipe)");
    std::vector<std::string> names;
    for (VkPhysicalDevice d : devs) {
      VkPhysicalDeviceProperties p;
      vkGetPhysicalDeviceProperties(d, &p);
      names.push_back(p.deviceName);
    }
    auto usable = [&](VkPhysicalDevice d) {
      VkPhysicalDeviceProperties p;
      vkGetPhysicalDeviceProperties(d, &p);
      if (p.apiVersion < VK_API_VERSION_1_2) return false;
      uint32_t en = 0;
      vkEnumerateDeviceExtensionProperties(d, nullptr, &en, nullptr);
      std::vector<VkExtensionProperties> have(en);
      vkEnumerateDeviceExtensionProperties(d, nullptr, &en, have.data());
      for (const char* want : opts.device_extensions)
        if (std::none_of(have.begin(), have.end(),
                         [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, want) == 0; }))
          return false;
      return true;
    };
    int chosen = -1;
    if (!opts.device.empty()) {
      const bool numeric = std::all_of(opts.device.begin(), opts.device.end(),
                                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
      if (numeric) {
        const unsigned long idx = std::strtoul(opts.device.c_str(), nullptr, 10);
        if (idx >= devs.size())
          fail("--device ", opts.device, ": only ", devs.size(), " device(s) present");
        chosen = int(idx);
      } else {
        for (size_t i = 0; i < devs.size(); ++i)
          if (lower(names[i]).find(lower(opts.device)) != std::string::npos) { chosen = int(i); break; }
        if (chosen < 0) {
          std::string all;
          for (size_t i = 0; i < names.size(); ++i) all += cat(i ? ", " : "", i, ": ", names[i]);
          fail("--device ", opts.device, ": no such device (present: ", all, ")");
        }
      }
      if (!usable(devs[chosen]))
        fail("--device ", opts.device, ": ", names[chosen], " lacks Vulkan 1.2 or a needed extension");
    } else {
      int best_rank = 99;
      for (size_t i = 0; i < devs.size(); ++i) {
        if (!usable(devs[i])) continue;
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(devs[i], &p);
        if (type_rank(p.deviceType) < best_rank) { best_rank = type_rank(p.deviceType); chosen = int(i); }
      }
      if (chosen < 0) fail("no Vulkan 1.2 device found", opts.device_extensions.empty() ? "" : " with the needed extensions");
    }
    physical_ = devs[chosen];
    vkGetPhysicalDeviceProperties(physical_, &props_);
    vkGetPhysicalDeviceMemoryProperties(physical_, &mem_props_);
    device_name_ = props_.deviceName;

    // One queue that does graphics and compute.
    uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> qf(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &qn, qf.data());
    bool found = false;
    for (uint32_t i = 0; i < qn; ++i) {
      const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
      if ((qf[i].queueFlags & need) != need) continue;
      VkBool32 present = VK_TRUE;
      if (surface_) VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(physical_, i, surface_, &present));
      if (present) {
        queue_family_ = i;
        timestamp_bits_ = qf[i].timestampValidBits;
        found = true;
        break;
      }
    }
    if (!found) fail(device_name_, surface_ ? ": no graphics+compute queue that presents to the window" : ": no graphics+compute queue");

    // Features: layered rendering from the vertex shader (shadow-map batches).
    VkPhysicalDeviceVulkan12Features have12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    have.pNext = &have12;
    vkGetPhysicalDeviceFeatures2(physical_, &have);
    if (!have12.shaderOutputLayer)
      fail(device_name_, ": shaderOutputLayer (layered rendering from the vertex shader) is not supported");

    VkPhysicalDeviceVulkan12Features want12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    want12.shaderOutputLayer = VK_TRUE;
    VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    want.pNext = &want12;
    want.features.shaderFloat64 = have.features.shaderFloat64;
    want.features.shaderImageGatherExtended = have.features.shaderImageGatherExtended;
    // Culled shadow views draw through one indirect call per batch where
    // these exist (render/shadow_pass.cpp; direct draws otherwise).
    want.features.multiDrawIndirect = have.features.multiDrawIndirect;
    want.features.drawIndirectFirstInstance = have.features.drawIndirectFirstInstance;
    indirect_draws_ = have.features.multiDrawIndirect && have.features.drawIndirectFirstInstance;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = queue_family_;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    dci.pNext = &want;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = uint32_t(opts.device_extensions.size());
    dci.ppEnabledExtensionNames = opts.device_extensions.data();
    VK_CHECK(vkCreateDevice(physical_, &dci, nullptr, &device_));
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = queue_family_;
    VK_CHECK(vkCreateCommandPool(device_, &pci, nullptr, &pool_));
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(device_, &fci, nullptr, &fence_));
  } catch (...) {
    release();
    throw;
  }
}

Context::~Context() { release(); }

std::shared_ptr<void> Context::cached(const std::string& key, const std::function<std::shared_ptr<void>()>& make) {
  std::unique_lock<std::mutex> lock(cache_mutex_);
  if (auto it = cache_.find(key); it != cache_.end()) {
    const std::shared_future<std::shared_ptr<void>> made = it->second;
    lock.unlock();
    return made.get();  // waits while another thread makes it
  }
  std::promise<std::shared_ptr<void>> making;
  cache_.emplace(key, making.get_future().share());
  lock.unlock();
  try {
    std::shared_ptr<void> v = make();
    making.set_value(v);
    return v;
  } catch (...) {
    making.set_exception(std::current_exception());
    lock.lock();
    cache_.erase(key);
    throw;
  }
}

void Context::release() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    cache_.clear();
    if (fence_) vkDestroyFence(device_, fence_, nullptr);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (surface_) {
    vkDestroySurfaceKHR(instance_, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

uint32_t Context::memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < mem_props_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (mem_props_.memoryTypes[i].propertyFlags & flags) == flags) return i;
  fail(device_name_, ": no memory type with flags ", flags);
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cb;
  VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cb));
  struct Free {
    VkDevice d; VkCommandPool p; VkCommandBuffer c;
    ~Free() { vkFreeCommandBuffers(d, p, 1, &c); }
  } free_cb{device_, pool_, cb};
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cb, &bi));
  record(cb);
  VK_CHECK(vkEndCommandBuffer(cb));
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cb;
  VK_CHECK(vkQueueSubmit(queue_, 1, &si, fence_));
  // A bounded wait: a hung or lost device becomes an error, not a hang.
  constexpr uint64_t kTimeoutNs = 600ull * 1000 * 1000 * 1000;
  VkResult r = vkWaitForFences(device_, 1, &fence_, VK_TRUE, kTimeoutNs);
  ++submits_;
  if (fault_ != VK_SUCCESS && submits_ >= fault_after_) {
    vkWaitForFences(device_, 1, &fence_, VK_TRUE, kTimeoutNs);  // leave the queue idle for cleanup
    r = fault_;
  }
  if (r == VK_TIMEOUT) fail("GPU work did not finish within 600 s (", device_name_, "); nothing was written");
  if (r != VK_SUCCESS) vk_fail(r, "vkWaitForFences", __FILE__, __LINE__);
  VK_CHECK(vkResetFences(device_, 1, &fence_));
}

}  // namespace vsl
