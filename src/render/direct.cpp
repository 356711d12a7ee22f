#include "render/direct.h"

#include <algorithm>

#include "core/error.h"
#include "gpu/timer.h"
#include "scene/camera.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/accumulate.h"
#include "render/check.h"
#include "render/pass_util.h"
#include "gpu/kernel.h"
#include "shaders/shade_direct.comp.h"
#include "shared/config.h"
#include "render/shadow_pass.h"

namespace vsl {

RenderResult render_direct(Context& ctx, const Scene& scene, const RenderSettings& s, SceneGpu& gpu_scene,
                           GbufferPass& gbuffer, Image2D& accum) {
  RenderResult result;
  const uint32_t W = uint32_t(s.width), H = uint32_t(s.height);
  const auto& limits = ctx.properties().limits;
  if (W > limits.maxImageDimension2D || H > limits.maxImageDimension2D)
    fail("--res ", W, "x", H, " exceeds this device's limit of ", limits.maxImageDimension2D);
  if (uint32_t(s.shadow_resolution) > limits.maxImageDimension2D)
    fail("--shadow-res ", s.shadow_resolution, " exceeds this device's limit of ",
         limits.maxImageDimension2D);

  // Lights and their batches: as many views per batch as the memory budget
  // and the layer limit allow.
  std::vector<GpuLight> lights = build_direct_lights(scene, s.area_samples, s.env_samples, s.seed);
  const uint32_t max_layers = max_shadow_layers(ctx, s.shadow_resolution, s.shadow_memory);
  std::vector<GpuShadowView> views;
  std::vector<LightBatch> batches = make_batches(lights, max_layers, views);
  uint32_t layers_needed = 6;
  for (const LightBatch& b : batches) layers_needed = std::max(layers_needed, b.layer_count);
  result.stats.lights = lights.size();
  result.stats.shadow_maps = views.size();
  result.stats.batches = int(batches.size());

  Buffer light_buf(ctx, std::max<std::size_t>(lights.size(), 1) * sizeof(GpuLight),
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  light_buf.write(lights.data(), lights.size() * sizeof(GpuLight));
  Buffer view_buf(ctx, std::max<std::size_t>(views.size(), 1) * sizeof(GpuShadowView),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  view_buf.write(views.data(), views.size() * sizeof(GpuShadowView));

  ShadowPass shadow(ctx, gpu_scene, uint32_t(s.shadow_resolution), layers_needed,
                    light_buf.handle(), view_buf.handle());
  if (s.shadow_cull) shadow.cull_with(lights, views);
  std::vector<Kernel::Binding> bindings = gbuffer_bindings();
  bindings.push_back({SHADE_BIND_ACCUM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
  bindings.push_back({SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  bindings.push_back({SHADE_BIND_SHADOW, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER});
  Specialization spec;
  spec.add(/* HAS_ANISOTROPY = */ scene.any_anisotropy() ? 1u : 0u);
  Kernel shade(ctx, spv_shade_direct_comp, sizeof(spv_shade_direct_comp), bindings, sizeof(shader::ShadePush), &spec);
  {
    DescriptorWriter w = shade.writer();
    write_gbuffer(w, gbuffer, gpu_scene.materials());
    w.storage_image(SHADE_BIND_ACCUM, accum.view())
        .buffer(SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, light_buf.handle())
        .sampled_image(SHADE_BIND_SHADOW, shadow.maps().view(), shadow.compare_sampler(),
                       VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
        .flush(ctx);
  }
  GpuTimer timer(ctx);

  AccumulateDesc desc;
  desc.shadow_resolution = uint32_t(s.shadow_resolution);
  desc.shade = [&](VkCommandBuffer cb, const shader::ShadePush& push, const VkRect2D& area, bool) {
    shade.dispatch(cb, &push, (area.extent.width + CONFIG_PIXEL_GROUP - 1) / CONFIG_PIXEL_GROUP,
                   (area.extent.height + CONFIG_PIXEL_GROUP - 1) / CONFIG_PIXEL_GROUP);
  };
  result.image = accumulate(ctx, scene, s, gbuffer, shadow, batches, accum, timer, result.stats, desc);
  if (s.check) {
    result.stats.nonfinite.emplace_back("gbuffer", nonfinite_gbuffer(ctx, gbuffer, render_area(s)));
    result.stats.nonfinite.emplace_back("shading", result.image.count_nonfinite());
  }
  return result;
}

}  // namespace vsl
