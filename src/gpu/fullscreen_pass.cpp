#include "gpu/fullscreen_pass.h"

#include <map>

#include "gpu/context.h"
#include "gpu/render_pass.h"
#include "shaders/fullscreen.vert.h"

namespace vsl {

bool FullscreenPass::supported(Context& ctx) {
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), VK_FORMAT_R32G32B32A32_SFLOAT, &fp);
  return (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT) != 0;
}

FullscreenPass::FullscreenPass(Context& ctx, const uint32_t* frag_spv, std::size_t frag_bytes,
                               const std::vector<Kernel::Binding>& bindings, uint32_t push_bytes, Specialization* spec,
                               VkImageView target, uint32_t width, uint32_t height)
    : push_bytes_(push_bytes), width_(width), height_(height) {
  RenderPassDesc rd;
  rd.colors = {VK_FORMAT_R32G32B32A32_SFLOAT};
  rd.load_colors = true;
  pass_ = make_render_pass(ctx, rd);
  framebuffer_ = make_framebuffer(ctx, pass_, {target}, width, height, 1);
  std::vector<VkDescriptorSetLayoutBinding> b;
  std::map<VkDescriptorType, uint32_t> counts;
  for (const Kernel::Binding& x : bindings) {
    b.push_back({x.binding, x.type, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
    counts[x.type]++;
  }
  set_layout_ = make_set_layout(ctx, b);
  layout_ = make_pipeline_layout(ctx, {set_layout_}, push_bytes, VK_SHADER_STAGE_FRAGMENT_BIT);
  ShaderModule vert = make_shader(ctx, spv_fullscreen_vert, sizeof(spv_fullscreen_vert));
  ShaderModule frag = make_shader(ctx, frag_spv, frag_bytes);
  GraphicsDesc gd;
  gd.vert = vert;
  gd.frag = frag;
  gd.frag_spec = spec;
  gd.layout = layout_;
  gd.render_pass = pass_;
  gd.color_attachments = 1;
  gd.additive_blend = true;
  pipeline_ = make_graphics_pipeline(ctx, gd);
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, n] : counts) sizes.push_back({type, n});
  pool_ = make_descriptor_pool(ctx, sizes, 1);
  set_ = allocate_set(ctx, pool_, set_layout_);
}

void FullscreenPass::record(VkCommandBuffer cb, const void* push) const {
  begin_pass(cb, pass_, framebuffer_, width_, height_);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
  if (push_bytes_) vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, push_bytes_, push);
  vkCmdDraw(cb, 3, 1, 0, 0);
  vkCmdEndRenderPass(cb);
  VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  mb.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                     VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                           VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       0, 1, &mb, 0, nullptr, 0, nullptr);
}

}  // namespace vsl
