#include "render/vsl_eval.h"
#include "shared/config.h"

#include <cstdint>

#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "shaders/vsl_eval.comp.h"

namespace vsl {

static_assert(sizeof(shader::EvalCase) == 2 * 128 + 32, "std430 layout of EvalCase");

std::vector<glm::vec3> evaluate_on_gpu(Context& ctx, const std::vector<shader::EvalCase>& cases) {
  const std::size_t n = cases.size();
  std::vector<glm::vec3> out(n);
  if (n == 0) return out;
  Buffer in(ctx, n * sizeof(shader::EvalCase), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  in.write(cases.data(), n * sizeof(shader::EvalCase));
  Buffer res(ctx, n * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);

  DescriptorSetLayout layout = make_set_layout(
      ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}});
  DescriptorPool pool = make_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}}, 1);
  VkDescriptorSet set = allocate_set(ctx, pool, layout);
  DescriptorWriter(set)
      .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, in.handle())
      .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, res.handle())
      .flush(ctx);
  PipelineLayout pl = make_pipeline_layout(ctx, {layout}, sizeof(uint32_t), VK_SHADER_STAGE_COMPUTE_BIT);
  ShaderModule mod = make_shader(ctx, spv_vsl_eval_comp, sizeof(spv_vsl_eval_comp));
  PipelineHandle pipe = make_compute_pipeline(ctx, mod, pl);

  const uint32_t count = uint32_t(n);
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipe);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pl, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cb, pl, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(count), &count);
    vkCmdDispatch(cb, (count + CONFIG_ITEM_GROUP - 1) / CONFIG_ITEM_GROUP, 1, 1);
    VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b, 0,
                         nullptr, 0, nullptr);
  });
  const auto* r = static_cast<const glm::vec4*>(res.mapped());
  for (std::size_t i = 0; i < n; ++i) out[i] = glm::vec3(r[i]);
  return out;
}

}  // namespace vsl
