// Light tracing (docs/method.md section 6): paths from the real sources, in
// proportion to their power, leave a virtual light at the source (bounce 0)
// and at every surface vertex that can reflect (bounce >= 1).
//
// Power: path i starts at source s, chosen with probability P_s (luminance
// of its RGB power over the total), carrying Phi = power_s / (P_s * P), P
// the number of paths. The sum of all bounce-0 records then estimates the
// emitted power without bias (exactly when the sources share one colour),
// and a bounce-k record carries the power that arrives there by that path.
//
// Transport choices (written down where they are made, in light_tracer.cpp):
//   - every surface reflects on both sides (glTF culls back faces of
//     single-sided materials when rendering, but light still arrives there);
//     normals are turned toward the side the light arrived from;
//   - no virtual light on a perfect mirror (metallic >= 1, roughness <= 0.02),
//     the path continues through it; none on a black surface (is_black), the
//     path ends there;
//   - continuation by brdf_sample, throughput *= f cos / pdf with cos about
//     the record's normal (no adjoint shading-normal correction); a direction
//     below the geometric surface ends the path;
//   - Russian roulette from bounce 2 on, survival min(1, max_c beta_c / Phi_c);
//   - at most max_depth bounces (records have bounce <= max_depth).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "host/ray_scene.h"
#include "scene/surface_material.h"
#include "host/virtual_light.h"
#include "scene/scene.h"

namespace vsl {

struct LightTraceOptions {
  std::uint64_t target_lights = 10000;  // stop after the first path that reaches it
  // Merge each directional light's bounce-0 records into one, which counts
  // nothing toward the target. They differ only in their point on the
  // beam's disk, which no estimator uses, so one record with their summed
  // power is exact; a sun that mostly misses the scene then costs neither
  // memory nor shadow maps for each path that left it. The environment's
  // bounce-0 records (one direction each) are dropped, uncounted: the
  // renderer represents its direct light by stratified samples of its own.
  bool merge_directional = false;
  std::uint64_t seed = 1;
  int max_depth = 31;  // bounces after leaving the source (light_tracer_depth(32))
  int threads = 0;    // 0 = all cores; the output does not depend on it
};

struct LightSet {
  std::vector<VirtualLight> lights;  // the merged directional records first (merge_directional),
                                     // then path 0's records, path 1's, ...
  glm::dvec3 emitted_power{0.0};     // sum of every source's RGB power (W)
  std::uint64_t paths = 0;           // P, the smallest count with counted lights >= target
                                     // (or 64 * target + 4096 paths, if fewer arise)
};

// Deterministic: path i draws from Pcg32(seed, i) only, so for one seed the
// records (and their order) are the same for every thread count. Throws
// vsl::Error for a negative max_depth. No emitting source: no lights.
LightSet trace_lights(const RayScene& rays, const Scene& scene, const LightTraceOptions& options);

// The light tracer's bounce limit for a longest path of `max_depth`
// scattering events (pbrt's maxdepth, as the path tracer counts): a bounce-b
// record reaches the eye after b + 1 of them.
inline int light_tracer_depth(int max_depth) { return max_depth - 1; }

// A perfect mirror hosts no virtual light (its BRDF is a delta): metallic
// and roughness as evaluated at the point (textures applied).
inline bool is_perfect_mirror(float metallic, float roughness) { return metallic >= 1.0f && roughness <= 0.02f; }

// A surface whose BRDF is zero for every pair of directions (a black
// dielectric with no specular lobe) hosts no virtual light either: it would
// light nothing, and the path ends there.
inline bool is_black(const Material& m, float metallic, const glm::vec3& base_color) {
  return metallic <= 0.0f && m.specular <= 0.0f && base_color.x <= 0.0f && base_color.y <= 0.0f &&
         base_color.z <= 0.0f;
}

}  // namespace vsl
