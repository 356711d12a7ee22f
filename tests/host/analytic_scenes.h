// Scenes with known radiance, built in code for the integrator tests.
#pragma once

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "support/scene_builder.h"

namespace vsl::test {

// pbrt's furnace: inside a closed sphere of albedo a and emission e,
// radiance is e / (1 - a) everywhere (1 for a = e = 0.5). Lambert only
// (specular 0), double-sided, the camera at the centre.
inline Scene furnace_scene(float albedo = 0.5f, float emission = 0.5f, int subdivisions = 3) {
  Scene s;
  Material m;
  m.base_color = glm::vec4(glm::vec3(albedo), 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.specular = 0.0f;
  m.emission = glm::vec3(emission);
  m.double_sided = true;
  s.materials.push_back(m);
  // Icosphere.
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p = glm::normalize(p);
  std::vector<glm::uvec3> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                               {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int k = 0; k < subdivisions; ++k) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      return mid[key] = uint32_t(v.size() - 1);
    };
    std::vector<glm::uvec3> g;
    for (auto tri : f) {
      const uint32_t a = midpoint(tri.x, tri.y), b = midpoint(tri.y, tri.z), c = midpoint(tri.z, tri.x);
      g.push_back({tri.x, a, c});
      g.push_back({tri.y, b, a});
      g.push_back({tri.z, c, b});
      g.push_back({a, b, c});
    }
    f = g;
  }
  for (auto tri : f)
    for (uint32_t i : {tri.x, tri.z, tri.y}) {  // reversed: front faces point inward
      Vertex vx;
      vx.position = v[i];
      vx.normal = -v[i];
      s.indices.push_back(uint32_t(s.vertices.size()));
      s.vertices.push_back(vx);
      s.bounds.extend(v[i]);
    }
  s.primitives.push_back({0, uint32_t(s.indices.size()), 0});
  Camera cam;
  cam.position = glm::vec3(0.0f);
  cam.forward = glm::vec3(0, 0, -1);
  cam.up = glm::vec3(0, 1, 0);
  cam.yfov = 1.2f;
  cam.znear = 1e-3f;
  s.cameras.push_back(cam);
  return s;
}

// A Lambert plane z = 0 (albedo a, specular 0) under a point light of
// intensity I at height h, seen from above.
inline Scene lit_plane_scene(float albedo, float intensity, glm::vec3 light) {
  Scene s;
  Material m;
  m.base_color = glm::vec4(glm::vec3(albedo), 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.specular = 0.0f;
  s.materials.push_back(m);
  add_quad(s, {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}}, glm::vec3(0, 0, 1), 0);
  PunctualLight pl;
  pl.position = light;
  pl.intensity = intensity;
  s.lights.push_back(pl);
  s.cameras.push_back(look_at({0.3f, -1.0f, 2.5f}, glm::vec3(0.0f), {0, 0, 1}, 0.8f));
  return s;
}

}  // namespace vsl::test

namespace vsl::test {

// A lamp close under a ceiling (issue 12): a 2 x 2 m single-sided Lambert
// ceiling (albedo 0.7, specular 0) at y = 2 facing down, a 0.5 x 0.5 m
// single-sided emitter 0.2 m below it facing up (radiance 40, black), and
// optionally a 2 x 2 m floor like the ceiling at y = 0 facing up, which the
// lamp lights only through the ceiling.
struct LampScene {
  static constexpr float kAlbedo = 0.7f;
  static constexpr float kRadiance = 40.0f;
  static constexpr float kCeiling = 2.0f;
  static constexpr float kLamp = 1.8f;
  static constexpr float kHalf = 0.25f;  // lamp half-size
  // The lamp's corners, counter-clockwise seen from above (its front).
  static std::vector<glm::dvec3> lamp() {
    return {{-kHalf, kLamp, -kHalf}, {-kHalf, kLamp, kHalf}, {kHalf, kLamp, kHalf}, {kHalf, kLamp, -kHalf}};
  }
};

inline Scene lamp_under_ceiling_scene(bool floor, const Camera& camera) {
  Scene s;
  Material white;
  white.base_color = glm::vec4(glm::vec3(LampScene::kAlbedo), 1.0f);
  white.metallic = 0.0f;
  white.roughness = 1.0f;
  white.specular = 0.0f;
  Material lamp = white;
  lamp.base_color = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  lamp.emission = glm::vec3(LampScene::kRadiance);
  s.materials = {white, lamp};
  const float c = LampScene::kCeiling, l = LampScene::kLamp, h = LampScene::kHalf;
  add_quad(s, {{-1, c, -1}, {1, c, -1}, {1, c, 1}, {-1, c, 1}}, {0, -1, 0}, 0);
  add_quad(s, {{-h, l, -h}, {-h, l, h}, {h, l, h}, {h, l, -h}}, {0, 1, 0}, 1);
  if (floor) add_quad(s, {{-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}}, {0, 1, 0}, 0);
  s.cameras.push_back(camera);
  return s;
}

}  // namespace vsl::test
