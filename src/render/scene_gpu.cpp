#include "render/scene_gpu.h"

#include <algorithm>

#include "gpu/check.h"
#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "render/upload.h"
#include "shared/types.h"

namespace vsl {

namespace {

shader::GpuTextureRef gpu_ref(const TextureRef& r) {
  shader::GpuTextureRef g;
  g.u = glm::vec4(r.row_u, float(r.texcoord));
  g.v = glm::vec4(r.row_v, r.present() ? 1.0f : 0.0f);
  return g;
}

VkSamplerAddressMode address_mode(Wrap w) {
  switch (w) {
    case Wrap::Clamp: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case Wrap::Mirror: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case Wrap::Repeat: break;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

}  // namespace

SceneGpu::SceneGpu(Context& ctx, const Scene& scene, float shadow_simplify) : scene_(&scene) {
  // The triangles in the shadow clusters' order (each primitive's range
  // is kept, so the G-buffer draws them as before).
  ShadowClusters sorted = build_shadow_clusters(scene, shadow_simplify);
  clusters_ = std::move(sorted.clusters);
  shadow_primitives_ = std::move(sorted.shadow_primitives);
  shadow_triangles_ = sorted.shadow_indices.size() / 3;
  if (shadow_simplify > 0.0f)
    shadow_indices_ = upload_buffer(ctx, sorted.shadow_indices.data(), sorted.shadow_indices.size() * sizeof(uint32_t),
                                    VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  vertices_ = upload_buffer(ctx, sorted.vertices.data(), sorted.vertices.size() * sizeof(Vertex),
                            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = upload_buffer(ctx, sorted.indices.data(), sorted.indices.size() * sizeof(uint32_t),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

  std::vector<shader::GpuMaterial> mats;
  for (const Material& m : scene.materials) {
    shader::GpuMaterial g{};
    g.base_color = m.base_color;
    g.emission = glm::vec4(m.emission, m.double_sided ? 1.0f : 0.0f);
    g.params = glm::vec4(m.metallic, m.roughness, m.anisotropy_strength, m.anisotropy_rotation);
    g.specular = glm::vec4(m.specular_color, m.specular);
    // BLEND is rendered as MASK at 0.5 (README), as the ray paths do.
    const float cutoff = m.alpha_mode == AlphaMode::Mask ? m.alpha_cutoff : m.alpha_mode == AlphaMode::Blend ? 0.5f : -1.0f;
    g.extra = glm::vec4(m.ior, cutoff, m.normal_scale, 0.0f);
    g.base_tex = gpu_ref(m.base_color_texture);
    g.mr_tex = gpu_ref(m.metallic_roughness_texture);
    g.normal_tex = gpu_ref(m.normal_texture);
    g.emissive_tex = gpu_ref(m.emissive_texture);
    mats.push_back(g);
  }
  materials_ = upload_buffer(ctx, mats.data(), mats.size() * sizeof(shader::GpuMaterial),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  // Each texture in the formats its roles read it in.
  std::vector<bool> as_srgb(scene.textures.size(), false), as_linear(scene.textures.size(), false);
  for (const Material& m : scene.materials) {
    for (const TextureRef* r : {&m.base_color_texture, &m.emissive_texture})
      if (r->present()) as_srgb[std::size_t(r->texture)] = true;
    for (const TextureRef* r : {&m.metallic_roughness_texture, &m.normal_texture})
      if (r->present()) as_linear[std::size_t(r->texture)] = true;
  }
  srgb_.resize(scene.textures.size());
  linear_.resize(scene.textures.size());
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    if (as_srgb[i]) srgb_[i] = upload_rgba8(ctx, t.rgba8.data(), t.width, t.height, VK_FORMAT_R8G8B8A8_SRGB);
    if (as_linear[i]) linear_[i] = upload_rgba8(ctx, t.rgba8.data(), t.width, t.height, VK_FORMAT_R8G8B8A8_UNORM);
  }
  const uint8_t white[4] = {255, 255, 255, 255};
  white_srgb_ = upload_rgba8(ctx, white, 1, 1, VK_FORMAT_R8G8B8A8_SRGB);
  white_linear_ = upload_rgba8(ctx, white, 1, 1, VK_FORMAT_R8G8B8A8_UNORM);

  auto sampler = [&](Wrap s, Wrap t) -> VkSampler {
    auto it = samplers_.find({s, t});
    if (it != samplers_.end()) return it->second;
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = VK_FILTER_LINEAR;
    si.minFilter = VK_FILTER_LINEAR;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = address_mode(s);
    si.addressModeV = address_mode(t);
    si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    si.maxLod = 0.0f;
    VkSampler v;
    VK_CHECK(vkCreateSampler(ctx.device(), &si, nullptr, &v));
    return samplers_.emplace(std::make_pair(s, t), Sampler(ctx.device(), v)).first->second;
  };

  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (uint32_t b = 0; b < GBUF_TEXTURE_COUNT; ++b)
    bindings.push_back({b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  material_layout_ = make_set_layout(ctx, bindings);
  const uint32_t n = uint32_t(scene.materials.size());
  pool_ = make_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, GBUF_TEXTURE_COUNT * n}}, n);
  for (const Material& m : scene.materials) {
    VkDescriptorSet set = allocate_set(ctx, pool_, material_layout_);
    DescriptorWriter w(set);
    const std::pair<uint32_t, const TextureRef*> slots[] = {{GBUF_BIND_BASE_TEXTURE, &m.base_color_texture},
                                                            {GBUF_BIND_MR_TEXTURE, &m.metallic_roughness_texture},
                                                            {GBUF_BIND_NORMAL_TEXTURE, &m.normal_texture},
                                                            {GBUF_BIND_EMISSIVE_TEXTURE, &m.emissive_texture}};
    for (const auto& [binding, ref] : slots) {
      const bool srgb = binding == GBUF_BIND_BASE_TEXTURE || binding == GBUF_BIND_EMISSIVE_TEXTURE;
      if (ref->present()) {
        const Texture& t = scene.textures[std::size_t(ref->texture)];
        const Image2D& img = srgb ? srgb_[std::size_t(ref->texture)] : linear_[std::size_t(ref->texture)];
        w.sampled_image(binding, img.view(), sampler(t.wrap_s, t.wrap_t), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
      } else {
        w.sampled_image(binding, (srgb ? white_srgb_ : white_linear_).view(), sampler(Wrap::Repeat, Wrap::Repeat),
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
      }
    }
    w.flush(ctx);
    material_sets_.push_back(set);
  }
}

}  // namespace vsl
