#include "gpu/fullscreen_pass.h"

#include <cstdint>
#include <sstream>
#include <string>

#include "gpu/context.h"
#include "gpu/render_pass.h"
#include "shaders/fullscreen.vert.h"

namespace vsl {

bool FullscreenPass::supported(Context& ctx) {
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), VK_FORMAT_R32G32B32A32_SFLOAT, &fp);
  return (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT) != 0;
}

std::shared_ptr<FullscreenPass::Compiled> FullscreenPass::compile(Context& ctx, const uint32_t* frag_spv,
                                                                  std::size_t frag_bytes,
                                                                  const std::vector<Kernel::Binding>& bindings,
                                                                  uint32_t push_bytes, Specialization* spec) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  std::ostringstream key;
  key << "fullscreen " << reinterpret_cast<std::uintptr_t>(frag_spv) << " " << frag_bytes << " push " << push_bytes
      << " spec";
  if (spec)
    for (uint32_t v : spec->values) key << " " << v;
  key << " bindings";
  for (const Kernel::Binding& x : bindings) {
    b.push_back({x.binding, x.type, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
    key << " " << x.binding << ":" << int(x.type);
  }
  return std::static_pointer_cast<Compiled>(ctx.cached(key.str(), [&]() -> std::shared_ptr<void> {
    auto c = std::make_shared<Compiled>();
    RenderPassDesc rd;
    rd.colors = {VK_FORMAT_R32G32B32A32_SFLOAT};
    rd.load_colors = true;
    c->pass = make_render_pass(ctx, rd);
    c->set_layout = make_set_layout(ctx, b);
    c->layout = make_pipeline_layout(ctx, {c->set_layout}, push_bytes, VK_SHADER_STAGE_FRAGMENT_BIT);
    ShaderModule vert = make_shader(ctx, spv_fullscreen_vert, sizeof(spv_fullscreen_vert));
    ShaderModule frag = make_shader(ctx, frag_spv, frag_bytes);
    GraphicsDesc gd;
    gd.vert = vert;
    gd.frag = frag;
    gd.frag_spec = spec;
    gd.layout = c->layout;
    gd.render_pass = c->pass;
    gd.color_attachments = 1;
    gd.additive_blend = true;
    c->pipeline = make_graphics_pipeline(ctx, gd);
    return c;
  }));
}

void FullscreenPass::precompile(Context& ctx, const uint32_t* frag_spv, std::size_t frag_bytes,
                                const std::vector<Kernel::Binding>& bindings, uint32_t push_bytes,
                                Specialization* spec) {
  compile(ctx, frag_spv, frag_bytes, bindings, push_bytes, spec);
}

FullscreenPass::FullscreenPass(Context& ctx, const uint32_t* frag_spv, std::size_t frag_bytes,
                               const std::vector<Kernel::Binding>& bindings, uint32_t push_bytes, Specialization* spec,
                               VkImageView target, uint32_t width, uint32_t height)
    : push_bytes_(push_bytes),
      width_(width),
      height_(height),
      compiled_(compile(ctx, frag_spv, frag_bytes, bindings, push_bytes, spec)) {
  framebuffer_ = make_framebuffer(ctx, compiled_->pass, {target}, width, height, 1);
  pool_ = make_descriptor_pool(ctx, pool_sizes(bindings), 1);
  set_ = allocate_set(ctx, pool_, compiled_->set_layout);
}

void FullscreenPass::record(VkCommandBuffer cb, const void* push, VkRect2D area,
                            const std::vector<uint32_t>& dynamic_offsets) const {
  begin_pass(cb, compiled_->pass, framebuffer_, width_, height_, {}, area);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, compiled_->pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, compiled_->layout, 0, 1, &set_,
                          uint32_t(dynamic_offsets.size()), dynamic_offsets.data());
  if (push_bytes_) vkCmdPushConstants(cb, compiled_->layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, push_bytes_, push);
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
