// The shadow-mapped lights of the direct pass: the scene's punctual lights,
// and point samples on area emitters with cosine emission, plus their
// grouping into batches that fit the shadow-map array.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"
#include "shared/types.h"

namespace vsl {

using shader::GpuLight;
using shader::GpuShadowView;

// `area_samples` points spread over the emitters in proportion to power
// (stratified over the power CDF); each carries Le * A_t / (p_t * M) so that
// the sum over samples estimates the area integral without bias.
std::vector<GpuLight> build_direct_lights(const Scene& scene, int area_samples, std::uint64_t seed);

// Views each light needs: 6 cube faces, or 1 orthographic map.
int views_of(const GpuLight& light);

struct LightBatch {
  std::uint32_t first_light = 0;
  std::uint32_t light_count = 0;
  std::uint32_t first_view = 0;
  std::uint32_t view_count = 0;
};

// Groups lights into batches of at most `max_layers` views, assigns each
// light its batch-local first layer (GpuLight::shadow.x) and lists the views.
std::vector<LightBatch> make_batches(std::vector<GpuLight>& lights, std::uint32_t max_layers,
                                     std::vector<GpuShadowView>& views);

}  // namespace vsl
