#include "gpu/kernel.h"

#include <cstdint>
#include <map>
#include <sstream>
#include <string>

#include "gpu/context.h"

namespace vsl {

std::shared_ptr<Kernel::Compiled> Kernel::compile(Context& ctx, const uint32_t* spv, std::size_t bytes,
                                                  const std::vector<Binding>& bindings, uint32_t push_bytes,
                                                  Specialization* spec) {
  // The key: the embedded SPIR-V (its address identifies it), the constants,
  // the bindings and the push size.
  std::ostringstream key;
  key << "kernel " << reinterpret_cast<std::uintptr_t>(spv) << " " << bytes << " push " << push_bytes << " spec";
  if (spec)
    for (uint32_t v : spec->values) key << " " << v;
  key << " bindings";
  std::vector<VkDescriptorSetLayoutBinding> b;
  for (const Binding& x : bindings) {
    b.push_back({x.binding, x.type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    key << " " << x.binding << ":" << int(x.type);
  }
  return std::static_pointer_cast<Compiled>(ctx.cached(key.str(), [&]() -> std::shared_ptr<void> {
    auto c = std::make_shared<Compiled>();
    c->set_layout = make_set_layout(ctx, b);
    c->layout = make_pipeline_layout(ctx, {c->set_layout}, push_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
    ShaderModule mod = make_shader(ctx, spv, bytes);
    c->pipeline = make_compute_pipeline(ctx, mod, c->layout, spec);
    return c;
  }));
}

std::vector<VkDescriptorPoolSize> pool_sizes(const std::vector<Kernel::Binding>& bindings) {
  std::map<VkDescriptorType, uint32_t> counts;
  for (const Kernel::Binding& x : bindings) counts[x.type]++;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, n] : counts) sizes.push_back({type, n});
  return sizes;
}

void Kernel::precompile(Context& ctx, const uint32_t* spv, std::size_t bytes, const std::vector<Binding>& bindings,
                        uint32_t push_bytes, Specialization* spec) {
  compile(ctx, spv, bytes, bindings, push_bytes, spec);
}

Kernel::Kernel(Context& ctx, const uint32_t* spv, std::size_t bytes, const std::vector<Binding>& bindings,
               uint32_t push_bytes, Specialization* spec)
    : push_bytes_(push_bytes), compiled_(compile(ctx, spv, bytes, bindings, push_bytes, spec)) {
  pool_ = make_descriptor_pool(ctx, pool_sizes(bindings), 1);
  set_ = allocate_set(ctx, pool_, compiled_->set_layout);
}

void Kernel::dispatch(VkCommandBuffer cb, const void* push, uint32_t gx, uint32_t gy, uint32_t gz) const {
  dispatch(cb, push, {}, gx, gy, gz);
}

void Kernel::dispatch(VkCommandBuffer cb, const void* push, const std::vector<uint32_t>& dynamic_offsets,
                      uint32_t gx, uint32_t gy, uint32_t gz) const {
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, compiled_->pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, compiled_->layout, 0, 1, &set_,
                          uint32_t(dynamic_offsets.size()), dynamic_offsets.data());
  if (push_bytes_) vkCmdPushConstants(cb, compiled_->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
  vkCmdDispatch(cb, gx, gy, gz);
}

}  // namespace vsl
