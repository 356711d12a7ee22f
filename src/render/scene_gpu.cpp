#include "render/scene_gpu.h"

#include "gpu/check.h"
#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "render/upload.h"
#include "shared/types.h"

namespace vsl {

SceneGpu::SceneGpu(Context& ctx, const Scene& scene) : scene_(&scene) {
  vertices_ = upload_buffer(ctx, scene.vertices.data(), scene.vertices.size() * sizeof(Vertex),
                            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = upload_buffer(ctx, scene.indices.data(), scene.indices.size() * sizeof(uint32_t),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

  std::vector<shader::GpuMaterial> mats;
  for (const Material& m : scene.materials) {
    shader::GpuMaterial g{};
    g.base_color = m.base_color;
    g.emission = glm::vec4(m.emission, m.double_sided ? 1.0f : 0.0f);
    g.params = glm::vec4(m.metallic, m.roughness, m.anisotropy_strength, m.anisotropy_rotation);
    g.specular = glm::vec4(m.specular_color, m.specular);
    g.extra = glm::vec4(m.ior, m.base_color_texture >= 0 ? 1.0f : 0.0f, 0.0f, 0.0f);
    mats.push_back(g);
  }
  materials_ = upload_buffer(ctx, mats.data(), mats.size() * sizeof(shader::GpuMaterial),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  for (const Texture& t : scene.textures)
    textures_.push_back(upload_rgba8(ctx, t.rgba8.data(), t.width, t.height, VK_FORMAT_R8G8B8A8_SRGB));
  const uint8_t white[4] = {255, 255, 255, 255};
  white_ = upload_rgba8(ctx, white, 1, 1, VK_FORMAT_R8G8B8A8_SRGB);

  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = VK_FILTER_LINEAR;
  si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  si.maxLod = 0.0f;
  VkSampler s;
  VK_CHECK(vkCreateSampler(ctx.device(), &si, nullptr, &s));
  sampler_ = Sampler(ctx.device(), s);

  material_layout_ = make_set_layout(
      ctx, {{GBUF_BIND_BASE_TEXTURE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
  const uint32_t n = uint32_t(scene.materials.size());
  pool_ = make_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, n}}, n);
  for (const Material& m : scene.materials) {
    VkDescriptorSet set = allocate_set(ctx, pool_, material_layout_);
    const Image2D& img = m.base_color_texture >= 0 ? textures_[m.base_color_texture] : white_;
    DescriptorWriter(set)
        .sampled_image(GBUF_BIND_BASE_TEXTURE, img.view(), sampler_,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
        .flush(ctx);
    material_sets_.push_back(set);
  }
}

}  // namespace vsl
