// Shadow maps for a batch of lights, in one render pass into a layered D32
// array image (Vulkan 1.2 shaderOutputLayer): each view (cube face or orthographic map) picks
// its layer in the vertex shader from the instance index. Unculled, every
// primitive is one draw instanced over the batch's views; culled
// (cull_with), each view draws its own runs of surviving clusters
// (render/shadow_clusters.h), all of them through one indirect multi-draw.
// Cut-out materials draw through a fragment shader that discards their
// holes, primitive by primitive.
#pragma once

#include <memory>
#include <vector>

#include "gpu/handle.h"
#include "gpu/resources.h"
#include "render/lights.h"
#include "render/scene_gpu.h"
#include "render/shadow_maps.h"

namespace vsl {

class ShadowPass {
 public:
  // `layers`: capacity of the array image; `lights`, `views`: GPU buffers of
  // GpuLight and GpuShadowView.
  ShadowPass(Context& ctx, const SceneGpu& scene, uint32_t resolution, uint32_t layers,
             VkBuffer lights, VkBuffer views);
  // Culls the scene's clusters per view from here on (render/shadow_clusters.h):
  // host copies of the buffers' lights and views.
  void cull_with(std::vector<GpuLight> lights, std::vector<GpuShadowView> views);
  // Draws views [first_view, first_view + view_count), which use array
  // layers [0, layers): only those are cleared. With culling, the draw
  // commands live in one buffer until the next record(): submit and wait in
  // between (every caller does).
  void record(VkCommandBuffer cb, uint32_t first_view, uint32_t view_count, uint32_t layers);
  // Triangles the last record() drew, summed over its views.
  std::uint64_t triangles_drawn() const { return triangles_drawn_; }
  const Image2D& maps() const { return *maps_; }
  VkSampler compare_sampler() const { return sampler_; }
  uint32_t resolution() const { return resolution_; }

 private:
  const SceneGpu* scene_;
  uint32_t resolution_;
  ShadowMaps maps_;
  Sampler sampler_;
  struct Compiled {  // shared by every shadow pass of a Context
    RenderPass pass;
    DescriptorSetLayout set_layout;
    PipelineLayout layout;
    PipelineHandle pipeline;
  };
  std::shared_ptr<Compiled> compiled_;
  uint32_t layers_;
  // One per layer count a record() has used: a batch clears only its layers.
  std::vector<std::pair<uint32_t, Framebuffer>> framebuffers_;
  DescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  bool cutouts_ = false;
  PipelineLayout alpha_layout_;
  PipelineHandle alpha_pipeline_;
  // Culling.
  Context* ctx_ = nullptr;
  bool culling_ = false;
  std::vector<GpuLight> host_lights_;
  std::vector<GpuShadowView> host_views_;
  Buffer commands_;
  std::uint64_t triangles_drawn_ = 0;
};

}  // namespace vsl
