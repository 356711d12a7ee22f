// Receivers and lights for the integral tests: diffuse, glossy and
// anisotropic at either end, near and far, head-on and grazing.
#pragma once

#include <string>
#include <vector>

#include "shared/light.h"

namespace vsl::test {

struct Material {
  const char* name;
  float metallic, roughness, anisotropy;
};

inline const Material kDiffuse{"diffuse", 0.0f, 1.0f, 0.0f};
inline const Material kGlossy{"glossy", 1.0f, 0.3f, 0.0f};
inline const Material kAniso{"aniso", 1.0f, 0.45f, 0.8f};
inline const Material kPlastic{"plastic", 0.0f, 0.35f, 0.0f};

inline glm::vec3 unit(float x, float y, float z) { return glm::normalize(glm::vec3(x, y, z)); }

// A receiver at the origin with normal +z.
inline shader::Receiver receiver(const Material& m, glm::vec3 w_o, glm::vec3 base = glm::vec3(0.8f, 0.6f, 0.5f)) {
  shader::Receiver r;
  r.x = glm::vec3(0.0f);
  r.w_o = glm::normalize(w_o);
  r.brdf = shader::make_brdf_params(base, m.metallic, m.roughness, m.anisotropy, 1.5f, 1.0f, glm::vec3(1.0f));
  r.frame = shader::make_frame(glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), 1.0f, 0.3f);
  return r;
}

// A surface light at distance d along `dir` from the origin, facing back
// toward it (tilted by `tilt`), lit from w_in, with radius r.
inline shader::VslLight surface_light(const Material& m, glm::vec3 dir, float d, float radius, glm::vec3 w_in,
                                      glm::vec3 tilt = glm::vec3(0.0f)) {
  shader::VslLight L{};
  const glm::vec3 p = glm::normalize(dir) * d;
  const glm::vec3 n = glm::normalize(-glm::normalize(dir) + tilt);
  L.p_radius = glm::vec4(p, radius);
  L.n_kind = glm::vec4(n, float(VL_SURFACE));
  glm::vec3 wi = glm::normalize(w_in);
  if (glm::dot(wi, n) <= 0.05f) wi = glm::normalize(wi + n);
  L.w_in = glm::vec4(wi, m.metallic);
  L.phi = glm::vec4(1.0f, 0.7f, 0.4f, m.roughness);
  L.base = glm::vec4(0.9f, 0.8f, 0.7f, m.anisotropy);
  const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0.3f, 1.0f, 0.2f)));
  L.tangent = glm::vec4(t, 0.5f);
  L.specular = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
  L.extra = glm::vec4(1.5f, 1.0f, 1.0f, 0.0f);
  return L;
}

// A receiver in the GPU check's encoding (shared/eval.h): a VslLight whose
// p is x, n the normal (+z), w_in the view direction.
inline shader::VslLight receiver_record(const Material& m, glm::vec3 w_o,
                                        glm::vec3 base = glm::vec3(0.8f, 0.6f, 0.5f)) {
  shader::VslLight R{};
  R.p_radius = glm::vec4(0.0f);
  R.n_kind = glm::vec4(0.0f, 0.0f, 1.0f, float(VL_SURFACE));
  R.w_in = glm::vec4(glm::normalize(w_o), m.metallic);
  R.phi = glm::vec4(0.0f, 0.0f, 0.0f, m.roughness);
  R.base = glm::vec4(base, m.anisotropy);
  R.tangent = glm::vec4(1.0f, 0.0f, 0.0f, 0.3f);
  R.specular = glm::vec4(1.0f);
  R.extra = glm::vec4(1.5f, 1.0f, 0.0f, 0.0f);
  return R;
}

}  // namespace vsl::test
