#include "render/gbuffer_pass.h"

#include <cstddef>

#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "gpu/render_pass.h"
#include "shaders/gbuffer.frag.h"
#include "shaders/gbuffer.vert.h"

namespace vsl {

GbufferPass::GbufferPass(Context& ctx, const SceneGpu& scene, uint32_t width, uint32_t height)
    : ctx_(&ctx), scene_(&scene), width_(width), height_(height) {
  std::vector<VkImageView> views;
  for (auto& img : images_) {
    ImageDesc d;
    d.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    d.width = width;
    d.height = height;
    // Transfer source: --check reads the G-buffer back.
    d.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    img = Image2D(ctx, d);
    views.push_back(img.view());
  }
  ImageDesc dd;
  dd.format = VK_FORMAT_D32_SFLOAT;
  dd.width = width;
  dd.height = height;
  dd.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  depth_ = Image2D(ctx, dd);
  views.push_back(depth_.view());

  RenderPassDesc rd;
  rd.colors.assign(GBUF_COUNT, VK_FORMAT_R32G32B32A32_SFLOAT);
  rd.depth = VK_FORMAT_D32_SFLOAT;
  pass_ = make_render_pass(ctx, rd);
  framebuffer_ = make_framebuffer(ctx, pass_, views, width, height, 1);

  scene_layout_ = make_set_layout(ctx, {{GBUF_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                                         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
  pool_ = make_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}}, 1);
  scene_set_ = allocate_set(ctx, pool_, scene_layout_);
  DescriptorWriter(scene_set_)
      .buffer(GBUF_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, scene.materials())
      .flush(ctx);
  layout_ = make_pipeline_layout(ctx, {scene_layout_, scene.material_set_layout()},
                                 sizeof(shader::GbufferPush),
                                 VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);

  ShaderModule vert = make_shader(ctx, spv_gbuffer_vert, sizeof(spv_gbuffer_vert));
  ShaderModule frag = make_shader(ctx, spv_gbuffer_frag, sizeof(spv_gbuffer_frag));
  Specialization spec;
  spec.add(/* HAS_TEXTURES = */ scene.scene().any_texture() ? 1u : 0u);
  GraphicsDesc gd;
  gd.vert = vert;
  gd.frag = frag;
  gd.frag_spec = &spec;
  gd.layout = layout_;
  gd.render_pass = pass_;
  gd.vertex_stride = sizeof(Vertex);
  gd.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
                   {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
                   {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
                   {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, tangent))},
                   {4, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv1))},
                   {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, color))}};
  gd.color_attachments = GBUF_COUNT;
  pipeline_ = make_graphics_pipeline(ctx, gd);
}

void GbufferPass::record(VkCommandBuffer cb, const glm::mat4& view_proj, VkRect2D area) {
  std::vector<VkClearValue> clears(GBUF_COUNT + 1);
  clears[GBUF_COUNT].depthStencil = {1.0f, 0};
  begin_pass(cb, pass_, framebuffer_, width_, height_, clears, area);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  VkDeviceSize offset = 0;
  VkBuffer vb = scene_->vertices();
  vkCmdBindVertexBuffers(cb, 0, 1, &vb, &offset);
  vkCmdBindIndexBuffer(cb, scene_->indices(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, GBUF_SET_SCENE, 1,
                          &scene_set_, 0, nullptr);
  shader::GbufferPush push{};
  push.view_proj = view_proj;
  for (const Primitive& prim : scene_->scene().primitives) {
    if (prim.index_count == 0) continue;
    VkDescriptorSet ms = scene_->material_set(prim.material);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, GBUF_SET_MATERIAL, 1, &ms,
                            0, nullptr);
    push.material = uint32_t(prim.material);
    vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(push), &push);
    vkCmdDrawIndexed(cb, prim.index_count, 1, prim.first_index, 0, 0);
  }
  vkCmdEndRenderPass(cb);
}

}  // namespace vsl
