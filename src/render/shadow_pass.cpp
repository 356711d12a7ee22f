#include "render/shadow_pass.h"

#include <cstddef>

#include "core/error.h"
#include "gpu/check.h"
#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "gpu/render_pass.h"
#include "shaders/shadow.vert.h"
#include "shaders/shadow_alpha.frag.h"
#include "shaders/shadow_alpha.vert.h"
#include "shared/types.h"

namespace vsl {

namespace {

// The depth-only draw of shadow views: vertex positions only, no culling,
// reversed depth.
GraphicsDesc shadow_graphics_desc(VkShaderModule vert, VkPipelineLayout layout, VkRenderPass pass) {
  GraphicsDesc gd;
  gd.vert = vert;
  gd.layout = layout;
  gd.render_pass = pass;
  gd.vertex_stride = sizeof(Vertex);
  gd.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  gd.cull = VK_CULL_MODE_NONE;  // open geometry casts shadows from both sides
  // No slope-scaled raster bias: the receiver's normal offset of 1.5 texels
  // clears a planar surface's own depth under the 2x2 filter at every angle
  // (it needs 1.5 sin(theta)), while a slope bias pushes an occluder back by
  // up to a texel times tan(theta) and lets light through where a thin wall
  // meets a ceiling (in a zero-thickness room under a sun, a slope bias of 1.5
  // let 6x (VPL maps, 128 texels) to 28x (direct, 512) more light through).
  gd.depth_bias = false;
  gd.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
  return gd;
}

}  // namespace

ShadowPass::ShadowPass(Context& ctx, const SceneGpu& scene, uint32_t resolution, uint32_t layers,
                       VkBuffer lights, VkBuffer views)
    : scene_(&scene), resolution_(resolution), ctx_(&ctx) {
  maps_ = acquire_shadow_maps(ctx, resolution, layers);

  sampler_ = make_compare_sampler(ctx, VK_COMPARE_OP_GREATER_OR_EQUAL);  // reversed depth (shared/shadow.h)

  for (const Material& m : scene.scene().materials) cutouts_ = cutouts_ || m.alpha_mode != AlphaMode::Opaque;
  // The render pass, layouts and depth-only pipeline are the same for every
  // shadow pass: built once per Context (lavapipe compiles a pipeline in
  // milliseconds, and the viewer makes shadow passes every frame).
  compiled_ = std::static_pointer_cast<Compiled>(ctx.cached("shadow pass", [&]() -> std::shared_ptr<void> {
    auto c = std::make_shared<Compiled>();
    RenderPassDesc rd;
    rd.depth = VK_FORMAT_D32_SFLOAT;
    rd.store_depth = true;
    rd.depth_final = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    c->pass = make_render_pass(ctx, rd);
    c->set_layout = make_set_layout(
        ctx, {{SHADOW_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
              {SHADOW_BIND_VIEWS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
              {SHADOW_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    c->layout = make_pipeline_layout(ctx, {c->set_layout}, sizeof(shader::ShadowPush), VK_SHADER_STAGE_VERTEX_BIT);
    ShaderModule vert = make_shader(ctx, spv_shadow_vert, sizeof(spv_shadow_vert));
    c->pipeline = make_graphics_pipeline(ctx, shadow_graphics_desc(vert, c->layout, c->pass));
    return c;
  }));
  layers_ = layers;
  pool_ = make_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3}}, 1);
  set_ = allocate_set(ctx, pool_, compiled_->set_layout);
  DescriptorWriter(set_)
      .buffer(SHADOW_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights)
      .buffer(SHADOW_BIND_VIEWS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, views)
      .buffer(SHADOW_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, scene.materials())
      .flush(ctx);

  if (cutouts_) {
    alpha_layout_ = make_pipeline_layout(ctx, {compiled_->set_layout, scene.material_set_layout()},
                                         sizeof(shader::ShadowPush), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
    ShaderModule avert = make_shader(ctx, spv_shadow_alpha_vert, sizeof(spv_shadow_alpha_vert));
    ShaderModule afrag = make_shader(ctx, spv_shadow_alpha_frag, sizeof(spv_shadow_alpha_frag));
    GraphicsDesc ad = shadow_graphics_desc(avert, alpha_layout_, compiled_->pass);
    ad.vert = avert;
    ad.frag = afrag;
    ad.layout = alpha_layout_;
    ad.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
                     {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
                     {4, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv1))},
                     {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, color))}};
    alpha_pipeline_ = make_graphics_pipeline(ctx, ad);
  }
}

void ShadowPass::cull_with(std::vector<GpuLight> lights, std::vector<GpuShadowView> views) {
  host_lights_ = std::move(lights);
  host_views_ = std::move(views);
  culling_ = true;
}

namespace {

struct Run {
  uint32_t first_index, index_count, view;
};

}  // namespace

