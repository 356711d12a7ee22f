// The swapchain and the frame that shows an image in the window: the 8-bit
// sRGB pixels go through a staging buffer into an image, are blitted
// (scaled) onto the swapchain image, and an overlay (the ImGui panel) is
// drawn on top in one render pass. One frame in flight: the fence is waited
// before the next frame, which is all lavapipe can use anyway.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/resources.h"

namespace vsl {

using Semaphore = Handle<VkSemaphore, vkDestroySemaphore>;
using Fence = Handle<VkFence, vkDestroyFence>;
using CommandPool = Handle<VkCommandPool, vkDestroyCommandPool>;
using ImageView = Handle<VkImageView, vkDestroyImageView>;
using Framebuffer = Handle<VkFramebuffer, vkDestroyFramebuffer>;

class Presenter {
 public:
  Presenter(Context& ctx, int width, int height);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  VkRenderPass render_pass() const { return render_pass_; }
  uint32_t min_image_count() const { return min_images_; }
  uint32_t image_count() const { return uint32_t(images_.size()); }
  VkExtent2D extent() const { return extent_; }

  // Rebuilds the swapchain for a new framebuffer size (0 x 0 = minimised:
  // callers wait instead).
  void recreate(int width, int height);

  // Shows `rgba` (8-bit sRGB, w x h, top row first) scaled to the window,
  // then records `overlay` inside the render pass, and presents. Returns
  // false when the swapchain is out of date (the caller recreates it).
  bool present(const std::vector<std::uint8_t>& rgba, int w, int h,
               const std::function<void(VkCommandBuffer)>& overlay);

  // Asks the next present() to read the window back (image and panel) as
  // 8-bit sRGB RGB; false if the swapchain cannot be a transfer source.
  bool request_capture();
  bool take_capture(std::vector<std::uint8_t>& rgb, int& w, int& h);

 private:
  void create_swapchain(int width, int height);
  void destroy_swapchain();

  Context& ctx_;
  VkSurfaceFormatKHR format_{};
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  uint32_t min_images_ = 2;
  std::vector<VkImage> images_;
  std::vector<ImageView> views_;
  std::vector<Framebuffer> framebuffers_;
  std::vector<Semaphore> rendered_;  // one per swapchain image: present waits on it
  RenderPass render_pass_;
  Semaphore acquired_;
  Fence fence_;
  CommandPool pool_;
  VkCommandBuffer cb_ = VK_NULL_HANDLE;
  Buffer staging_;
  Image2D source_;  // the shown image at its own size
  VkFilter filter_ = VK_FILTER_NEAREST;
  bool can_capture_ = false, capture_wanted_ = false, captured_ = false;
  Buffer capture_;
  VkExtent2D capture_extent_{};
};

}  // namespace vsl
