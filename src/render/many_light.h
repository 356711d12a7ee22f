// The many-light frame (METHOD.md sections 2, 3, 5, 7): virtual lights from
// the host, MRCS rows on the GPU (cube maps at sampled pixels, the reduced
// matrix), clustering on the host, then the representatives' shadow maps and
// column shading with VSLs or the VPL baselines.
#pragma once

#include <vector>

#include "host/ray_scene.h"
#include "render/renderer.h"
#include "shared/light.h"

namespace vsl {

RenderResult render_many(Context& ctx, const Scene& scene, const RenderSettings& settings);

// The host stage alone: traced, sized and packed lights (bounce-0 records
// get radius 0: they sample the sources exactly). --indirect-only drops them.
std::vector<shader::VslLight> make_virtual_lights(const Scene& scene, const RenderSettings& settings);
std::vector<shader::VslLight> make_virtual_lights(const RayScene& rays, const Scene& scene, const RenderSettings& settings);

// The rows, clustering and columns for a given light set (tests inject
// their own lights). `rays`: the scene's BVH if the caller has one (host
// rows build their own otherwise).
RenderResult render_lights(Context& ctx, const Scene& scene, const RenderSettings& settings,
                           const std::vector<shader::VslLight>& lights, const RayScene* rays = nullptr);

// Every method: direct goes to render_direct, the rest to render_many.
RenderResult render(Context& ctx, const Scene& scene, const RenderSettings& settings);

}  // namespace vsl
