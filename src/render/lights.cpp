#include "render/lights.h"
#include "shared/config.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "host/light_sources.h"
#include "scene/surface_material.h"

namespace vsl {

namespace {

float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace

float shadow_radius(const Scene& scene) { return std::max(scene.bounds.radius(), 1e-6f); }

void cube_range(const Scene& scene, const glm::vec3& p, GpuLight& L) {
  const float far_z = 1.01f * (glm::length(p - scene.bounds.center()) + scene.bounds.radius()) + 1e-6f;
  L.shadow.y = float(SHADOW_NEAR_FRACTION) * far_z;
  L.shadow.z = far_z;
}

int views_of(const GpuLight& light) {
  const int kind = int(light.position.w);
  return kind == LIGHT_DIRECTIONAL ? 1 : (kind == LIGHT_HEMI ? 5 : 6);
}

std::vector<GpuLight> build_direct_lights(const Scene& scene, int area_samples, int env_samples, std::uint64_t seed) {
  std::vector<GpuLight> out;
  for (const PunctualLight& pl : scene.lights) {
    GpuLight L{};
    const glm::vec3 I = pl.color * pl.intensity;
    switch (pl.type) {
      case PunctualLight::Type::Point:
        L.position = glm::vec4(pl.position, float(LIGHT_POINT));
        L.intensity = glm::vec4(I, 0.0f);
        cube_range(scene, pl.position, L);
        break;
      case PunctualLight::Type::Spot:
        L.position = glm::vec4(pl.position, float(LIGHT_SPOT));
        L.axis = glm::vec4(pl.direction, std::cos(pl.outer_cone));
        L.intensity = glm::vec4(I, std::cos(pl.inner_cone));
        cube_range(scene, pl.position, L);
        break;
      case PunctualLight::Type::Directional:
        L.position = glm::vec4(scene.bounds.center(), float(LIGHT_DIRECTIONAL));
        L.axis = glm::vec4(pl.direction, 0.0f);
        L.intensity = glm::vec4(I, 0.0f);
        L.shadow.z = std::max(1.01f * scene.bounds.radius(), 1e-6f);
        break;
    }
    out.push_back(L);
  }

  // The environment: --env-samples beams, each an orthographic shadow map.
  for (const EnvironmentBeam& b : environment_beams(scene.environment, env_samples, seed)) {
    GpuLight L{};
    L.position = glm::vec4(scene.bounds.center(), float(LIGHT_DIRECTIONAL));
    L.axis = glm::vec4(-b.w, 0.0f);
    L.intensity = glm::vec4(b.weight, 0.0f);
    L.shadow.z = std::max(1.01f * scene.bounds.radius(), 1e-6f);
    out.push_back(L);
  }

  const std::vector<EmissiveTriangle> tris = emissive_triangles(scene);
  if (tris.empty() || area_samples <= 0) return out;
  // CDF over emitter power (luminance), so bright emitters get more samples.
  std::vector<double> cdf(tris.size() + 1, 0.0);
  for (std::size_t i = 0; i < tris.size(); ++i)
    cdf[i + 1] = cdf[i] + std::max(double(luminance(tris[i].power)), 0.0);
  const double total = cdf.back();
  if (!(total > 0.0)) return out;

  Pcg32 rng(seed, 0xa4ea);
  const float offset = float(CONFIG_LIGHT_LIFT) * shadow_radius(scene);
  for (int s = 0; s < area_samples; ++s) {
    const double u = (s + rng.uniform()) / area_samples * total;
    std::size_t t = std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin() - 1;
    t = std::min(t, tris.size() - 1);
    while (cdf[t + 1] - cdf[t] <= 0.0 && t > 0) --t;
    const EmissiveTriangle& et = tris[t];
    const double p_t = (cdf[t + 1] - cdf[t]) / total;
    // Uniform point on the triangle (square-root parametrisation).
    const float su = std::sqrt(rng.uniform());
    const float v = rng.uniform();
    const glm::vec3 a = scene.vertices[scene.indices[3 * et.triangle]].position;
    const glm::vec3 b = scene.vertices[scene.indices[3 * et.triangle + 1]].position;
    const glm::vec3 c = scene.vertices[scene.indices[3 * et.triangle + 2]].position;
    const glm::vec3 p = (1.0f - su) * a + su * (1.0f - v) * b + su * v * c;
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const Material& m = scene.materials[et.material];
    // A double-sided emitter: one side per sample, each with probability
    // 1/2 (et.power counts both), as the light tracer picks it. The point
    // sits just off the chosen side, so the emitter's own surface hides it
    // from the other.
    float sides = 1.0f;
    if (m.double_sided) {
      sides = 2.0f;
      if (rng.uniform() < 0.5f) n = -n;
    }
    GpuLight L{};
    L.position = glm::vec4(p + offset * n, float(LIGHT_AREA_SAMPLE));
    L.axis = glm::vec4(n, 0.0f);
    // The point's own radiance (a textured emitter varies over the triangle).
    const glm::vec3 le = emission_at(scene, m, triangle_attributes(scene, et.triangle, su * (1.0f - v), su * v));
    L.intensity = glm::vec4(le * float(sides * et.area / (p_t * area_samples)), 0.0f);
    cube_range(scene, p, L);
    out.push_back(L);
  }
  return out;
}

std::vector<LightBatch> make_batches(std::vector<GpuLight>& lights, std::uint32_t max_layers,
                                     std::vector<GpuShadowView>& views, std::uint32_t max_lights) {
  if (max_lights < 1) fail("a light batch must hold at least one light");
  if (max_layers < 6) fail("shadow-map array holds only ", max_layers, " layers; a cube needs 6");
  std::vector<LightBatch> batches;
  views.clear();
  LightBatch cur;
  std::uint32_t layer = 0;
  for (std::uint32_t i = 0; i < lights.size(); ++i) {
    const std::uint32_t nv = std::uint32_t(views_of(lights[i]));
    if (layer + nv > max_layers || cur.light_count >= max_lights) {
      batches.push_back(cur);
      cur = LightBatch{i, 0, std::uint32_t(views.size()), 0};
      layer = 0;
    }
    lights[i].shadow.x = float(layer);
    for (std::uint32_t f = 0; f < nv; ++f) views.push_back({i, f, layer + f, 0});
    layer += nv;
    cur.light_count++;
    cur.view_count += nv;
    cur.layer_count = layer;
  }
  if (cur.light_count) batches.push_back(cur);
  return batches;
}

}  // namespace vsl
