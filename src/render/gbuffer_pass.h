// The G-buffer raster pass: world position, shading and geometric normals,
// material parameters and emission per pixel, as RGBA32F storage images.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "gpu/handle.h"
#include "gpu/resources.h"
#include "render/scene_gpu.h"
#include "shared/types.h"

namespace vsl {

class GbufferPass {
 public:
  GbufferPass(Context& ctx, const SceneGpu& scene, uint32_t width, uint32_t height);
  // area: the pixels to rasterize (an empty extent: all).
  void record(VkCommandBuffer cb, const glm::mat4& view_proj, VkRect2D area = {});
  const Image2D& image(int i) const { return images_[i]; }

 private:
  Context* ctx_;
  const SceneGpu* scene_;
  uint32_t width_, height_;
  std::array<Image2D, GBUF_COUNT> images_;
  Image2D depth_;
  RenderPass pass_;
  Framebuffer framebuffer_;
  DescriptorSetLayout scene_layout_;
  DescriptorPool pool_;
  VkDescriptorSet scene_set_ = VK_NULL_HANDLE;
  PipelineLayout layout_;
  PipelineHandle pipeline_;
};

}  // namespace vsl
