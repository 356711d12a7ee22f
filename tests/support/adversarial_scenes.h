// Scenes built to attack the estimators' assumptions (issue 12): thin and
// single-sided geometry, lights next to surfaces and outside the room, a
// sun through a window, surfaces seen and lit from behind. Each is small
// enough for agreement tests at a few thousand lights.
#pragma once

#include <cmath>

#include "scene/builder.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "scene/subdivide.h"

namespace vsl::test {

inline vsl::Material lambert(glm::vec3 albedo, bool double_sided = false) {
  vsl::Material m;
  m.base_color = glm::vec4(albedo, 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.specular = 0.0f;
  m.double_sided = double_sided;
  return m;
}

inline vsl::Material glossy(glm::vec3 base, float metallic, float roughness) {
  vsl::Material m;
  m.base_color = glm::vec4(base, 1.0f);
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

inline vsl::Material emitter(float radiance) {
  vsl::Material m = lambert(glm::vec3(0.0f));
  m.emission = glm::vec3(radiance);
  return m;
}

// An axis-aligned quad in the plane `axis` = c (0 x, 1 y, 2 z) over
// [a0, a1] x [b0, b1] of the other two axes in cyclic order, facing +axis
// when `positive`, else -axis.
inline void add_axis_quad(Scene& s, int axis, float c, float a0, float a1, float b0, float b1, bool positive,
                          int material) {
  auto at = [&](float a, float b) {
    glm::vec3 p(0.0f);
    p[axis] = c;
    p[(axis + 1) % 3] = a;
    p[(axis + 2) % 3] = b;
    return p;
  };
  glm::vec3 n(0.0f);
  n[axis] = positive ? 1.0f : -1.0f;
  if (positive)
    add_quad(s, {at(a0, b0), at(a1, b0), at(a1, b1), at(a0, b1)}, n, material);
  else
    add_quad(s, {at(a0, b0), at(a0, b1), at(a1, b1), at(a1, b0)}, n, material);
}

// A thin double-sided shelf (one quad, 1 x 1 m at y = 0.6) over a 3 x 3 m
// Lambert floor, under a small area lamp at y = 1.6 facing down. The shelf's
// underside gets no direct light, only what the floor reflects up to it,
// while its top, a few float ULPs away, is in full light. The camera sits
// under the shelf, looking up at that underside, or above, at the scene.
inline Scene thin_shelf_scene(bool camera_under_shelf) {
  Scene s;
  s.materials = {lambert(glm::vec3(0.7f)), lambert(glm::vec3(0.7f), true), emitter(30.0f)};
  add_axis_quad(s, 1, 0.0f, -1.5f, 1.5f, -1.5f, 1.5f, true, 0);   // floor (y axis: a = z, b = x)
  add_axis_quad(s, 1, 0.6f, -0.5f, 0.5f, -0.5f, 0.5f, true, 1);   // shelf
  add_axis_quad(s, 1, 1.6f, -0.15f, 0.15f, -0.15f, 0.15f, false, 2);  // lamp, facing down
  s.cameras.push_back(camera_under_shelf
                          ? look_at_camera({0.0f, 0.1f, 0.0f}, {0.0f, 0.6f, 0.0f}, {0.0f, 0.0f, 1.0f}, 1.2f)
                          : look_at_camera({0.0f, 1.4f, 2.6f}, {0.0f, 0.2f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.9f));
  return s;
}

// A closed 4 x 2.5 x 4 m room of zero-thickness, single-sided walls facing
// in, with a 1.6 x 1 m window in the wall z = 0, and a sun outside shining
// in through it onto the floor near that wall. The sun also lights the
// outside of the roof and the walls (their back faces). The camera looks
// away from the sunlit patch: all it sees is lit by bounces.
inline Scene sun_room_scene() {
  Scene s;
  s.materials = {lambert(glm::vec3(0.75f)), glossy(glm::vec3(0.5f, 0.35f, 0.2f), 0.0f, 0.3f),
                 glossy(glm::vec3(0.8f), 1.0f, 0.35f)};
  const float W = 4.0f, H = 2.5f, D = 4.0f;
  add_axis_quad(s, 1, 0.0f, 0.0f, D, 0.0f, W, true, 1);    // floor, glossy wood (a = z, b = x)
  add_axis_quad(s, 1, H, 0.0f, D, 0.0f, W, false, 0);      // ceiling
  add_axis_quad(s, 0, 0.0f, 0.0f, H, 0.0f, D, true, 0);    // west wall x = 0 (a = y, b = z)
  add_axis_quad(s, 0, W, 0.0f, H, 0.0f, D, false, 2);      // east wall, rough metal
  add_axis_quad(s, 2, D, 0.0f, W, 0.0f, H, false, 0);      // far wall z = D (a = x, b = y)
  // The window wall z = 0 facing +z, around the opening [1.2, 2.8] x [1, 2].
  add_axis_quad(s, 2, 0.0f, 0.0f, 1.2f, 0.0f, H, true, 0);
  add_axis_quad(s, 2, 0.0f, 2.8f, W, 0.0f, H, true, 0);
  add_axis_quad(s, 2, 0.0f, 1.2f, 2.8f, 0.0f, 1.0f, true, 0);
  add_axis_quad(s, 2, 0.0f, 1.2f, 2.8f, 2.0f, H, true, 0);
  PunctualLight sun;
  sun.type = PunctualLight::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(0.1f, -0.8f, 0.6f));
  sun.intensity = 15.0f;
  s.lights.push_back(sun);
  s.cameras.push_back(look_at_camera({2.0f, 1.5f, 0.3f}, {2.0f, 1.1f, 4.0f}, {0.0f, 1.0f, 0.0f}, 1.1f));
  return s;
}

// A single-sided plane facing up, lit and seen from below: the convention
// that every surface reflects on both faces (README, conventions) makes its
// underside as bright as its top would be.
inline Scene backface_scene() {
  Scene s;
  s.materials = {lambert(glm::vec3(0.6f))};
  add_axis_quad(s, 1, 0.0f, -1.0f, 1.0f, -1.0f, 1.0f, true, 0);
  PunctualLight p;
  p.position = glm::vec3(0.3f, -0.8f, 0.1f);
  p.intensity = 2.0f;
  s.lights.push_back(p);
  s.cameras.push_back(look_at_camera({0.0f, -1.6f, 1.2f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f));
  return s;
}

// A point light 1 cm under the ceiling of a closed 2 x 2 x 2 m Lambert box:
// the bounce-0 records stack on one point next to a surface.
inline Scene point_near_ceiling_scene() {
  Scene s;
  s.materials = {lambert(glm::vec3(0.7f)), lambert(glm::vec3(0.7f, 0.3f, 0.2f))};
  add_axis_quad(s, 1, 0.0f, -1.0f, 1.0f, -1.0f, 1.0f, true, 0);
  add_axis_quad(s, 1, 2.0f, -1.0f, 1.0f, -1.0f, 1.0f, false, 0);
  add_axis_quad(s, 0, -1.0f, 0.0f, 2.0f, -1.0f, 1.0f, true, 1);
  add_axis_quad(s, 0, 1.0f, 0.0f, 2.0f, -1.0f, 1.0f, false, 0);
  add_axis_quad(s, 2, -1.0f, -1.0f, 1.0f, 0.0f, 2.0f, true, 0);
  add_axis_quad(s, 2, 1.0f, -1.0f, 1.0f, 0.0f, 2.0f, false, 0);
  PunctualLight p;
  p.position = glm::vec3(0.2f, 1.99f, -0.1f);
  p.intensity = 1.5f;
  s.lights.push_back(p);
  s.cameras.push_back(look_at_camera({0.0f, 1.0f, 0.95f}, {0.0f, 1.2f, -1.0f}, {0.0f, 1.0f, 0.0f}, 1.4f));
  return s;
}

// A box on a ground plane under a sun, in view: the sun's direct light and
// the box's shadow fill the image, its bounce the rest.
inline Scene sunlit_box_scene() {
  Scene s;
  s.materials = {lambert(glm::vec3(0.5f)), glossy(glm::vec3(0.7f, 0.5f, 0.3f), 0.0f, 0.3f)};
  add_axis_quad(s, 1, 0.0f, -3.0f, 3.0f, -3.0f, 3.0f, true, 0);  // ground
  add_axis_quad(s, 1, 1.0f, -0.5f, 0.5f, -0.5f, 0.5f, true, 1);  // box top
  add_axis_quad(s, 0, 0.5f, 0.0f, 1.0f, -0.5f, 0.5f, true, 1);    // +x side
  add_axis_quad(s, 0, -0.5f, 0.0f, 1.0f, -0.5f, 0.5f, false, 1);  // -x side
  add_axis_quad(s, 2, 0.5f, -0.5f, 0.5f, 0.0f, 1.0f, true, 1);    // +z side
  add_axis_quad(s, 2, -0.5f, -0.5f, 0.5f, 0.0f, 1.0f, false, 1);  // -z side
  PunctualLight sun;
  sun.type = PunctualLight::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -0.8f, -0.3f));
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
  s.cameras.push_back(look_at_camera({1.5f, 2.5f, 3.5f}, {0.0f, 0.3f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.9f));
  return s;
}

// A UV sphere of `rings` x 2 `rings` quads (two triangles each), facing out.
inline void add_sphere(Scene& s, glm::vec3 centre, float radius, int rings, int material) {
  const auto base = std::uint32_t(s.vertices.size());
  const int segs = 2 * rings;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segs; ++j) {
      const float th = float(M_PI) * float(i) / float(rings), ph = 2.0f * float(M_PI) * float(j) / float(segs);
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      Vertex v;
      v.position = centre + radius * n;
      v.normal = n;
      s.vertices.push_back(v);
      s.bounds.extend(v.position);
    }
  const std::uint32_t first = std::uint32_t(s.indices.size());
  const auto at = [&](int i, int j) { return base + std::uint32_t(i * (segs + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      // Counter-clockwise seen from outside; the pole rows' degenerate halves are skipped.
      if (i > 0) s.indices.insert(s.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      if (i + 1 < rings) s.indices.insert(s.indices.end(), {at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  s.primitives.push_back({first, std::uint32_t(s.indices.size()) - first, material});
}

// Curved, finely tessellated geometry (issue 14's large scenes in small): a
// closed Lambert room under a ceiling lamp with a glossy metal sphere and a
// plastic one, 30k triangles in all, the room's walls midpoint-split too
// (scene/subdivide.h). The GPU's shadow maps draw it culled per cluster and
// simplified (the defaults); the CPU estimators trace the full triangles.
inline Scene curved_room_scene() {
  Scene s;
  s.materials = {lambert(glm::vec3(0.7f)), emitter(8.0f), glossy(glm::vec3(0.9f, 0.7f, 0.4f), 1.0f, 0.25f),
                 glossy(glm::vec3(0.7f, 0.1f, 0.08f), 0.0f, 0.35f)};
  add_axis_quad(s, 1, 0.0f, -1.0f, 1.0f, -1.0f, 1.0f, true, 0);   // floor
  add_axis_quad(s, 1, 2.0f, -1.0f, 1.0f, -1.0f, 1.0f, false, 0);  // ceiling
  add_axis_quad(s, 0, -1.0f, 0.0f, 2.0f, -1.0f, 1.0f, true, 0);
  add_axis_quad(s, 0, 1.0f, 0.0f, 2.0f, -1.0f, 1.0f, false, 0);
  add_axis_quad(s, 2, -1.0f, -1.0f, 1.0f, 0.0f, 2.0f, true, 0);
  add_axis_quad(s, 2, 1.0f, -1.0f, 1.0f, 0.0f, 2.0f, false, 0);
  add_axis_quad(s, 1, 1.99f, -0.25f, 0.25f, -0.25f, 0.25f, false, 1);  // lamp, facing down
  add_sphere(s, {-0.4f, 0.4f, -0.2f}, 0.4f, 48, 2);
  add_sphere(s, {0.45f, 0.3f, 0.3f}, 0.3f, 48, 3);
  subdivide(s, 30000);
  s.cameras.push_back(look_at_camera({0.0f, 1.2f, 0.95f}, {0.0f, 0.4f, -0.3f}, {0.0f, 1.0f, 0.0f}, 1.3f));
  return s;
}

}  // namespace vsl::test
