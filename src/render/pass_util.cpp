#include "render/pass_util.h"

#include <algorithm>

#include "gpu/context.h"
#include "shared/types.h"

namespace vsl {

void memory_barrier(VkCommandBuffer cb, VkPipelineStageFlags src, VkAccessFlags src_access, VkPipelineStageFlags dst,
                    VkAccessFlags dst_access) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  vkCmdPipelineBarrier(cb, src, dst, 0, 1, &b, 0, nullptr, 0, nullptr);
}

std::vector<Kernel::Binding> gbuffer_bindings() {
  std::vector<Kernel::Binding> b;
  for (uint32_t i = 0; i < GBUF_COUNT; ++i) b.push_back({SHADE_BIND_GBUFFER + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
  b.push_back({SHADE_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  return b;
}

void write_gbuffer(DescriptorWriter& w, const GbufferPass& g, VkBuffer materials) {
  for (uint32_t i = 0; i < GBUF_COUNT; ++i) w.storage_image(SHADE_BIND_GBUFFER + i, g.image(int(i)).view());
  w.buffer(SHADE_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, materials);
}

uint32_t max_shadow_layers(const Context& ctx, int resolution, std::size_t budget) {
  const auto& limits = ctx.properties().limits;
  const std::size_t layer_bytes = std::size_t(resolution) * resolution * 4;
  return uint32_t(std::min<std::size_t>({std::size_t(limits.maxImageArrayLayers),
                                         std::size_t(limits.maxFramebufferLayers),
                                         std::max<std::size_t>(6, budget / layer_bytes)}));
}

Specialization many_light_specialization(const Scene& scene, const RenderSettings& s) {
  Specialization spec;
  spec.add(/* HAS_ANISOTROPY = */ scene.any_anisotropy() ? 1u : 0u);
  spec.add(/* METHOD = */ uint32_t(s.method));
  spec.add(/* VSL_CREASE = */ s.vsl_crease ? 1u : 0u);
  return spec;
}

}  // namespace vsl
