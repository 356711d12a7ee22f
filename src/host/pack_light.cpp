#include "host/pack_light.h"

namespace vsl {

shader::VslLight pack_light(const VirtualLight& vl, const Scene& scene) {
  shader::VslLight L{};
  int kind = VL_SURFACE;
  switch (vl.kind) {
    case LightKind::Surface: kind = VL_SURFACE; break;
    case LightKind::AreaSample: kind = VL_AREA; break;
    case LightKind::Point: kind = VL_POINT; break;
    case LightKind::Spot: kind = VL_SPOT; break;
    case LightKind::Directional:
    case LightKind::EnvironmentSample: kind = VL_DIRECTIONAL; break;
  }
  L.p_radius = glm::vec4(vl.p, vl.radius);
  L.n_kind = glm::vec4(vl.n, float(kind));
  L.phi = glm::vec4(vl.phi, 1.0f);
  L.extra = glm::vec4(1.5f, 1.0f, float(vl.bounce), 0.0f);
  if (vl.kind == LightKind::Surface && vl.material >= 0) {
    const Material& m = scene.materials[std::size_t(vl.material)];
    L.w_in = glm::vec4(vl.w_in, vl.metallic);
    L.phi.w = vl.roughness;
    L.base = glm::vec4(vl.base_color, m.anisotropy_strength);
    L.tangent = glm::vec4(glm::vec3(vl.tangent), m.anisotropy_rotation);
    L.specular = glm::vec4(m.specular_color, m.specular);
    L.extra.x = m.ior;
    L.extra.y = vl.tangent.w < 0.0f ? -1.0f : 1.0f;
  } else if (vl.kind == LightKind::Spot) {
    L.base = glm::vec4(vl.spot_cos.x, vl.spot_cos.y, 0.0f, 0.0f);
  } else if (vl.kind == LightKind::Directional || vl.kind == LightKind::EnvironmentSample) {
    L.extra.w = scene.bounds.radius();  // the emitting disk (host/light_sources.cpp)
  }
  return L;
}

shader::Receiver make_receiver(const Material& m, const SurfaceMaterial& sm, glm::vec3 x, glm::vec4 tangent,
                               glm::vec3 w_o) {
  shader::Receiver r;
  r.x = x;
  r.w_o = w_o;
  r.brdf = shader::make_brdf_params(sm.base_color, sm.metallic, sm.roughness, m.anisotropy_strength, m.ior,
                                    m.specular, m.specular_color);
  r.frame = shader::make_frame(sm.normal, glm::vec3(tangent), tangent.w < 0.0f ? -1.0f : 1.0f,
                               m.anisotropy_rotation);
  return r;
}

shader::Receiver make_receiver(const Scene& scene, const SurfacePoint& sp, glm::vec3 w_o) {
  const Material& m = scene.materials[std::size_t(sp.material)];
  return make_receiver(m, evaluate_material(scene, m, attributes_of(sp, sp.ns)), sp.p, sp.tangent, w_o);
}

shader::Receiver make_receiver(const Scene& scene, int material, glm::vec3 x, glm::vec3 n, glm::vec4 tangent,
                               glm::vec3 w_o) {
  const Material& m = scene.materials[std::size_t(material)];
  SurfaceAttributes a;
  a.normal = n;
  a.tangent = tangent;
  return make_receiver(m, evaluate_material(scene, m, a), x, tangent, w_o);
}

}  // namespace vsl
