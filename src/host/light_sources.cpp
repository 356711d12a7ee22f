#include "host/light_sources.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "host/ray_scene.h"
#include "scene/surface_material.h"

namespace vsl {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Orthonormal t, b around unit n (Duff et al. 2017, "Building an
// Orthonormal Basis, Revisited").
void basis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  const float s = n.z >= 0.0f ? 1.0f : -1.0f;
  const float a = -1.0f / (s + n.z);
  const float k = n.x * n.y * a;
  t = glm::vec3(1.0f + s * n.x * n.x * a, s * k, -s * n.x);
  b = glm::vec3(k, s + n.y * n.y * a, -n.y);
}

// A direction with 1 - cos(theta) = omc about `axis`, azimuth 2 pi u.
glm::vec3 around(const glm::vec3& axis, double omc, float u) {
  glm::vec3 t, b;
  basis(axis, t, b);
  const double sin_t = std::sqrt(std::max(0.0, omc * (2.0 - omc)));
  const double phi = 2.0 * kPi * u;
  const glm::vec3 d = t * float(sin_t * std::cos(phi)) + b * float(sin_t * std::sin(phi)) +
                      axis * float(1.0 - omc);
  return glm::normalize(d);
}

// 53 random bits in [0, 1).
double uniform_double(Pcg32& rng) {
  const std::uint64_t hi = rng.next() >> 5;  // 27 bits
  const std::uint64_t lo = rng.next() >> 6;  // 26 bits
  return double((hi << 26) | lo) * (1.0 / 9007199254740992.0);
}

struct SpotShape {
  double omc_inner;  // 1 - cos(inner)
  double omc_outer;  // 1 - cos(outer)
  double cap() const { return omc_inner; }
  double band() const { return (omc_outer - omc_inner) / 3.0; }
};

SpotShape spot_shape(const PunctualLight& l) {
  const double outer = std::clamp(double(l.outer_cone), 0.0, kPi);
  const double inner = std::clamp(double(l.inner_cone), 0.0, outer);
  return {one_minus_cos(inner), one_minus_cos(outer)};
}

}  // namespace

glm::dvec3 punctual_power(const PunctualLight& light, const Bounds& bounds) {
  const glm::dvec3 I = glm::dvec3(light.color) * double(light.intensity);
  switch (light.type) {
    case PunctualLight::Type::Point:
      return 4.0 * kPi * I;
    case PunctualLight::Type::Spot: {
      // Integral over the sphere of t^2: the inner cap is 2 pi (1 - cos_inner),
      // the band 2 pi (cos_inner - cos_outer) / 3. When inner == outer the
      // band is empty (a hard edge).
      const SpotShape s = spot_shape(light);
      return 2.0 * kPi * (s.cap() + s.band()) * I;
    }
    case PunctualLight::Type::Directional: {
      const double r = bounds.radius();
      return kPi * r * r * I;
    }
  }
  return glm::dvec3(0.0);
}

glm::dvec3 environment_power(const Environment& env, const Bounds& bounds) {
  const double r = bounds.radius();
  return env.present() ? kPi * r * r * env.integral() : glm::dvec3(0.0);
}

