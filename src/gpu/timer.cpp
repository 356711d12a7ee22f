#include "gpu/timer.h"

#include "gpu/check.h"
#include "gpu/context.h"

namespace vsl {

GpuTimer::GpuTimer(Context& ctx, uint32_t capacity) : ctx_(&ctx), capacity_(capacity) {
  const auto& limits = ctx.properties().limits;
  // timestampComputeAndGraphics promises timestamps on every graphics and
  // compute queue; without it the queue's own valid bits decide.
  bits_ = ctx.timestamp_valid_bits();
  supported_ = bits_ > 0 && limits.timestampPeriod > 0.0f;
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
  for (uint32_t i = 0; i + 1 < used_; i += 2) out.emplace_back(stages_[i / 2], seconds_between(ts[i], ts[i + 1]));
  return out;
}

double timestamp_seconds(uint64_t begin, uint64_t end, uint32_t valid_bits, double period_ns) {
  // Only the low `valid_bits` bits are meaningful; a wrap between the two
  // reads is undone by the modular difference.
  const uint64_t mask = valid_bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << valid_bits) - 1;
  const uint64_t dt = ((end & mask) - (begin & mask)) & mask;
  return double(dt) * period_ns * 1e-9;
}

double GpuTimer::seconds_between(uint64_t begin, uint64_t end) const {
  return timestamp_seconds(begin, end, bits_, period_ns_);
}

}  // namespace vsl
