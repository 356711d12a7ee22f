#include "render/many_light.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/progress.h"
#include "core/random.h"
#include "core/sampling.h"
#include "gpu/kernel.h"
#include "gpu/timer.h"
#include "host/light_sources.h"
#include "host/light_tracer.h"
#include "host/mrcs.h"
#include "host/pack_light.h"
#include "host/radius.h"
#include "host/ray_scene.h"
#include "scene/camera.h"
#include "render/background.h"
#include "render/columns.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/accumulate.h"
#include "render/check.h"
#include "host/memory_budget.h"
#include "render/shadow_pass.h"
#include "shaders/rows_eval.comp.h"
#include "shaders/rows_setup.comp.h"
#include "shaders/shade_many.comp.h"

namespace vsl {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int method_constant(Method m) {
  switch (m) {
    case Method::Vpl: return METHOD_VPL;
    case Method::VplClamped: return METHOD_VPL_CLAMPED;
    default: return METHOD_VSL;
  }
}

}  // namespace

// Host stage: trace, size and pack the virtual lights.
std::vector<shader::VslLight> make_virtual_lights(const Scene& scene, const RenderSettings& s) {
  const RayScene rays(scene);
  LightTraceOptions lo;
  lo.target_lights = s.lights;
  lo.seed = s.seed;
  lo.max_depth = light_tracer_depth(s.max_depth);
  lo.merge_directional = true;  // one record per sun (host/light_tracer.h)
  LightSet set = trace_lights(rays, scene, lo);
  RadiusOptions ro;
  ro.k = s.radius_k;
  ro.scale = s.radius_scale;
  assign_indirect_radii(set.lights, scene, ro);
  std::vector<shader::VslLight> out;
  out.reserve(set.lights.size());
  for (const VirtualLight& vl : set.lights) {
    if (s.indirect_only && vl.bounce == 0) continue;
    out.push_back(pack_light(vl, scene));  // bounce 0: radius 0, a VPL
  }
  // The environment's direct light: --env-samples stratified beams, each a
  // directional record (the light tracer's own bounce-0 environment records,
  // one per path, were dropped).
  if (!s.indirect_only) {
    const float R = scene.bounds.radius();
    for (const EnvironmentBeam& b : environment_beams(scene.environment, s.env_samples, s.seed)) {
      VirtualLight vl;
      vl.kind = LightKind::EnvironmentSample;
      vl.n = -b.w;
      vl.p = scene.bounds.center() + (1.01f * R) * b.w;
      vl.phi = b.weight * (3.14159265f * R * R);  // over the disk of radius R (pack_light)
      out.push_back(pack_light(vl, scene));
    }
  }
  return out;
}

