#include "scene/subdivide.h"

#include <algorithm>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vsl {

namespace {

Vertex midpoint(const Vertex& a, const Vertex& b) {
  Vertex m;
  m.position = 0.5f * (a.position + b.position);
  const glm::vec3 n = a.normal + b.normal;
  m.normal = glm::dot(n, n) > 0.0f ? glm::normalize(n) : a.normal;
  m.uv = 0.5f * (a.uv + b.uv);
  m.uv1 = 0.5f * (a.uv1 + b.uv1);
  m.color = 0.5f * (a.color + b.color);
  const glm::vec3 t = glm::vec3(a.tangent) + glm::vec3(b.tangent);
  m.tangent = glm::vec4(glm::dot(t, t) > 0.0f ? glm::normalize(t) : glm::vec3(a.tangent), a.tangent.w);
  return m;
}

// One pass over the splittable primitives.
void split_once(Scene& scene, const std::vector<bool>& split) {
  std::unordered_map<std::uint64_t, std::uint32_t> mids;
  auto mid = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
    auto [it, added] = mids.try_emplace(key, std::uint32_t(scene.vertices.size()));
    if (added) scene.vertices.push_back(midpoint(scene.vertices[a], scene.vertices[b]));
    return it->second;
  };
  std::vector<std::uint32_t> indices;
  std::vector<Primitive> prims;
  for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
    Primitive out = scene.primitives[p];
    out.first_index = std::uint32_t(indices.size());
    const Primitive& in = scene.primitives[p];
    for (std::uint32_t k = in.first_index; k + 2 < in.first_index + in.index_count; k += 3) {
      const std::uint32_t a = scene.indices[k], b = scene.indices[k + 1], c = scene.indices[k + 2];
      if (!split[p]) {
        indices.insert(indices.end(), {a, b, c});
        continue;
      }
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      indices.insert(indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    out.index_count = std::uint32_t(indices.size()) - out.first_index;
    prims.push_back(out);
  }
  scene.indices = std::move(indices);
  scene.primitives = std::move(prims);
}

}  // namespace

void subdivide(Scene& scene, std::size_t min_triangles) {
  std::vector<bool> split(scene.primitives.size());
  std::size_t splittable = 0;
  for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
    const Primitive& prim = scene.primitives[p];
    split[p] = !scene.materials[std::size_t(prim.material)].emissive();
    if (split[p]) splittable += prim.index_count / 3;
  }
  if (splittable == 0) return;
  while (scene.triangle_count() < min_triangles) {
    // The last pass splits only the largest primitives it needs (whole
    // primitives, so no edge is split on one side only), to land near the
    // target rather than up to 4x past it.
    std::size_t need = min_triangles - scene.triangle_count();
    std::vector<bool> now(split.size(), false);
    if (3 * splittable <= need) {
      now = split;
    } else {
      std::vector<std::size_t> order;
      for (std::size_t p = 0; p < split.size(); ++p)
        if (split[p]) order.push_back(p);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return scene.primitives[a].index_count > scene.primitives[b].index_count;
      });
      for (std::size_t p : order) {
        if (need == 0) break;
        now[p] = true;
        const std::size_t added = 3 * std::size_t(scene.primitives[p].index_count / 3);
        need = added >= need ? 0 : need - added;
      }
    }
    std::size_t splitting = 0;
    for (std::size_t p = 0; p < now.size(); ++p)
      if (now[p]) splitting += scene.primitives[p].index_count / 3;
    // Each split triangle adds 3 triangles and at most 3 vertices.
    const std::size_t new_tris = scene.triangle_count() + 3 * splitting;
    if (3 * new_tris > 0xffffffffu || scene.vertices.size() + 3 * splitting > 0xffffffffu)
      fail("--subdivide ", min_triangles, ": ", new_tris, " triangles exceed 32-bit indices");
    split_once(scene, now);
    splittable = 0;
    for (std::size_t p = 0; p < split.size(); ++p)
      if (split[p]) splittable += scene.primitives[p].index_count / 3;
  }
}

}  // namespace vsl
