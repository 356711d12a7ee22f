// The scene on the GPU: one vertex and one index buffer for everything, the
// material table, and one descriptor set per material for its texture
// (lavapipe cannot index sampler arrays dynamically).
#pragma once

#include <vector>

#include "gpu/handle.h"
#include "gpu/resources.h"
#include "scene/scene.h"

namespace vsl {

class SceneGpu {
 public:
  SceneGpu(Context& ctx, const Scene& scene);

  const Scene& scene() const { return *scene_; }
  VkBuffer vertices() const { return vertices_.handle(); }
  VkBuffer indices() const { return indices_.handle(); }
  VkBuffer materials() const { return materials_.handle(); }
  VkDescriptorSetLayout material_set_layout() const { return material_layout_; }
  VkDescriptorSet material_set(int material) const { return material_sets_[material]; }

 private:
  const Scene* scene_;
  Buffer vertices_;
  Buffer indices_;
  Buffer materials_;
  std::vector<Image2D> textures_;
  Image2D white_;
  Sampler sampler_;
  DescriptorSetLayout material_layout_;
  DescriptorPool pool_;
  std::vector<VkDescriptorSet> material_sets_;
};

}  // namespace vsl
