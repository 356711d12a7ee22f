#include "render/accumulate.h"

#include <algorithm>

#include "core/progress.h"
#include "core/sampling.h"
#include "render/pass_util.h"
#include "render/readback.h"
#include "scene/camera.h"
#include "shared/random.h"
#include "shared/types.h"

namespace vsl {

VkRect2D render_area(const RenderSettings& s) {
  const PixelRect r = crop_rect(s);
  return {{r.x0, r.y0}, {uint32_t(r.width()), uint32_t(r.height())}};
}

// The area's 8x8 tiles whole, within the image: the G-buffer is drawn over
// them, so that a tile at a --crop window's edge has the receivers (and so
// the light-culling masks, shared/tile_cull.h) the whole image's tile has,
// and a window's pixels come out bit for bit as in the whole image.
VkRect2D tile_aligned(const VkRect2D& a, uint32_t width, uint32_t height) {
  const uint32_t x0 = uint32_t(a.offset.x) / TILE_SIZE * TILE_SIZE, y0 = uint32_t(a.offset.y) / TILE_SIZE * TILE_SIZE;
  const uint32_t x1 = std::min(width, (uint32_t(a.offset.x) + a.extent.width + TILE_SIZE - 1) / TILE_SIZE * TILE_SIZE);
  const uint32_t y1 = std::min(height, (uint32_t(a.offset.y) + a.extent.height + TILE_SIZE - 1) / TILE_SIZE * TILE_SIZE);
  return {{int32_t(x0), int32_t(y0)}, {x1 - x0, y1 - y0}};
}

Image accumulate(Context& ctx, const Scene& scene, const RenderSettings& s, GbufferPass& gbuffer, ShadowPass& shadow,
                 std::vector<LightBatch> batches, const Image2D& accum, GpuTimer& timer, RenderStats& stats,
                 const AccumulateDesc& desc) {
  const uint32_t W = uint32_t(s.width), H = uint32_t(s.height);
  const Camera cam = active_camera(scene);
  const VkRect2D area = render_area(s);
  const VkRect2D gbuffer_area = tile_aligned(area, W, H);
  if (batches.empty()) batches.push_back(LightBatch{});  // emission only
  Progress progress(desc.progress_label, long(batches.size()), s.quiet);
  for (std::size_t bi = 0; bi < batches.size(); ++bi) {
    const LightBatch& batch = batches[bi];
    ctx.submit_and_wait([&](VkCommandBuffer cb) {
      timer.reset(cb);
      if (bi == 0) {
        transition(cb, accum, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                   VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
        VkClearColorValue zero{};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cb, accum.handle(), VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
        // Shading adds into it from a compute pass or by blending.
        memory_barrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                           VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
      }
      timer.begin(cb, "shadow_maps");
      shadow.record(cb, batch.first_view, batch.view_count, batch.layer_count);
      timer.end(cb);
      for (int sample = 0; sample < s.spp; ++sample) {
        // With one sample the first batch's G-buffer serves every batch (no
        // pass between writes it); with more, each batch redraws each
        // sample's jittered one.
        const bool redraw = bi == 0 || s.spp > 1;
        if (redraw) {
          timer.begin(cb, "gbuffer");
          gbuffer.record(cb, camera_view_proj(cam, s.width, s.height, gbuffer_jitter(s, sample)), gbuffer_area);
          timer.end(cb);
        }
        shader::ShadePush push{};
        push.camera = glm::vec4(cam.position, 1.0f / float(s.spp));
        push.first_light = batch.first_light;
        push.light_count = batch.light_count;
        push.add_emission = bi == 0 && desc.add_emission ? 1u : 0u;
        push.width = W;
        push.height = H;
        push.shadow_resolution = desc.shadow_resolution;
        push.normal_offset = s.normal_offset;
        // Each pass draws its own VSL sample streams (pass 0 keeps the seed's,
        // which the CPU gather reproduces), so --spp averages independent
        // quadratures as well as pixel positions.
        push.seed = sample == 0 ? uint32_t(s.seed) : shader::hash_combine(uint32_t(s.seed), uint32_t(sample));
        push.clamp_max = s.clamp;
        push.vsl_multiplier = s.vsl_samples;
        push.origin_x = uint32_t(area.offset.x), push.origin_y = uint32_t(area.offset.y);
        timer.begin(cb, desc.shade_stage);
        desc.shade(cb, push, area, redraw);
        timer.end(cb);
        // This sample's writes are seen by the next one, and by the readback.
        memory_barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT);
      }
    });
    for (const auto& [stage, t] : timer.collect()) stats.add_time(stage, t);
    stats.shadow_triangles += shadow.triangles_drawn();
    progress.update(long(bi + 1));
  }
  progress.finish();
  return read_back(ctx, accum, area);
}

}  // namespace vsl
