#include "render/many_light.h"

#include <algorithm>
#include <chrono>
#include <future>

#include "core/error.h"
#include "gpu/timer.h"
#include "host/light_sources.h"
#include "host/light_tracer.h"
#include "host/memory_budget.h"
#include "host/mrcs.h"
#include "host/pack_light.h"
#include "host/radius.h"
#include "host/ray_scene.h"
#include "render/check.h"
#include "render/accumulate.h"
#include "render/columns.h"
#include "render/rows.h"

namespace vsl {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// --stats's view of the clustering (RenderStats::mrcs_*).
void record_mrcs_stats(const ClusterStats& cs, const std::vector<Representative>& reps,
                       const std::vector<std::uint32_t>& cluster_of, RenderStats& st) {
  st.mrcs_empty_columns = cs.empty_norm_columns;
  if (reps.empty()) return;
  std::vector<std::size_t> size(reps.size(), 0);
  for (std::uint32_t k : cluster_of) ++size[k];
  std::size_t big = 0;
  for (std::size_t k = 0; k < reps.size(); ++k) {
    if (reps[k].weight > reps[big].weight) big = k;
    st.mrcs_max_weight_over_size =
        std::max(st.mrcs_max_weight_over_size, double(reps[k].weight) / double(std::max<std::size_t>(size[k], 1)));
  }
  st.mrcs_largest_weight = reps[big].weight;
  st.mrcs_largest_weight_cluster = size[big];
}

}  // namespace

// Host stage: trace, size and pack the virtual lights.
std::vector<shader::VslLight> make_virtual_lights(const Scene& scene, const RenderSettings& s) {
  const RayScene rays(scene);
  return make_virtual_lights(rays, scene, s);
}

std::vector<shader::VslLight> make_virtual_lights(const RayScene& rays, const Scene& scene, const RenderSettings& s) {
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


void check_many_light_limits(Context& ctx, const RenderSettings& s) {
  // Refuse what cannot fit before tracing a single path.
  const VkDeviceSize range = ctx.properties().limits.maxStorageBufferRange;
  if (s.lights * sizeof(shader::VslLight) > range)
    fail("--lights ", s.lights, ": the light records need ", s.lights * sizeof(shader::VslLight) >> 20,
         " MiB, over this device's storage-buffer limit of ", range >> 20, " MiB (at most ",
         range / sizeof(shader::VslLight), " lights)");
  const bool brute = s.cols <= 0 || std::uint64_t(s.cols) >= s.lights;
  check_host_memory(s.lights, brute ? 0 : std::uint64_t(s.rows));
}

RenderResult render_many(Context& ctx, const Scene& scene, const RenderSettings& s, const RayScene& rays,
                         SceneGpu& gpu_scene, GbufferPass& gbuffer, Image2D& accum) {
  check_many_light_limits(ctx, s);
  const auto t = Clock::now();
  const std::vector<shader::VslLight> lights = make_virtual_lights(rays, scene, s);
  const double t_lights = since(t);
  RenderResult r = render_lights(ctx, scene, s, lights, rays, gpu_scene, gbuffer, accum);
  r.stats.host_seconds.insert(r.stats.host_seconds.begin(), {"lights", t_lights});
  if (s.check) r.stats.nonfinite.insert(r.stats.nonfinite.begin(), {"lights", nonfinite_lights(lights)});
  return r;
}

RenderResult render_lights(Context& ctx, const Scene& scene, const RenderSettings& s,
                           const std::vector<shader::VslLight>& lights, const RayScene& rays, SceneGpu& gpu_scene,
                           GbufferPass& gbuffer, Image2D& accum) {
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

  GpuTimer timer(ctx);
  // The columns' pipelines are built on another thread meanwhile: the rows
  // and the clustering are host work, and a pipeline is one thread's.
  std::future<void> pipelines = std::async(std::launch::async, [&] { precompile_columns(ctx, scene, s); });

  // Which lights become columns, and with what weight.
  std::vector<Representative> reps;
  const bool brute = s.cols <= 0 || uint32_t(s.cols) >= N;
  if (brute) {
    for (uint32_t j = 0; j < N; ++j) reps.push_back({j, 1.0f});
  } else {
    const std::vector<glm::uvec2> pix = row_pixels(s.rows, s.width, s.height, s.cluster_seed);
    st.rows = pix.size();
    ReducedMatrix m;
    if (s.rows_device == RowsDevice::Gpu) {
      Buffer light_buf(ctx, std::max<std::size_t>(N, 1) * sizeof(shader::VslLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                       true);
      light_buf.write(lights.data(), std::size_t(N) * sizeof(shader::VslLight));
      m = rows_on_gpu(ctx, scene, gpu_scene, gbuffer, timer, light_buf.handle(), N, pix, s, st);
    } else {
      t = Clock::now();
      m = rows_on_host(scene, rays, lights, pix, s);
      st.host_seconds.emplace_back("rows", since(t));
    }
    if (s.check) st.nonfinite.emplace_back("rows", nonfinite_matrix(m));

    t = Clock::now();
    ClusterOptions co;
    co.clusters = uint32_t(s.cols);
    co.seed = s.cluster_seed;
    co.uniform_mix = s.mrcs_uniform_mix;
    ClusterStats cs;
    std::vector<std::uint32_t> cluster_of;
    reps = cluster_lights(m, co, &cs, &cluster_of);
    record_mrcs_stats(cs, reps, cluster_of, st);
    st.host_seconds.emplace_back("clustering", since(t));
  }

  pipelines.get();
  result.image = shade_columns(ctx, scene, gpu_scene, gbuffer, accum, timer, lights, reps, s, st);
  if (s.check) {
    st.nonfinite.emplace_back("gbuffer", nonfinite_gbuffer(ctx, gbuffer, render_area(s)));
    st.nonfinite.emplace_back("columns", result.image.count_nonfinite());
  }
  return result;
}

}  // namespace vsl
