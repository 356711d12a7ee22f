#include "bench/bench_scene.h"

#include <cmath>

#include "host/pack_light.h"
#include "host/virtual_light.h"
#include "scene/builder.h"
#include "scene/camera.h"
#include "shared/vsl.h"

namespace vsl {

Scene bench_plane(const PlaneMaterial& pm, int cells) {
  Scene s;
  s.source = "bench plane";
  Material m;
  m.name = "plane";
  m.base_color = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.roughness = pm.roughness;
  m.metallic = pm.metallic;
  m.anisotropy_strength = pm.anisotropy;
  s.materials.push_back(m);
  add_grid(s, {-1.0f, 0.0f, 1.0f}, {2.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -2.0f}, cells, cells, 0);
  // From 2.5 above, the plane just fills a square image.
  s.cameras.push_back(look_at_camera({0.0f, 2.5f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f},
                                     2.0f * std::atan(1.0f / 2.5f)));
  s.bounds.extend({0.0f, 2.5f, 0.0f});
  return s;
}

std::vector<shader::VslLight> bench_lights(const Scene& plane, int n, float radius) {
  std::vector<shader::VslLight> out;
  const int side = std::max(1, int(std::ceil(std::sqrt(double(n)))));
  for (int k = 0; k < n; ++k) {
    VirtualLight vl;
    const float u = (float(k % side) + 0.5f) / float(side), v = (float(k / side) + 0.5f) / float(side);
    vl.p = glm::vec3(-0.9f + 1.8f * u, 1.0f, -0.9f + 1.8f * v);
    vl.n = glm::vec3(0.0f, -1.0f, 0.0f);  // reflecting downward, toward the plane
    vl.w_in = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    vl.phi = glm::vec3(1.0f / float(n));
    vl.radius = radius;
    vl.material = 0;
    vl.bounce = 1;
    vl.kind = LightKind::Surface;
    vl.base_color = glm::vec3(0.8f);
    out.push_back(pack_light(vl, plane));
  }
  return out;
}

ShadingWork shading_work(const Scene& plane, const std::vector<shader::VslLight>& lights, int W, int H, Method method,
                         float multiplier) {
  ShadingWork w;
  const Camera cam = active_camera(plane);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      glm::vec3 o, d;
      camera_ray(cam, W, H, float(x) + 0.5f, float(y) + 0.5f, o, d);
      if (!(d.y < 0.0f)) continue;
      const glm::vec3 p = o + d * (-o.y / d.y);
      if (std::abs(p.x) > 1.0f || std::abs(p.z) > 1.0f) continue;  // background: no receiver
      const shader::Receiver r =
          make_receiver(plane, 0, p, {0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 1.0f}, -d);
      for (const shader::VslLight& L : lights) {
        ++w.pairs;
        if (method != Method::Vsl || !(L.p_radius.w > 0.0f)) {
          ++w.samples;
          continue;
        }
        const shader::LightEval e = shader::light_eval(L);
        glm::vec3 axis;
        const float sin2 = shader::vsl_cone(r, L, axis);
        if (sin2 <= float(VSL_FAR_SIN2)) {
          ++w.samples;
          continue;
        }
        const std::uint32_t n = shader::vsl_sample_count(r, e, sin2, multiplier);
        w.samples += n;
        if (shader::vsl_balance(shader::lobe_solid_angle(r.brdf), e, sin2)) w.mis_samples += n;
      }
    }
  return w;
}

}  // namespace vsl
