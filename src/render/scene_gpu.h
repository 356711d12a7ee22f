// The scene on the GPU: one vertex and one index buffer for everything (its
// shadow clusters alongside), the
// material table, and one descriptor set per material for its four texture
// slots (lavapipe cannot index sampler arrays dynamically). A texture is
// uploaded as sRGB, as linear, or both, as its roles need; each gets the
// sampler of its wrap modes.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "gpu/handle.h"
#include "gpu/resources.h"
#include "render/shadow_clusters.h"
#include "scene/scene.h"

namespace vsl {

class SceneGpu {
 public:
  // shadow_simplify: the shadow geometry's simplification error (render/shadow_clusters.h); 0 = none.
  SceneGpu(Context& ctx, const Scene& scene, float shadow_simplify = 0.0f);

  const Scene& scene() const { return *scene_; }
  VkBuffer vertices() const { return vertices_.handle(); }
  // Each primitive's triangles spatially sorted (render/shadow_clusters.h).
  VkBuffer indices() const { return indices_.handle(); }
  const std::vector<ShadowCluster>& clusters() const { return clusters_; }
  // What the shadow maps draw: the same triangles, or simplified ones.
  VkBuffer shadow_indices() const { return shadow_indices_.handle() ? shadow_indices_.handle() : indices_.handle(); }
  const std::vector<Primitive>& shadow_primitives() const { return shadow_primitives_; }
  std::size_t shadow_triangle_count() const { return shadow_triangles_; }
  VkBuffer materials() const { return materials_.handle(); }
  VkDescriptorSetLayout material_set_layout() const { return material_layout_; }
  VkDescriptorSet material_set(int material) const { return material_sets_[material]; }

 private:
  const Scene* scene_;
  Buffer vertices_;
  Buffer indices_;
  std::vector<ShadowCluster> clusters_;
  Buffer shadow_indices_;  // empty when the shadow maps draw `indices_`
  std::vector<Primitive> shadow_primitives_;
  std::size_t shadow_triangles_ = 0;
  Buffer materials_;
  std::vector<Image2D> srgb_;    // per Scene texture, when a colour role uses it
  std::vector<Image2D> linear_;  // per Scene texture, when a data role uses it
  Image2D white_srgb_;
  Image2D white_linear_;
  std::map<std::pair<Wrap, Wrap>, Sampler> samplers_;
  DescriptorSetLayout material_layout_;
  DescriptorPool pool_;
  std::vector<VkDescriptorSet> material_sets_;
};

}  // namespace vsl
