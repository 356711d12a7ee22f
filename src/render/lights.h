// The shadow-mapped lights of the direct pass: the scene's punctual lights,
// and point samples on area emitters with cosine emission, plus their
// grouping into batches that fit the shadow-map array.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"
#include "shared/shadow.h"
#include "shared/types.h"

namespace vsl {

using shader::GpuLight;
using shader::GpuShadowView;

// `area_samples` points spread over the emitters in proportion to power
// (stratified over the power CDF); each carries Le * A_t / (p_t * M) so that
// the sum over samples estimates the area integral without bias.
// The environment (if any) as `env_samples` directional lights (host/light_sources.h,
// environment_beams).
std::vector<GpuLight> build_direct_lights(const Scene& scene, int area_samples, int env_samples, std::uint64_t seed);

// The scene's bounding radius, never 0: what the shadow maps' ranges and
// lifts are sized by.
float shadow_radius(const Scene& scene);

// Near plane of a cube map at `p` (shadow.y): SHADOW_NEAR_FRACTION of the
// farthest scene point, which is shadow.z (kept for reference: the
// projection has no far plane, shared/shadow.h).
void cube_range(const Scene& scene, const glm::vec3& p, GpuLight& L);

// Views each light needs, one array layer each: 6 cube faces, 5 for a
// hemicube (faces 0-4; its back face 5 has no layer), or 1 orthographic map.
int views_of(const GpuLight& light);

struct LightBatch {
  std::uint32_t first_light = 0;
  std::uint32_t light_count = 0;
  std::uint32_t first_view = 0;
  std::uint32_t view_count = 0;
  std::uint32_t layer_count = 0;  // array layers the batch uses (= view_count)
};

// Groups lights into batches of at most `max_layers` views and `max_lights`
// lights, assigns each light its batch-local first layer (GpuLight::shadow.x)
// and lists the views.
std::vector<LightBatch> make_batches(std::vector<GpuLight>& lights, std::uint32_t max_layers,
                                     std::vector<GpuShadowView>& views, std::uint32_t max_lights = UINT32_MAX);

}  // namespace vsl
