#include "render/readback.h"

#include <cstring>

namespace vsl {

Image read_back(Context& ctx, const Image2D& img, VkRect2D area) {
  if (area.extent.width == 0 || area.extent.height == 0) area = {{0, 0}, {img.desc().width, img.desc().height}};
  const uint32_t W = area.extent.width, H = area.extent.height;
  Buffer host(ctx, VkDeviceSize(W) * H * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    transition(cb, img, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
               VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageOffset = {area.offset.x, area.offset.y, 0};
    region.imageExtent = {W, H, 1};
    vkCmdCopyImageToBuffer(cb, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, host.handle(), 1, &region);
    VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b, 0, nullptr, 0,
                         nullptr);
  });
  Image out{int(W), int(H)};
  std::memcpy(out.rgba.data(), host.mapped(), std::size_t(W) * H * 16);
  return out;
}

}  // namespace vsl