namespace {

// One random pixel in each of about `rows` blocks tiling the image.
std::vector<glm::uvec2> row_pixels(int rows, int W, int H, std::uint64_t seed) {
  const double aspect = double(W) / H;
  int gx = std::max(1, int(std::lround(std::sqrt(rows * aspect))));
  int gy = std::max(1, (rows + gx - 1) / gx);
  std::vector<glm::uvec2> out;
  Pcg32 rng(seed, 0x524f5753);
  for (int by = 0; by < gy; ++by)
    for (int bx = 0; bx < gx; ++bx) {
      if (int(out.size()) >= rows) break;
      const int x0 = bx * W / gx, x1 = std::max(x0 + 1, (bx + 1) * W / gx);
      const int y0 = by * H / gy, y1 = std::max(y0 + 1, (by + 1) * H / gy);
      const int x = std::min(W - 1, x0 + int(rng.uniform() * (x1 - x0)));
      const int y = std::min(H - 1, y0 + int(rng.uniform() * (y1 - y0)));
      out.push_back(glm::uvec2(uint32_t(x), uint32_t(y)));
    }
  return out;
}

std::vector<Kernel::Binding> gbuffer_bindings() {
  std::vector<Kernel::Binding> b;
  for (uint32_t i = 0; i < GBUF_COUNT; ++i) b.push_back({SHADE_BIND_GBUFFER + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
  b.push_back({SHADE_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  return b;
}

void write_gbuffer(DescriptorWriter& w, const GbufferPass& g, VkBuffer materials) {
  for (uint32_t i = 0; i < GBUF_COUNT; ++i) w.storage_image(SHADE_BIND_GBUFFER + i, g.image(int(i)).view());
  w.buffer(SHADE_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, materials);
}

void barrier(VkCommandBuffer cb, VkPipelineStageFlags src, VkAccessFlags src_access, VkPipelineStageFlags dst,
             VkAccessFlags dst_access) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  vkCmdPipelineBarrier(cb, src, dst, 0, 1, &b, 0, nullptr, 0, nullptr);
}

uint32_t max_layers_for(const Context& ctx, int resolution, std::size_t budget) {
  const auto& limits = ctx.properties().limits;
  const std::size_t layer_bytes = std::size_t(resolution) * resolution * 4;
  return uint32_t(std::min<std::size_t>({std::size_t(limits.maxImageArrayLayers),
                                         std::size_t(limits.maxFramebufferLayers),
                                         std::max<std::size_t>(6, budget / layer_bytes)}));
}

}  // namespace

RenderResult render(Context& ctx, const Scene& scene, const RenderSettings& s) {
  RenderResult r = s.method == Method::Direct ? render_direct(ctx, scene, s) : render_many(ctx, scene, s);
  add_environment_background(r.image, scene, s);
  return r;
}

RenderResult render_many(Context& ctx, const Scene& scene, const RenderSettings& s) {
  // Refuse what cannot fit before tracing a single path.
  const VkDeviceSize range = ctx.properties().limits.maxStorageBufferRange;
  if (s.lights * sizeof(shader::VslLight) > range)
    fail("--lights ", s.lights, ": the light records need ", s.lights * sizeof(shader::VslLight) >> 20,
         " MiB, over this device's storage-buffer limit of ", range >> 20, " MiB (at most ",
         range / sizeof(shader::VslLight), " lights)");
  const bool brute = s.cols <= 0 || std::uint64_t(s.cols) >= s.lights;
  check_host_memory(s.lights, brute ? 0 : std::uint64_t(s.rows));
  const auto t = Clock::now();
  const std::vector<shader::VslLight> lights = make_virtual_lights(scene, s);
  const double t_lights = since(t);
  RenderResult r = render_lights(ctx, scene, s, lights);
  r.stats.host_seconds.insert(r.stats.host_seconds.begin(), {"lights", t_lights});
  if (s.check) r.stats.nonfinite.insert(r.stats.nonfinite.begin(), {"lights", nonfinite_lights(lights)});
  return r;
}

RenderResult render_lights(Context& ctx, const Scene& scene, const RenderSettings& s,
                           const std::vector<shader::VslLight>& lights) {
  RenderResult result;
  RenderStats& st = result.stats;
  const uint32_t W = uint32_t(s.width), H = uint32_t(s.height);
  const auto& limits = ctx.properties().limits;
  if (W > limits.maxImageDimension2D || H > limits.maxImageDimension2D)
    fail("--res ", W, "x", H, " exceeds this device's limit of ", limits.maxImageDimension2D);
  const uint32_t res = uint32_t(s.light_shadow_resolution);
  if (res > limits.maxImageDimension2D)
    fail("--shadow-res ", res, " exceeds this device's limit of ", limits.maxImageDimension2D);

  auto t = Clock::now();
  st.virtual_lights = lights.size();
  const uint32_t N = uint32_t(lights.size());
  if (std::size_t(N) * sizeof(shader::VslLight) > limits.maxStorageBufferRange)
    fail("--lights ", s.lights, ": ", N, " virtual lights exceed this device's storage-buffer limit of ",
         limits.maxStorageBufferRange / sizeof(shader::VslLight), " lights");

  const Camera cam = active_camera(scene);
  SceneGpu gpu_scene(ctx, scene);
  GbufferPass gbuffer(ctx, gpu_scene, W, H);
  GpuTimer timer(ctx);
  const glm::vec4 scene_sphere(scene.bounds.center(), std::max(scene.bounds.radius(), 1e-6f));
  const std::size_t budget = s.shadow_memory;
  Specialization spec;
  spec.add(/* HAS_ANISOTROPY = */ scene.any_anisotropy() ? 1u : 0u);
  spec.add(/* METHOD = */ uint32_t(method_constant(s.method)));
  spec.add(/* VSL_CREASE = */ s.vsl_crease ? 1u : 0u);

  Buffer light_buf(ctx, std::max<std::size_t>(N, 1) * sizeof(shader::VslLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  light_buf.write(lights.data(), std::size_t(N) * sizeof(shader::VslLight));

  // Which lights become columns, and with what weight.
  std::vector<Representative> reps;
  const bool brute = s.cols <= 0 || uint32_t(s.cols) >= N;
  if (brute) {
    for (uint32_t j = 0; j < N; ++j) reps.push_back({j, 1.0f});
  } else {
    // Rows: cube maps at sampled pixels, then every light at each of them.
    const std::vector<glm::uvec2> pix = row_pixels(s.rows, s.width, s.height, s.cluster_seed);
    const uint32_t R = uint32_t(pix.size());
    st.rows = R;
    const uint32_t max_layers = max_layers_for(ctx, int(res), budget);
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
    Kernel eval(ctx, spv_rows_eval_comp, sizeof(spv_rows_eval_comp), eb, sizeof(shader::RowPush), &spec);
    {
      DescriptorWriter w = eval.writer();
      write_gbuffer(w, gbuffer, gpu_scene.materials());
      w.buffer(SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, light_buf.handle())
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
          gbuffer.record(cb, camera_view_proj(cam, s.width, s.height, pixel_jitter(0, uint32_t(s.spp), s.seed)));
          timer.end(cb);
          setup.dispatch(cb, &rp, (R + 63) / 64);
          barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
        }
        rp.first_row = b * batch_rows;
        const uint32_t n_rows = std::min(batch_rows, R - rp.first_row);
        timer.begin(cb, "rows");
        row_shadow.record(cb, rp.first_row * 6, n_rows * 6);
        eval.dispatch(cb, &rp, (N + 63) / 64, n_rows);
        timer.end(cb);
        // The next batch's shadow pass overwrites the maps this one read.
        barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
      });
      for (const auto& [stage, sec] : timer.collect()) st.add_time(stage, sec);
      const auto* src = static_cast<const glm::vec4*>(matrix.mapped());
      const std::size_t first = std::size_t(b) * batch_rows * N;
      const std::size_t count = std::size_t(std::min(batch_rows, R - b * batch_rows)) * N;
      for (std::size_t k = 0; k < count; ++k) m.rgb[first + k] = glm::vec3(src[k]);
      progress.update(long(b + 1));
    }
    progress.finish();
    if (s.check) st.nonfinite.emplace_back("rows", nonfinite_matrix(m));

    t = Clock::now();
    ClusterOptions co;
    co.clusters = uint32_t(s.cols);
    co.seed = s.cluster_seed;
    co.uniform_mix = s.mrcs_uniform_mix;
    reps = cluster_lights(m, co);
    st.host_seconds.emplace_back("clustering", since(t));
  }

  // Columns: the representatives, weighted.
  ColumnSet cols;
  for (const Representative& r : reps) {
    cols.lights.push_back(lights[r.light]);
    cols.shadows.push_back(shadow_entry(lights[r.light], scene, r.weight, r.light));
  }
  st.columns = cols.lights.size();
  std::vector<GpuShadowView> views;
  std::vector<LightBatch> batches = make_batches(cols.shadows, max_layers_for(ctx, int(res), budget), views);
  uint32_t layers_needed = 6;
  for (const LightBatch& b : batches) layers_needed = std::max(layers_needed, b.layer_count);
  st.lights = cols.lights.size();
  st.shadow_maps = views.size();
  st.batches = int(batches.size());

  Buffer col_lights(ctx, std::max<std::size_t>(cols.lights.size(), 1) * sizeof(shader::VslLight),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  col_lights.write(cols.lights.data(), cols.lights.size() * sizeof(shader::VslLight));
  Buffer col_shadows(ctx, std::max<std::size_t>(cols.shadows.size(), 1) * sizeof(GpuLight),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  col_shadows.write(cols.shadows.data(), cols.shadows.size() * sizeof(GpuLight));
  Buffer view_buf(ctx, std::max<std::size_t>(views.size(), 1) * sizeof(GpuShadowView), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                  true);
  view_buf.write(views.data(), views.size() * sizeof(GpuShadowView));
  ShadowPass shadow(ctx, gpu_scene, res, layers_needed, col_shadows.handle(), view_buf.handle());

  ImageDesc ad;
  ad.width = W;
  ad.height = H;
  ad.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image2D accum(ctx, ad);
  std::vector<Kernel::Binding> sb = gbuffer_bindings();
  sb.push_back({SHADE_BIND_ACCUM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
  sb.push_back({SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  sb.push_back({SHADE_BIND_SHADOW_INFO, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  sb.push_back({SHADE_BIND_SHADOW, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER});
  Kernel shade(ctx, spv_shade_many_comp, sizeof(spv_shade_many_comp), sb, sizeof(shader::ShadePush), &spec);
  {
    DescriptorWriter w = shade.writer();
    write_gbuffer(w, gbuffer, gpu_scene.materials());
    w.storage_image(SHADE_BIND_ACCUM, accum.view())
        .buffer(SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, col_lights.handle())
        .buffer(SHADE_BIND_SHADOW_INFO, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, col_shadows.handle())
        .sampled_image(SHADE_BIND_SHADOW, shadow.maps().view(), shadow.compare_sampler(),
                       VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
        .flush(ctx);
  }

  AccumulateDesc desc;
  desc.progress_label = "render: columns";
  desc.shade_stage = "columns";
  desc.shadow_resolution = res;
  desc.add_emission = !s.indirect_only;  // emitters seen directly are not indirect light
  desc.shade = [&](VkCommandBuffer cb, const shader::ShadePush& push) {
    shade.dispatch(cb, &push, (W + 7) / 8, (H + 7) / 8);
  };
  result.image = accumulate(ctx, scene, s, gbuffer, shadow, batches, accum, timer, st, desc);
  if (s.check) {
    st.nonfinite.emplace_back("gbuffer", nonfinite_gbuffer(ctx, gbuffer));
    st.nonfinite.emplace_back("columns", result.image.count_nonfinite());
  }
  return result;
}

}  // namespace vsl
