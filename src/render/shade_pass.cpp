#include "render/shade_pass.h"
#include "shared/config.h"

#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "shaders/shade_direct.comp.h"

namespace vsl {

ShadePass::ShadePass(Context& ctx, const Scene& scene, const GbufferPass& gbuffer,
                     const ShadowPass& shadow, const Image2D& accum, VkBuffer lights,
                     VkBuffer materials) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  for (uint32_t i = 0; i < GBUF_COUNT; ++i)
    b.push_back({SHADE_BIND_GBUFFER + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  b.push_back({SHADE_BIND_ACCUM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  b.push_back({SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  b.push_back({SHADE_BIND_SHADOW, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  b.push_back({SHADE_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  set_layout_ = make_set_layout(ctx, b);
  pool_ = make_descriptor_pool(ctx,
                               {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, GBUF_COUNT + 1},
                                {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}},
                               1);
  set_ = allocate_set(ctx, pool_, set_layout_);
  DescriptorWriter w(set_);
  for (uint32_t i = 0; i < GBUF_COUNT; ++i) w.storage_image(SHADE_BIND_GBUFFER + i, gbuffer.image(int(i)).view());
  w.storage_image(SHADE_BIND_ACCUM, accum.view())
      .buffer(SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights)
      .buffer(SHADE_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, materials)
      .sampled_image(SHADE_BIND_SHADOW, shadow.maps().view(), shadow.compare_sampler(),
                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
      .flush(ctx);
  layout_ = make_pipeline_layout(ctx, {set_layout_}, sizeof(shader::ShadePush), VK_SHADER_STAGE_COMPUTE_BIT);

  ShaderModule mod = make_shader(ctx, spv_shade_direct_comp, sizeof(spv_shade_direct_comp));
  Specialization spec;
  spec.add(/* HAS_ANISOTROPY = */ scene.any_anisotropy() ? 1u : 0u);
  pipeline_ = make_compute_pipeline(ctx, mod, layout_, &spec);
}

void ShadePass::record(VkCommandBuffer cb, const shader::ShadePush& push) {
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cb, (push.width + CONFIG_PIXEL_GROUP - 1) / CONFIG_PIXEL_GROUP,
                (push.height + CONFIG_PIXEL_GROUP - 1) / CONFIG_PIXEL_GROUP, 1);
}

}  // namespace vsl
