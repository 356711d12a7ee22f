#include "gpu/render_pass.h"

#include "gpu/check.h"
#include "gpu/context.h"

namespace vsl {

void begin_pass(VkCommandBuffer cb, VkRenderPass pass, VkFramebuffer framebuffer, uint32_t width, uint32_t height,
                const std::vector<VkClearValue>& clears, VkRect2D area) {
  if (area.extent.width == 0 || area.extent.height == 0) area = {{0, 0}, {width, height}};
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = pass;
  bi.framebuffer = framebuffer;
  bi.renderArea = area;
  bi.clearValueCount = uint32_t(clears.size());
  bi.pClearValues = clears.empty() ? nullptr : clears.data();
  vkCmdBeginRenderPass(cb, &bi, VK_SUBPASS_CONTENTS_INLINE);
  VkViewport vp{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  vkCmdSetViewport(cb, 0, 1, &vp);
  vkCmdSetScissor(cb, 0, 1, &area);
}

RenderPass make_render_pass(Context& ctx, const RenderPassDesc& d) {
  std::vector<VkAttachmentDescription> atts;
  std::vector<VkAttachmentReference> color_refs;
  for (VkFormat f : d.colors) {
    VkAttachmentDescription a{};
    a.format = f;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = d.load_colors ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = d.load_colors ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_UNDEFINED;
    a.finalLayout = VK_IMAGE_LAYOUT_GENERAL;
    color_refs.push_back({uint32_t(atts.size()), d.load_colors ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    atts.push_back(a);
  }
  VkAttachmentReference depth_ref{};
  const bool has_depth = d.depth != VK_FORMAT_UNDEFINED;
  if (has_depth) {
    VkAttachmentDescription a{};
    a.format = d.depth;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = d.store_depth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    a.finalLayout = d.depth_final;
    depth_ref = {uint32_t(atts.size()), VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    atts.push_back(a);
  }
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = uint32_t(color_refs.size());
  sub.pColorAttachments = color_refs.data();
  sub.pDepthStencilAttachment = has_depth ? &depth_ref : nullptr;

  const VkPipelineStageFlags attach_stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                             VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                             VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags attach_writes = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  const VkPipelineStageFlags reader_stages =
      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  VkSubpassDependency deps[2]{};
  // Earlier shader reads of these images finish before the clear (WAR).
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = reader_stages | attach_stages;
  deps[0].dstStageMask = attach_stages;
  deps[0].srcAccessMask = attach_writes;
  deps[0].dstAccessMask = attach_writes | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                          VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
  // Attachment writes are visible to later shader reads.
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = attach_stages;
  deps[1].dstStageMask = reader_stages;
  deps[1].srcAccessMask = attach_writes;
  deps[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT;

  VkRenderPassCreateInfo ci{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  ci.attachmentCount = uint32_t(atts.size());
  ci.pAttachments = atts.data();
  ci.subpassCount = 1;
  ci.pSubpasses = &sub;
  ci.dependencyCount = 2;
  ci.pDependencies = deps;
  VkRenderPass rp;
  VK_CHECK(vkCreateRenderPass(ctx.device(), &ci, nullptr, &rp));
  return RenderPass(ctx.device(), rp);
}

Framebuffer make_framebuffer(Context& ctx, VkRenderPass pass, const std::vector<VkImageView>& views,
                             uint32_t width, uint32_t height, uint32_t layers) {
  VkFramebufferCreateInfo ci{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  ci.renderPass = pass;
  ci.attachmentCount = uint32_t(views.size());
  ci.pAttachments = views.data();
  ci.width = width;
  ci.height = height;
  ci.layers = layers;
  VkFramebuffer fb;
  VK_CHECK(vkCreateFramebuffer(ctx.device(), &ci, nullptr, &fb));
  return Framebuffer(ctx.device(), fb);
}

}  // namespace vsl
