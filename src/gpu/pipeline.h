// Small builders for shader modules, descriptor layouts and pipelines.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/handle.h"

namespace vsl {

class Context;

ShaderModule make_shader(Context& ctx, const uint32_t* code, std::size_t bytes);

// Bindings of one set: (binding, type, count, stages).
DescriptorSetLayout make_set_layout(Context& ctx,
                                    const std::vector<VkDescriptorSetLayoutBinding>& bindings);

PipelineLayout make_pipeline_layout(Context& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                    uint32_t push_bytes, VkShaderStageFlags push_stages);

// Specialization constants, each 4 bytes, ids 0..n-1 in order.
struct Specialization {
  std::vector<uint32_t> values;
  std::vector<VkSpecializationMapEntry> entries;
  VkSpecializationInfo info{};
  void add(uint32_t v);
  void add_float(float v);
  const VkSpecializationInfo* get();
};

PipelineHandle make_compute_pipeline(Context& ctx, VkShaderModule module, VkPipelineLayout layout,
                                     Specialization* spec = nullptr);

struct GraphicsDesc {
  VkShaderModule vert = VK_NULL_HANDLE;
  VkShaderModule frag = VK_NULL_HANDLE;  // may be null (depth-only)
  Specialization* frag_spec = nullptr;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  std::vector<VkVertexInputAttributeDescription> attributes;
  uint32_t vertex_stride = 0;
  uint32_t color_attachments = 0;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  bool depth_bias = false;
  float depth_bias_slope = 0.0f;
  float depth_bias_constant = 0.0f;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;  // GREATER_OR_EQUAL for reversed depth
  bool additive_blend = false;  // colour attachments: dst += src (ONE, ONE)
};

PipelineHandle make_graphics_pipeline(Context& ctx, const GraphicsDesc& d);

// A descriptor pool sized for `sets` sets of the given types.
DescriptorPool make_descriptor_pool(Context& ctx, const std::vector<VkDescriptorPoolSize>& sizes,
                                    uint32_t sets);
VkDescriptorSet allocate_set(Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// Descriptor writes collected, then flushed in one vkUpdateDescriptorSets.
// The shadow-map sampler: nearest (D32 has no linear filter on lavapipe),
// clamped, comparing LESS_OR_EQUAL (lit when not behind the map).
// A nearest-texel depth-compare sampler; `op` compares the reference
// against the stored depth (VK_COMPARE_OP_GREATER_OR_EQUAL for the shadow
// maps' reversed depth: lit when the point is no nearer the light).
Sampler make_compare_sampler(Context& ctx, VkCompareOp op);

class DescriptorWriter {
 public:
  explicit DescriptorWriter(VkDescriptorSet set) : set_(set) {}
  // range: bytes from the start (VK_WHOLE_SIZE: all); a dynamic uniform
  // buffer's window, its offset given at each bind.
  DescriptorWriter& buffer(uint32_t binding, VkDescriptorType type, VkBuffer buf,
                           VkDeviceSize range = VK_WHOLE_SIZE);
  DescriptorWriter& storage_image(uint32_t binding, VkImageView view);
  DescriptorWriter& sampled_image(uint32_t binding, VkImageView view, VkSampler sampler,
                                  VkImageLayout layout);
  void flush(Context& ctx);

 private:
  VkDescriptorSet set_;
  std::vector<VkDescriptorBufferInfo> buffers_;
  std::vector<VkDescriptorImageInfo> images_;
  struct Pending { uint32_t binding; VkDescriptorType type; std::size_t index; bool is_image; };
  std::vector<Pending> pending_;
};

}  // namespace vsl
