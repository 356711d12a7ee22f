// Shadow geometry in clusters, culled per view (issue 14): each primitive's
// triangles are sorted spatially (meshoptimizer) and cut into runs of at
// most kClusterTriangles, each with a bounding sphere; a shadow view then
// draws only the runs that can reach it, merged where they are adjacent in
// the index buffer. A cube face keeps what meets its 90-degree frustum; a
// hemisphere light's faces also drop what lies wholly behind its surface's
// plane (a segment from the light to a lit receiver never goes there); an
// orthographic map keeps everything (it covers the whole scene).
//
// Optionally the shadow geometry is simplified (meshopt_simplify, a target
// error as a fraction of the scene's extent; cut-out primitives are kept
// whole): fewer triangles per map, at the price of occluders that stand off
// the true surfaces by up to that error (docs/bench.md measures the trade).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shared/types.h"

namespace vsl {

inline constexpr std::uint32_t kClusterTriangles = 256;

struct ShadowCluster {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
  std::uint32_t first_index = 0;  // into ShadowClusters::shadow_indices
  std::uint32_t index_count = 0;
  int primitive = 0;
};

// The scene's triangles for the rasterizer: each primitive's spatially
// sorted, and the vertices in order of first use, so a cluster's vertices
// are close together in the buffer as well (lavapipe shades the vertex
// range an indexed draw spans).
struct ShadowClusters {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;          // every triangle (the G-buffer's)
  std::vector<std::uint32_t> shadow_indices;   // the shadow maps': `indices`, or simplified
  std::vector<Primitive> shadow_primitives;    // the primitives' ranges in shadow_indices
  std::vector<ShadowCluster> clusters;         // in shadow_indices order
};

ShadowClusters build_shadow_clusters(const Scene& scene, float simplify_error = 0.0f,
                                     std::uint32_t triangles_per_cluster = kClusterTriangles);

// Whether a cluster can appear in a light's view (face: GpuShadowView::face).
bool cluster_in_view(const ShadowCluster& c, const shader::GpuLight& light, std::uint32_t face);

}  // namespace vsl
