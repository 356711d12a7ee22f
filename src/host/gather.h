// The many-light sum at one receiving point on the CPU, with ray-traced
// visibility: sum over lights of V(x, p) * contribution. The same shared
// contribution code as the shader, so it is the CPU side of GPU checks and
// of measurements that need no GPU.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "host/ray_scene.h"
#include "shared/light.h"
#include "shared/method.h"

namespace vsl {

struct GatherOptions {
  Method method = Method::Vsl;  // a many-light method
  float clamp = 0.0f;             // VplClamped: largest RGB channel per light
  float sample_multiplier = 1.0f; // Vsl: times vsl_sample_count
  bool crease = true;             // Vsl: the crease normalisation (shared/vsl.h), on as in RenderSettings
  bool indirect_only = false;     // skip bounce-0 lights
  std::uint32_t seed = 1;
};

// Whether light L is visible from x (offset along ng). Lights on surfaces
// are offset along their own normal so their own surface does not occlude.
bool light_visible(const RayScene& rays, glm::vec3 x, glm::vec3 ng, const shader::VslLight& L,
                   float scene_magnitude);

glm::dvec3 gather(const RayScene& rays, const std::vector<shader::VslLight>& lights,
                  const shader::Receiver& r, glm::vec3 ng, std::uint32_t point,
                  const GatherOptions& options, float scene_magnitude);

}  // namespace vsl
