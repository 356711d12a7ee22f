#include "gpu/calibration.h"

#include <chrono>
#include "shared/config.h"

#include "gpu/check.h"
#include "gpu/kernel.h"
#include "gpu/resources.h"
#include "gpu/timer.h"
#include "shaders/calibrate.comp.h"

namespace vsl {

namespace {
struct CalibrationPush {
  uint32_t samples, layers, side, pad;
};
constexpr uint32_t kSide = 256, kLayers = 6;
constexpr double kFlopPerSample = 288.0;
}  // namespace

Calibration run_calibration(Context& ctx, uint32_t invocations, uint32_t samples_each) {
  ImageDesc d;
  d.format = VK_FORMAT_D32_SFLOAT;
  d.width = d.height = kSide;
  d.layers = kLayers;
  // Attachment usage: the read-only depth layout needs it, as shadow maps have it.
  d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  d.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  Image2D maps(ctx, d);
  Sampler sampler = make_compare_sampler(ctx, VK_COMPARE_OP_GREATER_OR_EQUAL);  // as the shadow maps
  Buffer out(ctx, std::size_t(invocations) * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  Kernel k(ctx, spv_calibrate_comp, sizeof(spv_calibrate_comp),
           {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
           sizeof(CalibrationPush));
  k.writer()
      .sampled_image(0, maps.view(), sampler, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)
      .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out.handle())
      .flush(ctx);
  GpuTimer timer(ctx);
  const CalibrationPush push{samples_each, kLayers, kSide, 0};
  const auto wall0 = std::chrono::steady_clock::now();
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    transition(cb, maps, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
               0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkClearDepthStencilValue half{0.5f, 0};
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, kLayers};
    vkCmdClearDepthStencilImage(cb, maps.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &half, 1, &range);
    transition(cb, maps, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
               VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
               VK_ACCESS_SHADER_READ_BIT);
    timer.reset(cb);
    timer.begin(cb, "calibration");
    k.dispatch(cb, &push, (invocations + CONFIG_ITEM_GROUP - 1) / CONFIG_ITEM_GROUP);
    timer.end(cb);
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  Calibration c;
  for (const auto& [name, t] : timer.collect()) c.seconds += t;
  // After other work, lavapipe's timestamps around this dispatch have come
  // back near zero (tests/render/budget_test.cpp); the submission's wall
  // time, which includes the dispatch, is then the measure.
  if (c.seconds < 0.5 * wall) {
    c.seconds = wall;
    c.wall_clock = true;
  }
  c.samples = std::uint64_t(invocations) * samples_each;
  if (c.seconds > 0.0) {
    c.ns_per_sample = c.seconds * 1e9 / double(c.samples);
    c.gflops = kFlopPerSample * double(c.samples) / c.seconds * 1e-9;
  }
  return c;
}

Calibration calibrate(Context& ctx, uint32_t invocations) {
  run_calibration(ctx, invocations, 64);  // the warm-up (calibration.h)
  // The fastest: interference only ever slows a dispatch.
  Calibration best;
  for (int i = 0; i < 3; ++i) {
    const Calibration c = run_calibration(ctx, invocations, 64);
    if (c.ns_per_sample > 0.0 && (!(best.ns_per_sample > 0.0) || c.ns_per_sample < best.ns_per_sample)) best = c;
  }
  return best;
}

}  // namespace vsl
