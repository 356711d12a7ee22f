#include "render/shadow_clusters.h"

#include <algorithm>
#include <cmath>

#include <meshoptimizer.h>

#include "shared/shadow.h"

namespace vsl {

ShadowClusters build_shadow_clusters(const Scene& scene, float simplify_error, std::uint32_t per_cluster) {
  ShadowClusters out;
  out.indices = scene.indices;
  per_cluster = std::max(per_cluster, 1u);
  for (const Primitive& prim : scene.primitives) {
    if (prim.index_count < 3) continue;
    std::uint32_t* range = out.indices.data() + prim.first_index;
    const std::vector<std::uint32_t> in(range, range + prim.index_count);
    meshopt_spatialSortTriangles(range, in.data(), in.size(), &scene.vertices[0].position.x, scene.vertices.size(),
                                 sizeof(Vertex));
  }
  out.vertices.resize(scene.vertices.size());
  if (!out.indices.empty())
    out.vertices.resize(meshopt_optimizeVertexFetch(out.vertices.data(), out.indices.data(), out.indices.size(),
                                                    scene.vertices.data(), scene.vertices.size(), sizeof(Vertex)));
  // The shadow maps' triangles: simplified per primitive (then sorted
  // again, for tight clusters), or all of them.
  out.shadow_primitives = scene.primitives;
  if (simplify_error > 0.0f && !out.vertices.empty()) {
    for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
      const Primitive& prim = scene.primitives[p];
      Primitive& sp = out.shadow_primitives[p];
      sp.first_index = std::uint32_t(out.shadow_indices.size());
      const std::uint32_t* src = out.indices.data() + prim.first_index;
      if (scene.materials[std::size_t(prim.material)].alpha_mode != AlphaMode::Opaque || prim.index_count < 3) {
        out.shadow_indices.insert(out.shadow_indices.end(), src, src + prim.index_count);
      } else {
        std::vector<std::uint32_t> simple(prim.index_count);
        simple.resize(meshopt_simplify(simple.data(), src, prim.index_count, &out.vertices[0].position.x,
                                       out.vertices.size(), sizeof(Vertex), 0, simplify_error, 0, nullptr));
        std::vector<std::uint32_t> sorted(simple.size());
        meshopt_spatialSortTriangles(sorted.data(), simple.data(), simple.size(), &out.vertices[0].position.x,
                                     out.vertices.size(), sizeof(Vertex));
        out.shadow_indices.insert(out.shadow_indices.end(), sorted.begin(), sorted.end());
      }
      sp.index_count = std::uint32_t(out.shadow_indices.size()) - sp.first_index;
    }
  } else {
    out.shadow_indices = out.indices;
  }
  for (std::size_t p = 0; p < out.shadow_primitives.size(); ++p) {
    const Primitive& prim = out.shadow_primitives[p];
    if (prim.index_count < 3) continue;
    const std::uint32_t* range = out.shadow_indices.data() + prim.first_index;
    for (std::uint32_t k = 0; k < prim.index_count; k += 3 * per_cluster) {
      ShadowCluster c;
      c.first_index = prim.first_index + k;
      c.index_count = std::min(3 * per_cluster, prim.index_count - k);
      c.primitive = int(p);
      Bounds b;
      for (std::uint32_t i = 0; i < c.index_count; ++i) b.extend(out.vertices[range[k + i]].position);
      c.center = b.center();
      float r2 = 0.0f;
      for (std::uint32_t i = 0; i < c.index_count; ++i) {
        const glm::vec3 d = out.vertices[range[k + i]].position - c.center;
        r2 = std::max(r2, glm::dot(d, d));
      }
      // A little more than the farthest vertex, for the rounding of the tests.
      c.radius = std::sqrt(r2) * (1.0f + 1e-5f) + 1e-7f * (glm::length(c.center) + 1.0f);
      out.clusters.push_back(c);
    }
  }
  return out;
}

bool cluster_in_view(const ShadowCluster& c, const shader::GpuLight& light, std::uint32_t face) {
  const int kind = int(light.position.w);
  if (kind == LIGHT_DIRECTIONAL) return true;
  const glm::vec3 q = shader::shadow_local(light, c.center - glm::vec3(light.position));
  const float r = c.radius;
  // Behind a hemisphere light's plane (its local +z is the emitting axis).
  if (kind == LIGHT_HEMI && q.z < -r) return false;
  const int axis = int(face / 2);
  const float s = face % 2 == 0 ? 1.0f : -1.0f;
  const float z = s * shader::axis_component(q, axis);
  const float u = shader::axis_component(q, (axis + 1) % 3);
  const float v = shader::axis_component(q, (axis + 2) % 3);
  // The face sees z >= near and |u|, |v| <= z: four planes through the
  // light with unit normals (z -+ u) / sqrt 2, (z -+ v) / sqrt 2.
  const float k = 0.70710678f;
  if (z < -r) return false;
  return (z - u) * k >= -r && (z + u) * k >= -r && (z - v) * k >= -r && (z + v) * k >= -r;
}

}  // namespace vsl
