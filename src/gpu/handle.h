// A move-only owner for one Vulkan device object, destroyed with its
// vkDestroy* function.
#pragma once

#include <utility>

#include <vulkan/vulkan.h>

namespace vsl {

template <class T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
class Handle {
 public:
  Handle() = default;
  Handle(VkDevice device, T h) : device_(device), h_(h) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : device_(o.device_), h_(o.h_) { o.h_ = VK_NULL_HANDLE; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) { reset(); device_ = o.device_; h_ = o.h_; o.h_ = VK_NULL_HANDLE; }
    return *this;
  }
  T get() const { return h_; }
  operator T() const { return h_; }
  void reset() {
    if (h_ != VK_NULL_HANDLE) Destroy(device_, h_, nullptr);
    h_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T h_ = VK_NULL_HANDLE;
};

using ShaderModule = Handle<VkShaderModule, vkDestroyShaderModule>;
using PipelineHandle = Handle<VkPipeline, vkDestroyPipeline>;
using PipelineLayout = Handle<VkPipelineLayout, vkDestroyPipelineLayout>;
using DescriptorSetLayout = Handle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = Handle<VkDescriptorPool, vkDestroyDescriptorPool>;
using Sampler = Handle<VkSampler, vkDestroySampler>;
using RenderPass = Handle<VkRenderPass, vkDestroyRenderPass>;
using Framebuffer = Handle<VkFramebuffer, vkDestroyFramebuffer>;
using QueryPool = Handle<VkQueryPool, vkDestroyQueryPool>;

}  // namespace vsl
