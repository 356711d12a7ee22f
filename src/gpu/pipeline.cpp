#include "gpu/pipeline.h"

#include <cstring>

#include "gpu/check.h"
#include "gpu/context.h"

namespace vsl {

ShaderModule make_shader(Context& ctx, const uint32_t* code, std::size_t bytes) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = bytes;
  ci.pCode = code;
  VkShaderModule m;
  VK_CHECK(vkCreateShaderModule(ctx.device(), &ci, nullptr, &m));
  return ShaderModule(ctx.device(), m);
}

DescriptorSetLayout make_set_layout(Context& ctx,
                                    const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = uint32_t(bindings.size());
  ci.pBindings = bindings.data();
  VkDescriptorSetLayout l;
  VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &ci, nullptr, &l));
  return DescriptorSetLayout(ctx.device(), l);
}

PipelineLayout make_pipeline_layout(Context& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                    uint32_t push_bytes, VkShaderStageFlags push_stages) {
  VkPushConstantRange range{push_stages, 0, push_bytes};
  VkPipelineLayoutCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = uint32_t(sets.size());
  ci.pSetLayouts = sets.data();
  ci.pushConstantRangeCount = push_bytes ? 1 : 0;
  ci.pPushConstantRanges = &range;
  VkPipelineLayout l;
  VK_CHECK(vkCreatePipelineLayout(ctx.device(), &ci, nullptr, &l));
  return PipelineLayout(ctx.device(), l);
}

Sampler make_compare_sampler(Context& ctx, VkCompareOp op) {
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = VK_FILTER_NEAREST;
  si.minFilter = VK_FILTER_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.compareEnable = VK_TRUE;
  si.compareOp = op;
  si.maxLod = 0.0f;
  VkSampler s;
  VK_CHECK(vkCreateSampler(ctx.device(), &si, nullptr, &s));
  return Sampler(ctx.device(), s);
}

void Specialization::add(uint32_t v) {
  entries.push_back({uint32_t(entries.size()), uint32_t(values.size() * 4), 4});
  values.push_back(v);
}

void Specialization::add_float(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  add(bits);
}

const VkSpecializationInfo* Specialization::get() {
  info.mapEntryCount = uint32_t(entries.size());
  info.pMapEntries = entries.data();
  info.dataSize = values.size() * 4;
  info.pData = values.data();
  return &info;
}

PipelineHandle make_compute_pipeline(Context& ctx, VkShaderModule module, VkPipelineLayout layout,
                                     Specialization* spec) {
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module;
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = spec ? spec->get() : nullptr;
  ci.layout = layout;
  VkPipeline p;
  VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &p));
  return PipelineHandle(ctx.device(), p);
}

PipelineHandle make_graphics_pipeline(Context& ctx, const GraphicsDesc& d) {
  VkPipelineShaderStageCreateInfo stages[2]{};
  uint32_t nstages = 0;
  stages[nstages++] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                       VK_SHADER_STAGE_VERTEX_BIT, d.vert, "main", nullptr};
  if (d.frag)
    stages[nstages++] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                         VK_SHADER_STAGE_FRAGMENT_BIT, d.frag, "main",
                         d.frag_spec ? d.frag_spec->get() : nullptr};

  VkVertexInputBindingDescription binding{0, d.vertex_stride, VK_VERTEX_INPUT_RATE_VERTEX};
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = d.attributes.empty() ? 0 : 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = uint32_t(d.attributes.size());
  vi.pVertexAttributeDescriptions = d.attributes.data();

  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = d.cull;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  rs.depthBiasEnable = d.depth_bias ? VK_TRUE : VK_FALSE;
  rs.depthBiasSlopeFactor = d.depth_bias_slope;
  rs.depthBiasConstantFactor = d.depth_bias_constant;

  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = VK_TRUE;
  ds.depthCompareOp = d.depth_compare;

  std::vector<VkPipelineColorBlendAttachmentState> blends(d.color_attachments);
  for (auto& b : blends) {
    b.colorWriteMask = 0xF;
    if (d.additive_blend) {
      b.blendEnable = VK_TRUE;
      b.srcColorBlendFactor = b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
      b.srcAlphaBlendFactor = b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
    }
  }
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = uint32_t(blends.size());
  cb.pAttachments = blends.data();

  VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dyn;

  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  ci.stageCount = nstages;
  ci.pStages = stages;
  ci.pVertexInputState = &vi;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vp;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pDepthStencilState = &ds;
  ci.pColorBlendState = &cb;
  ci.pDynamicState = &dy;
  ci.layout = d.layout;
  ci.renderPass = d.render_pass;
  VkPipeline p;
  VK_CHECK(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &p));
  return PipelineHandle(ctx.device(), p);
}

DescriptorPool make_descriptor_pool(Context& ctx, const std::vector<VkDescriptorPoolSize>& sizes,
                                    uint32_t sets) {
  VkDescriptorPoolCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  ci.maxSets = sets;
  ci.poolSizeCount = uint32_t(sizes.size());
  ci.pPoolSizes = sizes.data();
  VkDescriptorPool p;
  VK_CHECK(vkCreateDescriptorPool(ctx.device(), &ci, nullptr, &p));
  return DescriptorPool(ctx.device(), p);
}

VkDescriptorSet allocate_set(Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout;
  VkDescriptorSet s;
  VK_CHECK(vkAllocateDescriptorSets(ctx.device(), &ai, &s));
  return s;
}

DescriptorWriter& DescriptorWriter::buffer(uint32_t binding, VkDescriptorType type, VkBuffer buf,
                                           VkDeviceSize range) {
  buffers_.push_back({buf, 0, range});
  pending_.push_back({binding, type, buffers_.size() - 1, false});
  return *this;
}

DescriptorWriter& DescriptorWriter::storage_image(uint32_t binding, VkImageView view) {
  images_.push_back({VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
  pending_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, images_.size() - 1, true});
  return *this;
}

DescriptorWriter& DescriptorWriter::sampled_image(uint32_t binding, VkImageView view,
                                                  VkSampler sampler, VkImageLayout layout) {
  images_.push_back({sampler, view, layout});
  pending_.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size() - 1, true});
  return *this;
}

void DescriptorWriter::flush(Context& ctx) {
  std::vector<VkWriteDescriptorSet> writes;
  for (const Pending& p : pending_) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = p.binding;
    w.descriptorCount = 1;
    w.descriptorType = p.type;
    if (p.is_image) w.pImageInfo = &images_[p.index];
    else w.pBufferInfo = &buffers_[p.index];
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(ctx.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
  pending_.clear();
}

}  // namespace vsl
