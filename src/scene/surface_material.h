// The material at a surface point, textures applied: the one lookup every
// CPU estimator uses (the path tracer, the light tracer's records, the CPU
// gather), matched by the G-buffer (shaders/gbuffer.frag) on the GPU.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vsl {

// What a surface point interpolates from its triangle's vertices.
struct SurfaceAttributes {
  glm::vec2 uv0{0.0f};
  glm::vec2 uv1{0.0f};
  glm::vec4 color{1.0f};  // COLOR_0
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit shading normal, on the side being shaded
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // interpolated xyz (any length), w bitangent sign
};

struct SurfaceMaterial {
  glm::vec3 base_color{1.0f};  // factor x sRGB texture x COLOR_0, linear
  float alpha = 1.0f;          // the same product's alpha
  float metallic = 0.0f;       // factor x texture B
  float roughness = 1.0f;      // factor x texture G
  glm::vec3 emission{0.0f};    // factor x strength x sRGB texture
  // The shading normal, perturbed by the normal map (glTF, MikkTSpace
  // conventions: n' = normalize(x s t + y s b + z n), (x, y, z) = 2 texel - 1,
  // s the scale, t the tangent made orthogonal to n, b = w cross(n, t)).
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

SurfaceMaterial evaluate_material(const Scene& scene, const Material& m, const SurfaceAttributes& a);


// The attributes of triangle `tri` at barycentrics (1 - b1 - b2, b1, b2)
// (Embree's u, v), with the interpolated vertex normal.
SurfaceAttributes triangle_attributes(const Scene& scene, std::uint32_t tri, float b1, float b2);

// The emitted radiance of material m at those attributes: the factor times
// the emissive texture (only the UVs are read).
glm::vec3 emission_at(const Scene& scene, const Material& m, const SurfaceAttributes& a);

// The normal-mapped normal alone (the formula above); `n` when the map's
// result is degenerate.
glm::vec3 perturb_normal(glm::vec3 n, glm::vec4 tangent, glm::vec3 texel_rgb, float scale);

// Whether MASK (and BLEND, rendered as MASK at 0.5) cuts the surface here.
bool alpha_cut(const Material& m, float alpha);

}  // namespace vsl
