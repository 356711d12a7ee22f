#include "render/rows.h"
#include "shared/config.h"

#include <algorithm>

#include "core/error.h"
#include "core/progress.h"
#include "core/sampling.h"
#include "gpu/context.h"
#include "gpu/kernel.h"
#include "gpu/timer.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/pass_util.h"
#include "render/scene_gpu.h"
#include "render/shadow_pass.h"
#include "scene/camera.h"
#include "shaders/rows_eval.comp.h"
#include "shaders/rows_setup.comp.h"

namespace vsl {

ReducedMatrix rows_on_gpu(Context& ctx, const Scene& scene, const SceneGpu& gpu_scene, GbufferPass& gbuffer,
                          GpuTimer& timer, VkBuffer light_buffer, std::uint32_t N,
                          const std::vector<glm::uvec2>& pix, const RenderSettings& s, RenderStats& st) {
  const auto& limits = ctx.properties().limits;
  const uint32_t res = uint32_t(s.light_shadow_resolution);
  const Camera cam = active_camera(scene);
  const glm::vec4 scene_sphere(scene.bounds.center(), shadow_radius(scene));
  const uint32_t R = uint32_t(pix.size());
  const uint32_t max_layers = max_shadow_layers(ctx, int(res), s.shadow_memory);
  // Rows per batch: as many cube maps as the shadow budget holds, and as
  // many matrix rows as one storage buffer can address.
  const std::size_t row_bytes = std::size_t(N) * sizeof(glm::vec4);
  if (row_bytes > limits.maxStorageBufferRange)
    fail("--lights ", s.lights, ": one row of the reduced matrix (", N, " lights) exceeds this device's storage-buffer limit");
  const uint32_t batch_rows = std::max(1u, std::min({R, max_layers / 6, uint32_t(limits.maxStorageBufferRange / row_bytes)}));
  Buffer pix_buf(ctx, R * sizeof(glm::uvec2), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  pix_buf.write(pix.data(), R * sizeof(glm::uvec2));
  Buffer row_lights(ctx, R * sizeof(GpuLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  std::vector<GpuShadowView> views;
  for (uint32_t i = 0; i < R; ++i)
    for (uint32_t f = 0; f < 6; ++f) views.push_back({i, f, 6 * (i % batch_rows) + f, 0});
  Buffer view_buf(ctx, views.size() * sizeof(GpuShadowView), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  view_buf.write(views.data(), views.size() * sizeof(GpuShadowView));
  Buffer matrix(ctx, std::max<std::size_t>(std::size_t(batch_rows) * row_bytes, 16), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                true);
  ReducedMatrix m;
  m.rows = R;
  m.cols = N;
  m.rgb.resize(std::size_t(R) * N);

  ShadowPass row_shadow(ctx, gpu_scene, res, 6 * batch_rows, row_lights.handle(), view_buf.handle());
  Kernel setup(ctx, spv_rows_setup_comp, sizeof(spv_rows_setup_comp),
               {{GBUF_POSITION, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {GBUF_GEOMETRIC, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                {ROWS_BIND_PIXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, {ROWS_BIND_ROW_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
               sizeof(shader::RowPush));
  setup.writer()
      .storage_image(GBUF_POSITION, gbuffer.image(GBUF_POSITION).view())
      .storage_image(GBUF_GEOMETRIC, gbuffer.image(GBUF_GEOMETRIC).view())
      .buffer(ROWS_BIND_PIXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, pix_buf.handle())
      .buffer(ROWS_BIND_ROW_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, row_lights.handle())
      .flush(ctx);
  std::vector<Kernel::Binding> eb = gbuffer_bindings();
  eb.push_back({SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  eb.push_back({SHADE_BIND_SHADOW, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER});
  eb.push_back({ROWS_BIND_PIXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  eb.push_back({ROWS_BIND_MATRIX, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  eb.push_back({ROWS_BIND_ROW_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  Specialization spec = many_light_specialization(scene, s);
  Kernel eval(ctx, spv_rows_eval_comp, sizeof(spv_rows_eval_comp), eb, sizeof(shader::RowPush), &spec);
  {
    DescriptorWriter w = eval.writer();
    write_gbuffer(w, gbuffer, gpu_scene.materials());
    w.buffer(SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, light_buffer)
        .sampled_image(SHADE_BIND_SHADOW, row_shadow.maps().view(), row_shadow.compare_sampler(),
                       VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
        .buffer(ROWS_BIND_PIXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, pix_buf.handle())
        .buffer(ROWS_BIND_MATRIX, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, matrix.handle())
        .buffer(ROWS_BIND_ROW_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, row_lights.handle())
        .flush(ctx);
  }
  shader::RowPush rp{};
  rp.camera = glm::vec4(cam.position, 0.0f);
  rp.scene = scene_sphere;
  rp.row_count = R;
  rp.batch_rows = batch_rows;
  rp.light_count = N;
  rp.shadow_resolution = res;
  rp.normal_offset = s.normal_offset;
  rp.seed = uint32_t(s.seed);
  rp.clamp_max = s.clamp;
  rp.vsl_multiplier = s.vsl_samples;
  const uint32_t row_batches = (R + batch_rows - 1) / batch_rows;
  Progress progress("render: rows", long(row_batches), s.quiet);
  for (uint32_t b = 0; b < row_batches; ++b) {
    ctx.submit_and_wait([&](VkCommandBuffer cb) {
      timer.reset(cb);
      if (b == 0) {
        timer.begin(cb, "gbuffer");
        gbuffer.record(cb, camera_view_proj(cam, s.width, s.height, gbuffer_jitter(s, 0)));
        timer.end(cb);
        setup.dispatch(cb, &rp, (R + CONFIG_ITEM_GROUP - 1) / CONFIG_ITEM_GROUP);
        memory_barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                       VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_ACCESS_SHADER_READ_BIT);
      }
      rp.first_row = b * batch_rows;
      const uint32_t n_rows = std::min(batch_rows, R - rp.first_row);
      timer.begin(cb, "rows");
      row_shadow.record(cb, rp.first_row * 6, n_rows * 6, n_rows * 6);
      eval.dispatch(cb, &rp, (N + CONFIG_ITEM_GROUP - 1) / CONFIG_ITEM_GROUP, n_rows);
      timer.end(cb);
      // The next batch's shadow pass overwrites the maps this one read.
      memory_barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                     VK_ACCESS_HOST_READ_BIT);
    });
    for (const auto& [stage, sec] : timer.collect()) st.add_time(stage, sec);
    const auto* src = static_cast<const glm::vec4*>(matrix.mapped());
    const std::size_t first = std::size_t(b) * batch_rows * N;
    const std::size_t count = std::size_t(std::min(batch_rows, R - b * batch_rows)) * N;
    for (std::size_t k = 0; k < count; ++k) m.rgb[first + k] = glm::vec3(src[k]);
    progress.update(long(b + 1));
  }
  progress.finish();
  return m;
}

}  // namespace vsl
