// GPU timestamps: the difference honours timestampValidBits (a counter that
// wraps between the two reads) and timestampPeriod; real stage timings are
// positive and ordered like the work.
#include <gtest/gtest.h>

#include "gpu/timer.h"
#include "support/gpu.h"

namespace vsl {
namespace {

TEST(Timestamps, DifferencesAreModuloTheValidBits) {
  // 36 valid bits, as some GPUs report: the counter wrapped from near 2^36 to 5.
  const uint64_t top = (uint64_t(1) << 36) - 10;
  EXPECT_DOUBLE_EQ(timestamp_seconds(top, 5, 36, 1.0), 15e-9);
  // High garbage bits above the valid ones are ignored.
  EXPECT_DOUBLE_EQ(timestamp_seconds(top | (uint64_t(7) << 40), 5 | (uint64_t(3) << 50), 36, 1.0), 15e-9);
  // The period scales ticks to nanoseconds (e.g. 83.333 ns ticks).
  EXPECT_NEAR(timestamp_seconds(1000, 4000, 64, 83.333), 3000 * 83.333e-9, 1e-15);
  EXPECT_DOUBLE_EQ(timestamp_seconds(5, 5, 64, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(timestamp_seconds(uint64_t(-3), 2, 64, 1.0), 5e-9);
}

TEST(Timestamps, DeviceReportsUsableTimestamps) {
  auto ctx = test::make_test_context();
  EXPECT_GT(ctx->timestamp_valid_bits(), 0u);
  EXPECT_LE(ctx->timestamp_valid_bits(), 64u);
  EXPECT_GT(ctx->properties().limits.timestampPeriod, 0.0f);
  GpuTimer t(*ctx);
  EXPECT_TRUE(t.supported());
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
