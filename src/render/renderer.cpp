#include "render/renderer.h"

#include <algorithm>

#include "core/error.h"
#include "core/progress.h"
#include "core/sampling.h"
#include "gpu/timer.h"
#include "scene/camera.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/readback.h"
#include "render/shade_pass.h"
#include "render/shadow_pass.h"

namespace vsl {

namespace {

// Compute writes of one dispatch are visible to the next one, and to copies.
void compute_barrier(VkCommandBuffer cb) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &b,
                       0, nullptr, 0, nullptr);
}

}  // namespace

RenderResult render_direct(Context& ctx, const Scene& scene, const RenderSettings& s) {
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
  std::vector<GpuLight> lights = build_direct_lights(scene, s.area_samples, s.seed);
  const std::size_t layer_bytes = std::size_t(s.shadow_resolution) * s.shadow_resolution * 4;
  uint32_t max_layers = uint32_t(std::min<std::size_t>(
      {std::size_t(limits.maxImageArrayLayers), std::size_t(limits.maxFramebufferLayers),
       std::max<std::size_t>(6, s.shadow_memory / layer_bytes)}));
  std::vector<GpuShadowView> views;
  std::vector<LightBatch> batches = make_batches(lights, max_layers, views);
  uint32_t layers_needed = 6;
  for (const LightBatch& b : batches) layers_needed = std::max(layers_needed, b.layer_count);
  result.stats.lights = lights.size();
  result.stats.shadow_maps = views.size();
  result.stats.batches = int(batches.size());

  SceneGpu gpu_scene(ctx, scene);
  Buffer light_buf(ctx, std::max<std::size_t>(lights.size(), 1) * sizeof(GpuLight),
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  light_buf.write(lights.data(), lights.size() * sizeof(GpuLight));
  Buffer view_buf(ctx, std::max<std::size_t>(views.size(), 1) * sizeof(GpuShadowView),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  view_buf.write(views.data(), views.size() * sizeof(GpuShadowView));

  GbufferPass gbuffer(ctx, gpu_scene, W, H);
  ShadowPass shadow(ctx, gpu_scene, uint32_t(s.shadow_resolution), layers_needed,
                    light_buf.handle(), view_buf.handle());
  ImageDesc ad;
  ad.width = W;
  ad.height = H;
  ad.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image2D accum(ctx, ad);
  ShadePass shade(ctx, scene, gbuffer, shadow, accum, light_buf.handle(), gpu_scene.materials());
  GpuTimer timer(ctx);

  const Camera& cam = scene.cameras.empty() ? default_camera(scene.bounds) : scene.cameras[0];
  if (batches.empty()) batches.push_back(LightBatch{});  // emission only
  Progress progress("render: batch", long(batches.size()), s.quiet);
  for (std::size_t bi = 0; bi < batches.size(); ++bi) {
    const LightBatch& batch = batches[bi];
    ctx.submit_and_wait([&](VkCommandBuffer cb) {
      timer.reset(cb);
      if (bi == 0) {
        transition(cb, accum, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                   VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_TRANSFER_WRITE_BIT);
        VkClearColorValue zero{};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cb, accum.handle(), VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
        VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                             0, 1, &b, 0, nullptr, 0, nullptr);
      }
      timer.begin(cb, "shadow_maps");
      shadow.record(cb, batch.first_view, batch.view_count);
      timer.end(cb);
      for (int sample = 0; sample < s.spp; ++sample) {
        const glm::vec2 jitter = pixel_jitter(uint32_t(sample), uint32_t(s.spp), s.seed);
        timer.begin(cb, "gbuffer");
        gbuffer.record(cb, camera_view_proj(cam, s.width, s.height, jitter));
        timer.end(cb);
        shader::ShadePush push{};
        push.camera = glm::vec4(cam.position, 1.0f / float(s.spp));
        push.first_light = batch.first_light;
        push.light_count = batch.light_count;
        push.add_emission = bi == 0 ? 1u : 0u;
        push.width = W;
        push.height = H;
        push.shadow_resolution = uint32_t(s.shadow_resolution);
        push.normal_offset = s.normal_offset;
        timer.begin(cb, "shading");
        shade.record(cb, push);
        timer.end(cb);
        compute_barrier(cb);
      }
    });
    for (const auto& [stage, t] : timer.collect()) result.stats.add_time(stage, t);
    progress.update(long(bi + 1));
  }
  progress.finish();

  result.image = read_back(ctx, accum);
  return result;
}

}  // namespace vsl
