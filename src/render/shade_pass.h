// Direct-light shading: a compute pass over the G-buffer that loops over a
// batch of shadow-mapped lights and adds their weighted sum to the RGBA32F
// accumulation image.
#pragma once

#include "gpu/handle.h"
#include "gpu/resources.h"
#include "render/gbuffer_pass.h"
#include "render/shadow_pass.h"
#include "shared/types.h"

namespace vsl {

class ShadePass {
 public:
  ShadePass(Context& ctx, const Scene& scene, const GbufferPass& gbuffer, const ShadowPass& shadow,
            const Image2D& accum, VkBuffer lights, VkBuffer materials);
  void record(VkCommandBuffer cb, const shader::ShadePush& push);

 private:
  DescriptorSetLayout set_layout_;
  DescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  PipelineLayout layout_;
  PipelineHandle pipeline_;
};

}  // namespace vsl
