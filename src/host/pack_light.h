// Host records into the shared-shader form: virtual lights into VslLight
// (what the GPU buffer holds), surface points into Receiver.
#pragma once

#include "host/ray_scene.h"
#include "host/virtual_light.h"
#include "scene/surface_material.h"
#include "scene/scene.h"
#include "shared/light.h"

namespace vsl {

shader::VslLight pack_light(const VirtualLight& vl, const Scene& scene);

// The receiving point at x for material m, evaluated there as sm (textures
// applied, sm.normal the unit shading normal), with the vertex tangent
// (xyz, w = bitangent sign), seen from direction w_o (unit, away from x).
shader::Receiver make_receiver(const Material& m, const SurfaceMaterial& sm, glm::vec3 x, glm::vec4 tangent,
                               glm::vec3 w_o);

// The receiving point of a ray hit (its material evaluated there), seen
// from w_o.
shader::Receiver make_receiver(const Scene& scene, const SurfacePoint& sp, glm::vec3 w_o);

// A receiver of an untextured material at x with unit shading normal n and
// tangent (tests and benchmarks that build surfaces by hand).
shader::Receiver make_receiver(const Scene& scene, int material, glm::vec3 x, glm::vec3 n, glm::vec4 tangent,
                               glm::vec3 w_o);

}  // namespace vsl