SourceTable build_sources(const Scene& scene) {
  SourceTable table;
  table.triangles = emissive_triangles(scene);
  for (std::size_t i = 0; i < table.triangles.size(); ++i) {
    LightSource s;
    s.type = LightSource::Type::Triangle;
    s.index = int(i);
    s.power = glm::dvec3(table.triangles[i].power);
    table.sources.push_back(s);
  }
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const PunctualLight& l = scene.lights[i];
    LightSource s;
    s.type = l.type == PunctualLight::Type::Point  ? LightSource::Type::Point
             : l.type == PunctualLight::Type::Spot ? LightSource::Type::Spot
                                                   : LightSource::Type::Directional;
    s.index = int(i);
    s.power = punctual_power(l, scene.bounds);
    table.sources.push_back(s);
  }
  if (scene.environment.present()) {
    LightSource s;
    s.type = LightSource::Type::Environment;
    s.power = environment_power(scene.environment, scene.bounds);
    table.sources.push_back(s);
  }

  double total = 0.0;
  for (const LightSource& s : table.sources) {
    table.total_power += s.power;
    const double w = luminance(s.power);
    if (std::isfinite(w) && w > 0.0) total += w;
  }
  if (!(total > 0.0) || !std::isfinite(total)) return table;  // nothing to emit
  table.cdf.assign(table.sources.size() + 1, 0.0);
  for (std::size_t i = 0; i < table.sources.size(); ++i) {
    const double w = luminance(table.sources[i].power);
    const double p = (std::isfinite(w) && w > 0.0) ? w / total : 0.0;
    table.sources[i].probability = p;
    table.cdf[i + 1] = table.cdf[i] + p;
  }
  table.cdf.back() = 1.0;
  return table;
}

std::vector<EnvironmentBeam> environment_beams(const Environment& env, int count, std::uint64_t seed) {
  std::vector<EnvironmentBeam> out;
  if (!env.present() || count <= 0) return out;
  Pcg32 rng(seed, 0x656e76);
  const double ox = rng.uniform(), oy = rng.uniform();
  for (int k = 0; k < count; ++k) {
    // R2 (Roberts 2018): the plastic constant's powers.
    double u = ox + 0.7548776662466927 * (k + 1), v = oy + 0.5698402909980532 * (k + 1);
    u -= std::floor(u);
    v -= std::floor(v);
    float pdf = 0.0f;
    EnvironmentBeam b;
    b.w = env.sample(glm::vec2(float(u), float(v)), pdf);
    if (!(pdf > 0.0f)) continue;
    b.weight = env.radiance(b.w) / (pdf * float(count));
    out.push_back(b);
  }
  return out;
}

