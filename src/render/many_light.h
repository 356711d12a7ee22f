// The many-light frame (docs/method.md sections 2, 3, 5, 7), the orchestration of
// its stages: virtual lights traced and sized on the host, MRCS rows (the
// reduced matrix; render/rows.h, on the host by default), clustering on the
// host, then the representatives' shadow maps and column shading with VSLs
// or the VPL baselines (render/columns.h).
#pragma once

#include <vector>

#include "gpu/context.h"
#include "gpu/resources.h"
#include "host/ray_scene.h"
#include "render/gbuffer_pass.h"
#include "render/renderer.h"
#include "render/scene_gpu.h"
#include "shared/light.h"

namespace vsl {

// Refuses a light count the device's buffers cannot hold, before tracing.
void check_many_light_limits(Context& ctx, const RenderSettings& settings);

// The many-light frame on the Renderer's resources (render/renderer.h).
RenderResult render_many(Context& ctx, const Scene& scene, const RenderSettings& settings, const RayScene& rays,
                         SceneGpu& gpu_scene, GbufferPass& gbuffer, Image2D& accum);

// The host stage alone: traced, sized and packed lights (bounce-0 records
// get radius 0: they sample the sources exactly). --indirect-only drops them.
std::vector<shader::VslLight> make_virtual_lights(const Scene& scene, const RenderSettings& settings);
std::vector<shader::VslLight> make_virtual_lights(const RayScene& rays, const Scene& scene, const RenderSettings& settings);

// The rows, clustering and columns for a given light set.
RenderResult render_lights(Context& ctx, const Scene& scene, const RenderSettings& settings,
                           const std::vector<shader::VslLight>& lights, const RayScene& rays, SceneGpu& gpu_scene,
                           GbufferPass& gbuffer, Image2D& accum);

}  // namespace vsl
