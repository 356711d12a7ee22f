#include "render/columns.h"
#include "shared/config.h"
#include "shared/light_shadow.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/fullscreen_pass.h"
#include "gpu/kernel.h"
#include "render/accumulate.h"
#include "render/light_cull.h"
#include "render/pass_util.h"
#include "render/shadow_pass.h"
#include "shaders/shade_many.comp.h"
#include "shaders/shade_many.frag.h"

namespace vsl {

namespace {

// The uniform-buffer window the shading pass reads a batch's lights through
// (shaders/columns.glsl): as many records as the largest (VslLight) fits in
// maxUniformBufferRange, at most 512, and the step in lights at which all
// three records' offsets meet minUniformBufferOffsetAlignment.
struct LightWindow {
  uint32_t lights = 0;  // records per window
  uint32_t step = 1;    // a window starts on a multiple of this many lights
};

static_assert(SHADE_BIND_LIGHTS < SHADE_BIND_SHADOW_INFO && SHADE_BIND_SHADOW_INFO < SHADE_BIND_LIGHT_EVALS,
              "the dynamic offsets below are in this order");
static_assert(sizeof(shader::VslLight) % 32 == 0 && sizeof(GpuLight) % 32 == 0 &&
              sizeof(shader::PackedLightEval) % 32 == 0 && sizeof(shader::VslLight) >= sizeof(shader::PackedLightEval));

LightWindow light_window(const VkPhysicalDeviceLimits& limits) {
  LightWindow w;
  w.lights = std::min<uint32_t>(512, limits.maxUniformBufferRange / uint32_t(sizeof(shader::VslLight)));
  // Each record's size is a multiple of 32 bytes (128, 64, 64).
  const uint32_t align = uint32_t(std::max<VkDeviceSize>(1, limits.minUniformBufferOffsetAlignment));
  w.step = align / std::gcd(align, 32u);
  if (w.lights < w.step + 1) fail("device: maxUniformBufferRange ", limits.maxUniformBufferRange,
                                  " holds too few lights for the columns pass");
  return w;
}

template <class T>
Buffer uniform_records(Context& ctx, const std::vector<T>& v, const LightWindow& w, VkBufferUsageFlags extra = 0) {
  // A window may start at any step up to the last light: room for it past the end.
  Buffer b(ctx, (v.size() + w.lights) * sizeof(T), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | extra, true);
  b.write(v.data(), v.size() * sizeof(T));
  return b;
}

// The frame light_shadow_placement places a scene's lights' maps by.
glm::vec4 light_shadow_frame(const Scene& scene) {
  return glm::vec4(scene.bounds.center(), float(CONFIG_LIGHT_LIFT) * shadow_radius(scene));
}

// The shading pass's constants: the method's and the scene's, and the window.
Specialization column_specialization(Context& ctx, const Scene& scene, const RenderSettings& s) {
  Specialization spec = many_light_specialization(scene, s);
  spec.add(/* COLUMN_WINDOW = */ light_window(ctx.properties().limits).lights);
  return spec;
}

bool raster_columns(Context& ctx, const RenderSettings& s) {
  return s.columns_pass == ColumnsPass::Raster && FullscreenPass::supported(ctx);
}

std::vector<Kernel::Binding> column_bindings(bool raster) {
  std::vector<Kernel::Binding> sb = gbuffer_bindings();
  if (!raster) sb.push_back({SHADE_BIND_ACCUM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
  sb.push_back({SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC});
  sb.push_back({SHADE_BIND_SHADOW_INFO, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC});
  sb.push_back({SHADE_BIND_SHADOW, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER});
  sb.push_back({SHADE_BIND_LIGHT_EVALS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC});
  sb.push_back({SHADE_BIND_TILE_MASKS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  return sb;
}

}  // namespace

void precompile_columns(Context& ctx, const Scene& scene, const RenderSettings& s) {
  Specialization spec = column_specialization(ctx, scene, s);
  TileCull::precompile(ctx, &spec);
  const uint32_t push = uint32_t(sizeof(shader::ShadePush));
  if (raster_columns(ctx, s))
    FullscreenPass::precompile(ctx, spv_shade_many_frag, sizeof(spv_shade_many_frag), column_bindings(true), push,
                               &spec);
  else
    Kernel::precompile(ctx, spv_shade_many_comp, sizeof(spv_shade_many_comp), column_bindings(false), push, &spec);
}

GpuLight shadow_entry(const shader::VslLight& L, const Scene& scene, float weight, std::uint32_t index) {
  GpuLight g{};
  shader::light_shadow_placement(L, light_shadow_frame(scene), g);
  if (shader::light_kind(L) == VL_DIRECTIONAL) g.shadow.z = 1.01f * shadow_radius(scene);
  else cube_range(scene, glm::vec3(g.position), g);
  g.intensity = glm::vec4(weight, float(index), 0.0f, 0.0f);
  return g;
}

Image shade_columns(Context& ctx, const Scene& scene, const SceneGpu& gpu_scene, GbufferPass& gbuffer,
                    const Image2D& accum, GpuTimer& timer,
                    const std::vector<shader::VslLight>& lights, const std::vector<Representative>& reps,
                    const RenderSettings& s, RenderStats& st) {
  const uint32_t W = uint32_t(s.width), H = uint32_t(s.height);
  const uint32_t res = uint32_t(s.light_shadow_resolution);
  const std::size_t budget = s.shadow_memory;
  Specialization spec = column_specialization(ctx, scene, s);
  const LightWindow window = light_window(ctx.properties().limits);
  // Columns: the representatives, weighted.
  ColumnSet cols;
  for (const Representative& r : reps) {
    cols.lights.push_back(lights[r.light]);
    cols.shadows.push_back(shadow_entry(lights[r.light], scene, r.weight, r.light));
  }
  st.columns = cols.lights.size();
  std::vector<GpuShadowView> views;
  // A batch's lights fit one window wherever it starts (up to step - 1 lights before its first).
  std::vector<LightBatch> batches =
      make_batches(cols.shadows, max_shadow_layers(ctx, int(res), budget), views, window.lights - (window.step - 1));
  uint32_t layers_needed = 6;
  for (const LightBatch& b : batches) layers_needed = std::max(layers_needed, b.layer_count);
  st.lights = cols.lights.size();
  st.shadow_maps = views.size();
  st.batches = int(batches.size());

  Buffer col_lights = uniform_records(ctx, cols.lights, window);
  // Per-light work done once, not per pixel (shared/light.h, PackedLightEval).
  std::vector<shader::PackedLightEval> evals;
  evals.reserve(cols.lights.size());
  for (const shader::VslLight& L : cols.lights) evals.push_back(shader::pack_light_eval(shader::light_eval(L)));
  Buffer col_evals = uniform_records(ctx, evals, window);
  // The shadow pass reads the same entries as a storage buffer.
  Buffer col_shadows = uniform_records(ctx, cols.shadows, window, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  Buffer view_buf(ctx, std::max<std::size_t>(views.size(), 1) * sizeof(GpuShadowView), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                  true);
  view_buf.write(views.data(), views.size() * sizeof(GpuShadowView));
  ShadowPass shadow(ctx, gpu_scene, res, layers_needed, col_shadows.handle(), view_buf.handle());
  if (s.shadow_cull) shadow.cull_with(cols.shadows, views);

  // The Renderer's accumulation image has COLOR_ATTACHMENT usage wherever the raster pass is supported.
  const bool raster = raster_columns(ctx, s);
  const std::vector<Kernel::Binding> sb = column_bindings(raster);
  const TileCull cull(ctx, gbuffer, gpu_scene.materials(), W, H, window.lights, col_lights.handle(), &spec);
  std::optional<Kernel> kernel;
  std::optional<FullscreenPass> fullscreen;
  if (raster)
    fullscreen.emplace(ctx, spv_shade_many_frag, sizeof(spv_shade_many_frag), sb, uint32_t(sizeof(shader::ShadePush)),
                       &spec, accum.view(), W, H);
  else
    kernel.emplace(ctx, spv_shade_many_comp, sizeof(spv_shade_many_comp), sb, uint32_t(sizeof(shader::ShadePush)), &spec);
  {
    DescriptorWriter w = raster ? fullscreen->writer() : kernel->writer();
    write_gbuffer(w, gbuffer, gpu_scene.materials());
    if (!raster) w.storage_image(SHADE_BIND_ACCUM, accum.view());
    const auto dyn = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    w.buffer(SHADE_BIND_LIGHTS, dyn, col_lights.handle(), window.lights * sizeof(shader::VslLight))
        .buffer(SHADE_BIND_SHADOW_INFO, dyn, col_shadows.handle(), window.lights * sizeof(GpuLight))
        .sampled_image(SHADE_BIND_SHADOW, shadow.maps().view(), shadow.compare_sampler(),
                       VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
        .buffer(SHADE_BIND_LIGHT_EVALS, dyn, col_evals.handle(), window.lights * sizeof(shader::PackedLightEval))
        .buffer(SHADE_BIND_TILE_MASKS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cull.masks().handle())
        .flush(ctx);
  }

  AccumulateDesc desc;
  desc.progress_label = "render: columns";
  desc.shade_stage = "columns";
  desc.shadow_resolution = res;
  desc.add_emission = !s.indirect_only;  // emitters seen directly are not indirect light
  const glm::vec4 light_frame = light_shadow_frame(scene);
  desc.shade = [&](VkCommandBuffer cb, const shader::ShadePush& batch_push, const VkRect2D& area, bool new_gbuffer) {
    const uint32_t w = area.extent.width, h = area.extent.height;
    // The window starts at the batch's first light rounded down to a step;
    // the shader indexes it from there. Offsets in binding order (7, 10, 14).
    shader::ShadePush push = batch_push;
    const uint32_t base = push.first_light / window.step * window.step;
    push.first_light -= base;
    push.tiles_x = cull.tiles_x();
    push.light_frame = light_frame;
    push.area_w = w, push.area_h = h;
    const std::vector<uint32_t> offsets = {uint32_t(base * sizeof(shader::VslLight)), uint32_t(base * sizeof(GpuLight)),
                                           uint32_t(base * sizeof(shader::PackedLightEval))};
    cull.record(cb, push, offsets[0], s.light_cull, new_gbuffer);  // the same lights window
    if (raster) fullscreen->record(cb, &push, area, offsets);
    else kernel->dispatch(cb, &push, offsets, (w + CONFIG_PIXEL_GROUP - 1) / CONFIG_PIXEL_GROUP,
                          (h + CONFIG_PIXEL_GROUP - 1) / CONFIG_PIXEL_GROUP);
  };
  Image image = accumulate(ctx, scene, s, gbuffer, shadow, batches, accum, timer, st, desc);
  st.tile_light_pairs_kept += cull.pairs_kept();
  st.tile_light_pairs += cull.pairs();
  st.tile_light_pairs_cone_only += cull.pairs_cone_only();
  return image;
}

}  // namespace vsl