void ShadowPass::record(VkCommandBuffer cb, uint32_t first_view, uint32_t view_count, uint32_t layers) {
  if (layers < 1 || layers > layers_) fail("shadow pass: ", layers, " layers asked of an array of ", layers_);
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  for (const auto& [n, fb] : framebuffers_)
    if (n == layers) framebuffer = fb;
  if (!framebuffer) {
    framebuffers_.emplace_back(layers, make_framebuffer(*ctx_, compiled_->pass, {maps_->view()}, resolution_,
                                                        resolution_, layers));
    framebuffer = framebuffers_.back().second;
  }
  VkClearValue clear{};
  clear.depthStencil = {0.0f, 0};  // reversed depth: 0 is infinitely far
  begin_pass(cb, compiled_->pass, framebuffer, resolution_, resolution_, {clear});
  const Scene& scene = scene_->scene();
  const std::vector<Primitive>& prims = scene_->shadow_primitives();
  triangles_drawn_ = 0;
  if (view_count > 0 && scene_->shadow_triangle_count() > 0) {
    VkDeviceSize offset = 0;
    VkBuffer vb = scene_->vertices();
    vkCmdBindVertexBuffers(cb, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cb, scene_->shadow_indices(), 0, VK_INDEX_TYPE_UINT32);
    shader::ShadowPush push{first_view, resolution_, 0, 0};
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, compiled_->pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, compiled_->layout, 0, 1, &set_, 0, nullptr);
    vkCmdPushConstants(cb, compiled_->layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);

    // Per primitive, the runs of index buffer each view draws: the whole
    // primitive, or (culling) its surviving clusters merged where adjacent.
    std::vector<std::vector<Run>> runs(prims.size());
    if (culling_) {
      const std::vector<ShadowCluster>& clusters = scene_->clusters();
      for (uint32_t v = 0; v < view_count; ++v) {
        const GpuShadowView& view = host_views_[first_view + v];
        const GpuLight& light = host_lights_[view.light];
        for (const ShadowCluster& c : clusters) {
          if (!cluster_in_view(c, light, view.face)) continue;
          std::vector<Run>& r = runs[std::size_t(c.primitive)];
          if (!r.empty() && r.back().view == v && r.back().first_index + r.back().index_count == c.first_index)
            r.back().index_count += c.index_count;
          else
            r.push_back({c.first_index, c.index_count, v});
        }
      }
    } else {
      for (std::size_t p = 0; p < prims.size(); ++p)
        if (prims[p].index_count > 0) runs[p].push_back({prims[p].first_index, prims[p].index_count, ~0u});
    }
    // Draw commands: opaque primitives first (one pipeline), then each
    // cut-out primitive with its material's textures.
    std::vector<VkDrawIndexedIndirectCommand> cmds;
    struct Group {
      int primitive;  // -1: every opaque primitive
      std::size_t first, count;
    };
    std::vector<Group> groups;
    auto add_runs = [&](std::size_t p) {
      for (const Run& r : runs[p]) {
        const uint32_t instances = r.view == ~0u ? view_count : 1;
        cmds.push_back({r.index_count, instances, r.first_index, 0, r.view == ~0u ? 0u : r.view});
        triangles_drawn_ += std::uint64_t(r.index_count / 3) * instances;
      }
    };
    groups.push_back({-1, 0, 0});
    for (std::size_t p = 0; p < prims.size(); ++p)
      if (scene.materials[std::size_t(prims[p].material)].alpha_mode == AlphaMode::Opaque) add_runs(p);
    groups.back().count = cmds.size();
    for (std::size_t p = 0; p < prims.size(); ++p) {
      if (scene.materials[std::size_t(prims[p].material)].alpha_mode == AlphaMode::Opaque || runs[p].empty())
        continue;
      groups.push_back({int(p), cmds.size(), 0});
      add_runs(p);
      groups.back().count = cmds.size() - groups.back().first;
    }
    const bool indirect = ctx_->indirect_draws() && culling_;
    if (indirect) {
      const std::size_t bytes = std::max<std::size_t>(cmds.size(), 1) * sizeof(VkDrawIndexedIndirectCommand);
      if (commands_.size() < bytes) commands_ = Buffer(*ctx_, bytes + bytes / 2, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, true);
      commands_.write(cmds.data(), cmds.size() * sizeof(VkDrawIndexedIndirectCommand));
    }
    const uint32_t max_draws = std::max(1u, ctx_->properties().limits.maxDrawIndirectCount);
    auto issue = [&](const Group& g) {
      if (indirect) {
        for (std::size_t k = 0; k < g.count; k += max_draws)
          vkCmdDrawIndexedIndirect(cb, commands_.handle(), (g.first + k) * sizeof(VkDrawIndexedIndirectCommand),
                                   uint32_t(std::min<std::size_t>(max_draws, g.count - k)),
                                   sizeof(VkDrawIndexedIndirectCommand));
      } else {
        for (std::size_t k = g.first; k < g.first + g.count; ++k)
          vkCmdDrawIndexed(cb, cmds[k].indexCount, cmds[k].instanceCount, cmds[k].firstIndex, 0, cmds[k].firstInstance);
      }
    };
    issue(groups[0]);
    if (groups.size() > 1) {
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, alpha_pipeline_);
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, alpha_layout_, 0, 1, &set_, 0, nullptr);
      for (std::size_t gi = 1; gi < groups.size(); ++gi) {
        const int p = groups[gi].primitive;
        const int material = prims[std::size_t(p)].material;
        VkDescriptorSet ms = scene_->material_set(material);
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, alpha_layout_, 1, 1, &ms, 0, nullptr);
        push.material = uint32_t(material);
        vkCmdPushConstants(cb, alpha_layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(push), &push);
        issue(groups[gi]);
      }
    }
  }
  vkCmdEndRenderPass(cb);
}

}  // namespace vsl
