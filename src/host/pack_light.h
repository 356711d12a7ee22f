// Host records into the shared-shader form: virtual lights into VslLight
// (what the GPU buffer holds), surface points into Receiver.
#pragma once

#include "host/virtual_light.h"
#include "scene/scene.h"
#include "shared/light.h"

namespace vsl {

shader::VslLight pack_light(const VirtualLight& vl, const Scene& scene);

// The receiving point for a material at x with shading normal n (unit),
// tangent (xyz, w = bitangent sign) and base colour (texture applied), seen
// from direction w_o (unit, away from x).
shader::Receiver make_receiver(const Scene& scene, int material, glm::vec3 base_color, glm::vec3 x,
                               glm::vec3 n, glm::vec4 tangent, glm::vec3 w_o);

}  // namespace vsl
