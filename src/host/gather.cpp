#include "host/gather.h"

#include <cmath>

#include "shared/contribution.h"

namespace vsl {

bool light_visible(const RayScene& rays, glm::vec3 x, glm::vec3 ng, const shader::VslLight& L,
                   float scene_magnitude) {
  // As the shaders test it: a light behind the receiver's own surface is
  // shadowed by it, and each end is offset only to its own front side.
  const int kind = shader::light_kind(L);
  if (kind == VL_DIRECTIONAL) {
    const glm::vec3 w = -glm::vec3(L.n_kind);
    if (glm::dot(w, ng) <= 0.0f) return false;
    return !rays.occluded(offset_ray_origin(x, ng, scene_magnitude), w, 1e30f);
  }
  const glm::vec3 p(L.p_radius);
  if (!(glm::dot(p - x, ng) > 0.0f)) return false;
  const glm::vec3 o = offset_ray_origin(x, ng, scene_magnitude);
  // Surface and area lights sit on geometry: lift them off it, on their side.
  glm::vec3 q = p;
  if (kind == VL_SURFACE || kind == VL_AREA) {
    const glm::vec3 n(L.n_kind);
    if (!(glm::dot(n, o - p) > 0.0f)) return false;
    q = offset_ray_origin(p, n, scene_magnitude);
  }
  return !rays.segment_occluded(o, q);
}

glm::dvec3 gather(const RayScene& rays, const std::vector<shader::VslLight>& lights,
                  const shader::Receiver& r, glm::vec3 ng, std::uint32_t point,
                  const GatherOptions& opt, float scene_magnitude) {
  glm::dvec3 sum(0.0);
  const shader::LobeSampler lx = shader::receiver_lobe(r);  // the point's side, once for every light
  for (std::uint32_t j = 0; j < lights.size(); ++j) {
    const shader::VslLight& L = lights[j];
    if (opt.indirect_only && L.extra.z < 0.5f) continue;
    // The shadow ray first, as the rows do: it costs far less than the integral.
    if (!light_visible(rays, r.x, ng, L, scene_magnitude)) continue;
    const glm::vec3 c = shader::light_contribution(r, lx, shader::light_eval(L), shader::light_stream(point, j, opt.seed),
                                                   int(opt.method), opt.clamp, opt.sample_multiplier, opt.crease, false);
    if (c.x <= 0.0f && c.y <= 0.0f && c.z <= 0.0f) continue;
    sum += glm::dvec3(c);
  }
  return sum;
}

}  // namespace vsl
