// Midpoint subdivision keeps the surfaces, the emitters and the attributes.
#include <gtest/gtest.h>

#include <map>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "scene/builtin.h"
#include "scene/subdivide.h"

namespace vsl {
namespace {

double area_of(const Scene& s, const Primitive& p) {
  double a = 0.0;
  for (std::uint32_t k = p.first_index; k < p.first_index + p.index_count; k += 3) {
    const glm::vec3 v0 = s.vertices[s.indices[k]].position, v1 = s.vertices[s.indices[k + 1]].position,
                    v2 = s.vertices[s.indices[k + 2]].position;
    a += 0.5 * double(glm::length(glm::cross(v1 - v0, v2 - v0)));
  }
  return a;
}

// Edges used by exactly one triangle: a watertight split adds none inside a mesh.
std::size_t open_edges(const Scene& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (std::size_t k = 0; k < s.indices.size(); k += 3)
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = s.indices[k + e], b = s.indices[k + (e + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }
  std::size_t open = 0;
  for (const auto& [edge, n] : uses) open += n == 1;
  return open;
}

TEST(Subdivide, KeepsAreaEmittersAndBoundsOnTableau) {
  const Scene before = load_scene("tableau");
  Scene after = before;
  subdivide(after, 50000);
  EXPECT_GE(after.triangle_count(), 50000u);
  // The last pass stops near the target: past it by at most the largest primitive's split.
  std::size_t largest = 0;
  for (const Primitive& p : after.primitives) largest = std::max<std::size_t>(largest, p.index_count / 3);
  EXPECT_LE(after.triangle_count(), 50000u + largest);
  ASSERT_EQ(after.primitives.size(), before.primitives.size());
  for (std::size_t p = 0; p < before.primitives.size(); ++p) {
    const bool emits = before.materials[std::size_t(before.primitives[p].material)].emissive();
    const double a0 = area_of(before, before.primitives[p]), a1 = area_of(after, after.primitives[p]);
    EXPECT_NEAR(a1, a0, 1e-4 * a0) << "primitive " << p;
    if (emits) {
      EXPECT_EQ(after.primitives[p].index_count, before.primitives[p].index_count);
    } else if (before.primitives[p].index_count > 0) {
      EXPECT_GT(after.primitives[p].index_count, before.primitives[p].index_count);
    }
  }
  EXPECT_EQ(emissive_triangles(after).size(), emissive_triangles(before).size());
  EXPECT_EQ(after.bounds.lo, before.bounds.lo);
  EXPECT_EQ(after.bounds.hi, before.bounds.hi);
}

TEST(Subdivide, SplitsAClosedMeshWithoutCracks) {
  // A tetrahedron: closed, so any unshared midpoint would open an edge.
  Scene s;
  s.materials.push_back(Material{});
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
    Vertex v;
    v.position = p;
    v.uv = glm::vec2(p.x, p.y);
    v.color = glm::vec4(p, 1.0f);
    s.vertices.push_back(v);
    s.bounds.extend(p);
  }
  s.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  s.primitives.push_back({0, 12, 0});
  ASSERT_EQ(open_edges(s), 0u);
  subdivide(s, 100);
  EXPECT_EQ(s.triangle_count(), 4u * 4 * 4 * 4);  // three passes: 4 -> 16 -> 64 -> 256
  EXPECT_EQ(open_edges(s), 0u);
  // V - E + F = 2 for the closed surface.
  EXPECT_EQ(long(s.vertices.size()) - long(s.indices.size() / 2) + long(s.triangle_count()), 2);
  // Attributes are linear in position here, and stay so.
  for (const Vertex& v : s.vertices) {
    EXPECT_NEAR(v.uv.x, v.position.x, 1e-6f);
    EXPECT_NEAR(v.color.z, v.position.z, 1e-6f);
  }
}

TEST(Subdivide, NothingToSplitIsANoOp) {
  Scene s = load_scene("tableau");
  const std::size_t n = s.triangle_count();
  subdivide(s, n);
  EXPECT_EQ(s.triangle_count(), n);
  for (Material& m : s.materials) m.emission = glm::vec3(1.0f);
  subdivide(s, 10 * n);
  EXPECT_EQ(s.triangle_count(), n);
}

}  // namespace
}  // namespace vsl
