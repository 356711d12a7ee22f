// Single-subpass render passes whose attachments are cleared on load and
// handed to later compute or fragment shader reads through explicit external
// dependencies (so no extra barriers are needed around them).
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/handle.h"

namespace vsl {

class Context;

struct RenderPassDesc {
  std::vector<VkFormat> colors;           // final layout GENERAL (storage reads)
  VkFormat depth = VK_FORMAT_UNDEFINED;   // optional
  VkImageLayout depth_final = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  bool store_depth = false;
  // Colours kept (LOAD) in GENERAL layout throughout instead of cleared:
  // a pass that adds into an accumulation image.
  bool load_colors = false;
};

RenderPass make_render_pass(Context& ctx, const RenderPassDesc& d);

// Begins `pass` on the width x height framebuffer, with its clear values:
// the viewport covers it all, the render area and scissor `area` (an empty
// extent: all of it), so that a window's fragments are the whole pass's.
void begin_pass(VkCommandBuffer cb, VkRenderPass pass, VkFramebuffer framebuffer, uint32_t width, uint32_t height,
                const std::vector<VkClearValue>& clears = {}, VkRect2D area = {});

Framebuffer make_framebuffer(Context& ctx, VkRenderPass pass, const std::vector<VkImageView>& views,
                             uint32_t width, uint32_t height, uint32_t layers);

}  // namespace vsl
