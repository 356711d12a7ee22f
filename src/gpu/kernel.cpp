#include "gpu/kernel.h"

#include <map>

#include "gpu/context.h"

namespace vsl {

Kernel::Kernel(Context& ctx, const uint32_t* spv, std::size_t bytes, const std::vector<Binding>& bindings,
               uint32_t push_bytes, Specialization* spec)
    : push_bytes_(push_bytes) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  std::map<VkDescriptorType, uint32_t> counts;
  for (const Binding& x : bindings) {
    b.push_back({x.binding, x.type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    counts[x.type]++;
  }
  set_layout_ = make_set_layout(ctx, b);
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, n] : counts) sizes.push_back({type, n});
  pool_ = make_descriptor_pool(ctx, sizes, 1);
  set_ = allocate_set(ctx, pool_, set_layout_);
  layout_ = make_pipeline_layout(ctx, {set_layout_}, push_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
  ShaderModule mod = make_shader(ctx, spv, bytes);
  pipeline_ = make_compute_pipeline(ctx, mod, layout_, spec);
}

void Kernel::dispatch(VkCommandBuffer cb, const void* push, uint32_t gx, uint32_t gy, uint32_t gz) const {
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  if (push_bytes_) vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
  vkCmdDispatch(cb, gx, gy, gz);
}

}  // namespace vsl
