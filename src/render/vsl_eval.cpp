#include "render/vsl_eval.h"
#include "shared/config.h"

#include <cstdint>

#include "gpu/kernel.h"
#include "gpu/pipeline.h"
#include "render/pass_util.h"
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

  Kernel k(ctx, spv_vsl_eval_comp, sizeof(spv_vsl_eval_comp),
           {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, sizeof(uint32_t));
  k.writer()
      .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, in.handle())
      .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, res.handle())
      .flush(ctx);
  const uint32_t count = uint32_t(n);
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    k.dispatch(cb, &count, (count + CONFIG_ITEM_GROUP - 1) / CONFIG_ITEM_GROUP);
    memory_barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                   VK_ACCESS_HOST_READ_BIT);
  });
  const auto* r = static_cast<const glm::vec4*>(res.mapped());
  for (std::size_t i = 0; i < n; ++i) out[i] = glm::vec3(r[i]);
  return out;
}

}  // namespace vsl
