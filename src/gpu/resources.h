// GPU resources as move-only owners. Headless rendering waits for the queue
// after every submit, so destruction at scope exit never races the GPU; the
// viewer defers destruction by a frame (see render/).
#pragma once

#include <cstddef>
#include <utility>

#include <vulkan/vulkan.h>

namespace vsl {

class Context;

class Buffer {
 public:
  Buffer() = default;
  // host_visible buffers are persistently mapped (coherent).
  Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible);
  ~Buffer();
  Buffer(Buffer&& o) noexcept { swap(o); }
  Buffer& operator=(Buffer&& o) noexcept { swap(o); return *this; }

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  // Copies into a host-visible buffer.
  void write(const void* data, std::size_t bytes, std::size_t offset = 0);

 private:
  void release();
  void swap(Buffer& o) noexcept {
    std::swap(ctx_, o.ctx_); std::swap(buffer_, o.buffer_); std::swap(memory_, o.memory_);
    std::swap(size_, o.size_); std::swap(mapped_, o.mapped_);
  }
  Context* ctx_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

struct ImageDesc {
  VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
  uint32_t width = 1, height = 1, layers = 1;
  VkImageUsageFlags usage = 0;
  VkImageViewType view_type = VK_IMAGE_VIEW_TYPE_2D;
};

class Image2D {
 public:
  Image2D() = default;
  Image2D(Context& ctx, const ImageDesc& desc);
  ~Image2D();
  Image2D(Image2D&& o) noexcept { swap(o); }
  Image2D& operator=(Image2D&& o) noexcept { swap(o); return *this; }

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  const ImageDesc& desc() const { return desc_; }
  VkImageAspectFlags aspect() const;

 private:
  void release();
  void swap(Image2D& o) noexcept {
    std::swap(ctx_, o.ctx_); std::swap(image_, o.image_); std::swap(memory_, o.memory_);
    std::swap(view_, o.view_); std::swap(desc_, o.desc_);
  }
  Context* ctx_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  ImageDesc desc_{};
};

// A whole-image layout transition with a full pipeline barrier between the
// given stages (coarse, but passes here are few and large).
void transition(VkCommandBuffer cb, const Image2D& img, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);

bool is_depth_format(VkFormat f);

}  // namespace vsl
