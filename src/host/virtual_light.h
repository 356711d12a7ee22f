// Virtual lights made by the light tracer (METHOD.md sections 1 and 6): a
// record of where light arrived, from where, with how much power, and the
// BRDF it leaves by. Bounce 0 records are direct samples on the sources.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace vsl {

enum class LightKind : std::uint8_t {
  Surface,      // bounce >= 1: reflects Phi by the BRDF at p
  AreaSample,   // bounce 0 on an emissive triangle: cosine emission about n
  Point,        // bounce 0 at a point light: isotropic
  Spot,         // bounce 0 at a spot light: glTF cone falloff about n
  Directional,  // bounce 0 of a directional light: parallel along -n... see w_in
};

struct VirtualLight {
  glm::vec3 p{0.0f};     // position
  glm::vec3 n{0.0f};     // unit shading normal, on the side the light arrived from
                         // (AreaSample: emitter normal; Spot: cone axis;
                         // Directional: travel direction)
  glm::vec3 w_in{0.0f};  // unit, from p toward where the light came from (Surface only)
  glm::vec3 phi{0.0f};   // power carried, RGB (W)
  float radius = 0.0f;   // VSL radius, set by assign_radii
  int material = -1;     // Scene::materials index (Surface, AreaSample)
  int bounce = 0;
  LightKind kind = LightKind::Surface;
  // Surface: the BRDF inputs at p that are not in the material table.
  glm::vec3 base_color{0.0f};  // base colour with its texture applied
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // anisotropy frame at p (xyz unit, w sign)
  // Spot: cos(inner), cos(outer).
  glm::vec2 spot_cos{1.0f, 0.0f};
};

}  // namespace vsl

namespace vsl {
const char* light_kind_name(LightKind kind);
}  // namespace vsl
