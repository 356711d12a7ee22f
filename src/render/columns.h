// Column shading: the chosen lights' shadow maps in batches, and their
// weighted contributions (shaders/shade_many.comp) added to the image.
#pragma once

#include <vector>

#include "gpu/kernel.h"
#include "gpu/resources.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/settings.h"
#include "shared/light.h"

namespace vsl {

// The shadow-map entry of a virtual light: a cube at p lifted off its own
// surface, or the orthographic map of a directional light. intensity.x
// holds `weight`, intensity.y the light's index in the full set.
GpuLight shadow_entry(const shader::VslLight& L, const Scene& scene, float weight, std::uint32_t index);

struct ColumnSet {
  std::vector<shader::VslLight> lights;
  std::vector<GpuLight> shadows;
};

}  // namespace vsl
