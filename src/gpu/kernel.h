// A compute shader with its one descriptor set, pipeline layout and push
// constants: what every compute pass here needs.
#pragma once

#include <memory>
#include <vector>

#include "gpu/handle.h"
#include "gpu/pipeline.h"

namespace vsl {

class Context;

class Kernel {
 public:
  struct Binding {
    uint32_t binding;
    VkDescriptorType type;
  };
  Kernel(Context& ctx, const uint32_t* spv, std::size_t bytes, const std::vector<Binding>& bindings,
         uint32_t push_bytes, Specialization* spec = nullptr);
  // Builds (into the Context's cache) the pipeline such a Kernel uses, so
  // that it can be made on another thread ahead of the pass.
  static void precompile(Context& ctx, const uint32_t* spv, std::size_t bytes, const std::vector<Binding>& bindings,
                         uint32_t push_bytes, Specialization* spec = nullptr);

  // Descriptor writes for the kernel's set; flush() them before dispatching.
  DescriptorWriter writer() const { return DescriptorWriter(set_); }
  void dispatch(VkCommandBuffer cb, const void* push, uint32_t gx, uint32_t gy = 1, uint32_t gz = 1) const;
  // The same with the set's dynamic offsets, in binding order.
  void dispatch(VkCommandBuffer cb, const void* push, const std::vector<uint32_t>& dynamic_offsets, uint32_t gx,
                uint32_t gy = 1, uint32_t gz = 1) const;

 private:
  struct Compiled {  // shared through Context::cached by shader, constants and bindings
    DescriptorSetLayout set_layout;
    PipelineLayout layout;
    PipelineHandle pipeline;
  };
  static std::shared_ptr<Compiled> compile(Context& ctx, const uint32_t* spv, std::size_t bytes,
                                           const std::vector<Binding>& bindings, uint32_t push_bytes,
                                           Specialization* spec);
  uint32_t push_bytes_;
  std::shared_ptr<Compiled> compiled_;
  DescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// One descriptor of each binding's type, for a pool that holds one such set.
std::vector<VkDescriptorPoolSize> pool_sizes(const std::vector<Kernel::Binding>& bindings);

}  // namespace vsl
