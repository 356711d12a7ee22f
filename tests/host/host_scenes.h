// Scenes built in C++ for the host (ray tracing, light tracing, radius)
// tests: boxes and plates at any scale and orientation, diffuse materials
// that make the glTF BRDF exactly Lambert.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "host/virtual_light.h"
#include "scene/scene.h"

namespace vsl::host_test {

// Exactly Lambert under brdf.h: no metal, no dielectric specular (F0 = F90 = 0).
inline Material lambert(float albedo) {
  Material m;
  m.base_color = glm::vec4(glm::vec3(albedo), 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.specular = 0.0f;
  return m;
}

// Appends triangle (a, b, c) (counter-clockwise seen from its front, where
// cross(b - a, c - a) points) with flat vertex normals.
inline void add_triangle(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, int material) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = std::uint32_t(s.vertices.size());
  for (const glm::vec3& p : {a, b, c}) {
    Vertex v;
    v.position = p;
    v.normal = n;
    glm::vec3 t = glm::normalize(b - a);
    v.tangent = glm::vec4(t, 1.0f);
    s.vertices.push_back(v);
    s.bounds.extend(p);
  }
  if (!s.primitives.empty() && s.primitives.back().material == material &&
      s.primitives.back().first_index + s.primitives.back().index_count == s.indices.size()) {
    s.primitives.back().index_count += 3;
  } else {
    s.primitives.push_back({std::uint32_t(s.indices.size()), 3, material});
  }
  for (std::uint32_t k = 0; k < 3; ++k) s.indices.push_back(base + k);
}

// Quad a b c d (counter-clockwise from its front) as two triangles.
inline void add_quad(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material) {
  add_triangle(s, a, b, c, material);
  add_triangle(s, a, c, d, material);
}

// The affine map applied to every corner: world = offset + M * local.
struct Placement {
  glm::mat3 M{1.0f};
  glm::vec3 offset{0.0f};
  glm::vec3 operator()(glm::vec3 p) const { return offset + M * p; }
};

// A rotation from three angles (radians).
inline glm::mat3 rotation(float a, float b, float c) {
  const glm::mat3 rx(1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a));
  const glm::mat3 ry(std::cos(b), 0, -std::sin(b), 0, 1, 0, std::sin(b), 0, std::cos(b));
  const glm::mat3 rz(std::cos(c), std::sin(c), 0, -std::sin(c), std::cos(c), 0, 0, 0, 1);
  return rz * ry * rx;
}

// The closed box [lo, hi]: 6 faces of 2 triangles each, appended in order
// (face f of the box is its triangles 2f and 2f+1), facing inward (a room)
// or outward (a block), all of `material`. P must be a similarity.
inline void add_box(Scene& s, glm::vec3 lo, glm::vec3 hi, int material, const Placement& P = {},
                    bool inward = true) {
  const auto c = [&](int x, int y, int z) {
    return P(glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z));
  };
  const glm::vec3 centre = P(0.5f * (lo + hi));
  // Each face wound so that its front (cross(b - a, c - a)) faces the centre.
  const auto face = [&](glm::vec3 a, glm::vec3 b, glm::vec3 cc, glm::vec3 d) {
    if ((glm::dot(glm::cross(b - a, cc - a), centre - a) > 0.0f) == inward)
      add_quad(s, a, b, cc, d, material);
    else
      add_quad(s, a, d, cc, b, material);
  };
  face(c(0, 0, 0), c(1, 0, 0), c(1, 0, 1), c(0, 0, 1));  // y = lo
  face(c(0, 1, 0), c(1, 1, 0), c(1, 1, 1), c(0, 1, 1));  // y = hi
  face(c(0, 0, 0), c(0, 1, 0), c(0, 1, 1), c(0, 0, 1));  // x = lo
  face(c(1, 0, 0), c(1, 1, 0), c(1, 1, 1), c(1, 0, 1));  // x = hi
  face(c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0));  // z = lo
  face(c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1));  // z = hi
}

// Splits light records into paths (each path starts with its bounce-0 record).
inline std::vector<std::pair<std::size_t, std::size_t>> path_ranges(
    const std::vector<VirtualLight>& lights) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (lights[i].bounce == 0) out.push_back({i, i});
    out.back().second = i + 1;
  }
  return out;
}

}  // namespace vsl::host_test
