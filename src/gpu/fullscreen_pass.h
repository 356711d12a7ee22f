// A fragment shader over a whole image, adding into it: one full-screen
// triangle per record() in a render pass that loads the RGBA32F target and
// blends ONE + ONE, with one descriptor set and push constants visible to
// the fragment stage. The raster twin of Kernel (gpu/kernel.h).
#pragma once

#include <memory>
#include <vector>

#include "gpu/handle.h"
#include "gpu/kernel.h"
#include "gpu/pipeline.h"

namespace vsl {

class Context;

class FullscreenPass {
 public:
  // target: an RGBA32F image view in GENERAL layout with COLOR_ATTACHMENT usage.
  FullscreenPass(Context& ctx, const uint32_t* frag_spv, std::size_t frag_bytes,
                 const std::vector<Kernel::Binding>& bindings, uint32_t push_bytes, Specialization* spec,
                 VkImageView target, uint32_t width, uint32_t height);

  DescriptorWriter writer() const { return DescriptorWriter(set_); }
  // Draws, then makes the additions visible to compute, transfer and later passes.
  // area: the pixels to shade (an empty extent: all).
  // dynamic_offsets: the set's dynamic buffer offsets, in binding order.
  void record(VkCommandBuffer cb, const void* push, VkRect2D area = {},
              const std::vector<uint32_t>& dynamic_offsets = {}) const;

  // Builds (into the Context's cache) the pipeline such a pass uses, so that
  // it can be made on another thread ahead of the pass.
  static void precompile(Context& ctx, const uint32_t* frag_spv, std::size_t frag_bytes,
                         const std::vector<Kernel::Binding>& bindings, uint32_t push_bytes, Specialization* spec);
  // Whether the device can blend into RGBA32F attachments.
  static bool supported(Context& ctx);

 private:
  // The render pass, layouts and pipeline, shared through Context::cached by
  // shader, constants and bindings (lavapipe compiles a pipeline in tens to
  // hundreds of milliseconds; the viewer renders every frame anew).
  struct Compiled {
    RenderPass pass;
    DescriptorSetLayout set_layout;
    PipelineLayout layout;
    PipelineHandle pipeline;
  };
  static std::shared_ptr<Compiled> compile(Context& ctx, const uint32_t* frag_spv, std::size_t frag_bytes,
                                           const std::vector<Kernel::Binding>& bindings, uint32_t push_bytes,
                                           Specialization* spec);
  uint32_t push_bytes_, width_, height_;
  std::shared_ptr<Compiled> compiled_;
  Framebuffer framebuffer_;
  DescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace vsl
