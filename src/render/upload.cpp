#include "render/upload.h"

#include "gpu/context.h"

namespace vsl {

Buffer upload_buffer(Context& ctx, const void* data, std::size_t bytes, VkBufferUsageFlags usage) {
  const std::size_t size = bytes ? bytes : 16;
  Buffer staging(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  if (bytes) staging.write(data, bytes);
  Buffer dst(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cb, staging.handle(), dst.handle(), 1, &region);
  });
  return dst;
}

Image2D upload_rgba8(Context& ctx, const void* pixels, int width, int height, VkFormat format) {
  const std::size_t bytes = std::size_t(width) * height * 4;
  Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  staging.write(pixels, bytes);
  ImageDesc d;
  d.format = format;
  d.width = uint32_t(width);
  d.height = uint32_t(height);
  d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image2D img(ctx, d);
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    transition(cb, img, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
               VK_ACCESS_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(width), uint32_t(height), 1};
    vkCmdCopyBufferToImage(cb, staging.handle(), img.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    transition(cb, img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
               VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
               VK_ACCESS_SHADER_READ_BIT);
  });
  return img;
}

}  // namespace vsl
