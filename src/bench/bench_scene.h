// Synthetic scenes for `vsl bench`: a square plane seen from straight
// above, lit by a grid of surface VSLs hovering over it, so that every
// (pixel, light) pair is visible and the work is known exactly.
#pragma once

#include <cstdint>
#include <vector>

#include "render/settings.h"
#include "scene/scene.h"
#include "shared/light.h"

namespace vsl {

struct PlaneMaterial {
  float roughness = 1.0f;
  float metallic = 0.0f;
  float anisotropy = 0.0f;  // > 0 switches the shaders' anisotropy specialization on
};

// The plane [-1,1]^2 at y = 0 as `cells` x `cells` quads (2 cells^2 triangles).
Scene bench_plane(const PlaneMaterial& m, int cells = 1);

// n lights in a square grid at height 1, facing down, each of `radius`.
std::vector<shader::VslLight> bench_lights(const Scene& plane, int n, float radius);

// The shading loop's work over a W x H image, counted on the host with the
// shaders' own functions (shared/vsl.h): estimator iterations summed over
// every (pixel, light) pair; a VPL or a far-field VSL counts one.
struct ShadingWork {
  std::uint64_t pairs = 0;
  std::uint64_t samples = 0;
  std::uint64_t mis_samples = 0;  // of those, in the three-strategy branch (the rest cone-only)
};
ShadingWork shading_work(const Scene& plane, const std::vector<shader::VslLight>& lights, int width, int height,
                         Method method, float multiplier);

}  // namespace vsl
