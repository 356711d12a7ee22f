// The real light sources the light tracer emits from (docs/method.md section 6):
// their powers, the power-proportional choice among them, and emission
// sampling (a start point, a direction and the bounce-0 virtual light).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/random.h"
#include "host/virtual_light.h"
#include "scene/scene.h"

namespace vsl {

// Rec. 709 luminance: the weight of a source in the selection CDF.
inline double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// Power (W, RGB) that a punctual light emits, glTF units read radiometrically:
//   point: 4 pi I;
//   spot: 2 pi I ((1 - cos_inner) + (cos_inner - cos_outer) / 3), the integral
//         of glTF's falloff t^2, t = clamp((cos - cos_outer) / (cos_inner - cos_outer));
//   directional: E pi R^2 with R = bounds.radius(), the part that meets the scene.
// I and E are color * intensity. The environment's: pi R^2 times the
// integral of its radiance over the sphere (each direction's light crossing
// the disk of radius R that faces it).
glm::dvec3 punctual_power(const PunctualLight& light, const Bounds& bounds);
glm::dvec3 environment_power(const Environment& env, const Bounds& bounds);

struct LightSource {
  enum class Type { Triangle, Point, Spot, Directional, Environment };
  Type type = Type::Point;
  int index = 0;         // into SourceTable::triangles or Scene::lights
  glm::dvec3 power{0.0};  // RGB, W
  double probability = 0.0;  // of being chosen for a path
};

struct SourceTable {
  std::vector<EmissiveTriangle> triangles;  // emissive_triangles(scene)
  std::vector<LightSource> sources;         // triangles first, then Scene::lights order, then the environment
  std::vector<double> cdf;                  // size sources + 1, over luminance, cdf.back() == 1
  glm::dvec3 total_power{0.0};              // every source, selectable or not
  bool any() const { return !cdf.empty(); }  // some source has positive luminance
};

SourceTable build_sources(const Scene& scene);

// A path's start: the bounce-0 record and the ray leaving the source.
struct Emission {
  VirtualLight record;   // phi = power / probability (the caller divides by #paths)
  glm::vec3 origin{0.0f};  // already offset off the emitting surface
  glm::vec3 dir{0.0f};     // unit
};

// Chooses a source by the CDF and samples it: a uniform point on an emitting
// triangle with cosine emission about the emitting side (a double-sided
// emitter picks its side with probability 1/2); a uniform direction for a
// point light; the exact glTF falloff for a spot (a mixture of the uniform
// inner cap and the falloff band, inverted analytically, so every photon has
// the same weight); a uniform point on a disk of radius R perpendicular to a
// directional light, 1.01 R upstream of the bounds' centre.
Emission sample_emission(const Scene& scene, const SourceTable& table, Pcg32& rng);

// The environment's direct light as `count` parallel beams: directions w
// toward the sky drawn by its importance (a rotated R2 sequence, so the
// set is stratified), each weighted by L(w) / (pdf(w) count), so that
// sum_k weight_k f(w_k) estimates the integral of L(w) f(w) over the sphere.
struct EnvironmentBeam {
  glm::vec3 w{0.0f, 1.0f, 0.0f};  // unit, toward the sky (light travels along -w)
  glm::vec3 weight{0.0f};         // irradiance-like: W/m^2 on a surface facing w
};
std::vector<EnvironmentBeam> environment_beams(const Environment& env, int count, std::uint64_t seed);

// 1 - cos(angle), without cancellation for small angles.
inline double one_minus_cos(double angle) {
  const double s = std::sin(0.5 * angle);
  return 2.0 * s * s;
}

}  // namespace vsl