Emission sample_emission(const Scene& scene, const SourceTable& table, Pcg32& rng) {
  if (!table.any()) fail("light tracer: no light source emits");
  // The source: the first with cdf[i] <= u < cdf[i+1] and positive probability.
  const double u = uniform_double(rng);
  std::size_t i = std::size_t(std::upper_bound(table.cdf.begin(), table.cdf.end(), u) -
                              table.cdf.begin()) - 1;
  i = std::min(i, table.sources.size() - 1);
  while (table.sources[i].probability <= 0.0 && i > 0) --i;
  while (table.sources[i].probability <= 0.0 && i + 1 < table.sources.size()) ++i;
  const LightSource& src = table.sources[i];

  Emission e;
  VirtualLight& r = e.record;
  r.bounce = 0;
  r.phi = glm::vec3(src.power / src.probability);
  const float u1 = rng.uniform();
  const float u2 = rng.uniform();
  const float u3 = rng.uniform();
  switch (src.type) {
    case LightSource::Type::Triangle: {
      const EmissiveTriangle& et = table.triangles[std::size_t(src.index)];
      const glm::vec3 a = scene.vertices[scene.indices[3 * std::size_t(et.triangle)]].position;
      const glm::vec3 b = scene.vertices[scene.indices[3 * std::size_t(et.triangle) + 1]].position;
      const glm::vec3 c = scene.vertices[scene.indices[3 * std::size_t(et.triangle) + 2]].position;
      // Uniform on the triangle (square-root parametrisation).
      const float su = std::sqrt(u1);
      r.p = (1.0f - su) * a + (su * (1.0f - u2)) * b + (su * u2) * c;
      // A textured emitter: the power this triangle was chosen by is its
      // mean over the triangle; this point carries its own radiance.
      const Material& em = scene.materials[std::size_t(et.material)];
      if (em.emissive_texture.present()) {
        const glm::vec3 le = emission_at(scene, em, triangle_attributes(scene, et.triangle, su * (1.0f - u2), su * u2));
        r.phi *= le / glm::max(et.mean_emission, glm::vec3(1e-30f));
      }
      glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
      const float u4 = rng.uniform();
      if (scene.materials[std::size_t(et.material)].double_sided && u4 < 0.5f) n = -n;
      const float u5 = rng.uniform();
      // Cosine about n: 1 - cos = 1 - sqrt(1 - u) (Malley).
      e.dir = around(n, 1.0 - std::sqrt(1.0 - double(u3)), u5);
      const glm::vec3 m = glm::max(glm::max(glm::abs(a), glm::abs(b)), glm::abs(c));
      e.origin = offset_ray_origin(r.p, n, std::max(m.x, std::max(m.y, m.z)));
      r.kind = LightKind::AreaSample;
      r.n = n;
      r.material = et.material;
      break;
    }
    case LightSource::Type::Point: {
      const PunctualLight& l = scene.lights[std::size_t(src.index)];
      r.kind = LightKind::Point;
      r.p = l.position;
      r.n = glm::vec3(0.0f);  // no axis
      // Uniform sphere: 1 - cos uniform in [0, 2].
      e.dir = around(glm::vec3(0.0f, 0.0f, 1.0f), 2.0 * double(u1), u2);
      e.origin = l.position;
      break;
    }
    case LightSource::Type::Spot: {
      const PunctualLight& l = scene.lights[std::size_t(src.index)];
      const glm::vec3 axis = glm::normalize(l.direction);
      const SpotShape s = spot_shape(l);
      // Density over directions proportional to the falloff: the cap (t = 1)
      // uniformly, or the band with density t^2 in cos, i.e. t = cbrt(u).
      double omc;
      const double total = s.cap() + s.band();
      if (double(u1) * total < s.cap()) {
        omc = double(u2) * s.omc_inner;
      } else {
        const double t = std::cbrt(double(u2));
        omc = s.omc_outer - (s.omc_outer - s.omc_inner) * t;
      }
      e.dir = around(axis, omc, u3);
      e.origin = l.position;
      r.kind = LightKind::Spot;
      r.p = l.position;
      r.n = axis;
      r.spot_cos = glm::vec2(float(1.0 - s.omc_inner), float(1.0 - s.omc_outer));
      break;
    }
    case LightSource::Type::Environment: {
      float pdf = 0.0f;
      const glm::vec3 w = scene.environment.sample(glm::vec2(u1, u2), pdf);  // toward the sky
      const float R = scene.bounds.radius();
      glm::vec3 t, b;
      basis(-w, t, b);
      const float rr = R * std::sqrt(u3);
      const float phi = float(2.0 * kPi) * rng.uniform();
      r.kind = LightKind::EnvironmentSample;
      r.n = -w;
      r.p = scene.bounds.center() + (1.01f * R) * w + rr * (std::cos(phi) * t + std::sin(phi) * b);
      // src.power is pi R^2 times the integral; this direction carries L / pdf of it.
      r.phi = pdf > 0.0f ? glm::vec3(kPi * double(R) * R / src.probability) * scene.environment.radiance(w) / pdf
                         : glm::vec3(0.0f);
      e.dir = -w;
      e.origin = r.p;
      break;
    }
    case LightSource::Type::Directional: {
      const PunctualLight& l = scene.lights[std::size_t(src.index)];
      const glm::vec3 dir = glm::normalize(l.direction);
      const float R = scene.bounds.radius();
      glm::vec3 t, b;
      basis(dir, t, b);
      const float rr = R * std::sqrt(u1);
      const float phi = float(2.0 * kPi) * u2;
      r.kind = LightKind::Directional;
      r.p = scene.bounds.center() - (1.01f * R) * dir + rr * (std::cos(phi) * t + std::sin(phi) * b);
      r.n = dir;
      e.dir = dir;
      e.origin = r.p;
      break;
    }
  }
  return e;
}

}  // namespace vsl
