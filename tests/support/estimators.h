// Independent runs of the renderers for agreement tests: run k uses seed k
// (light set, clustering, pixel and quadrature streams, path samples), so
// runs are independent and every failure reproduces.
#pragma once

#include <vector>

#include "core/image.h"
#include "gpu/context.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "render/path_tracer_settings.h"
#include "scene/scene.h"
#include "support/cpu_many_light.h"

namespace vsl::test {

// The path tracer at the raster's pixel positions (pixel centres for one
// sample per pixel), `spp` passes per run.
inline std::vector<Image> pt_runs(const Scene& scene, RenderSettings s, int runs, int spp) {
  const RayScene rays(scene);
  std::vector<Image> out;
  for (int k = 1; k <= runs; ++k) {
    s.seed = std::uint64_t(k);
    s.spp = spp;
    PathTracerOptions o = path_tracer_options(s);
    o.pixel_positions = 1;
    out.push_back(path_trace(scene, rays, o).image);
  }
  return out;
}

// The GPU renderers (s.method), one sample per pixel.
inline std::vector<Image> gpu_runs(Context& ctx, const Scene& scene, RenderSettings s, int runs) {
  std::vector<Image> out;
  for (int k = 1; k <= runs; ++k) {
    s.seed = s.cluster_seed = std::uint64_t(k);
    out.push_back(render(ctx, scene, s).image);
  }
  return out;
}

// Brute-force VPLs gathered on the CPU with ray-traced visibility (no
// shadow-map bias), one light set per run: the renderer's own light sets
// (make_virtual_lights honours s.lights, s.max_depth, s.indirect_only).
inline std::vector<Image> cpu_vpl_runs(const Scene& scene, RenderSettings s, int runs) {
  const RayScene rays(scene);
  std::vector<Image> out;
  for (int k = 1; k <= runs; ++k) {
    s.seed = std::uint64_t(k);
    out.push_back(cpu_many_light(scene, rays, make_virtual_lights(scene, s), Method::Vpl, s.width, s.height,
                                 std::uint32_t(k), s.indirect_only));
  }
  return out;
}

}  // namespace vsl::test
