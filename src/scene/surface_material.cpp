#include "scene/surface_material.h"

#include <cmath>

#include "scene/texture_lookup.h"

namespace vsl {

glm::vec3 perturb_normal(glm::vec3 n, glm::vec4 tangent, glm::vec3 texel_rgb, float scale) {
  glm::vec3 t = glm::vec3(tangent) - n * glm::dot(n, glm::vec3(tangent));
  const float tl = glm::dot(t, t);
  if (!(tl > 1e-20f)) return n;
  t *= 1.0f / std::sqrt(tl);
  const glm::vec3 b = glm::cross(n, t) * (tangent.w < 0.0f ? -1.0f : 1.0f);
  const glm::vec3 m = texel_rgb * 2.0f - 1.0f;
  const glm::vec3 p = t * (m.x * scale) + b * (m.y * scale) + n * m.z;
  const float pl = glm::dot(p, p);
  if (!(pl > 1e-20f) || !std::isfinite(pl)) return n;
  return p / std::sqrt(pl);
}

bool alpha_cut(const Material& m, float alpha) {
  if (m.alpha_mode == AlphaMode::Mask) return alpha < m.alpha_cutoff;
  if (m.alpha_mode == AlphaMode::Blend) return alpha < 0.5f;
  return false;
}

SurfaceAttributes triangle_attributes(const Scene& scene, std::uint32_t tri, float b1, float b2) {
  const Vertex& A = scene.vertices[scene.indices[3 * std::size_t(tri)]];
  const Vertex& B = scene.vertices[scene.indices[3 * std::size_t(tri) + 1]];
  const Vertex& C = scene.vertices[scene.indices[3 * std::size_t(tri) + 2]];
  const float b0 = 1.0f - b1 - b2;
  SurfaceAttributes a;
  a.uv0 = b0 * A.uv + b1 * B.uv + b2 * C.uv;
  a.uv1 = b0 * A.uv1 + b1 * B.uv1 + b2 * C.uv1;
  a.color = b0 * A.color + b1 * B.color + b2 * C.color;
  a.normal = b0 * A.normal + b1 * B.normal + b2 * C.normal;
  a.tangent = glm::vec4(b0 * glm::vec3(A.tangent) + b1 * glm::vec3(B.tangent) + b2 * glm::vec3(C.tangent),
                        A.tangent.w < 0.0f ? -1.0f : 1.0f);
  return a;
}

glm::vec3 emission_at(const Scene& scene, const Material& m, const SurfaceAttributes& a) {
  if (!m.emissive_texture.present()) return m.emission;
  return m.emission * glm::vec3(sample_ref(scene, m.emissive_texture, a.uv0, a.uv1, true));
}

SurfaceMaterial evaluate_material(const Scene& scene, const Material& m, const SurfaceAttributes& a) {
  SurfaceMaterial out;
  const glm::vec4 base = m.base_color * sample_ref(scene, m.base_color_texture, a.uv0, a.uv1, true) * a.color;
  out.base_color = glm::vec3(base);
  out.alpha = base.a;
  const glm::vec4 mr = sample_ref(scene, m.metallic_roughness_texture, a.uv0, a.uv1, false);
  out.metallic = m.metallic * mr.b;
  out.roughness = m.roughness * mr.g;
  out.emission = emission_at(scene, m, a);
  out.normal = a.normal;
  if (m.normal_texture.present())
    out.normal = perturb_normal(a.normal, a.tangent,
                                glm::vec3(sample_ref(scene, m.normal_texture, a.uv0, a.uv1, false)),
                                m.normal_scale);
  return out;
}

}  // namespace vsl
