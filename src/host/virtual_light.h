// Virtual lights made by the light tracer (docs/method.md sections 1 and 6): a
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
  Directional,  // bounce 0 of a directional light: a parallel beam travelling along n
  EnvironmentSample,  // bounce 0 from the environment: a parallel beam along n, as Directional
};

// Directional: the beam crosses a disk of radius R = scene.bounds.radius()
// perpendicular to n, centred 1.01 R upstream of the bounds' centre; its
// records are uniform points of that disk, each carrying an equal share.
struct VirtualLight {
  glm::vec3 p{0.0f};     // position (Directional: a point of the beam's disk, see below)
  glm::vec3 n{0.0f};     // Surface: unit shading normal (normal-mapped) on the side the light
                         // arrived from (the geometric one where w_in is below the shading
                         // horizon), so dot(n, w_in) > 0. AreaSample: unit geometric
                         // normal of the emitting side. Spot: cone axis. Directional:
                         // travel direction. Point: zero (no axis).
  glm::vec3 w_in{0.0f};  // unit, from p toward where the light came from (Surface only; else 0)
  glm::vec3 phi{0.0f};   // power carried, RGB (W): power_s / (P_s * paths) at bounce 0,
                         // times the path throughput after (light_tracer.h)
  float radius = 0.0f;   // VSL radius, set by assign_radii
  int material = -1;     // Scene::materials index (Surface, AreaSample; else -1)
  int bounce = 0;
  LightKind kind = LightKind::Surface;
  // Surface: the BRDF inputs at p that are not in the material table
  // (other kinds keep the defaults).
  glm::vec3 base_color{0.0f};  // base colour with its texture and COLOR_0 applied
  float metallic = 0.0f;       // with the metallic-roughness texture applied
  float roughness = 1.0f;
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // interpolated vertex tangent at p (xyz unit,
                                             // not yet orthogonal to n: make_frame does
                                             // that; w bitangent sign)
  // Spot: cos(inner), cos(outer).
  glm::vec2 spot_cos{1.0f, 0.0f};
};

}  // namespace vsl

namespace vsl {
const char* light_kind_name(LightKind kind);
}  // namespace vsl
