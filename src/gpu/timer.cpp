#include "gpu/timer.h"

#include "gpu/check.h"
#include "gpu/context.h"

namespace vsl {

GpuTimer::GpuTimer(Context& ctx, uint32_t capacity) : ctx_(&ctx), capacity_(capacity) {
  const auto& limits = ctx.properties().limits;
  supported_ = limits.timestampComputeAndGraphics == VK_TRUE;
  period_ns_ = limits.timestampPeriod;
  if (!supported_) return;
  VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = capacity_;
  VkQueryPool p;
  VK_CHECK(vkCreateQueryPool(ctx.device(), &ci, nullptr, &p));
  pool_ = QueryPool(ctx.device(), p);
}

void GpuTimer::reset(VkCommandBuffer cb) {
  used_ = 0;
  stages_.clear();
  if (supported_) vkCmdResetQueryPool(cb, pool_, 0, capacity_);
}

void GpuTimer::begin(VkCommandBuffer cb, const std::string& stage) {
  if (!supported_ || used_ + 2 > capacity_) return;
  stages_.push_back(stage);
  vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_, used_++);
}

void GpuTimer::end(VkCommandBuffer cb) {
  if (!supported_ || used_ % 2 == 0) return;
  vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, used_++);
}

std::vector<std::pair<std::string, double>> GpuTimer::collect() {
  std::vector<std::pair<std::string, double>> out;
  if (!supported_ || used_ == 0) return out;
  std::vector<uint64_t> ts(used_);
  VK_CHECK(vkGetQueryPoolResults(ctx_->device(), pool_, 0, used_, ts.size() * sizeof(uint64_t),
                                 ts.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  for (uint32_t i = 0; i + 1 < used_; i += 2) {
    const uint64_t dt = ts[i + 1] >= ts[i] ? ts[i + 1] - ts[i] : 0;
    out.emplace_back(stages_[i / 2], double(dt) * period_ns_ * 1e-9);
  }
  return out;
}

}  // namespace vsl
